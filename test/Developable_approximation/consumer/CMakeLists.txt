# A project of a user's that uses the package, as the package's README says to: through
# find_package() of an installed package, or through add_subdirectory() of its source tree
# (-DDEVELOPABLE_APPROXIMATION_SOURCE_DIR=...), header-only and linked to the compiled library.
# The package's test suite builds and runs it both ways (build_and_run_consumer.cmake).
cmake_minimum_required(VERSION 3.16...3.29)
project(Developable_approximation_consumer CXX)

if(DEVELOPABLE_APPROXIMATION_SOURCE_DIR)
  add_subdirectory("${DEVELOPABLE_APPROXIMATION_SOURCE_DIR}" developable_approximation)
else()
  find_package(Developable_approximation 1.0 REQUIRED)
  message(STATUS "Found Developable_approximation ${Developable_approximation_VERSION} in ${Developable_approximation_DIR}")
endif()

add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE CGAL::Developable_approximation)
# The same program linked to the compiled library, which the package provides both ways.
add_executable(consumer_with_library consumer.cpp)
target_link_libraries(consumer_with_library PRIVATE CGAL::Developable_approximation_library)
