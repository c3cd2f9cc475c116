# Checks that the documentation and the package's description list exactly what the code has:
# the named parameters, the command-line options, this package's parameters, the public functions
# and the CGAL packages the headers use. Needs nothing but CMake:
#
#   cmake -DSOURCE_DIR=<repository root> -P doc/Developable_approximation/check_documented_parameters.cmake
#
# Optional: -DCGAL_INCLUDE_DIR=<dir holding CGAL/> to read CGAL's list of named parameters
# (CGAL/STL_Extension/internal/parameters_interface.h) for CGAL tags this script does not know, and
# the package of each CGAL header (see 5 below); /usr/include and /usr/local/include are also
# searched.
#
# 1. For each documented function of the public headers (include/CGAL/Polygon_mesh_processing/*.h)
# whose reference documentation has a \cgalNamedParamsBegin list, three sets must be equal:
#   (a) the named parameters the function reads: every get_parameter(np, TAG) in its own definition
#       and in the files listed in READ_SOURCES_<function> below. A tag of this package is mapped
#       to its parameter through the X-macro lists CGAL_DEVELOPABLE_PARAMETERS and
#       CGAL_DEVELOPABLE_MAP_PARAMETERS of
#       internal/Developable_common/named_parameter_tags.h, a CGAL tag through CGAL_TAG_<tag> below
#       (or CGAL's parameters_interface.h), e.g. vertex_point -> vertex_point_map;
#   (b) the parameters of its \cgalParamNBegin{...} entries in the header;
#   (c) the rows of the manual's table(s) of named parameters for that function: a Markdown table
#       right after a line `<!-- named parameters of: f() [g() ...] -->` in
#       doc/Developable_approximation/Developable_approximation.txt; the first backquoted word of a
#       row is the parameter, and a column headed "Functions" limits a row to the functions named
#       there as `f()`.
# Also: every parameter of the X-macro lists must be read by a documented function and be named in
# PackageDescription.txt.
#
# 2. This package's parameters: the manual's list after the line `<!-- package parameters -->` (the
# lines up to the next blank line; every `name` in backquotes, but not a function `f()`) must name
# exactly the parameters of the X-macro lists, both ways.
#
# 3. The command-line options declared with add_options() in
# examples/Developable_approximation/developable_approximation_cli.cpp (those with a help text;
# entries without one are positional arguments) must be those of the manual's table after
# `<!-- command-line options -->` (long and short forms).
#
# 4. The public functions, the documented functions of the public headers whose documentation has
# a \cgalExample or a \cgalNamedParamsBegin (functions, not types), must each be named in
# package_info/Developable_approximation/description.txt or long_description.txt.
#
# 5. package_info/Developable_approximation/dependencies (one CGAL package a line) must list exactly
# the CGAL packages whose headers the package's headers include: every `#include <CGAL/...>` of a
# file under include/ that names a header not in this repository. A CGAL header is mapped to its
# package by the installed CGAL itself where possible: every installed CGAL header names its
# source file in a `$URL: ...` keyword line whose path ends in
# `/blob/<version>/<Package>/include/CGAL/...`, and <Package> is the package (CGAL's per-package
# source layout). A header that is not
# installed (one of another CGAL version, included under #if) or has no such line is mapped by the
# table CGAL_HEADER_PACKAGES below (header prefix=package, the longest prefix wins). A header that
# neither knows is a difference: add it to the table. Only the direct includes count, not what
# CGAL's headers include in turn (CGAL's own packages record their dependencies).
#
# On a difference, the script prints every one of them and fails (exit code 1).

cmake_minimum_required(VERSION 3.16)

if(NOT SOURCE_DIR)
  message(FATAL_ERROR "Usage: cmake -DSOURCE_DIR=<repository root> -P ${CMAKE_CURRENT_LIST_FILE}")
endif()
get_filename_component(SOURCE_DIR "${SOURCE_DIR}" ABSOLUTE)

set(PMP_DIR "include/CGAL/Polygon_mesh_processing")
set(NAMED_PARAMETERS_HEADER "${PMP_DIR}/internal/Developable_common/named_parameter_tags.h")
set(MANUAL "doc/Developable_approximation/Developable_approximation.txt")
set(PACKAGE_DESCRIPTION "doc/Developable_approximation/PackageDescription.txt")
set(CLI_SOURCE "examples/Developable_approximation/developable_approximation_cli.cpp")
set(PACKAGE_INFO "package_info/Developable_approximation")

# Where a function reads its named parameters besides its own definition (paths relative to
# SOURCE_DIR): developable_approximation() in settings_from_named_parameters() (settings.h); the
# pieces read face_index_map in faces_in_index_order() (indexed_triangle_mesh.h), the refinement and
# the merging their other parameters in read_refinement_input() (refinement_input.h);
# make_cut_pattern() reads the pattern's sizes in pattern_parameters() (pattern_options.h) and its
# maps in pattern_from_mesh.h, write_cut_pattern() its pages in pdf_page_parameter() (pdf_pages.h;
# its overload for a mesh takes those of both and is documented without a list of its own).
set(READ_SOURCES_developable_approximation
  "${PMP_DIR}/internal/Developable_approximation/settings.h")
