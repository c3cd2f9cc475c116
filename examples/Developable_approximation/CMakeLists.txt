# The examples and the command-line program `developable_approximation`. This folder also builds on
# its own, like CGAL's example folders:
#   cmake -S examples/Developable_approximation -B build-examples
# against an installed package (find_package(Developable_approximation)), else against the
# package of this source tree. The programs take their input as an argument, or else read CGAL's
# demo data through CGAL::data_file_path() (set CGAL_DATA_DIR to CGAL's data folder).
cmake_minimum_required(VERSION 3.16...3.29)
project(Developable_approximation_Examples CXX)

find_package(CGAL REQUIRED)
if(NOT TARGET CGAL::Developable_approximation)
  find_package(Developable_approximation CONFIG QUIET)
  if(Developable_approximation_FOUND)
    message(STATUS "Using the installed Developable_approximation in ${Developable_approximation_DIR}")
  else()
    message(STATUS "Using the Developable_approximation of this source tree")
    add_subdirectory("${CMAKE_CURRENT_SOURCE_DIR}/../.." "${CMAKE_CURRENT_BINARY_DIR}/Developable_approximation")
  endif()
endif()

create_single_source_cgal_program("developable_approximation_example.cpp")
target_link_libraries(developable_approximation_example PRIVATE CGAL::Developable_approximation)
create_single_source_cgal_program("developable_approximation_constrained_polyhedron.cpp")
target_link_libraries(developable_approximation_constrained_polyhedron PRIVATE CGAL::Developable_approximation)
create_single_source_cgal_program("developable_cut_pattern_example.cpp")
target_link_libraries(developable_cut_pattern_example PRIVATE CGAL::Developable_approximation)

find_package(Boost QUIET COMPONENTS program_options)
if(NOT TARGET Boost::program_options)
  message(STATUS "NOTICE: the command-line program needs Boost.Program_options (Debian: "
                 "libboost-program-options-dev) and will not be built.")
  return()
endif()
create_single_source_cgal_program("developable_approximation_cli.cpp")
set_target_properties(developable_approximation_cli PROPERTIES OUTPUT_NAME developable_approximation)
target_link_libraries(developable_approximation_cli PRIVATE CGAL::Developable_approximation Boost::program_options)

# Tests of the programs on CGAL's demo data (as part of the package's test suite, or with
# -DBUILD_TESTING=ON when this folder is built on its own).
if(NOT (DEVELOPABLE_APPROXIMATION_BUILD_TESTS OR BUILD_TESTING))
  return()
endif()
set(meshes "${CGAL_DATA_DIR}/meshes")
if(NOT EXISTS "${meshes}/fandisk.off")
  message(FATAL_ERROR "The tests of the examples need CGAL's demo data: ${meshes}/fandisk.off is missing "
                      "(install libcgal-demo, or set CGAL_DATA_DIR).")
