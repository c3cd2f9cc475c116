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
  # Each failure: a non-zero exit code, one line naming the problem, no output file left.
  set(cli_output "${CMAKE_CURRENT_BINARY_DIR}/cli_test_output.off")
  file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/not_a_mesh.off" "this is not an OFF file\n")
  # Arguments separated by commas (a CMake list would split the table's entries).
  set(cli_failures
    "bad_option|--no-such-option"
    "bad_option_value|--iterations,many"
    "invalid_parameter|--min-angle,-1,${DEVELOPABLE_DEFAULT_MESH},${cli_output}"
    "missing_file|/nonexistent/mesh.off,${cli_output}"
    "directory|${CMAKE_CURRENT_BINARY_DIR},${cli_output}"
    "wrong_format|${CMAKE_CURRENT_BINARY_DIR}/not_a_mesh.off,${cli_output}"
    "polygons|${DEVELOPABLE_CGAL_DATA_DIR}/data/meshes/cube_poly.off,${cli_output}"
    "output_is_a_directory|--iterations,1,${DEVELOPABLE_DEFAULT_MESH},${CMAKE_CURRENT_BINARY_DIR}"
    "unwritable_output|--iterations,1,${DEVELOPABLE_DEFAULT_MESH},/nonexistent/folder/out.off"
    "unknown_output_format|--iterations,1,${DEVELOPABLE_DEFAULT_MESH},${CMAKE_CURRENT_BINARY_DIR}/out.unknown")
  foreach(failure ${cli_failures})
    string(FIND "${failure}" "|" bar)
    string(SUBSTRING "${failure}" 0 ${bar} name)
    math(EXPR first "${bar} + 1")
    string(SUBSTRING "${failure}" ${first} -1 arguments)
    add_test(NAME cli_refuses_${name}
             COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:developable_approximation> -DARGS=${arguments}
                     -DOUTPUT=${cli_output} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_failed_run.cmake)
  endforeach()
endif()