set(READ_SOURCES_segment_developable_patches
  "${PMP_DIR}/internal/Developable_common/indexed_triangle_mesh.h"
  "${PMP_DIR}/internal/Developable_patches/fold_lines.h"
  "${PMP_DIR}/internal/Developable_patches/fold_settings.h"
  "${PMP_DIR}/internal/Developable_patches/sharp_edge_seams.h")
set(READ_SOURCES_unfold_developable_patches
  "${PMP_DIR}/internal/Developable_common/indexed_triangle_mesh.h"
  "${PMP_DIR}/internal/Developable_patches/fold_lines.h"
  "${PMP_DIR}/internal/Developable_patches/fold_settings.h")
set(READ_SOURCES_refine_developable_patches
  "${PMP_DIR}/internal/Developable_common/indexed_triangle_mesh.h"
  "${PMP_DIR}/internal/Developable_patches/refinement_input.h"
  "${PMP_DIR}/internal/Developable_patches/sharp_edge_seams.h")
set(READ_SOURCES_merge_developable_patches
  "${PMP_DIR}/internal/Developable_common/indexed_triangle_mesh.h"
  "${PMP_DIR}/internal/Developable_patches/fold_lines.h"
  "${PMP_DIR}/internal/Developable_patches/fold_settings.h"
  "${PMP_DIR}/internal/Developable_patches/refinement_input.h"
  "${PMP_DIR}/internal/Developable_patches/sharp_edge_seams.h")
set(READ_SOURCES_make_cut_pattern
  "${PMP_DIR}/internal/Cut_pattern/pattern_from_mesh.h"
  "${PMP_DIR}/internal/Cut_pattern/pattern_options.h"
  "${PMP_DIR}/internal/Developable_patches/fold_settings.h")
set(READ_SOURCES_write_cut_pattern
  "${PMP_DIR}/internal/Cut_pattern/pdf_pages.h")

# CGAL's tags and the names of their parameters (the member functions of CGAL's parameter packs).
set(CGAL_TAG_vertex_point vertex_point_map)
set(CGAL_TAG_geom_traits geom_traits)
set(CGAL_TAG_vertex_is_constrained vertex_is_constrained_map)
set(CGAL_TAG_sparse_linear_solver sparse_linear_solver)
set(CGAL_TAG_visitor visitor)
set(CGAL_TAG_number_of_iterations number_of_iterations)
set(CGAL_TAG_face_index face_index_map)
set(CGAL_TAG_edge_is_constrained edge_is_constrained_map)

# CGAL headers (prefixes) and their packages, for the headers that the installed CGAL does not map
# (see 5 above): those of another CGAL version, or all of them where no CGAL is installed.
set(CGAL_HEADER_PACKAGES
  "CGAL/AABB_=AABB_tree"
  "CGAL/Bbox_2.h=Kernel_23"
  "CGAL/Boolean_set_operations_2=Boolean_set_operations_2"
  "CGAL/Gps_=Boolean_set_operations_2"
  "CGAL/Eigen_=Solver_interface"
  "CGAL/Exact_predicates_=Kernel_23"
  "CGAL/Kernel/=Kernel_23"
  "CGAL/FPU.h=Number_types"
  "CGAL/number_type_config.h=Number_types"
  "CGAL/number_utils.h=Algebraic_foundations"
  "CGAL/Iterator_range.h=STL_Extension"
  "CGAL/Named_function_parameters.h=STL_Extension"
  "CGAL/STL_Extension/=STL_Extension"
  "CGAL/tags.h=STL_Extension"
  "CGAL/Polygon_2=Polygon"
  "CGAL/Polygon_with_holes_2.h=Polygon"
  "CGAL/Polygon_mesh_processing/=Polygon_mesh_processing"
  "CGAL/Simple_cartesian.h=Cartesian_kernel"
  "CGAL/Spatial_sort_traits_adapter_3.h=Spatial_sorting"
  "CGAL/hilbert_sort.h=Spatial_sorting"
  "CGAL/Weights/=Weights"
  "CGAL/boost/graph/=BGL"
  "CGAL/box_intersection_d.h=Box_intersection_d"
  "CGAL/convex_hull_2.h=Convex_hull_2"
  "CGAL/min_quadrilateral_2.h=Bounding_volumes"
  "CGAL/minkowski_sum_2.h=Minkowski_sum_2"
  "CGAL/property_map.h=Property_map"
  "CGAL/version.h=Installation")

set(SCRIPT_FILE "${CMAKE_CURRENT_LIST_FILE}")
set(ERRORS "")
# Appends one difference (the arguments, concatenated) to ERRORS.
function(report)
  set(text "")
  foreach(part IN LISTS ARGV)
    string(APPEND text "${part}")
  endforeach()
  set(ERRORS "${ERRORS}  - ${text}\n" PARENT_SCOPE)
endfunction()

function(read_source relative out)
  if(NOT EXISTS "${SOURCE_DIR}/${relative}")
    message(FATAL_ERROR "check_documented_parameters: ${SOURCE_DIR}/${relative} does not exist "
                        "(is SOURCE_DIR the root of the repository?)")
  endif()
  file(READ "${SOURCE_DIR}/${relative}" content)
  set(${out} "${content}" PARENT_SCOPE)
endfunction()

# Returns in `out` the elements of `a` that are not in `b` (lists of plain names).
function(difference out a b)
  set(result ${a})
  if(result AND b)
    list(REMOVE_ITEM result ${b})
  endif()
  set(${out} ${result} PARENT_SCOPE)
