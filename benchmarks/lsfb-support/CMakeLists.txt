# The support-budget driver (support.cc), built against a Release build of Eunoe:
#   cmake -S benchmarks/lsfb-support -B build-support -DEUNOE_BUILD=$PWD/build
#   cmake --build build-support
cmake_minimum_required(VERSION 3.13)
find_package(deal.II 9.4 REQUIRED HINTS ${DEAL_II_DIR} $ENV{DEAL_II_DIR})
deal_ii_initialize_cached_variables()
project(eunoe_support CXX)
set(CMAKE_CXX_STANDARD 17)
add_executable(support support.cc)
target_include_directories(support PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../../include)
foreach(_a coupling fluid dem closures core)
  target_link_libraries(support ${EUNOE_BUILD}/libeunoe_${_a}.so)
endforeach()
set_target_properties(support PROPERTIES BUILD_RPATH ${EUNOE_BUILD})
deal_ii_setup_target(support)
