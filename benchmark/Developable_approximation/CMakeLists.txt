# Benchmark programs: they print figures (times, memory, developability, distances); they are not
# tests. Run them from the repository root (or give mesh files as arguments) so that the shared
# meshes of ../shared/data are found; CGAL's demo meshes come through CGAL::data_file_path().
find_package(Boost REQUIRED COMPONENTS program_options)
foreach(benchmark developable_approximation_benchmark developable_approximation_quality
                  developable_approximation_speed developable_approximation_setup developable_patches cut_patterns
                  developability_picture)
  add_executable(${benchmark} ${benchmark}.cpp)
  target_link_libraries(${benchmark} PRIVATE CGAL::Developable_approximation CGAL::Data)
endforeach()
target_link_libraries(developable_approximation_speed PRIVATE Boost::program_options)
target_link_libraries(developable_approximation_setup PRIVATE Boost::program_options)

# The compile cost of a user's program (compile_cost/compile_cost.py reads the compile commands
# of these targets; they are not built with the rest).
add_executable(compile_cost_workshop_program EXCLUDE_FROM_ALL compile_cost/workshop_program.cpp)
target_link_libraries(compile_cost_workshop_program PRIVATE CGAL::Developable_approximation)
if(TARGET CGAL::Developable_approximation_library)
  add_executable(compile_cost_workshop_program_with_library EXCLUDE_FROM_ALL compile_cost/workshop_program_with_library.cpp)
  target_link_libraries(compile_cost_workshop_program_with_library PRIVATE CGAL::Developable_approximation_library)
endif()
add_executable(compile_cost_smooth_shape_program EXCLUDE_FROM_ALL compile_cost/smooth_shape_program.cpp)
target_link_libraries(compile_cost_smooth_shape_program PRIVATE CGAL::CGAL CGAL::Eigen3_support)

# The ESICUP strip-packing instances nested by nest_polygons() (needs nlohmann-json3-dev).
find_package(nlohmann_json 3 QUIET)
if(nlohmann_json_FOUND)
  add_executable(nesting_esicup nesting_esicup.cpp)
  target_link_libraries(nesting_esicup PRIVATE CGAL::Developable_approximation nlohmann_json::nlohmann_json)
else()
  message(STATUS "nlohmann_json not found: the benchmark nesting_esicup is not built")
endif()

# The Python module's overhead over the C++ call (embeds the interpreter: pybind11::embed).
if(TARGET developable)
  find_package(Python 3 COMPONENTS Interpreter Development.Module Development.Embed QUIET)
endif()
if(TARGET developable AND TARGET Python::Python)
  add_executable(python_module_overhead python_module_overhead.cpp)
  target_link_libraries(python_module_overhead PRIVATE CGAL::Developable_approximation_library CGAL::Data pybind11::embed Python::Python)
  target_compile_definitions(python_module_overhead PRIVATE DEVELOPABLE_PYTHON_MODULE_DIR="$<TARGET_FILE_DIR:developable>")
  add_dependencies(python_module_overhead developable)
endif()
