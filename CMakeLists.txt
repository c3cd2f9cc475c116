# Developable_approximation: a header-only CGAL Polygon Mesh Processing package.
#
# As the top-level project, this builds the examples (with the command-line program), the tests
# and the benchmarks. Included by another project with add_subdirectory(), it defines only the
# library target CGAL::Developable_approximation (the options below are then off by default).
# `cmake --install` installs the headers and a package configuration, so that another project
# finds it with find_package(Developable_approximation) and links CGAL::Developable_approximation.
cmake_minimum_required(VERSION 3.16...3.29)
project(Developable_approximation VERSION 1.0.0 LANGUAGES CXX)

if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(DEVELOPABLE_APPROXIMATION_TOP_LEVEL ON)
else()
  set(DEVELOPABLE_APPROXIMATION_TOP_LEVEL OFF)
endif()
option(DEVELOPABLE_APPROXIMATION_BUILD_EXAMPLES "Build the examples and the command-line program" ${DEVELOPABLE_APPROXIMATION_TOP_LEVEL})
option(DEVELOPABLE_APPROXIMATION_BUILD_TESTS "Build the tests (ctest)" ${DEVELOPABLE_APPROXIMATION_TOP_LEVEL})
option(DEVELOPABLE_APPROXIMATION_BUILD_BENCHMARKS "Build the benchmark programs" ${DEVELOPABLE_APPROXIMATION_TOP_LEVEL})
option(DEVELOPABLE_APPROXIMATION_SANITIZE "Build the examples, tests and benchmarks with -fsanitize=address,undefined" OFF)
option(DEVELOPABLE_APPROXIMATION_TEST_CONSUMER "Test that a project builds against the installed package and through add_subdirectory()" ON)
option(DEVELOPABLE_APPROXIMATION_BUILD_LIBRARY "Build the compiled library CGAL::Developable_approximation_library of the steps that do not depend on the user's types" ON)
option(DEVELOPABLE_APPROXIMATION_WARNINGS_AS_ERRORS "With GCC or Clang, build the examples, tests and benchmarks with -Wall -Wextra -Wshadow -Werror" ${DEVELOPABLE_APPROXIMATION_TOP_LEVEL})

