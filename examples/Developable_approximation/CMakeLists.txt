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

# The two first examples use the package header-only; the cut-pattern example and the
# command-line program, which run the whole chain, link its compiled library where it is there
# (the same results, in a fraction of the compile time).
if(TARGET CGAL::Developable_approximation_library)
  set(developable_library CGAL::Developable_approximation_library)
else()
  set(developable_library CGAL::Developable_approximation)
endif()
create_single_source_cgal_program("developable_approximation_example.cpp")
target_link_libraries(developable_approximation_example PRIVATE CGAL::Developable_approximation)
create_single_source_cgal_program("developable_approximation_constrained_polyhedron.cpp")
target_link_libraries(developable_approximation_constrained_polyhedron PRIVATE CGAL::Developable_approximation)
create_single_source_cgal_program("developable_cut_pattern_example.cpp")
target_link_libraries(developable_cut_pattern_example PRIVATE ${developable_library})
create_single_source_cgal_program("developable_measures_example.cpp")
target_link_libraries(developable_measures_example PRIVATE CGAL::Developable_approximation)
create_single_source_cgal_program("developable_pieces_example.cpp")
target_link_libraries(developable_pieces_example PRIVATE ${developable_library})
create_single_source_cgal_program("nest_polygons_example.cpp")
target_link_libraries(nest_polygons_example PRIVATE CGAL::Developable_approximation)

find_package(Boost QUIET COMPONENTS program_options)
find_package(nlohmann_json 3 QUIET)
if(NOT TARGET Boost::program_options OR NOT TARGET nlohmann_json::nlohmann_json)
  message(STATUS "NOTICE: the command-line program needs Boost.Program_options (Debian: "
                 "libboost-program-options-dev) and nlohmann's JSON (nlohmann-json3-dev) and will not be built.")
  return()
endif()
create_single_source_cgal_program("developable_approximation_cli.cpp")
set_target_properties(developable_approximation_cli PROPERTIES OUTPUT_NAME developable_approximation)
target_link_libraries(developable_approximation_cli PRIVATE ${developable_library} Boost::program_options
                      nlohmann_json::nlohmann_json)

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
# Built on its own, the package's variables are not in scope: which optional formats the package
# writes is read from the definitions its target carries.
if(NOT DEFINED DEVELOPABLE_APPROXIMATION_WITH_CAIRO)
  get_target_property(package_definitions CGAL::Developable_approximation INTERFACE_COMPILE_DEFINITIONS)
  foreach(library DXFLIB CAIRO)
    if("${package_definitions}" MATCHES "CGAL_DEVELOPABLE_APPROXIMATION_WITH_${library}")
      set(DEVELOPABLE_APPROXIMATION_WITH_${library} ON)
    else()
      set(DEVELOPABLE_APPROXIMATION_WITH_${library} OFF)
    endif()
  endforeach()
  message(STATUS "Developable_approximation writes DXF: ${DEVELOPABLE_APPROXIMATION_WITH_DXFLIB}, PDF: ${DEVELOPABLE_APPROXIMATION_WITH_CAIRO}")
