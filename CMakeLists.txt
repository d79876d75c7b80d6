# Eunoe: unresolved CFD-DEM for liquid-solid fluidized beds, on deal.II.
cmake_minimum_required(VERSION 3.13.4)

find_package(deal.II 9.4.0 REQUIRED HINTS ${DEAL_II_DIR} $ENV{DEAL_II_DIR})
if(NOT CMAKE_BUILD_TYPE)
  # Anything timed must be a Release build (doc/ARCHITECTURE.md, benchmarks/README.md).
  set(CMAKE_BUILD_TYPE "Release" CACHE STRING "Debug or Release" FORCE)
endif()
deal_ii_initialize_cached_variables()
project(eunoe CXX)

foreach(_feature MPI P4EST TRILINOS)
  if(NOT DEAL_II_WITH_${_feature})
    message(FATAL_ERROR "Eunoe needs deal.II built with ${_feature}")
  endif()
endforeach()

enable_testing()

# The DEM's contact loop and the assembly loops are where the time goes: optimise them
# fully for the machine that runs them (set OFF to build binaries for other CPUs).
option(EUNOE_NATIVE "Compile with -O3 -march=native" ON)
set(EUNOE_OPT_FLAGS -O3 -fno-math-errno)
if(EUNOE_NATIVE)
  list(APPEND EUNOE_OPT_FLAGS -march=native)
endif()

# The library, one shared library per area so that a program or test links (and a
# developer builds) only what it needs: eunoe_core, eunoe_closures, eunoe_dem,
# eunoe_fluid, eunoe_coupling; `eunoe` links them all. Sources: every .cc under
# src/<area>/ (one concept per file), picked up by CONFIGURE_DEPENDS globbing.
set(EUNOE_AREAS core closures dem fluid coupling)
set(EUNOE_DEPS_core "")
set(EUNOE_DEPS_closures eunoe_core)
set(EUNOE_DEPS_dem eunoe_core)
set(EUNOE_DEPS_fluid eunoe_core)
set(EUNOE_DEPS_coupling eunoe_core eunoe_closures eunoe_dem eunoe_fluid)
add_library(eunoe INTERFACE)
foreach(_area ${EUNOE_AREAS})
  file(GLOB_RECURSE _src CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/${_area}/*.cc)
  if(_src)
    add_library(eunoe_${_area} SHARED ${_src})
    target_include_directories(eunoe_${_area} PUBLIC ${CMAKE_SOURCE_DIR}/include)
    target_compile_features(eunoe_${_area} PUBLIC cxx_std_17)
    foreach(_dep ${EUNOE_DEPS_${_area}})
      if(TARGET ${_dep})
        target_link_libraries(eunoe_${_area} ${_dep})
      endif()
    endforeach()
    deal_ii_setup_target(eunoe_${_area})
    target_compile_options(eunoe_${_area} PRIVATE ${EUNOE_OPT_FLAGS})
    target_link_libraries(eunoe INTERFACE eunoe_${_area})
    install(TARGETS eunoe_${_area} LIBRARY DESTINATION lib)
  endif()
endforeach()

# Applications: applications/<name>/main.cc, each a thin executable linking libeunoe.
file(GLOB EUNOE_APP_DIRS LIST_DIRECTORIES true ${CMAKE_SOURCE_DIR}/applications/*)
foreach(_dir ${EUNOE_APP_DIRS})
  if(EXISTS ${_dir}/main.cc)
    get_filename_component(_app ${_dir} NAME)
    add_executable(${_app} ${_dir}/main.cc)
    # applications/<app>/libraries lists the areas it needs (default: all of them).
    set(_libs eunoe)
    if(EXISTS ${_dir}/libraries)
      file(STRINGS ${_dir}/libraries _areas)
      set(_libs "")
      foreach(_a ${_areas})
        list(APPEND _libs eunoe_${_a})
      endforeach()
    endif()
    target_link_libraries(${_app} ${_libs})
    target_compile_options(${_app} PRIVATE ${EUNOE_OPT_FLAGS})
    deal_ii_setup_target(${_app})
    set_target_properties(${_app} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
    install(TARGETS ${_app} RUNTIME DESTINATION bin)
  endif()
endforeach()

# Tests: each tests/<area>/CMakeLists.txt registers its own ctest cases. They read only
# the repository (reference cases in examples/ and tests/*/reference/); only benchmarks/
# read the peer-code inputs of a shared/ folder beside the checkout.
include(${CMAKE_SOURCE_DIR}/cmake/EunoeTesting.cmake)
file(GLOB EUNOE_TEST_DIRS LIST_DIRECTORIES true ${CMAKE_SOURCE_DIR}/tests/*)
foreach(_dir ${EUNOE_TEST_DIRS})
  if(EXISTS ${_dir}/CMakeLists.txt)
    add_subdirectory(${_dir})
  endif()
endforeach()
