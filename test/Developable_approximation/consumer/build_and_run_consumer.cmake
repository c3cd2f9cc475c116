# Builds the consumer project against the package one way (WAY = install or subdirectory) in
# WORK_DIR, runs its program, and checks what the package brought into the consumer's build:
# - install: `cmake --install` of the package's build into WORK_DIR/prefix, the consumer
#   configured with that prefix only, and the package found there;
# - subdirectory: add_subdirectory() of the source tree builds only the library target, not the
#   package's tests, examples or benchmarks, and unpacks no demo data;
# - examples: the package's example folder configured on its own against the installed package
#   (as a user who copies it out would), one example built and run on a demo mesh (DEMO_MESH).
file(REMOVE_RECURSE "${WORK_DIR}")
set(build "${WORK_DIR}/build")
set(configure_arguments -S "${CONSUMER_SOURCE_DIR}" -B "${build}" -G "${CMAKE_GENERATOR}"
    -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER} -DCMAKE_BUILD_TYPE=Release -DCGAL_DIR=${CGAL_DIR})

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE output ERROR_VARIABLE errors)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "failed (${status}): ${ARGN}\n${output}\n${errors}")
  endif()
  set(output "${output}" PARENT_SCOPE)
endfunction()

function(install_package prefix)
  run(${CMAKE_COMMAND} --install "${PACKAGE_BINARY_DIR}" --prefix "${prefix}")
endfunction()

if(WAY STREQUAL "examples")
  set(prefix "${WORK_DIR}/prefix")
  install_package("${prefix}")
  run(${CMAKE_COMMAND} -S "${PACKAGE_SOURCE_DIR}/examples/Developable_approximation" -B "${build}"
      -G "${CMAKE_GENERATOR}" -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER} -DCMAKE_BUILD_TYPE=Release
      -DCGAL_DIR=${CGAL_DIR} -DCMAKE_PREFIX_PATH=${prefix})
  if(NOT output MATCHES "Using the installed Developable_approximation in ${prefix}/")
    message(FATAL_ERROR "the examples did not use the package installed in ${prefix}:\n${output}")
  endif()
  run(${CMAKE_COMMAND} --build "${build}" --target developable_approximation_example)
  execute_process(COMMAND "${build}/developable_approximation_example" "${DEMO_MESH}"
                  WORKING_DIRECTORY "${build}" RESULT_VARIABLE status OUTPUT_VARIABLE output ERROR_VARIABLE errors)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "the example failed (${status}):\n${output}\n${errors}")
  endif()
  message(STATUS "examples: ${output}")
  return()
endif()

if(WAY STREQUAL "install")
  set(prefix "${WORK_DIR}/prefix")
  install_package("${prefix}")
  foreach(installed include/CGAL/Polygon_mesh_processing/developable_approximation.h
                    include/CGAL/Polygon_mesh_processing/angle_defects.h
                    lib/libCGAL_Developable_approximation_library.a)
    if(NOT EXISTS "${prefix}/${installed}")
      message(FATAL_ERROR "cmake --install did not install ${installed}")
    endif()
  endforeach()
  run(${CMAKE_COMMAND} ${configure_arguments} -DCMAKE_PREFIX_PATH=${prefix})
  if(NOT output MATCHES "Found Developable_approximation 1[.][0-9.]* in ${prefix}/")
    message(FATAL_ERROR "the package was not found in ${prefix}:\n${output}")
  endif()
elseif(WAY STREQUAL "subdirectory")
  run(${CMAKE_COMMAND} ${configure_arguments} -DDEVELOPABLE_APPROXIMATION_SOURCE_DIR=${PACKAGE_SOURCE_DIR})
  run(${CMAKE_COMMAND} --build "${build}" --target help)
  foreach(target test_hostile_input developable_approximation_example developable_approximation_speed)
    if(output MATCHES "${target}")
      message(FATAL_ERROR "add_subdirectory() of the package defined its target ${target}")
    endif()
  endforeach()
  file(GLOB_RECURSE unpacked "${build}/*.off")
  if(unpacked)
    message(FATAL_ERROR "add_subdirectory() of the package unpacked demo data: ${unpacked}")
  endif()
else()
  message(FATAL_ERROR "WAY must be install, subdirectory or examples")
endif()

run(${CMAKE_COMMAND} --build "${build}")
run("${build}/consumer")
message(STATUS "${WAY}: ${output}")
set(header_only "${output}")
run("${build}/consumer_with_library")
message(STATUS "${WAY}, linked to the compiled library: ${output}")
if(NOT output STREQUAL header_only)
  message(FATAL_ERROR "linked to the compiled library, the program printed\n${output}\nand header-only\n${header_only}")
endif()
