# The Python module's tests: one ctest per pytest file, run by the interpreter the module is built
# for (Debian: python3-pytest, python3-numpy, python3-meshio, python3-ezdxf), on the module of
# this build; the bit-for-bit comparisons run the command-line program of this build.
file(GLOB python_test_files CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.py")
set(python_test_environment
    "PYTHONPATH=$<TARGET_FILE_DIR:developable>"
    "CGAL_DATA_DIR=${CGAL_DATA_DIR}"
    "PYTHONDONTWRITEBYTECODE=1")
if(TARGET developable_approximation_cli)
  list(APPEND python_test_environment "DEVELOPABLE_CLI=$<TARGET_FILE:developable_approximation_cli>")
endif()
foreach(file ${python_test_files})
  get_filename_component(name "${file}" NAME_WE)
  add_test(NAME python_${name}
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider "${file}"
           WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  set_tests_properties(python_${name} PROPERTIES ENVIRONMENT "${python_test_environment}" TIMEOUT 300)
endforeach()

# `cmake --install` puts the module where that interpreter imports it from, under the prefix.
add_test(NAME python_module_installed
         COMMAND ${CMAKE_COMMAND} -DPACKAGE_BINARY_DIR=${PROJECT_BINARY_DIR}
                 -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/installed
                 -DMODULE_DIR=${DEVELOPABLE_APPROXIMATION_PYTHON_INSTALL_DIR}
                 -DPYTHON=${Python_EXECUTABLE}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_installed_module.cmake)
set_tests_properties(python_module_installed PROPERTIES TIMEOUT 300)
