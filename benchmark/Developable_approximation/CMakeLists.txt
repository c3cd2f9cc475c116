# Benchmark programs: they print figures (times, memory, developability, distances); they are not
# tests. Run them from the repository root (or give mesh files as arguments) so that the shared
# meshes of ../shared/data are found; CGAL's demo meshes come through CGAL::data_file_path().
find_package(Boost REQUIRED COMPONENTS program_options)
foreach(benchmark developable_approximation_benchmark developable_approximation_choices developable_approximation_quality
                  developable_approximation_speed developable_approximation_setup developable_patches cut_patterns)
  add_executable(${benchmark} ${benchmark}.cpp)
  target_link_libraries(${benchmark} PRIVATE CGAL::Developable_approximation CGAL::Data)
endforeach()
target_link_libraries(developable_approximation_speed PRIVATE Boost::program_options)
target_link_libraries(developable_approximation_setup PRIVATE Boost::program_options)