endfunction()

function(join out list)
  string(REPLACE ";" ", " text "${list}")
  set(${out} "${text}" PARENT_SCOPE)
endfunction()

# ------------------------------------------------------------------------------------------------
# This package's parameters: the X-macro list X(tag_t, tag, name).
read_source("${NAMED_PARAMETERS_HEADER}" np_header)
string(REGEX MATCH "#define CGAL_DEVELOPABLE_PARAMETERS\\(X\\)([^\n]*\\\\\n)*[^\n]*"
       xmacro "${np_header}")
# and the list of the parameters whose value is a property map, in the same form.
string(REGEX MATCH "#define CGAL_DEVELOPABLE_MAP_PARAMETERS\\(X\\)([^\n]*\\\\\n)*[^\n]*"
       map_xmacro "${np_header}")
string(APPEND xmacro "\n${map_xmacro}")
string(REGEX MATCHALL "X\\([ \t]*[A-Za-z0-9_]+[ \t]*,[ \t]*[A-Za-z0-9_]+[ \t]*,[ \t]*[A-Za-z0-9_]+[ \t]*\\)"
       entries "${xmacro}")
set(PACKAGE_PARAMETERS "")
foreach(entry IN LISTS entries)
  string(REGEX MATCH "X\\([ \t]*([A-Za-z0-9_]+)[ \t]*,[ \t]*([A-Za-z0-9_]+)[ \t]*,[ \t]*([A-Za-z0-9_]+)" _ "${entry}")
  set(PACKAGE_TAG_${CMAKE_MATCH_2} "${CMAKE_MATCH_3}")
  list(APPEND PACKAGE_PARAMETERS "${CMAKE_MATCH_3}")
endforeach()
if(NOT PACKAGE_PARAMETERS)
  message(FATAL_ERROR "check_documented_parameters: found no X(tag_t, tag, name) entry in the list "
                      "CGAL_DEVELOPABLE_PARAMETERS of ${NAMED_PARAMETERS_HEADER}; "
                      "update this script if the list has moved or changed form.")
endif()

# CGAL's own list, for CGAL tags not mapped above.
set(cgal_interface "")
foreach(dir "${CGAL_INCLUDE_DIR}" "/usr/include" "/usr/local/include")
  if(dir AND EXISTS "${dir}/CGAL/STL_Extension/internal/parameters_interface.h")
    file(READ "${dir}/CGAL/STL_Extension/internal/parameters_interface.h" cgal_interface)
    break()
  endif()
endforeach()

# The named parameters read by `text`: get_parameter(np, TAG) and get_parameter_reference(np, TAG),
# and face_index_map through CGAL's get_initialized_face_index_map(mesh, np).
# `where` names the file for the messages.
function(parameters_read text where out)
  set(names "")
  set(errors "")
  set(ws "[ \t\r\n]*")
  string(REGEX MATCHALL
         "get_parameter(_reference)?${ws}\\(${ws}[A-Za-z_][A-Za-z0-9_]*${ws},${ws}([A-Za-z_][A-Za-z0-9_]*${ws}::${ws})*[A-Za-z_][A-Za-z0-9_]*${ws}\\)"
         calls "${text}")
  foreach(call IN LISTS calls)
    string(REGEX REPLACE "[ \t\r\n]" "" call "${call}")
    string(REGEX MATCH ",(([A-Za-z_][A-Za-z0-9_]*::)*)([A-Za-z_][A-Za-z0-9_]*)\\)$" _ "${call}")
    set(qualifier "${CMAKE_MATCH_1}")
    set(tag "${CMAKE_MATCH_3}")
    set(name "")
    if(NOT qualifier MATCHES "^(::)?CGAL::internal_np::$" AND DEFINED PACKAGE_TAG_${tag})
      set(name "${PACKAGE_TAG_${tag}}")
    elseif(DEFINED CGAL_TAG_${tag})
      set(name "${CGAL_TAG_${tag}}")
    elseif(cgal_interface MATCHES "CGAL_add_[a-z_]*named_parameter[a-z_]*\\([ \t]*${tag}_t[ \t]*,[ \t]*${tag}[ \t]*,[ \t]*([A-Za-z0-9_]+)[ \t]*\\)")
      set(name "${CMAKE_MATCH_1}")
    elseif(qualifier MATCHES "^(::)?CGAL::internal_np::$")
      string(APPEND errors "  - ${where} reads the CGAL tag ${qualifier}${tag}, whose parameter name this "
                           "script does not know: add set(CGAL_TAG_${tag} <parameter name>) to ${SCRIPT_FILE}\n")
    else()
      string(APPEND errors "  - ${where} reads the tag ${qualifier}${tag}, which is not in the list "
                           "CGAL_DEVELOPABLE_PARAMETERS of ${NAMED_PARAMETERS_HEADER}\n")
    endif()
    if(NOT name STREQUAL "")
      list(APPEND names "${name}")
    endif()
  endforeach()
  # CGAL's helper get_initialized_face_index_map(mesh, np) reads face_index_map.
  if(text MATCHES "get_initialized_face_index_map${ws}\\(${ws}[A-Za-z_][A-Za-z0-9_]*${ws},${ws}np${ws}\\)")
    list(APPEND names face_index_map)
  endif()
  if(names)
    list(REMOVE_DUPLICATES names)
  endif()
  set(${out} ${names} PARENT_SCOPE)
  set(${out}_ERRORS "${errors}" PARENT_SCOPE)
