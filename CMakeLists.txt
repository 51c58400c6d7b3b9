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
option(FLEXROUTE_BUILD_TOOLS "Build the programs (flexroute, flexroute-bench); they need every room" ON)
option(BUILD_SHARED_LIBS "Build the rooms as shared libraries (default: static)" OFF)
# The rooms, lower before higher: each one target flexroute::<room> with its headers under
# <room>/include/flexroute/<room>/ (docs/architecture.md draws who may link whom). A subset (with the
# rooms it links) builds and installs only those, and finds only their dependencies, e.g.
# -DFLEXROUTE_ROOMS=common,geometry,statespace -DFLEXROUTE_BUILD_TESTS=OFF -DFLEXROUTE_BUILD_TOOLS=OFF
# (commas or semicolons).
set(FLEXROUTE_ALL_ROOMS common geometry statespace materials meshes optimizers scenarios planners rod refinement loop result outputs
    scenes benchmark)
# Empty (the default) means all, so that an existing build tree picks up a new room.
set(FLEXROUTE_ROOMS "" CACHE STRING "The rooms to build (empty: all)")
if(FLEXROUTE_ROOMS STREQUAL "")
  set(FLEXROUTE_ROOMS ${FLEXROUTE_ALL_ROOMS})
endif()
string(REPLACE "," ";" FLEXROUTE_ROOMS "${FLEXROUTE_ROOMS}")

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(FlexrouteDependencies)
include(FlexrouteTarget)
include(FlexrouteSanitizers)

foreach(room ${FLEXROUTE_ALL_ROOMS})
  if(room IN_LIST FLEXROUTE_ROOMS)
    add_subdirectory(${room})
  endif()
endforeach()
if(FLEXROUTE_BUILD_TOOLS)
  add_subdirectory(tools)
endif()

if(FLEXROUTE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
include(FlexroutePackage)
