# Benchmark programs: they print figures (times, memory, developability, distances); they are not
# tests. Run them by hand from the repository's parent folder so that ../shared/data is found, or
# give mesh files as arguments.
foreach(benchmark developable_approximation_benchmark developable_approximation_choices)
  add_executable(${benchmark} ${benchmark}.cpp)
  target_link_libraries(${benchmark} PRIVATE CGAL_Developable_approximation)
  target_compile_definitions(${benchmark} PRIVATE DEVELOPABLE_DEFAULT_MESH="${DEVELOPABLE_DEFAULT_MESH}")
endforeach()
