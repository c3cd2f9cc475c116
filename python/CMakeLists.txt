# The Python module `developable` (pybind11, Debian: pybind11-dev, python3-dev, python3-numpy):
# the package's functions on NumPy arrays. Built on the compiled library when there is one (the
# module then compiles in about a third of the time). `cmake --install` puts it into
# DEVELOPABLE_APPROXIMATION_PYTHON_INSTALL_DIR, by default lib/python3.X/dist-packages under the
# prefix, a folder that Debian's python3 searches for /usr/local.

pybind11_add_module(developable MODULE
  developable_module.cpp
  binding_arrays.cpp
  binding_results.cpp
  bind_approximation.cpp
  bind_measures.cpp
  bind_pieces.cpp
  bind_pattern.cpp)
if(TARGET CGAL::Developable_approximation_library)
  target_link_libraries(developable PRIVATE CGAL::Developable_approximation_library)
else()
  target_link_libraries(developable PRIVATE CGAL::Developable_approximation)
endif()
target_compile_definitions(developable PRIVATE DEVELOPABLE_PYTHON_VERSION="${PROJECT_VERSION}")
# The module is loaded next to the tests' build tree: the build folder python/.
set_target_properties(developable PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
if(DEVELOPABLE_APPROXIMATION_WARNINGS_AS_ERRORS AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(developable PRIVATE -Wall -Wextra -Wshadow -Werror)
endif()

set(DEVELOPABLE_APPROXIMATION_PYTHON_INSTALL_DIR
    "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages" CACHE STRING
    "Where cmake --install puts the Python module (relative to the prefix, or absolute)")
install(TARGETS developable LIBRARY DESTINATION "${DEVELOPABLE_APPROXIMATION_PYTHON_INSTALL_DIR}")