endfunction()

# ------------------------------------------------------------------------------------------------
# (a) and (b): the documented functions of the public headers and what they read.
file(GLOB public_headers RELATIVE "${SOURCE_DIR}" "${SOURCE_DIR}/${PMP_DIR}/*.h")
list(SORT public_headers)
set(FUNCTIONS "")
set(PUBLIC_FUNCTIONS "")
set(ALL_READ "")
foreach(header IN LISTS public_headers)
  read_source("${header}" rest)
  while(TRUE)
    string(FIND "${rest}" "/*!" start)
    if(start EQUAL -1)
      break()
    endif()
    string(SUBSTRING "${rest}" ${start} -1 rest)
    string(FIND "${rest}" "*/" end)
    if(end EQUAL -1)
      break()
    endif()
    math(EXPR end "${end} + 2")
    string(SUBSTRING "${rest}" 0 ${end} comment)
    string(SUBSTRING "${rest}" ${end} -1 rest)
    # The documented entity: the code up to the next documentation block.
    string(FIND "${rest}" "/*!" next)
    if(next EQUAL -1)
      set(code "${rest}")
    else()
      string(SUBSTRING "${rest}" 0 ${next} code)
    endif()
    string(REGEX MATCH "([A-Za-z_][A-Za-z0-9_]*)[ \t\r\n]*\\(" _ "${code}")
    set(function "${CMAKE_MATCH_1}")
    # A public function (4): documented with an example or named parameters, and not a type.
    if(function AND comment MATCHES "\\\\cgal(Example|NamedParamsBegin)"
       AND NOT code MATCHES
           "^[ \t\r\n]*(template[ \t\r\n]*<[^>]*>[ \t\r\n]*)?(struct|class|enum|union)[ \t\r\n]")
      list(APPEND PUBLIC_FUNCTIONS "${function}")
      set(PUBLIC_HEADER_OF_${function} "${header}")
    endif()
    if(NOT comment MATCHES "\\\\cgalNamedParamsBegin")
      if(code MATCHES "get_parameter")
        report("${header}: ${function}() reads named parameters, but its documentation has no "
               "\\cgalNamedParamsBegin list")
      endif()
      continue()
    endif()
    if(NOT function)
      report("${header}: found no function after a documentation block with \\cgalNamedParamsBegin")
      continue()
    endif()
    list(APPEND FUNCTIONS "${function}")
    set(HEADER_OF_${function} "${header}")

    string(REGEX MATCHALL "\\\\cgalParamNBegin{[^}]*}" documented "${comment}")
    set(DOCUMENTED_${function} "")
    foreach(entry IN LISTS documented)
      string(REGEX REPLACE "^\\\\cgalParamNBegin{[ \t]*([^} \t]*)[ \t]*}$" "\\1" entry "${entry}")
      list(APPEND DOCUMENTED_${function} "${entry}")
    endforeach()

    parameters_read("${code}" "${header} (${function}())" read)
    string(APPEND ERRORS "${read_ERRORS}")
    set(READ_${function} ${read})
    foreach(source IN LISTS READ_SOURCES_${function})
      read_source("${source}" source_text)
      parameters_read("${source_text}" "${source}" read)
      string(APPEND ERRORS "${read_ERRORS}")
      list(APPEND READ_${function} ${read})
    endforeach()
    if(READ_${function})
      list(REMOVE_DUPLICATES READ_${function})
    endif()
    list(APPEND ALL_READ ${READ_${function}})
  endwhile()
endforeach()
if(NOT FUNCTIONS)
  message(FATAL_ERROR "check_documented_parameters: found no documented function with a "
                      "\\cgalNamedParamsBegin list in ${SOURCE_DIR}/${PMP_DIR}/*.h")
endif()

# ------------------------------------------------------------------------------------------------
# Markdown tables of the manual. Cells are split at '|'; ';', '[' and ']' are masked first, since
# CMake lists split at ';' and group between brackets.
function(table_rows block out)
  string(REPLACE ";" "<semicolon>" block "${block}")
  string(REPLACE "[" "<lbracket>" block "${block}")
  string(REPLACE "]" "<rbracket>" block "${block}")
  string(REPLACE "\\" "<backslash>" block "${block}")
  string(REGEX REPLACE "^\n" "" block "${block}")
  string(REGEX REPLACE "\n$" "" block "${block}")
  string(REPLACE "\n" ";" lines "${block}")
  list(REMOVE_AT lines 0) # the marker line
  set(${out} ${lines} PARENT_SCOPE)
endfunction()

function(row_cells row out)
  string(REGEX REPLACE "^[ \t]*\\|" "" row "${row}")
  string(REGEX REPLACE "\\|[ \t]*$" "" row "${row}")
  string(REPLACE "|" ";" cells "${row}")
  set(${out} ${cells} PARENT_SCOPE)
endfunction()

