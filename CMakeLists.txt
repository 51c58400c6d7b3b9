cmake_minimum_required(VERSION 3.22)
project(flexroute VERSION 0.1.0 LANGUAGES CXX)

# flexroute: automatic routing of flexible 1D components (Hermansson et al. 2016) as OMPL plugins.

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(FLEXROUTE_WERROR "Treat compiler warnings as errors (CI turns this on)" OFF)
option(FLEXROUTE_BUILD_TESTS "Build the GoogleTest suite" ON)
option(FLEXROUTE_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(FlexrouteDependencies)
include(FlexrouteTarget)
include(FlexrouteSanitizers)

# The rooms, lower before higher: each one target flexroute::<room> with its headers under
# <room>/include/flexroute/<room>/ (docs/architecture.md draws who may link whom).
foreach(room common geometry statespace materials scenarios planners rod optimizers refinement loop result outputs scenes
        benchmark)
  add_subdirectory(${room})
endforeach()
add_subdirectory(tools)

if(FLEXROUTE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
include(FlexroutePackage)