if(DEVELOPABLE_APPROXIMATION_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# The benchmark compile_cost.py reads the compile commands of a user's program from the build.
if(DEVELOPABLE_APPROXIMATION_TOP_LEVEL)
  set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
endif()

# CGAL's demo meshes (Debian package libcgal-demo) are the examples' default inputs and the tests'
# data. Unpacked once into the build tree; CGAL's configuration then makes CGAL::data_file_path()
# find them (through CGAL_DATA_DIR), unless the user points CGAL_DATA_DIR elsewhere.
if(DEVELOPABLE_APPROXIMATION_BUILD_EXAMPLES OR DEVELOPABLE_APPROXIMATION_BUILD_TESTS OR DEVELOPABLE_APPROXIMATION_BUILD_BENCHMARKS)
  if(NOT CGAL_DATA_DIR AND NOT DEFINED ENV{CGAL_DATA_DIR})
    set(DEVELOPABLE_APPROXIMATION_CGAL_DATA_ARCHIVE "/usr/share/doc/libcgal-dev/data.tar.gz" CACHE FILEPATH
        "CGAL's demo data archive (Debian package libcgal-demo)")
    set(unpacked "${PROJECT_BINARY_DIR}/cgal_data")
    if(NOT EXISTS "${unpacked}/data/meshes")
      if(NOT EXISTS "${DEVELOPABLE_APPROXIMATION_CGAL_DATA_ARCHIVE}")
        message(FATAL_ERROR "The examples and tests need CGAL's demo data: install the Debian package "
                            "libcgal-demo, or set CGAL_DATA_DIR to a folder that holds meshes/fandisk.off.")
      endif()
      file(ARCHIVE_EXTRACT INPUT "${DEVELOPABLE_APPROXIMATION_CGAL_DATA_ARCHIVE}" DESTINATION "${unpacked}"
           PATTERNS "data/meshes/*.off")
    endif()
    set(CGAL_DATA_DIR "${unpacked}/data" CACHE PATH "CGAL's data folder, the default of CGAL::data_file_path()")
  endif()
endif()

find_package(CGAL REQUIRED)
find_package(Eigen3 3.3 QUIET)
include(CGAL_Eigen3_support)
if(NOT TARGET CGAL::Eigen3_support)
  message(FATAL_ERROR "Developable_approximation needs Eigen 3.3 or later (Debian: libeigen3-dev).")
endif()
find_package(TBB QUIET)
include(CGAL_TBB_support)
message(STATUS "Developable_approximation: CGAL ${CGAL_VERSION} from ${CGAL_DIR}")

# The package: headers only, with what they need.
add_library(CGAL_Developable_approximation INTERFACE)
add_library(CGAL::Developable_approximation ALIAS CGAL_Developable_approximation)
target_include_directories(CGAL_Developable_approximation INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
target_compile_features(CGAL_Developable_approximation INTERFACE cxx_std_17)
target_link_libraries(CGAL_Developable_approximation INTERFACE CGAL::CGAL CGAL::Eigen3_support)
if(TARGET CGAL::TBB_support)
  target_link_libraries(CGAL_Developable_approximation INTERFACE CGAL::TBB_support)
else()
  message(STATUS "Developable_approximation: TBB not found, the function runs sequentially.")
endif()

# METIS (Debian: libmetis-dev), through CGAL's METIS support, gives the default solver its
# nested-dissection ordering (a 2x faster factorisation on large meshes).
find_package(METIS QUIET)
include(CGAL_METIS_support)
if(TARGET CGAL::METIS_support)
  target_link_libraries(CGAL_Developable_approximation INTERFACE CGAL::METIS_support)
else()
  message(STATUS "Developable_approximation: METIS not found, the default solver orders by minimum degree.")
endif()

# DXF cut patterns (write_cut_pattern()) use dxflib (Debian: libdxflib-dev), found through
# pkg-config; without it, write_cut_pattern() writes SVG only.
find_package(PkgConfig QUIET)
if(PKG_CONFIG_FOUND)
  pkg_check_modules(DXFLIB QUIET IMPORTED_TARGET GLOBAL dxflib)
endif()
if(TARGET PkgConfig::DXFLIB)
  target_link_libraries(CGAL_Developable_approximation INTERFACE PkgConfig::DXFLIB)
  target_compile_definitions(CGAL_Developable_approximation INTERFACE CGAL_DEVELOPABLE_APPROXIMATION_WITH_DXFLIB)
  set(DEVELOPABLE_APPROXIMATION_WITH_DXFLIB ON)
else()
  message(STATUS "Developable_approximation: dxflib not found, cut patterns are written as SVG only.")
  set(DEVELOPABLE_APPROXIMATION_WITH_DXFLIB OFF)
endif()

# PDF cut patterns (print-ready, on a page per sheet or on A4 or Letter tiles) use cairo's PDF
# surface, and PNG pictures its image surface (Debian: libcairo2-dev), found through pkg-config;
# without it, write_cut_pattern() refuses .pdf files and write_developability_picture() .png files
# with FORMAT_UNAVAILABLE.
if(PKG_CONFIG_FOUND)
  pkg_check_modules(CAIRO QUIET IMPORTED_TARGET GLOBAL cairo-pdf)
endif()
if(TARGET PkgConfig::CAIRO)
  target_link_libraries(CGAL_Developable_approximation INTERFACE PkgConfig::CAIRO)
  target_compile_definitions(CGAL_Developable_approximation INTERFACE CGAL_DEVELOPABLE_APPROXIMATION_WITH_CAIRO)
  set(DEVELOPABLE_APPROXIMATION_WITH_CAIRO ON)
else()
  message(STATUS "Developable_approximation: cairo not found, cut patterns are not written as PDF, nor pictures as PNG.")
  set(DEVELOPABLE_APPROXIMATION_WITH_CAIRO OFF)
endif()

# The compiled library: the steps that do not depend on the user's mesh type or named parameters
# (the flow with the default solver, the orders of the indexed mesh, the segmentation and layouts of
# the pieces, the cut pattern from its flat pieces to the file), compiled once, so that a program
# that links it compiles in a fraction of the time and memory of the header-only use (see the
# manual). A program links CGAL::Developable_approximation_library instead of
# CGAL::Developable_approximation; its translation units then get
# CGAL_DEVELOPABLE_APPROXIMATION_USE_LIBRARY, and only declare those steps.
if(DEVELOPABLE_APPROXIMATION_BUILD_LIBRARY)
  add_library(CGAL_Developable_approximation_library STATIC
    src/Developable_approximation/approximation_steps.cpp
    src/Developable_approximation/patches_steps.cpp
    src/Developable_approximation/cut_pattern_steps.cpp
    src/Developable_approximation/measures_steps.cpp)
  add_library(CGAL::Developable_approximation_library ALIAS CGAL_Developable_approximation_library)
  target_link_libraries(CGAL_Developable_approximation_library PUBLIC CGAL_Developable_approximation)
  # (Its sources define CGAL_DEVELOPABLE_APPROXIMATION_BUILDING_LIBRARY themselves.)
  target_compile_definitions(CGAL_Developable_approximation_library INTERFACE CGAL_DEVELOPABLE_APPROXIMATION_USE_LIBRARY)
  set_target_properties(CGAL_Developable_approximation_library PROPERTIES POSITION_INDEPENDENT_CODE ON)
  # Built as the package's own programs are (see below): instrumented with the sanitizers, and
  # without warning.
  if(DEVELOPABLE_APPROXIMATION_SANITIZE)
    target_compile_options(CGAL_Developable_approximation_library PRIVATE
                           -fsanitize=address,undefined -fno-sanitize=vptr -fno-sanitize-recover=all -fno-omit-frame-pointer)
  endif()
  if(DEVELOPABLE_APPROXIMATION_WARNINGS_AS_ERRORS AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(CGAL_Developable_approximation_library PRIVATE -Wall -Wextra -Wshadow -Werror)
  endif()
endif()

# Installation: the headers, the compiled library and a package configuration that makes
# CGAL::Developable_approximation (and CGAL::Developable_approximation_library) from the CGAL,
# Eigen and TBB found where the package is used.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(DEVELOPABLE_APPROXIMATION_CONFIG_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/Developable_approximation")
install(DIRECTORY include/CGAL DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")
if(DEVELOPABLE_APPROXIMATION_BUILD_LIBRARY)
  install(TARGETS CGAL_Developable_approximation_library ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}")
  set(DEVELOPABLE_APPROXIMATION_LIBRARY_FILE
      "${CMAKE_STATIC_LIBRARY_PREFIX}CGAL_Developable_approximation_library${CMAKE_STATIC_LIBRARY_SUFFIX}")
endif()
configure_package_config_file(cmake/Developable_approximationConfig.cmake.in
  "${PROJECT_BINARY_DIR}/Developable_approximationConfig.cmake"
  INSTALL_DESTINATION "${DEVELOPABLE_APPROXIMATION_CONFIG_DIR}"
  PATH_VARS CMAKE_INSTALL_INCLUDEDIR CMAKE_INSTALL_LIBDIR)
write_basic_package_version_file("${PROJECT_BINARY_DIR}/Developable_approximationConfigVersion.cmake"
  COMPATIBILITY SameMajorVersion ARCH_INDEPENDENT)
install(FILES "${PROJECT_BINARY_DIR}/Developable_approximationConfig.cmake"
              "${PROJECT_BINARY_DIR}/Developable_approximationConfigVersion.cmake"
        DESTINATION "${DEVELOPABLE_APPROXIMATION_CONFIG_DIR}")

# The Python module `developable` (python/): on by default at top level when pybind11 and the
# Python headers are found (Debian: pybind11-dev, python3-dev); not with the sanitizers (the
# interpreter that loads it is not instrumented).
if(DEVELOPABLE_APPROXIMATION_TOP_LEVEL AND NOT DEVELOPABLE_APPROXIMATION_SANITIZE)
  set(python_default ON)
else()
  set(python_default OFF)
endif()
option(DEVELOPABLE_APPROXIMATION_BUILD_PYTHON "Build the Python module developable (pybind11)" ${python_default})
set(DEVELOPABLE_APPROXIMATION_WITH_PYTHON OFF)
if(DEVELOPABLE_APPROXIMATION_BUILD_PYTHON)
  find_package(Python 3 COMPONENTS Interpreter Development.Module QUIET)
  if(Python_FOUND)
    set(PYBIND11_FINDPYTHON ON)
    find_package(pybind11 CONFIG QUIET)
  endif()
  if(Python_FOUND AND pybind11_FOUND)
    add_subdirectory(python)
    set(DEVELOPABLE_APPROXIMATION_WITH_PYTHON ON)
    message(STATUS "Developable_approximation: Python module for Python ${Python_VERSION} (pybind11 ${pybind11_VERSION})")
  else()
    message(STATUS "Developable_approximation: pybind11 or the Python headers not found (Debian: pybind11-dev, "
                   "python3-dev), the Python module is not built.")
  endif()
endif()

if(NOT (DEVELOPABLE_APPROXIMATION_BUILD_EXAMPLES OR DEVELOPABLE_APPROXIMATION_BUILD_TESTS OR
        DEVELOPABLE_APPROXIMATION_BUILD_BENCHMARKS))
  return()
endif()

# What is built below (not the users' code): sanitizers on request, and no warning from the
# package's headers with GCC's or Clang's usual warnings.
if(DEVELOPABLE_APPROXIMATION_SANITIZE)
  # -fno-sanitize=vptr: CGAL's Arrangement_2 (under minkowski_sum_2() and the Boolean operations)
  # iterates its faces through a base-class pointer downcast to the derived face, which UBSan's vptr
  # check reports in CGAL's own header (Arrangement_2_iterators.h); every other check stays on.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=vptr -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
endif()
if(DEVELOPABLE_APPROXIMATION_WARNINGS_AS_ERRORS AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  add_compile_options(-Wall -Wextra -Wshadow -Werror)
endif()

if(DEVELOPABLE_APPROXIMATION_BUILD_TESTS)
  enable_testing()
endif()
if(DEVELOPABLE_APPROXIMATION_BUILD_EXAMPLES)
  add_subdirectory(examples/Developable_approximation)
endif()
if(DEVELOPABLE_APPROXIMATION_BUILD_TESTS)
  add_subdirectory(test/Developable_approximation)
  if(DEVELOPABLE_APPROXIMATION_WITH_PYTHON)
    add_subdirectory(test/python)
  endif()
endif()
if(DEVELOPABLE_APPROXIMATION_BUILD_BENCHMARKS)
  add_subdirectory(benchmark/Developable_approximation)
endif()

# A target that builds a chosen list of targets in parallel: `cmake --build --target A B` with the
# Makefile generator builds A, then B, each of them one source file on one core.
set(DEVELOPABLE_APPROXIMATION_TARGET_GROUP "" CACHE STRING
    "Targets that the target developable_approximation_target_group builds, in parallel")
if(DEVELOPABLE_APPROXIMATION_TARGET_GROUP)
  add_custom_target(developable_approximation_target_group)
  add_dependencies(developable_approximation_target_group ${DEVELOPABLE_APPROXIMATION_TARGET_GROUP})
endif()
