# Developable_approximation: a header-only CGAL Polygon Mesh Processing package.
# Builds the examples (with the command-line program), the tests and the benchmarks.
cmake_minimum_required(VERSION 3.16)
project(Developable_approximation LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

# AddressSanitizer and UndefinedBehaviorSanitizer for everything built here (`.ci/run` runs the
# tests so too); any report makes the program fail.
option(DEVELOPABLE_SANITIZE "Build with -fsanitize=address,undefined" OFF)
if(DEVELOPABLE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
endif()

find_package(CGAL REQUIRED)
find_package(Eigen3 3.3 QUIET)
include(CGAL_Eigen3_support)
find_package(TBB QUIET)
include(CGAL_TBB_support)
if(NOT TARGET CGAL::Eigen3_support)
  message(FATAL_ERROR "Developable_approximation needs Eigen 3.3 or later (Debian: libeigen3-dev).")
endif()
message(STATUS "CGAL ${CGAL_VERSION} from ${CGAL_DIR}")

# The package itself: headers only, with what they need.
add_library(CGAL_Developable_approximation INTERFACE)
target_include_directories(CGAL_Developable_approximation INTERFACE ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(CGAL_Developable_approximation INTERFACE CGAL::CGAL CGAL::Eigen3_support)
if(TARGET CGAL::TBB_support)
  target_link_libraries(CGAL_Developable_approximation INTERFACE CGAL::TBB_support)
else()
  message(STATUS "TBB not found: the local step runs sequentially.")
endif()

# CGAL's demo meshes (Debian package libcgal-demo), unpacked once into the build tree, serve as
# the command-line program's default input and as test data.
set(DEVELOPABLE_CGAL_DATA_ARCHIVE "/usr/share/doc/libcgal-dev/data.tar.gz" CACHE FILEPATH
    "CGAL's demo data archive (Debian package libcgal-demo)")
set(DEVELOPABLE_CGAL_DATA_DIR "${PROJECT_BINARY_DIR}/cgal_data")
if(EXISTS "${DEVELOPABLE_CGAL_DATA_ARCHIVE}" AND NOT EXISTS "${DEVELOPABLE_CGAL_DATA_DIR}/data/meshes")
  file(ARCHIVE_EXTRACT INPUT "${DEVELOPABLE_CGAL_DATA_ARCHIVE}" DESTINATION "${DEVELOPABLE_CGAL_DATA_DIR}"
       PATTERNS "data/meshes/*.off")
endif()
set(DEVELOPABLE_DEFAULT_MESH "${DEVELOPABLE_CGAL_DATA_DIR}/data/meshes/fandisk.off")

enable_testing()
add_subdirectory(examples/Developable_approximation)
add_subdirectory(test/Developable_approximation)
option(DEVELOPABLE_BUILD_BENCHMARKS "Build the benchmark programs" ON)
if(DEVELOPABLE_BUILD_BENCHMARKS)
  add_subdirectory(benchmark/Developable_approximation)
endif()