read_source("${MANUAL}" manual)
# The markers count at the start of a line only.
set(manual "\n${manual}")
set(MANUAL_FUNCTIONS "")
string(REGEX MATCHALL "\n[ \t]*<!--[ \t]*named parameters of:[^\n]*-->" markers "${manual}")
list(LENGTH markers number_of_tables)
set(position 0)
set(index 0)
while(index LESS number_of_tables)
  math(EXPR index "${index} + 1")
  # Take the blocks one after the other from the text itself (a block may contain ';').
  string(SUBSTRING "${manual}" ${position} -1 remaining)
  string(REGEX MATCH "\n[ \t]*<!--[ \t]*named parameters of:[^\n]*-->[ \t]*\n([ \t]*\\|[^\n]*\n)*" block "${remaining}")
  string(FIND "${remaining}" "${block}" offset)
  string(LENGTH "${block}" length)
  math(EXPR position "${position} + ${offset} + ${length}")

  string(REGEX MATCH "named parameters of:([^\n]*)-->" _ "${block}")
  string(REGEX MATCHALL "[A-Za-z_][A-Za-z0-9_]*[ \t]*\\([ \t]*\\)" table_functions "${CMAKE_MATCH_1}")
  list(TRANSFORM table_functions REPLACE "[ \t]*\\([ \t]*\\)$" "")
  if(NOT table_functions)
    report("${MANUAL}: the marker `<!-- named parameters of: ... -->` names no function (write f())")
    continue()
  endif()
  foreach(function IN LISTS table_functions)
    if(NOT function IN_LIST FUNCTIONS)
      report("${MANUAL}: a table of named parameters is marked for ${function}(), which is not a "
             "documented function with named parameters of ${PMP_DIR}/*.h")
    endif()
    list(APPEND MANUAL_FUNCTIONS "${function}")
  endforeach()

  table_rows("${block}" rows)
  list(LENGTH rows number_of_rows)
  if(number_of_rows LESS 2)
    report("${MANUAL}: no Markdown table right after the marker for ${table_functions}()")
    continue()
  endif()
  list(GET rows 0 header_row)
  row_cells("${header_row}" header_cells)
  set(functions_column -1)
  set(column 0)
  foreach(cell IN LISTS header_cells)
    string(STRIP "${cell}" cell)
    if(cell STREQUAL "Functions")
      set(functions_column ${column})
    endif()
    math(EXPR column "${column} + 1")
  endforeach()
  list(REMOVE_AT rows 0)
  foreach(row IN LISTS rows)
    if(row MATCHES "^[ \t|:-]*$") # the alignment row
      continue()
    endif()
    row_cells("${row}" cells)
    list(GET cells 0 first)
    if(NOT first MATCHES "`([A-Za-z_][A-Za-z0-9_]*)`")
      report("${MANUAL}: a row of the table of ${table_functions}() names no parameter in `backquotes`: ${row}")
      continue()
    endif()
    set(parameter "${CMAKE_MATCH_1}")
    set(row_functions ${table_functions})
    if(functions_column GREATER -1)
      list(LENGTH cells number_of_cells)
      set(row_functions "")
      if(functions_column LESS number_of_cells)
        list(GET cells ${functions_column} functions_cell)
        string(REGEX MATCHALL "[A-Za-z_][A-Za-z0-9_]*\\(\\)" row_functions "${functions_cell}")
        list(TRANSFORM row_functions REPLACE "\\(\\)$" "")
      endif()
      if(NOT row_functions)
        report("${MANUAL}: the row of `${parameter}` names no function in its Functions column")
      endif()
    endif()
    foreach(function IN LISTS row_functions)
      if(NOT function IN_LIST table_functions)
        report("${MANUAL}: the row of `${parameter}` names ${function}(), which its table's marker "
               "does not name")
      endif()
      list(APPEND MANUAL_${function} "${parameter}")
    endforeach()
  endforeach()
endwhile()

# ------------------------------------------------------------------------------------------------
# The comparison, function by function.
set(SUMMARY "")
foreach(function IN LISTS FUNCTIONS)
  set(header "${HEADER_OF_${function}}")
  difference(missing "${READ_${function}}" "${DOCUMENTED_${function}}")
  foreach(parameter IN LISTS missing)
    report("${function}() reads the named parameter `${parameter}`, but its reference "
           "documentation in ${header} has no \\cgalParamNBegin{${parameter}}")
  endforeach()
  difference(extra "${DOCUMENTED_${function}}" "${READ_${function}}")
  foreach(parameter IN LISTS extra)
    report("${header} documents \\cgalParamNBegin{${parameter}} for ${function}(), which "
           "${function}() does not read (no get_parameter(np, ...) of it was found. If it reads it "
           "in another file, add that file to READ_SOURCES_${function} in this script)")
  endforeach()
  if(NOT function IN_LIST MANUAL_FUNCTIONS)
    report("${MANUAL} has no table of the named parameters of ${function}() (a Markdown table "
           "after `<!-- named parameters of: ${function}() -->`)")
  else()
    difference(missing "${READ_${function}}" "${MANUAL_${function}}")
    foreach(parameter IN LISTS missing)
      report("the manual's table of the named parameters of ${function}() (${MANUAL}) has no row "
             "for `${parameter}`, which ${function}() reads")
    endforeach()
    difference(extra "${MANUAL_${function}}" "${READ_${function}}")
    foreach(parameter IN LISTS extra)
      report("the manual's table of the named parameters of ${function}() (${MANUAL}) lists "
             "`${parameter}`, which ${function}() does not read")
    endforeach()
  endif()
  list(LENGTH READ_${function} count)
  join(names "${READ_${function}}")
  string(APPEND SUMMARY "  ${function}(): ${count} named parameters (${names})\n")
