# Benchmark programs: they print figures (times, memory, developability, distances); they are not
# tests. Run them by hand from the repository (or its build folder) so that ../shared/data is
# found, or give mesh files as arguments.
find_package(Boost REQUIRED COMPONENTS program_options)
foreach(benchmark developable_approximation_benchmark developable_approximation_choices developable_approximation_speed)
  add_executable(${benchmark} ${benchmark}.cpp)
  target_link_libraries(${benchmark} PRIVATE CGAL_Developable_approximation)
  target_compile_definitions(${benchmark} PRIVATE DEVELOPABLE_DEFAULT_MESH="${DEVELOPABLE_DEFAULT_MESH}")
endforeach()
# The speed comparison with the reference implementation (see its first comment).
target_link_libraries(developable_approximation_speed PRIVATE Boost::program_options)
target_compile_definitions(developable_approximation_speed PRIVATE
  DEVELOPABLE_CGAL_DATA_DIR="${DEVELOPABLE_CGAL_DATA_DIR}/data/meshes")
