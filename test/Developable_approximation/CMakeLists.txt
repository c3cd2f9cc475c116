# Tests of the package. Each executable checks a few properties, prints every check with its
# measured value, and returns non-zero if one fails.
#
# The meshes are generated in code (include/developable_test_meshes.h), or are CGAL's demo meshes
# (Debian package libcgal-demo), found through CGAL::data_file_path(); a missing demo mesh fails.

# Most tests link the compiled library (CGAL::Developable_approximation_library, where it is built):
# they test the public functions, which compute the same with it as header-only (test_compiled_library
# checks that to the last bit), and compile in a fraction of the time. The tests that reach into
# the package's internals, give another sparse solver, or test the header-only build itself, use
# the package header-only.
set(DEVELOPABLE_LIBRARY_TESTS
  test_noisy_developables
  test_fixed_points_and_curved_inputs
  test_connectivity_frame_and_constraints
  test_mesh_types_and_threads
  test_invalid_input_and_parameters
  test_fuzz_hostile_input
  test_fuzz_cut_patterns
  test_developability_measures
  test_fidelity_controls
  test_developable_patches
  test_refine_developable_patches
  test_developable_folds)
set(DEVELOPABLE_HEADER_ONLY_TESTS
  test_named_parameters_and_result
  test_hostile_input
  test_sheet_nesting
  test_polygon_nesting)
if(TARGET CGAL::Developable_approximation_library)
  set(developable_library CGAL::Developable_approximation_library)
else()
  set(developable_library CGAL::Developable_approximation)
endif()

foreach(name ${DEVELOPABLE_LIBRARY_TESTS} ${DEVELOPABLE_HEADER_ONLY_TESTS})
  add_executable(${name} ${name}.cpp)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
  if(name IN_LIST DEVELOPABLE_LIBRARY_TESTS)
    target_link_libraries(${name} PRIVATE ${developable_library} CGAL::Data)
  else()
    target_link_libraries(${name} PRIVATE CGAL::Developable_approximation CGAL::Data)
  endif()
  add_test(NAME ${name} COMMAND ${name})
endforeach()
set(DEVELOPABLE_TESTS ${DEVELOPABLE_LIBRARY_TESTS} ${DEVELOPABLE_HEADER_ONLY_TESTS})

# The compiled library against the header-only package: the same program built both ways writes
# the points, pieces and patterns it computes, which must be the same to the last bit.
if(TARGET CGAL::Developable_approximation_library)
  foreach(way header_only library)
    set(name test_compiled_library_${way})
    add_executable(${name} test_compiled_library.cpp)
    target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
    add_test(NAME ${name} COMMAND ${name} ${CMAKE_CURRENT_BINARY_DIR}/compiled_library_${way}.txt
             WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/${way})
    file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/${way})
    set_tests_properties(${name} PROPERTIES FIXTURES_SETUP compiled_library_outputs)
    list(APPEND DEVELOPABLE_TESTS ${name})
  endforeach()
  target_link_libraries(test_compiled_library_header_only PRIVATE CGAL::Developable_approximation CGAL::Data)
  target_link_libraries(test_compiled_library_library PRIVATE CGAL::Developable_approximation_library CGAL::Data)
  add_test(NAME compiled_library_computes_as_header_only
           COMMAND ${CMAKE_COMMAND} -E compare_files ${CMAKE_CURRENT_BINARY_DIR}/compiled_library_header_only.txt
                   ${CMAKE_CURRENT_BINARY_DIR}/compiled_library_library.txt)
  set_tests_properties(compiled_library_computes_as_header_only PROPERTIES FIXTURES_REQUIRED compiled_library_outputs)
endif()

# The oracle test, built twice: the local step picks AVX at run time where it can, and the
# second build checks its SSE2 path. Both paths add the same products in the same order: the two
# builds write the points of their full runs, which must be the same to the last bit.
foreach(path "" "_sse2")
  set(name test_against_reference_implementation${path})
  add_executable(${name} test_against_reference_implementation.cpp)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(${name} PRIVATE CGAL::Developable_approximation CGAL::Data)
  add_test(NAME ${name} COMMAND ${name} ${CMAKE_CURRENT_BINARY_DIR}/full_run_points${path}.txt)
  set_tests_properties(${name} PROPERTIES FIXTURES_SETUP oracle_full_run_points)
  list(APPEND DEVELOPABLE_TESTS ${name})
endforeach()
target_compile_definitions(test_against_reference_implementation_sse2 PRIVATE CGAL_DEVELOPABLE_APPROXIMATION_NO_AVX)
add_test(NAME oracle_full_runs_same_with_and_without_avx
         COMMAND ${CMAKE_COMMAND} -E compare_files ${CMAKE_CURRENT_BINARY_DIR}/full_run_points.txt
                 ${CMAKE_CURRENT_BINARY_DIR}/full_run_points_sse2.txt)
set_tests_properties(oracle_full_runs_same_with_and_without_avx PROPERTIES FIXTURES_REQUIRED oracle_full_run_points)

