# Tests of developable_approximation(). Each executable checks a few properties, prints every
# check with its measured value, and returns non-zero if one fails.
#
# The meshes are generated in code (include/developable_test_meshes.h). One test also reads a
# CGAL demo mesh if the top-level CMakeLists.txt could unpack them (Debian package libcgal-demo);
# without it, that part is skipped.

set(DEVELOPABLE_TESTS
  test_noisy_developables
  test_fixed_points_and_curved_inputs
  test_connectivity_frame_and_constraints
  test_mesh_types_and_threads
  test_invalid_input_and_parameters
  test_named_parameters_and_result
  test_hostile_input
  test_fuzz_hostile_input
  test_against_reference_implementation)

foreach(name ${DEVELOPABLE_TESTS})
  add_executable(${name} ${name}.cpp)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(${name} PRIVATE CGAL_Developable_approximation)
  add_test(NAME ${name} COMMAND ${name})
endforeach()

# The neighbourhood search picks AVX at run time where it can; this build of the oracle test
# checks its SSE2 path too.
add_executable(test_against_reference_implementation_sse2 test_against_reference_implementation.cpp)
target_include_directories(test_against_reference_implementation_sse2 PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(test_against_reference_implementation_sse2 PRIVATE CGAL_Developable_approximation)
target_compile_definitions(test_against_reference_implementation_sse2 PRIVATE CGAL_DEVELOPABLE_APPROXIMATION_NO_AVX)
add_test(NAME test_against_reference_implementation_sse2 COMMAND test_against_reference_implementation_sse2)
list(APPEND DEVELOPABLE_TESTS test_against_reference_implementation_sse2)

foreach(name test_mesh_types_and_threads test_hostile_input test_against_reference_implementation
             test_against_reference_implementation_sse2)
  target_compile_definitions(${name} PRIVATE DEVELOPABLE_TEST_DATA_DIR="${DEVELOPABLE_CGAL_DATA_DIR}/data/meshes")
endforeach()

# A test runs in a few seconds at most; this bounds a hang.
set_tests_properties(${DEVELOPABLE_TESTS} PROPERTIES TIMEOUT 120)