endforeach()

read_source("${PACKAGE_DESCRIPTION}" package_description)
foreach(parameter IN LISTS PACKAGE_PARAMETERS)
  if(NOT parameter IN_LIST ALL_READ)
    report("`${parameter}` is in the list CGAL_DEVELOPABLE_PARAMETERS of "
           "${NAMED_PARAMETERS_HEADER}, but no documented function reads it")
  endif()
  if(NOT package_description MATCHES "`${parameter}`")
    report("the classified reference (${PACKAGE_DESCRIPTION}) does not name this package's "
           "named parameter `${parameter}`")
  endif()
endforeach()

# ------------------------------------------------------------------------------------------------
# The command-line options: the entries ("long[,short]", [value,] "help text") of the add_options()
# chains. The source is first reduced to a skeleton: comments dropped, each string literal replaced
# by a token S<n> (its text in STRING_<n>), each character literal by C; the chains then end at
# the first ';', and an entry is a parenthesised group whose top-level arguments are split at
# commas. An entry whose last argument is a string has a help text and is an option shown by
# --help; the others (a name and a value only) are the hidden positional arguments.
read_source("${CLI_SOURCE}" rest)
set(skeleton "")
set(number_of_strings 0)
while(NOT rest STREQUAL "")
  set(next -1)
  foreach(special "\"" "'" "//" "/*")
    string(FIND "${rest}" "${special}" at)
    if(at GREATER -1 AND (next EQUAL -1 OR at LESS next))
      set(next ${at})
    endif()
  endforeach()
  if(next EQUAL -1)
    string(APPEND skeleton "${rest}")
    break()
  endif()
  string(SUBSTRING "${rest}" 0 ${next} code)
  string(APPEND skeleton "${code}")
  string(SUBSTRING "${rest}" ${next} -1 rest)
  string(SUBSTRING "${rest}" 0 2 head)
  if(head STREQUAL "//")
    string(FIND "${rest}" "\n" end)
    if(end EQUAL -1)
      set(rest "")
    else()
      string(SUBSTRING "${rest}" ${end} -1 rest)
    endif()
    continue()
  elseif(head STREQUAL "/*")
    string(FIND "${rest}" "*/" end)
    if(end EQUAL -1)
      set(rest "")
    else()
      math(EXPR end "${end} + 2")
      string(SUBSTRING "${rest}" ${end} -1 rest)
      string(APPEND skeleton " ")
    endif()
    continue()
  endif()
  string(SUBSTRING "${rest}" 0 1 quote)
  if(quote STREQUAL "\"")
    string(REGEX MATCH "^\"([^\"\\\\]|\\\\.)*\"" literal "${rest}")
  else()
    string(REGEX MATCH "^'([^'\\\\]|\\\\.)*'" literal "${rest}")
  endif()
  if(literal STREQUAL "")
    string(APPEND skeleton "${rest}") # not terminated: keep as it is
    break()
  endif()
  string(LENGTH "${literal}" length)
  string(SUBSTRING "${rest}" ${length} -1 rest)
  if(quote STREQUAL "\"")
    math(EXPR number_of_strings "${number_of_strings} + 1")
    string(REGEX REPLACE "^\"(.*)\"$" "\\1" STRING_${number_of_strings} "${literal}")
    string(APPEND skeleton " S${number_of_strings} ")
  else()
    string(APPEND skeleton " C ")
  endif()
endwhile()

set(CODE_OPTIONS "")
set(ws "[ \t\r\n]*")
string(REGEX MATCHALL "add_options${ws}\\(${ws}\\)[^;]*" chains "${skeleton}")
if(NOT chains)
  report("${CLI_SOURCE}: found no add_options() chain")
endif()
foreach(chain IN LISTS chains)
  string(REGEX REPLACE "^add_options${ws}\\(${ws}\\)" "" chain "${chain}")
  # Each entry: a group with up to three levels of nested parentheses.
  set(inner0 "[^()]*")
  set(inner1 "[^()]*(\\(${inner0}\\)[^()]*)*")
  set(inner2 "[^()]*(\\(${inner1}\\)[^()]*)*")
  string(REGEX MATCHALL "\\(${inner2}\\)" groups "${chain}")
  foreach(group IN LISTS groups)
    string(REGEX REPLACE "^\\((.*)\\)$" "\\1" arguments "${group}")
    while(arguments MATCHES "\\(")
      string(REGEX REPLACE "\\([^()]*\\)" "" arguments "${arguments}")
    endwhile()
    string(REPLACE "," ";" arguments "${arguments}")
    list(LENGTH arguments number_of_arguments)
    list(GET arguments 0 name)
    list(GET arguments -1 last)
    string(STRIP "${name}" name)
    string(STRIP "${last}" last)
    if(NOT name MATCHES "^S([0-9]+)$")
      continue()
    endif()
    set(name "${STRING_${CMAKE_MATCH_1}}")
    if(number_of_arguments LESS 2 OR NOT last MATCHES "^S[0-9]+([ \t\r\n]+S[0-9]+)*$")
      continue() # no help text: a positional argument
    endif()
    if(NOT name MATCHES "^([A-Za-z0-9][-A-Za-z0-9]*)(,([A-Za-z0-9]))?$")
      report("${CLI_SOURCE}: cannot read the option name \"${name}\"")
      continue()
    endif()
    list(APPEND CODE_OPTIONS "--${CMAKE_MATCH_1}")
    if(NOT "${CMAKE_MATCH_3}" STREQUAL "")
      list(APPEND CODE_OPTIONS "-${CMAKE_MATCH_3}")
    endif()
  endforeach()