endif()
enable_testing()
set(cli $<TARGET_FILE:developable_approximation_cli>)
add_test(NAME example_developable_approximation COMMAND developable_approximation_example "${meshes}/elephant.off"
         WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
add_test(NAME example_developable_cut_pattern COMMAND developable_cut_pattern_example "${meshes}/elephant.off" 300
         WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
set_tests_properties(example_developable_cut_pattern PROPERTIES PASS_REGULAR_EXPRESSION "Wrote cut_pattern_tabs.svg")
add_test(NAME example_developable_approximation_constrained_polyhedron
         COMMAND developable_approximation_constrained_polyhedron "${meshes}/three_peaks.off"
         WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
add_test(NAME cli_runs_on_default_mesh COMMAND ${cli} --quiet --iterations 5
         WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
# The quality preset keeps every vertex within 1.2 % of the diagonal; the summary says so.
add_test(NAME cli_quality_preset COMMAND ${cli} --quality --iterations 10 "${meshes}/elephant.off"
                                         "${CMAKE_CURRENT_BINARY_DIR}/cli_quality.off"
         WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
set_tests_properties(cli_quality_preset PROPERTIES PASS_REGULAR_EXPRESSION "largest deviation from the input")
# The pieces of the result: every one within the strain bound, the files written.
add_test(NAME cli_pieces COMMAND ${cli} --quiet --iterations 5 --patches cli_patches.ply --pieces cli_pieces.obj
                                 "${meshes}/fandisk.off" cli_pieces.off
         WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
set_tests_properties(cli_pieces PROPERTIES PASS_REGULAR_EXPRESSION
                     "area within the bound 100\\.0%[^\n]*\nWrote [^\n]*cli_patches\\.ply[^\n]*\nWrote [^\n]*cli_pieces\\.obj")
# The cut patterns of the result: SVG with glue tabs (fandisk taken as metres, one sheet that holds
# all), DXF with an allowance on given sheets; the summary reports them.
add_test(NAME cli_pattern_svg COMMAND ${cli} --quiet --iterations 5 --pattern cli_pattern.svg --unit m --tabs
                                      "${meshes}/fandisk.off" cli_pattern.off
         WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
set_tests_properties(cli_pattern_svg PROPERTIES PASS_REGULAR_EXPRESSION
                     "Pattern: [0-9]+ pieces on 1 sheet[^\n]*[1-9][0-9]* tabs[^\n]*\nWrote [^\n]*cli_pattern\.svg")
if(DEVELOPABLE_APPROXIMATION_WITH_DXFLIB)
  add_test(NAME cli_pattern_dxf COMMAND ${cli} --quiet --iterations 5 --pattern cli_pattern.dxf --unit m --sheet 1.2x0.8
                                        --allowance 0.01 "${meshes}/fandisk.off" cli_pattern_dxf.off
           WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  set_tests_properties(cli_pattern_dxf PROPERTIES PASS_REGULAR_EXPRESSION
                       "Pattern: [0-9]+ pieces on [0-9]+ sheet\\(s\\) of 1\\.2 x 0\\.8 m[^\n]*\nWrote [^\n]*cli_pattern\.dxf")
endif()
# A sheet smaller than a piece is found once the pieces are known: the error names the piece.
add_test(NAME cli_pattern_sheet_smaller_than_a_piece
         COMMAND ${cli} --quiet --iterations 2 --pattern small_sheet.svg --unit m --sheet 0.01x0.01
                 "${meshes}/fandisk.off" cli_pattern_small.off
         WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
set_tests_properties(cli_pattern_sheet_smaller_than_a_piece PROPERTIES PASS_REGULAR_EXPRESSION
                     "developable_approximation: cannot write the cut pattern small_sheet\\.svg: piece [0-9]+ \\([^)]*\\) does not fit on a 0\\.01 m x 0\\.01 m sheet")
# The defaults of --help are the library's, and the default output is <input stem>_developable.off.
add_test(NAME cli_help_defaults_are_the_library_defaults
         COMMAND ${CMAKE_COMMAND} -DPROGRAM=${cli} -DMESH=${meshes}/helmet.off
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_help_defaults
                 -P "${CMAKE_CURRENT_SOURCE_DIR}/check_help_defaults.cmake")
# Each failure: its exit code, one line naming the problem, no output file left. The bad outputs
# come with a huge iteration count: check_failed_run.cmake allows 10 s, so they must be found
# before the computation.
set(cli_output "${CMAKE_CURRENT_BINARY_DIR}/cli_test_output.off")
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/not_a_mesh.off" "this is not an OFF file\n")
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/not_a_mesh.obj" "this is not an OBJ file\n")
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/mesh.unknown" "OFF\n0 0 0\n")
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/no_face.off" "OFF\n0 0 0\n")
# name|expected exit code|arguments separated by commas (a CMake list would split the entries)
# [|regular expression the error line must match].
set(cli_failures
  "bad_option|2|--no-such-option"
  "bad_option_value|2|--iterations,many"
  "too_many_arguments|2|a.off,b.off,c.off"
  "negative_threads|2|--threads,-2"
  "invalid_parameter|2|--min-angle,-1,${meshes}/fandisk.off,${cli_output}|minimum_cone_angle"
  "invalid_parameters_together|2|--start-angle,1,${meshes}/fandisk.off,${cli_output}|initial_cone_angle"
  "negative_iterations|2|--iterations,-1,${meshes}/fandisk.off,${cli_output}|number_of_iterations"
  "zero_deviation|2|--max-deviation,0,${meshes}/fandisk.off,${cli_output}|maximum_deviation"
  "negative_input_weight|2|--lambda-input,-1,${meshes}/fandisk.off,${cli_output}|input_position_weight"
  "zero_strain|2|--max-strain,0,${meshes}/fandisk.off,${cli_output}|--max-strain"
  "patches_not_ply|1|--iterations,100000,--patches,${CMAKE_CURRENT_BINARY_DIR}/patches.txt,${meshes}/fandisk.off,${cli_output}|extension must be .ply"
  "pieces_not_obj|1|--iterations,100000,--pieces,${CMAKE_CURRENT_BINARY_DIR}/pieces.off,${meshes}/fandisk.off,${cli_output}|extension must be .obj"
  "pattern_not_svg_or_dxf|1|--iterations,100000,--pattern,${CMAKE_CURRENT_BINARY_DIR}/pattern.pdf,${meshes}/fandisk.off,${cli_output}|extension must be .svg"
  "pattern_unwritable|1|--iterations,100000,--pattern,/nonexistent/folder/pattern.svg,${meshes}/fandisk.off,${cli_output}|does not exist"
  "bad_sheet|2|--sheet,0x400,${meshes}/fandisk.off,${cli_output}|--sheet"
  "bad_unit|2|--unit,furlong,${meshes}/fandisk.off,${cli_output}|--unit"
  "tabs_and_allowance|2|--tabs,--allowance,3,${meshes}/fandisk.off,${cli_output}|exclude each other"
  "missing_file|1|/nonexistent/mesh.off,${cli_output}"
  "directory|1|${CMAKE_CURRENT_BINARY_DIR},${cli_output}"
  "unknown_input_format|1|${CMAKE_CURRENT_BINARY_DIR}/mesh.unknown,${cli_output}"
  "wrong_format|1|${CMAKE_CURRENT_BINARY_DIR}/not_a_mesh.off,${cli_output}"
  "message_of_cgal_on_the_same_line|1|${CMAKE_CURRENT_BINARY_DIR}/not_a_mesh.obj,${cli_output}|\\([Ee]rror: unrecognized line: this\\)$"
  "no_face|1|${CMAKE_CURRENT_BINARY_DIR}/no_face.off,${cli_output}|empty mesh"
  "polygons|1|${meshes}/cube_poly.off,${cli_output}|not a triangle mesh"
  "output_is_a_directory|1|--iterations,100000,${meshes}/fandisk.off,${CMAKE_CURRENT_BINARY_DIR}"
  "unwritable_output|1|--iterations,100000,${meshes}/fandisk.off,/nonexistent/folder/out.off"
  "unknown_output_format|1|--iterations,100000,${meshes}/fandisk.off,${CMAKE_CURRENT_BINARY_DIR}/out.unknown"
  "output_without_extension|1|--iterations,100000,${meshes}/fandisk.off,${CMAKE_CURRENT_BINARY_DIR}/out")
foreach(failure ${cli_failures})
  string(REPLACE "|" ";" fields "${failure}")
  list(GET fields 0 name)
  list(GET fields 1 code)
  list(GET fields 2 arguments)
  set(message_check "")
  list(LENGTH fields count)
  if(count GREATER 3)
    list(GET fields 3 message)
    set(message_check "-DMESSAGE=${message}")
  endif()
  add_test(NAME cli_refuses_${name}
           COMMAND ${CMAKE_COMMAND} -DPROGRAM=${cli} -DARGS=${arguments} -DEXIT_CODE=${code}
                   -DOUTPUT=${cli_output} ${message_check} -P "${CMAKE_CURRENT_SOURCE_DIR}/check_failed_run.cmake")
endforeach()