# The cut patterns, read back by independent readers: ezdxf (python3-ezdxf) for DXF, Python's XML
# parser and rsvg-convert (librsvg2-bin) for SVG.
# Debian's interpreter, which has python3-ezdxf (another python3 first on the PATH may not).
find_program(DEVELOPABLE_APPROXIMATION_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(DEVELOPABLE_APPROXIMATION_PYTHON3 python3)
add_executable(test_cut_pattern test_cut_pattern.cpp)
target_include_directories(test_cut_pattern PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(test_cut_pattern PRIVATE CGAL::Developable_approximation CGAL::Data)
add_test(NAME test_cut_pattern
         COMMAND test_cut_pattern ${DEVELOPABLE_APPROXIMATION_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/read_dxf_pattern.py ${CMAKE_CURRENT_SOURCE_DIR}/read_svg_pattern.py)
list(APPEND DEVELOPABLE_TESTS test_cut_pattern)
# The placed pattern in memory (make_cut_pattern()), the writers on it, the assembly order.
add_executable(test_cut_pattern_in_memory test_cut_pattern_in_memory.cpp)
target_include_directories(test_cut_pattern_in_memory PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(test_cut_pattern_in_memory PRIVATE CGAL::Developable_approximation CGAL::Data)
add_test(NAME test_cut_pattern_in_memory
         COMMAND test_cut_pattern_in_memory ${DEVELOPABLE_APPROXIMATION_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/read_svg_pattern.py)
list(APPEND DEVELOPABLE_TESTS test_cut_pattern_in_memory)

# The PDF cut patterns, read back by poppler (poppler-utils: pdfinfo, pdftotext, pdftoppm). The
# setup installs poppler-utils: a missing program is passed as ...-NOTFOUND, and the test fails.
# Built twice: with cairo as found (the writer), and as a build without cairo (the refusal).
# (Named test_pdf_*, so that the sanitized stage of .ci/run, which selects the tests matching
# ^test_cut_pattern among the programs it builds, does not select them.)
foreach(tool pdfinfo pdftotext pdftoppm)
  string(TOUPPER ${tool} variable)
  find_program(DEVELOPABLE_APPROXIMATION_${variable} ${tool})
endforeach()
foreach(way "" "_without_cairo")
  set(name test_pdf_cut_pattern${way})
  add_executable(${name} test_pdf_cut_pattern.cpp)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(${name} PRIVATE CGAL::Developable_approximation CGAL::Data)
  add_test(NAME ${name} COMMAND ${name} ${DEVELOPABLE_APPROXIMATION_PDFINFO} ${DEVELOPABLE_APPROXIMATION_PDFTOTEXT}
                                ${DEVELOPABLE_APPROXIMATION_PDFTOPPM})
  if(DEVELOPABLE_APPROXIMATION_SANITIZE) # fontconfig's configuration, kept until exit
    set_tests_properties(${name} PROPERTIES ENVIRONMENT
      "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/examples/Developable_approximation/lsan_suppressions.txt")
  endif()
  list(APPEND DEVELOPABLE_TESTS ${name})
endforeach()
target_compile_definitions(test_pdf_cut_pattern_without_cairo PRIVATE CGAL_DEVELOPABLE_APPROXIMATION_TEST_WITHOUT_CAIRO)
# The assembly map (write_assembly_map()), rendered by rsvg-convert (librsvg2-bin). It reaches into
# the map's internals (the drawing order), hence header-only.
find_program(DEVELOPABLE_APPROXIMATION_RSVG_CONVERT rsvg-convert)
if(DEVELOPABLE_APPROXIMATION_RSVG_CONVERT)
  add_executable(test_assembly_map test_assembly_map.cpp)
  target_include_directories(test_assembly_map PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(test_assembly_map PRIVATE CGAL::Developable_approximation CGAL::Data)
  add_test(NAME test_assembly_map COMMAND test_assembly_map ${DEVELOPABLE_APPROXIMATION_RSVG_CONVERT})
  list(APPEND DEVELOPABLE_TESTS test_assembly_map)
  # The picture of a result (write_developability_picture()), read back, rendered by rsvg-convert,
  # and its PNG decoded by cairo.
  add_executable(test_developability_picture test_developability_picture.cpp)
  target_include_directories(test_developability_picture PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(test_developability_picture PRIVATE CGAL::Developable_approximation)
  add_test(NAME test_developability_picture COMMAND test_developability_picture ${DEVELOPABLE_APPROXIMATION_RSVG_CONVERT})
  if(DEVELOPABLE_APPROXIMATION_SANITIZE) # fontconfig's configuration, kept until exit
    set_tests_properties(test_developability_picture PROPERTIES ENVIRONMENT
      "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/examples/Developable_approximation/lsan_suppressions.txt")
  endif()
  list(APPEND DEVELOPABLE_TESTS test_developability_picture)
else()
  message(STATUS "NOTICE: rsvg-convert (Debian: librsvg2-bin) not found: test_assembly_map and test_developability_picture are not built.")
endif()

# A test runs in a few seconds at most; this bounds a hang.
set_tests_properties(${DEVELOPABLE_TESTS} PROPERTIES TIMEOUT 120)

# A project of a user's, built against this package both ways: installed (cmake --install into a
# temporary prefix, then find_package) and as a subdirectory; and the examples folder built on its
# own against the installed package. Each builds and runs a program.
if(DEVELOPABLE_APPROXIMATION_TEST_CONSUMER)
  foreach(way install subdirectory examples)
    add_test(NAME consumer_project_${way}
             COMMAND ${CMAKE_COMMAND} -DWAY=${way} -DPACKAGE_SOURCE_DIR=${PROJECT_SOURCE_DIR}
                     -DPACKAGE_BINARY_DIR=${PROJECT_BINARY_DIR} -DCGAL_DIR=${CGAL_DIR}
                     -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                     -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer_${way}
                     -DDEMO_MESH=${CGAL_DATA_DIR}/meshes/elephant.off
                     -DCMAKE_GENERATOR=${CMAKE_GENERATOR} -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/build_and_run_consumer.cmake)
    set_tests_properties(consumer_project_${way} PROPERTIES TIMEOUT 900)
  endforeach()
endif()

# The named parameters and command-line options the code accepts are those the documentation lists.
add_test(NAME documented_parameters_and_options
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -P ${PROJECT_SOURCE_DIR}/doc/Developable_approximation/check_documented_parameters.cmake)
