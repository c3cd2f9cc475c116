# Checks that the defaults PROGRAM shows in --help are those of developable_approximation(): the
# program passes no parameter of the method when none is given (the library's defaults apply) and
# all of them when one is, so a run without options and a run given every default of --help must
# write the same file, byte for byte. Done on the default mesh (no INPUT, no OUTPUT: this checks
# the default output name too) and on MESH, which runs more iterations, to smaller cone angles.
# Each run also checks where its lines go: the results (the summary, then the files written) on
# stdout, and on stderr (the runs are --quiet) only the program's messages, no result.
# WORK: a scratch folder.
cmake_minimum_required(VERSION 3.16)
execute_process(COMMAND "${PROGRAM}" --help RESULT_VARIABLE status OUTPUT_VARIABLE help)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "--help failed with exit code ${status}")
endif()
# Boost.Program_options shows them as "--name arg (=value)" or "-x [ --name ] arg (=value)"; the
# bracket goes first, as an unbalanced one in a CMake list stops it from splitting.
string(REPLACE " ] arg" " arg" help_without_brackets "${help}")
string(REGEX MATCHALL "--[a-z-]+ arg \\(=[^)]*\\)" shown "${help_without_brackets}")
set(defaults "")
foreach(option ${shown})
  string(REGEX REPLACE "^(--[a-z-]+).*\\(=([^)]*)\\)$" "\\1;\\2" name_and_value "${option}")
  list(APPEND defaults ${name_and_value})
endforeach()
foreach(name --iterations --min-angle --start-angle --decay --radius --sigma --lambda-pos --lambda-fair --threshold
             --lambda-input)
  if(NOT name IN_LIST defaults)
    message(FATAL_ERROR "--help shows no default for ${name}; help:\n${help}")
  endif()
endforeach()
message(STATUS "the defaults of --help: ${defaults}")

# Runs PROGRAM in WORK/<folder> with the arguments after `folder`.
function(run folder)
  file(REMOVE_RECURSE "${WORK}/${folder}")
  file(MAKE_DIRECTORY "${WORK}/${folder}")
  execute_process(COMMAND "${PROGRAM}" --quiet ${ARGN} WORKING_DIRECTORY "${WORK}/${folder}"
                  RESULT_VARIABLE status ERROR_VARIABLE errors OUTPUT_VARIABLE printed)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${PROGRAM} --quiet ${ARGN} failed with exit code ${status}:\n${errors}")
  endif()
  if(NOT printed MATCHES "^Done: [0-9]+ iterations in [^\n]*\n(  [^\n]*\n)+(Pieces: [^\n]*\nFolds: [^\n]*\n)?(Pattern: [^\n]*\n)?(Picture: [^\n]*\n)?(Wrote [^\n]*\n)+$")
    message(FATAL_ERROR "${PROGRAM} --quiet ${ARGN}: stdout is not the summary:\n${printed}")
  endif()
  string(REGEX REPLACE "(No input given: |Read )[^\n]*\n" "" others "${errors}")
  if(NOT others STREQUAL "")
    message(FATAL_ERROR "${PROGRAM} --quiet ${ARGN}: stderr has more than the program's messages:\n${others}")
  endif()
endfunction()

function(check_same_files first second)
  execute_process(COMMAND "${CMAKE_COMMAND}" -E compare_files "${first}" "${second}" RESULT_VARIABLE different)
  if(different)
    message(FATAL_ERROR "the defaults of --help are not those of the library: ${first} and ${second} differ")
  endif()
endfunction()

run(library)
run(help ${defaults})
check_same_files("${WORK}/library/elephant_developable.off" "${WORK}/help/elephant_developable.off")
run(library "${MESH}" out.off)
run(help ${defaults} "${MESH}" out.off)
check_same_files("${WORK}/library/out.off" "${WORK}/help/out.off")