endforeach()
if(chains AND NOT CODE_OPTIONS)
  report("${CLI_SOURCE}: found no option with a help text in its add_options() chains")
endif()

string(REGEX MATCH "\n[ \t]*<!--[ \t]*command-line options[ \t]*-->[ \t]*\n([ \t]*\\|[^\n]*\n)*" block "${manual}")
set(MANUAL_OPTIONS "")
if(NOT block)
  report("${MANUAL} has no table of command-line options (a Markdown table after "
         "`<!-- command-line options -->`)")
else()
  table_rows("${block}" rows)
  list(LENGTH rows number_of_rows)
  if(number_of_rows GREATER 0)
    list(REMOVE_AT rows 0) # the header
  endif()
  foreach(row IN LISTS rows)
    if(row MATCHES "^[ \t|:-]*$")
      continue()
    endif()
    row_cells("${row}" cells)
    list(GET cells 0 first)
    string(REGEX MATCHALL "`-[-A-Za-z0-9]+" options "${first}")
    if(NOT options)
      report("${MANUAL}: a row of the table of command-line options names no `-option`: ${row}")
    endif()
    list(TRANSFORM options REPLACE "^`" "")
    list(APPEND MANUAL_OPTIONS ${options})
  endforeach()
endif()
difference(missing "${CODE_OPTIONS}" "${MANUAL_OPTIONS}")
foreach(option IN LISTS missing)
  report("the command-line program (${CLI_SOURCE}) declares the option ${option}, which the "
         "manual's table of command-line options (${MANUAL}) does not list")
endforeach()
difference(extra "${MANUAL_OPTIONS}" "${CODE_OPTIONS}")
foreach(option IN LISTS extra)
  report("the manual's table of command-line options (${MANUAL}) lists ${option}, which the "
         "command-line program (${CLI_SOURCE}) does not declare")
endforeach()
list(LENGTH CODE_OPTIONS count)
join(names "${CODE_OPTIONS}")
string(APPEND SUMMARY "  the command-line program: ${count} option names (${names})\n")

# ------------------------------------------------------------------------------------------------
# 2. The manual's list of this package's parameters against the X-macro lists.
string(REGEX MATCH
       "\n[ \t]*<!--[ \t]*package parameters[ \t]*-->[ \t]*\n([^\n]*[^ \t\r\n][^\n]*\n)*"
       block "${manual}")
set(LISTED_PARAMETERS "")
if(NOT block)
  report("${MANUAL} has no list of this package's named parameters (the lines after "
         "`<!-- package parameters -->`, up to a blank line)")
else()
  string(REGEX REPLACE "^\n[^\n]*\n" "" block "${block}") # the marker line
  string(REGEX MATCHALL "`[A-Za-z_][A-Za-z0-9_]*`" names "${block}")
  foreach(name IN LISTS names)
    string(REGEX REPLACE "`" "" name "${name}")
    list(APPEND LISTED_PARAMETERS "${name}")
  endforeach()
  if(LISTED_PARAMETERS)
    list(REMOVE_DUPLICATES LISTED_PARAMETERS)
  endif()
  difference(missing "${PACKAGE_PARAMETERS}" "${LISTED_PARAMETERS}")
  foreach(parameter IN LISTS missing)
    report("the manual's list of this package's parameters (after `<!-- package parameters -->` in "
           "${MANUAL}) does not name `${parameter}`, which the X-macro lists of "
           "${NAMED_PARAMETERS_HEADER} declare")
  endforeach()
  difference(extra "${LISTED_PARAMETERS}" "${PACKAGE_PARAMETERS}")
  foreach(parameter IN LISTS extra)
    report("the manual's list of this package's parameters (after `<!-- package parameters -->` in "
           "${MANUAL}) names `${parameter}`, which is not in the X-macro lists of "
           "${NAMED_PARAMETERS_HEADER}")
  endforeach()
endif()
list(LENGTH PACKAGE_PARAMETERS count)
string(APPEND SUMMARY "  this package's parameters: ${count}, all in the manual's list\n")

# ------------------------------------------------------------------------------------------------
# 4. The public functions, named in package_info's descriptions.
read_source("${PACKAGE_INFO}/description.txt" description)
read_source("${PACKAGE_INFO}/long_description.txt" long_description)
set(descriptions "\n${description}\n${long_description}\n")
if(PUBLIC_FUNCTIONS)
  list(REMOVE_DUPLICATES PUBLIC_FUNCTIONS)
endif()
foreach(function IN LISTS PUBLIC_FUNCTIONS)
  if(NOT descriptions MATCHES "[^A-Za-z0-9_]${function}[^A-Za-z0-9_]")
    report("the public function ${function}() (${PUBLIC_HEADER_OF_${function}}) is named "
           "neither in ${PACKAGE_INFO}/description.txt nor in "
           "${PACKAGE_INFO}/long_description.txt")
  endif()
