# Example programs and the command-line program `developable_approximation`.
find_package(Boost REQUIRED COMPONENTS program_options)

add_executable(developable_approximation_example developable_approximation_example.cpp)
target_link_libraries(developable_approximation_example PRIVATE CGAL_Developable_approximation)
target_compile_definitions(developable_approximation_example PRIVATE
  DEVELOPABLE_DEFAULT_MESH="${DEVELOPABLE_DEFAULT_MESH}")

add_executable(developable_approximation_constrained_polyhedron developable_approximation_constrained_polyhedron.cpp)
target_link_libraries(developable_approximation_constrained_polyhedron PRIVATE CGAL_Developable_approximation)
target_compile_definitions(developable_approximation_constrained_polyhedron PRIVATE
  DEVELOPABLE_CONSTRAINED_EXAMPLE_MESH="${DEVELOPABLE_CGAL_DATA_DIR}/data/meshes/three_peaks.off")

# The command-line program.
add_executable(developable_approximation developable_approximation_cli.cpp)
target_link_libraries(developable_approximation PRIVATE CGAL_Developable_approximation Boost::program_options)
target_compile_definitions(developable_approximation PRIVATE
  DEVELOPABLE_DEFAULT_MESH="${DEVELOPABLE_DEFAULT_MESH}"
  DEVELOPABLE_DEFAULT_OUTPUT="${PROJECT_BINARY_DIR}/developable_output.off")

# The examples run on CGAL's demo data as part of the test suite.
if(EXISTS "${DEVELOPABLE_DEFAULT_MESH}")
  add_test(NAME example_developable_approximation_constrained_polyhedron
           COMMAND developable_approximation_constrained_polyhedron)
  add_test(NAME cli_runs_on_default_mesh COMMAND developable_approximation --quiet --iterations 5)
  add_test(NAME cli_refuses_bad_option COMMAND developable_approximation --no-such-option)
  set_tests_properties(cli_refuses_bad_option PROPERTIES WILL_FAIL TRUE)
  add_test(NAME cli_refuses_missing_file COMMAND developable_approximation /nonexistent/mesh.off)
  set_tests_properties(cli_refuses_missing_file PROPERTIES WILL_FAIL TRUE)
  add_test(NAME cli_refuses_invalid_parameter COMMAND developable_approximation --min-angle -1)
  set_tests_properties(cli_refuses_invalid_parameter PROPERTIES WILL_FAIL TRUE)
endif()
