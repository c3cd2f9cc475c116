# Runs PROGRAM with ARGS (separated by commas) and checks that it fails within TIMEOUT seconds
# (default 10: the checks come before the computation, and the tests give a bad output with a huge
# iteration count), with the exit code EXIT_CODE (if given), nothing on stdout (the results go there
# only when a run succeeds) and one error line on stderr, which matches the regular expression
# MESSAGE (if given), and leaves no file at OUTPUT (if given: one path, or several separated by
# commas), not even a partial one.
if(NOT TIMEOUT)
  set(TIMEOUT 10)
endif()
string(REPLACE "," ";" OUTPUT "${OUTPUT}")
foreach(output IN LISTS OUTPUT)
  file(REMOVE "${output}")
endforeach()
string(REPLACE "," ";" ARGS "${ARGS}")
execute_process(COMMAND "${PROGRAM}" ${ARGS} RESULT_VARIABLE status ERROR_VARIABLE errors OUTPUT_VARIABLE printed
                TIMEOUT ${TIMEOUT})
if(NOT status MATCHES "^[0-9]+$")
  message(FATAL_ERROR "expected a failure within ${TIMEOUT} s, got: ${status}; stderr:\n${errors}")
endif()
if(status EQUAL 0)
  message(FATAL_ERROR "expected a failure, got exit code 0; stderr:\n${errors}")
endif()
if(DEFINED EXIT_CODE AND NOT status EQUAL EXIT_CODE)
  message(FATAL_ERROR "expected exit code ${EXIT_CODE}, got ${status}; stderr:\n${errors}")
endif()
if(NOT printed STREQUAL "")
  message(FATAL_ERROR "a failed run printed on stdout:\n${printed}")
endif()
string(REPLACE ";" "," text "${errors}") # a ; in a message would split the list of matches
string(REGEX MATCHALL "developable_approximation: [^\n]*" lines "${text}")
list(LENGTH lines count)
if(NOT count EQUAL 1)
  message(FATAL_ERROR "expected one error line, got ${count}; stderr:\n${errors}")
endif()
# The error line starts a line of its own (nothing printed before it on that line) and ends stderr;
# the lines before it are the program's own progress lines and messages (so none printed by CGAL
# escaped the capture).
if(NOT text MATCHES "(^|\n)developable_approximation: [^\n]*\n$")
  message(FATAL_ERROR "the error line is not a whole line at the end of stderr; stderr:\n${errors}")
endif()
string(REGEX REPLACE "(No input given: |Read |Repaired )[^\n]*\n" "" others "${text}")
string(REGEX REPLACE "developable_approximation: [^\n]*\n$" "" others "${others}")
if(NOT others STREQUAL "")
  message(FATAL_ERROR "stderr has lines that are neither the error line nor the program's own:\n${others}")
endif()
if(DEFINED MESSAGE AND NOT lines MATCHES "${MESSAGE}")
  message(FATAL_ERROR "the error line does not match '${MESSAGE}': ${lines}")
endif()
# The program's temporary files are named .<stem>.partial-*<extension> beside their output; other
# files of the folder may belong to tests running at the same time.
foreach(output IN LISTS OUTPUT)
  get_filename_component(folder "${output}" DIRECTORY)
  get_filename_component(stem "${output}" NAME_WLE)
  file(GLOB leftovers "${output}" "${folder}/.${stem}.partial*")
  if(leftovers)
    message(FATAL_ERROR "a failed run left ${leftovers}")
  endif()
endforeach()
message(STATUS "exit code ${status}: ${lines}")