endif()
set(cli $<TARGET_FILE:developable_approximation_cli>)
add_test(NAME example_developable_approximation COMMAND developable_approximation_example "${meshes}/elephant.off"
         WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
add_test(NAME example_developable_measures COMMAND developable_measures_example "${meshes}/elephant.off"
         WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
set_tests_properties(example_developable_measures PROPERTIES PASS_REGULAR_EXPRESSION
                     "developable vertices [^\n]* % after[^\n]*\nHausdorff distance [0-9.e-]+ \\([0-9.e-]+ % of the diagonal\\)")
add_test(NAME example_developable_pieces COMMAND developable_pieces_example "${meshes}/elephant.off"
         WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
set_tests_properties(example_developable_pieces PROPERTIES PASS_REGULAR_EXPRESSION
                     "[0-9]+ patches merged into [1-9][0-9]? pieces[^\n]*\nWrote pieces_assembly_map\\.svg")
add_test(NAME example_nest_polygons COMMAND nest_polygons_example WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
set_tests_properties(example_nest_polygons PROPERTIES PASS_REGULAR_EXPRESSION "17 parts on [12] sheets")
add_test(NAME example_developable_cut_pattern COMMAND developable_cut_pattern_example "${meshes}/elephant.off" 300
         WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
set_tests_properties(example_developable_cut_pattern PROPERTIES PASS_REGULAR_EXPRESSION "Wrote cut_pattern_tabs.svg")
add_test(NAME example_developable_approximation_constrained_polyhedron
         COMMAND developable_approximation_constrained_polyhedron "${meshes}/three_peaks.off"
         WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
add_test(NAME cli_runs_on_default_mesh COMMAND ${cli} --quiet --iterations 5
         WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
# The quality preset: its bound from the mesh (a first run at the defaults) in the summary, the
# largest deviation, and with --hausdorff the measured Hausdorff distance too.
add_test(NAME cli_quality_preset COMMAND ${cli} --quality --hausdorff --iterations 10 "${meshes}/elephant.off"
                                         "${CMAKE_CURRENT_BINARY_DIR}/cli_quality.off"
         WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
set_tests_properties(cli_quality_preset PROPERTIES PASS_REGULAR_EXPRESSION
                     "bound from the mesh: a first run at the defaults \\([0-9]+ of the iterations\\) moved a vertex by up to [^\n]*; the run from its result kept every vertex within [^\n]*\n  largest deviation from the input [^\n]*\n  Hausdorff distance to the input [0-9.e-]+ \\([^\n]*within")
# With --max-deviation, the preset with that fixed tolerance: one run, every vertex within it.
add_test(NAME cli_quality_preset_fixed_tolerance
         COMMAND ${cli} --quality --max-deviation 0.01 --iterations 10 "${meshes}/elephant.off"
                 "${CMAKE_CURRENT_BINARY_DIR}/cli_quality_fixed.off"
         WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
set_tests_properties(cli_quality_preset_fixed_tolerance PROPERTIES
                     PASS_REGULAR_EXPRESSION "Done: 10 iterations[^\n]*\n  largest deviation from the input ([0-9]\\.[0-9]+e-03|1\\.000e-02) "
                     FAIL_REGULAR_EXPRESSION "bound from the mesh")
# The pieces of the result: every one within the strain bound, the files written (listed on stdout
# once all are).
add_test(NAME cli_pieces COMMAND ${cli} --quiet --iterations 5 --patches cli_patches.ply --pieces cli_pieces.obj
                                 "${meshes}/fandisk.off" cli_pieces.off
         WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
set_tests_properties(cli_pieces PROPERTIES PASS_REGULAR_EXPRESSION
                     "area within the bound 100\\.0%[^\n]*\nFolds: [0-9]+ edges [^\n]*\nWrote [^\n]*cli_pieces\\.off\nWrote [^\n]*cli_patches\\.ply\nWrote [^\n]*cli_patches\\.polylines\\.txt\nWrote [^\n]*cli_pieces\\.obj\n")
# --refine: the pieces made developable inside, every inner vertex within the angle-defect bound,
# every piece within the strain bound, the refined mesh written.
add_test(NAME cli_refine COMMAND ${cli} --quiet --refine --pieces cli_refine_pieces.obj "${meshes}/elephant.off" cli_refine.off
         WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
set_tests_properties(cli_refine PROPERTIES PASS_REGULAR_EXPRESSION
                     "Refinement: [1-9][0-9]* inner vertices, largest \\|angle defect\\| [0-9.e-]+ -> [0-9.e-]+ \\(bound 0\\.0005\\), 0 above the bound[^\n]*\nPieces: [^\n]*area within the bound 100\\.0%[^\n]*\nFolds: [^\n]*\nWrote [^\n]*cli_refine\\.off\nWrote [^\n]*cli_refine_pieces\\.obj\n")
# --merge: few large pieces, each within the strain bound and flat inside.
add_test(NAME cli_merge COMMAND ${cli} --quiet --merge --pieces cli_merge_pieces.obj --report cli_merge.json
                                "${meshes}/elephant.off" cli_merge.off
         WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
set_tests_properties(cli_merge PROPERTIES PASS_REGULAR_EXPRESSION
                     "Merging: [1-9][0-9]+ pieces into [1-9][0-9]? \\(1 run\\)\nRefinement: [^\n]* 0 above the bound[^\n]*\nPieces: [1-9][0-9]? [^\n]*area within the bound 100\\.0%[^\n]*\nFolds: [^\n]*\nWrote [^\n]*cli_merge\\.off\n")
# --seams-at-sharp-edges: a part cut along its sharp edges (fandisk at 30 degrees), merged: some
# pieces are glued along sharp edges, which become folds; with --no-folds, none.
add_test(NAME cli_seams_at_sharp_edges COMMAND ${cli} --quiet --iterations 20 --merge --seams-at-sharp-edges 30
                                               --patches cli_sharp.ply "${meshes}/fandisk.off" cli_sharp.off
         WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
set_tests_properties(cli_seams_at_sharp_edges PROPERTIES PASS_REGULAR_EXPRESSION
                     "Merging: [1-9][0-9]* pieces into [1-9][0-9]? [^\n]*\nRefinement: [^\n]*\nPieces: [^\n]*area within the bound 100\\.0%[^\n]*\nFolds: [1-9][0-9]* edges [^\n]*, largest (9[0-9]|1[0-9][0-9])\\.")
add_test(NAME cli_no_folds COMMAND ${cli} --quiet --iterations 20 --merge --seams-at-sharp-edges 30 --no-folds
                                   "${meshes}/fandisk.off" cli_no_folds.off
         WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
set_tests_properties(cli_no_folds PROPERTIES PASS_REGULAR_EXPRESSION
                     "Pieces: [^\n]*area within the bound 100\\.0%[^\n]*\nFolds: 0 edges [^\n]*sharper creases cut\\)\n")
# --target-pieces: the merging stops at the target (elephant merges to about 30 within the flow's
# deviation; 60 is reached in the first run).
add_test(NAME cli_target_pieces COMMAND ${cli} --quiet --target-pieces 60 "${meshes}/elephant.off" cli_target.off
         WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
set_tests_properties(cli_target_pieces PROPERTIES PASS_REGULAR_EXPRESSION
                     "Merging: [1-9][0-9]+ pieces into 60 \\(1 run\\)\n[^\n]*\nPieces: 60 [^\n]*area within the bound 100\\.0%")
# The cut patterns of the result: SVG with glue tabs (fandisk taken as metres, one sheet that holds
# all), DXF with an allowance on given sheets; the summary reports them.
add_test(NAME cli_pattern_svg COMMAND ${cli} --quiet --iterations 5 --pattern cli_pattern.svg --unit m --tabs
                                      "${meshes}/fandisk.off" cli_pattern.off
         WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
set_tests_properties(cli_pattern_svg PROPERTIES PASS_REGULAR_EXPRESSION
                     "Pattern: [0-9]+ pieces on 1 sheet[^\n]*[1-9][0-9]* tabs[^\n]*\nWrote [^\n]*cli_pattern\\.off\nWrote [^\n]*cli_pattern\\.svg\n")
if(DEVELOPABLE_APPROXIMATION_WITH_DXFLIB)
  add_test(NAME cli_pattern_dxf COMMAND ${cli} --quiet --iterations 5 --pattern cli_pattern.dxf --unit m --sheet 1.2x0.8
                                        --allowance 0.01 "${meshes}/fandisk.off" cli_pattern_dxf.off
           WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  set_tests_properties(cli_pattern_dxf PROPERTIES PASS_REGULAR_EXPRESSION
                       "Pattern: [0-9]+ pieces on [0-9]+ sheet\\(s\\) of 1\\.2 x 0\\.8 m[^\n]*\nWrote [^\n]*cli_pattern_dxf\\.off\nWrote [^\n]*cli_pattern\\.dxf\n")
endif()
# The two sides of every seam are the same line: on the merged cow (its pieces have cuts and slits
# inside them, which split the runs along them) both sides of each seam have the same length
# within hundredths of a millimetre; the texts are at least 2 mm.
add_test(NAME cli_pattern_seams_mate COMMAND ${cli} --quiet --merge --pattern cli_cow.svg --size 300 --sheet 600x400
                                            --allowance 3 "${meshes}/cow.off" cli_cow.off
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(cli_pattern_seams_mate PROPERTIES PASS_REGULAR_EXPRESSION
                     "Pattern: [0-9]+ pieces [^\n]*sides of a seam within 0\\.0[0-9]* mm of the same length, texts >= 2 mm")

# PDF on A4 tiles: the summary gives the pages, and pdfinfo (poppler-utils) reads them as A4.
if(DEVELOPABLE_APPROXIMATION_WITH_CAIRO)
  add_test(NAME cli_pattern_pdf COMMAND ${cli} --quiet --iterations 5 --pattern cli_pattern.pdf --pdf-page a4 --unit cm
                                        --sheet 60x40 "${meshes}/fandisk.off" cli_pattern_pdf.off
           WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  set_tests_properties(cli_pattern_pdf PROPERTIES FIXTURES_SETUP cli_pattern_pdf_file PASS_REGULAR_EXPRESSION
                       "Pattern: [0-9]+ pieces on [0-9]+ sheet\\(s\\) of 60 x 40 cm \\([1-9][0-9]* PDF page\\(s\\)\\)[^\n]*\nWrote [^\n]*cli_pattern_pdf\\.off\nWrote [^\n]*cli_pattern\\.pdf\n")
  find_program(DEVELOPABLE_APPROXIMATION_PDFINFO pdfinfo)
  add_test(NAME cli_pattern_pdf_is_a4 COMMAND ${DEVELOPABLE_APPROXIMATION_PDFINFO} cli_pattern.pdf
           WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  set_tests_properties(cli_pattern_pdf_is_a4 PROPERTIES FIXTURES_REQUIRED cli_pattern_pdf_file PASS_REGULAR_EXPRESSION
                       "Pages: +[1-9][0-9]*\n.*Page size: +595\\.2[0-9]* x 841\\.8[0-9]* pts \\(A4\\)")
endif()
# A sheet smaller than a piece is found once the pieces are known, after the whole computation:
# the error names the piece, and no output is left, not even the mesh (all are written at the end).
set(small_sheet_outputs "${CMAKE_CURRENT_BINARY_DIR}/cli_pattern_small.off,${CMAKE_CURRENT_BINARY_DIR}/small_sheet.svg,${CMAKE_CURRENT_BINARY_DIR}/small_sheet_pieces.obj,${CMAKE_CURRENT_BINARY_DIR}/small_sheet.json")
add_test(NAME cli_pattern_sheet_smaller_than_a_piece
         COMMAND ${CMAKE_COMMAND} -DPROGRAM=${cli} -DEXIT_CODE=1 -DTIMEOUT=600 -DOUTPUT=${small_sheet_outputs}
                 "-DARGS=--quiet,--iterations,2,--pattern,${CMAKE_CURRENT_BINARY_DIR}/small_sheet.svg,--pieces,${CMAKE_CURRENT_BINARY_DIR}/small_sheet_pieces.obj,--report,${CMAKE_CURRENT_BINARY_DIR}/small_sheet.json,--unit,m,--sheet,0.01x0.01,${meshes}/fandisk.off,${CMAKE_CURRENT_BINARY_DIR}/cli_pattern_small.off"
                 "-DMESSAGE=cannot write the cut pattern [^ ]*small_sheet\\.svg: piece [0-9]+ \\([^)]*\\) does not fit on a 0\\.01 m x 0\\.01 m sheet"
                 -P "${CMAKE_CURRENT_SOURCE_DIR}/check_failed_run.cmake")
# The assembly map of the pieces: written with the other outputs, and rendered by rsvg-convert
# (librsvg2-bin) where it is installed.
add_test(NAME cli_assembly_map COMMAND ${cli} --quiet --iterations 5 --assembly-map cli_assembly_map.svg
                                       "${meshes}/fandisk.off" cli_assembly_map.off
         WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
set_tests_properties(cli_assembly_map PROPERTIES FIXTURES_SETUP cli_assembly_map_file PASS_REGULAR_EXPRESSION
                     "Assembly map: [1-9][0-9]* pieces on 8 views, [1-9][0-9]* numbered, [0-9]+ seen but without room for their number, 0 hidden on every view; page [0-9]+ x [0-9]+ mm[^\n]*\nWrote [^\n]*cli_assembly_map\\.off\nWrote [^\n]*cli_assembly_map\\.svg\n")
find_program(DEVELOPABLE_APPROXIMATION_RSVG_CONVERT rsvg-convert)
if(DEVELOPABLE_APPROXIMATION_RSVG_CONVERT)
  add_test(NAME cli_assembly_map_renders
           COMMAND ${DEVELOPABLE_APPROXIMATION_RSVG_CONVERT} -o cli_assembly_map.png cli_assembly_map.svg
           WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  set_tests_properties(cli_assembly_map_renders PROPERTIES FIXTURES_REQUIRED cli_assembly_map_file)
endif()
# --picture: the input and the result shaded by angle defect (two panels), and the pieces (a
# third) when the run cuts any; the SVG renders (rsvg-convert); the PNG is a whole image of the
# size the report gives, not blank, and differs from the picture of another mesh.
add_test(NAME cli_picture COMMAND ${cli} --quiet --iterations 5 --picture cli_picture.svg "${meshes}/fandisk.off"
                                  cli_picture.off
         WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
set_tests_properties(cli_picture PROPERTIES FIXTURES_SETUP cli_picture_file PASS_REGULAR_EXPRESSION
                     "Picture: 2 panels, [0-9]+ x [0-9]+ mm, shaded by [^\n]*\nWrote [^\n]*cli_picture\\.off\nWrote [^\n]*cli_picture\\.svg\n")
if(DEVELOPABLE_APPROXIMATION_RSVG_CONVERT)
  add_test(NAME cli_picture_renders COMMAND ${DEVELOPABLE_APPROXIMATION_RSVG_CONVERT} -o cli_picture.png cli_picture.svg
           WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  set_tests_properties(cli_picture_renders PROPERTIES FIXTURES_REQUIRED cli_picture_file)
endif()
if(DEVELOPABLE_APPROXIMATION_WITH_CAIRO)
  foreach(mesh fandisk elephant)
    add_test(NAME cli_picture_pieces_${mesh}
             COMMAND ${cli} --quiet --iterations 5 --pieces cli_picture_${mesh}.obj --picture cli_picture_${mesh}.png
                     --report cli_picture_${mesh}.json "${meshes}/${mesh}.off" cli_picture_${mesh}.off
             WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
    set_tests_properties(cli_picture_pieces_${mesh} PROPERTIES FIXTURES_SETUP cli_picture_pngs PASS_REGULAR_EXPRESSION
                         "Picture: 3 panels, [0-9]+ x [0-9]+ mm [(][0-9]+ x [0-9]+ pixels[)]")
  endforeach()
  find_program(PYTHON3_EXECUTABLE python3)
  if(PYTHON3_EXECUTABLE)
    add_test(NAME cli_picture_png_checked
             COMMAND "${PYTHON3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/check_pictures.py" cli_picture_fandisk.json
                     cli_picture_fandisk.png cli_picture_elephant.png
             WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
    set_tests_properties(cli_picture_png_checked PROPERTIES FIXTURES_REQUIRED cli_picture_pngs
                         PASS_REGULAR_EXPRESSION "pictures: 2 checked")
  endif()
endif()
# A valid OFF file with a non-manifold vertex (two octahedra with one vertex in common), which
# CGAL::IO::read_polygon_mesh() refuses: read as a polygon soup, repaired (stderr says so), run.
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/non_manifold_vertex.off"
     "OFF\n11 16 0\n0 0 0\n0 0 2\n1 0 1\n0 1 1\n-1 0 1\n0 -1 1\n0 0 -2\n1 0 -1\n0 1 -1\n-1 0 -1\n0 -1 -1\n"
     "3 1 2 3\n3 1 3 4\n3 1 4 5\n3 1 5 2\n3 0 3 2\n3 0 4 3\n3 0 5 4\n3 0 2 5\n"
     "3 0 7 8\n3 0 8 9\n3 0 9 10\n3 0 10 7\n3 6 8 7\n3 6 9 8\n3 6 10 9\n3 6 7 10\n")
add_test(NAME cli_non_manifold_vertex COMMAND ${cli} --quiet --iterations 3 "${CMAKE_CURRENT_BINARY_DIR}/non_manifold_vertex.off"
                                              "${CMAKE_CURRENT_BINARY_DIR}/cli_non_manifold_vertex.off")
set_tests_properties(cli_non_manifold_vertex PROPERTIES PASS_REGULAR_EXPRESSION
                     "Repaired [^\n]*non_manifold_vertex\\.off, which is not a valid polygon mesh as written: read it as a polygon soup of 11 points and 16 polygons, then 1 non-manifold vertex duplicated \\(1 vertex added\\)\nRead [^\n]*: 12 vertices, 16 faces\n.*Done: 3 iterations.*\nWrote [^\n]*cli_non_manifold_vertex\\.off\n")
# --report with --pattern: where each piece went (number, sheet, rotation, translation).
add_test(NAME cli_pattern_report COMMAND ${cli} --quiet --iterations 3 --pattern cli_pattern_report.svg --sheet 300x200
                                         --size 300 --report cli_pattern_report.json "${meshes}/fandisk.off"
                                         cli_pattern_report.off
         WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
set_tests_properties(cli_pattern_report PROPERTIES FIXTURES_SETUP cli_pattern_report_file)
find_program(PYTHON3_EXECUTABLE python3)
if(PYTHON3_EXECUTABLE)
  add_test(NAME cli_pattern_report_places_pieces
           COMMAND "${PYTHON3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/check_pattern_report.py" cli_pattern_report.json
           WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  set_tests_properties(cli_pattern_report_places_pieces PROPERTIES FIXTURES_REQUIRED cli_pattern_report_file
                       PASS_REGULAR_EXPRESSION "pattern report: [1-9][0-9]* pieces placed")
endif()
# --report: the figures of the summary as JSON, checked by Python's JSON parser, in a file whose
# name needs escaping in JSON (a quote and a backslash).
set(cli_report "${CMAKE_CURRENT_BINARY_DIR}/cli_report_\"quoted\"\\.json")
add_test(NAME cli_report COMMAND ${cli} --quiet --iterations 3 --pieces cli_report_pieces.obj --report "${cli_report}"
                                 "${meshes}/fandisk.off" cli_report.off
         WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
set_tests_properties(cli_report PROPERTIES FIXTURES_SETUP cli_report_file PASS_REGULAR_EXPRESSION
                     "Wrote [^\n]*cli_report_\"quoted\"\\\\\\.json\n")
find_program(PYTHON3_EXECUTABLE python3)
if(PYTHON3_EXECUTABLE)
  add_test(NAME cli_report_is_json COMMAND "${PYTHON3_EXECUTABLE}" -m json.tool "${cli_report}")
  set_tests_properties(cli_report_is_json PROPERTIES FIXTURES_REQUIRED cli_report_file PASS_REGULAR_EXPRESSION
                       "\"iterations\": 3,.*\"converged\": (true|false),.*\"hausdorff_distance\": {\n *\"measured\": false,\n *\"at_most\": [0-9].*\"angle_defects\": {\n *\"input\": {\n *\"status\": \"success\",.*\"developable_fraction\": .*\"pieces\": {\n *\"number\": [1-9].*\"pattern\": null,\n *\"picture\": null,\n *\"written\": \\[\n *\"[^\n]*cli_report\\.off\",\n *\"[^\n]*cli_report_pieces\\.obj\",\n *\"[^\n]*cli_report_\\\\\"quoted\\\\\"\\\\\\\\\\.json\"\n *\\]\n}")
endif()
# The defaults of --help are the library's, and the default output is <input stem>_developable.off;
# the runs also check where their lines go (the summary on stdout, the progress on stderr).
add_test(NAME cli_help_defaults_are_the_library_defaults
         COMMAND ${CMAKE_COMMAND} -DPROGRAM=${cli} -DMESH=${meshes}/helmet.off
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_help_defaults
                 -P "${CMAKE_CURRENT_SOURCE_DIR}/check_help_defaults.cmake")
# Each failure: its exit code, one line naming the problem, nothing on stdout, no output file left.
# The bad outputs come with a huge iteration count: check_failed_run.cmake allows 10 s, so they must
# be found before the computation. A file of an option with a wrong extension is a bad command line.
# Each test has an output file of its own (@OUTPUT@ below), so that tests running at the same time
# do not see each other's temporary files.
set(cli_output "@OUTPUT@")
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/not_a_mesh.off" "this is not an OFF file\n")
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/not_a_mesh.obj" "this is not an OBJ file\n")
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/mesh.unknown" "OFF\n0 0 0\n")
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/no_face.off" "OFF\n0 0 0\n")
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/index_out_of_range.off" "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n")
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/truncated.off" "OFF\n3 1 0\n0 0 0\n1 0 0\n")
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
  "zero_angle_defect|2|--refine,--max-angle-defect,0,${meshes}/fandisk.off,${cli_output}|--max-angle-defect"
  "fold_angle_out_of_range|2|--merge,--fold-angle,0,${meshes}/fandisk.off,${cli_output}|--fold-angle"
  "zero_target_pieces|2|--target-pieces,0,${meshes}/fandisk.off,${cli_output}|--target-pieces"
  "sharp_edge_angle_out_of_range|2|--seams-at-sharp-edges,200,${meshes}/fandisk.off,${cli_output}|--seams-at-sharp-edges"
  "patches_not_ply|2|--iterations,100000,--patches,${CMAKE_CURRENT_BINARY_DIR}/patches.txt,${meshes}/fandisk.off,${cli_output}|--patches [^ ]*patches\\.txt: the extension must be \\.ply \\(try --help\\)$"
  "pieces_not_obj|2|--iterations,100000,--pieces,${CMAKE_CURRENT_BINARY_DIR}/pieces.off,${meshes}/fandisk.off,${cli_output}|--pieces [^ ]*pieces\\.off: the extension must be \\.obj \\(try --help\\)$"
  "report_not_json|2|--iterations,100000,--report,${CMAKE_CURRENT_BINARY_DIR}/report.txt,${meshes}/fandisk.off,${cli_output}|--report [^ ]*report\\.txt: the extension must be \\.json \\(try --help\\)$"
  "same_file_for_two_outputs|2|--iterations,100000,--pieces,${CMAKE_CURRENT_BINARY_DIR}/pieces.obj,${meshes}/fandisk.off,${CMAKE_CURRENT_BINARY_DIR}/pieces.obj|is given for two outputs"
  "pattern_unwritable|1|--iterations,100000,--pattern,/nonexistent/folder/pattern.svg,${meshes}/fandisk.off,${cli_output}|does not exist"
  "assembly_map_not_svg|2|--iterations,100000,--assembly-map,${CMAKE_CURRENT_BINARY_DIR}/map.pdf,${meshes}/fandisk.off,${cli_output}|--assembly-map [^ ]*map\\.pdf: the extension must be \\.svg \\(try --help\\)$"
  "assembly_map_unwritable|1|--iterations,100000,--assembly-map,/nonexistent/folder/map.svg,${meshes}/fandisk.off,${cli_output}|does not exist"
  "bad_sheet|2|--sheet,0x400,${meshes}/fandisk.off,${cli_output}|--sheet"
  "bad_unit|2|--unit,furlong,${meshes}/fandisk.off,${cli_output}|--unit"
  "tabs_and_allowance|2|--tabs,--allowance,3,${meshes}/fandisk.off,${cli_output}|exclude each other"
  "missing_file|1|/nonexistent/mesh.off,${cli_output}"
  "directory|1|${CMAKE_CURRENT_BINARY_DIR},${cli_output}"
  "unknown_input_format|1|${CMAKE_CURRENT_BINARY_DIR}/mesh.unknown,${cli_output}"
  "wrong_format|1|${CMAKE_CURRENT_BINARY_DIR}/not_a_mesh.off,${cli_output}|not_a_mesh\\.off: not a valid OFF file: no OFF header"
  "index_out_of_range|1|${CMAKE_CURRENT_BINARY_DIR}/index_out_of_range.off,${cli_output}|index_out_of_range\\.off: not a valid OFF file: face 0 \\(of 1\\): vertex index 7 is out of range \\(the 3 vertices are numbered from 0\\)$"
  "truncated_off|1|${CMAKE_CURRENT_BINARY_DIR}/truncated.off,${cli_output}|truncated\\.off: not a valid OFF file: vertex 2 \\(of 3\\): missing, or not numbers$"
  "message_of_cgal_on_the_same_line|1|${CMAKE_CURRENT_BINARY_DIR}/not_a_mesh.obj,${cli_output}|\\([Ee]rror: unrecognized line: this\\)$"
  "no_face|1|${CMAKE_CURRENT_BINARY_DIR}/no_face.off,${cli_output}|empty mesh"
  "polygons|1|${meshes}/cube_poly.off,${cli_output}|not a triangle mesh"
  "output_is_a_directory|1|--iterations,100000,${meshes}/fandisk.off,${CMAKE_CURRENT_BINARY_DIR}"
  "unwritable_output|1|--iterations,100000,${meshes}/fandisk.off,/nonexistent/folder/out.off"
  "unknown_output_format|2|--iterations,100000,${meshes}/fandisk.off,${CMAKE_CURRENT_BINARY_DIR}/out.unknown|out\\.unknown: cannot write this format: the extension must be one of [^ ]+(, [^ ]+)* \\(try --help\\)$"
  "output_without_extension|2|--iterations,100000,${meshes}/fandisk.off,${CMAKE_CURRENT_BINARY_DIR}/out")
set(pattern_extensions "\\.svg")
if(DEVELOPABLE_APPROXIMATION_WITH_DXFLIB)
  string(APPEND pattern_extensions ", \\.dxf")
endif()
if(DEVELOPABLE_APPROXIMATION_WITH_CAIRO)
  string(APPEND pattern_extensions ", \\.pdf")
endif()
string(REGEX REPLACE ", ([^,]*)$" " or \\1" pattern_extensions "${pattern_extensions}")
list(APPEND cli_failures
  "pattern_of_unknown_format|2|--iterations,100000,--pattern,${CMAKE_CURRENT_BINARY_DIR}/pattern.eps,${meshes}/fandisk.off,${cli_output}|--pattern [^ ]*pattern\\.eps: the extension must be ${pattern_extensions} \\(try --help\\)$"
  "bad_pdf_page|2|--pattern,${CMAKE_CURRENT_BINARY_DIR}/pattern.pdf,--pdf-page,a5,${meshes}/fandisk.off,${cli_output}|--pdf-page must be sheet, a4 or letter"
  "pdf_page_without_pdf|2|--pattern,${CMAKE_CURRENT_BINARY_DIR}/pattern.svg,--pdf-page,a4,${meshes}/fandisk.off,${cli_output}|--pdf-page needs a --pattern file ending in \\.pdf")
if(NOT DEVELOPABLE_APPROXIMATION_WITH_CAIRO)
  list(APPEND cli_failures
    "pdf_without_cairo|2|--pattern,${CMAKE_CURRENT_BINARY_DIR}/pattern.pdf,${meshes}/fandisk.off,${cli_output}|this build writes no PDF \\(it was built without cairo\\)")
endif()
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
  set(test_output "${CMAKE_CURRENT_BINARY_DIR}/cli_refuses_${name}.off")
  string(REPLACE "@OUTPUT@" "${test_output}" arguments "${arguments}")
  add_test(NAME cli_refuses_${name}
           COMMAND ${CMAKE_COMMAND} -DPROGRAM=${cli} -DARGS=${arguments} -DEXIT_CODE=${code}
                   -DOUTPUT=${test_output} ${message_check} -P "${CMAKE_CURRENT_SOURCE_DIR}/check_failed_run.cmake")
endforeach()

# With the sanitizers, fontconfig's configuration (which cairo loads to draw the texts of a PDF
# pattern or a PNG picture, and keeps until exit) is not a leak of the package's: every test of
# the program may write one (the default run writes a PNG picture).
if(DEVELOPABLE_APPROXIMATION_SANITIZE)
  get_property(program_tests DIRECTORY PROPERTY TESTS)
  set_property(TEST ${program_tests} APPEND PROPERTY ENVIRONMENT
               "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan_suppressions.txt:print_suppressions=0")
endif()