endforeach()
list(LENGTH PUBLIC_FUNCTIONS count)
join(names "${PUBLIC_FUNCTIONS}")
string(APPEND SUMMARY "  package_info's descriptions: ${count} public functions (${names})\n")

# ------------------------------------------------------------------------------------------------
# 5. The CGAL packages the headers include, against package_info's dependencies.
set(cgal_include_dirs "")
foreach(dir "${CGAL_INCLUDE_DIR}" "/usr/include" "/usr/local/include")
  if(dir AND EXISTS "${dir}/CGAL/version.h")
    list(APPEND cgal_include_dirs "${dir}")
  endif()
endforeach()
# Returns in `out` the package of the CGAL header `header` (such as CGAL/tags.h), or "".
function(package_of_cgal_header header out)
  foreach(dir IN LISTS cgal_include_dirs)
    if(EXISTS "${dir}/${header}")
      file(READ "${dir}/${header}" head LIMIT 4096)
      if(head MATCHES "\\$URL:[^\n$]*/blob/[^/\n]+/([A-Za-z0-9_]+)/include/CGAL/")
        set(${out} "${CMAKE_MATCH_1}" PARENT_SCOPE)
        return()
      endif()
    endif()
  endforeach()
  set(best "")
  set(best_length 0)
  foreach(entry IN LISTS CGAL_HEADER_PACKAGES)
    string(REGEX MATCH "^([^=]+)=(.+)$" _ "${entry}")
    set(prefix "${CMAKE_MATCH_1}")
    set(package "${CMAKE_MATCH_2}")
    string(LENGTH "${prefix}" length)
    string(SUBSTRING "${header}" 0 ${length} start)
    if(start STREQUAL prefix AND length GREATER best_length)
      set(best "${package}")
      set(best_length ${length})
    endif()
  endforeach()
  set(${out} "${best}" PARENT_SCOPE)
endfunction()

file(GLOB_RECURSE package_headers RELATIVE "${SOURCE_DIR}" "${SOURCE_DIR}/include/*.h")
list(SORT package_headers)
set(NEEDED_PACKAGES "")
set(CGAL_HEADERS "")
foreach(file IN LISTS package_headers)
  read_source("${file}" text)
  string(REGEX MATCHALL "\n[ \t]*#[ \t]*include[ \t]*<CGAL/[^>\n]+>" includes "\n${text}")
  foreach(include IN LISTS includes)
    string(REGEX REPLACE "^.*<(CGAL/[^>\n]+)>$" "\\1" header "${include}")
    if(EXISTS "${SOURCE_DIR}/include/${header}")
      continue() # one of this package's headers
    endif()
    if(DEFINED PACKAGE_OF_${header})
      set(package "${PACKAGE_OF_${header}}")
    else()
      package_of_cgal_header("${header}" package)
      set(PACKAGE_OF_${header} "${package}")
      list(APPEND CGAL_HEADERS "${header}")
    endif()
    if(package STREQUAL "")
      report("${file} includes <${header}>, whose CGAL package this script cannot tell (not "
             "found in an installed CGAL with a $URL line, nor in CGAL_HEADER_PACKAGES): add it "
             "to CGAL_HEADER_PACKAGES in ${SCRIPT_FILE}")
      continue()
    endif()
    if(NOT package IN_LIST NEEDED_PACKAGES)
      list(APPEND NEEDED_PACKAGES "${package}")
      set(NEEDED_BY_${package} "${file} includes <${header}>")
    endif()
  endforeach()
endforeach()
list(SORT NEEDED_PACKAGES)
read_source("${PACKAGE_INFO}/dependencies" dependencies_text)
string(REGEX REPLACE "\r" "" dependencies_text "${dependencies_text}")
string(REPLACE "\n" ";" dependency_lines "${dependencies_text}")
set(LISTED_PACKAGES "")
foreach(line IN LISTS dependency_lines)
  string(STRIP "${line}" line)
  if(NOT line STREQUAL "")
    list(APPEND LISTED_PACKAGES "${line}")
  endif()
endforeach()
difference(missing "${NEEDED_PACKAGES}" "${LISTED_PACKAGES}")
foreach(package IN LISTS missing)
  report("${PACKAGE_INFO}/dependencies does not list the CGAL package ${package} "
         "(${NEEDED_BY_${package}})")
endforeach()
difference(extra "${LISTED_PACKAGES}" "${NEEDED_PACKAGES}")
foreach(package IN LISTS extra)
  report("${PACKAGE_INFO}/dependencies lists the CGAL package ${package}, whose headers no "
         "header of include/ includes directly")
endforeach()
list(LENGTH NEEDED_PACKAGES count)
list(LENGTH CGAL_HEADERS headers_count)
join(names "${NEEDED_PACKAGES}")
string(APPEND SUMMARY "  package_info's dependencies: ${count} CGAL packages, of the "
                      "${headers_count} CGAL headers included (${names})\n")

if(ERRORS)
  message(FATAL_ERROR "The documentation and the code differ:\n${ERRORS}"
                      "(checked by ${CMAKE_CURRENT_LIST_FILE})")
endif()
message(STATUS "The documentation and package_info agree with the code:\n${SUMMARY}")
