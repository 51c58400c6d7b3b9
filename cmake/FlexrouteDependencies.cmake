# Locates flexroute's dependencies (all from Debian 12 packages; see .ci/install-deps) and wraps the
# ones without usable imported targets in INTERFACE targets of our own.

# Only what the rooms in FLEXROUTE_ROOMS (and the programs and tests, when built) need is looked for.

function(flexroute_needs result)
  set(${result} FALSE PARENT_SCOPE)
  if(FLEXROUTE_BUILD_TOOLS OR FLEXROUTE_BUILD_TESTS OR FLEXROUTE_BUILD_BENCHMARKS)
    set(${result} TRUE PARENT_SCOPE)
    return()
  endif()
  foreach(room ${ARGN})
    if(room IN_LIST FLEXROUTE_ROOMS)
      set(${result} TRUE PARENT_SCOPE)
    endif()
  endforeach()
endfunction()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
set(flexroute_boost_components filesystem serialization system)
if(FLEXROUTE_BUILD_TOOLS)
  list(APPEND flexroute_boost_components program_options)
endif()
find_package(Boost REQUIRED COMPONENTS ${flexroute_boost_components})

# OMPL 1.5.2 has no imported target and its config is lower case; ompl.pc forces -std=c++14.
find_package(ompl REQUIRED)
if(NOT TARGET flexroute_ompl)
  add_library(flexroute_ompl INTERFACE)
  target_include_directories(flexroute_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
  target_link_libraries(flexroute_ompl INTERFACE ${OMPL_LIBRARIES} Boost::filesystem Boost::serialization Boost::system)
endif()

flexroute_needs(need_scenarios scenarios)
if(need_scenarios)
  find_package(fcl 0.7 REQUIRED)
  find_package(yaml-cpp REQUIRED)
endif()
flexroute_needs(need_json meshes scenarios result outputs)
if(need_json)
  find_package(nlohmann_json 3 REQUIRED)
endif()
# assimp is no dependency of the libraries (flexroute reads every mesh format itself); the scenario
# tests and the world benchmark compare flexroute's readers with it.
if(FLEXROUTE_BUILD_TESTS OR FLEXROUTE_BUILD_BENCHMARKS)
  find_package(assimp REQUIRED)
endif()

flexroute_needs(need_ipopt optimizers)
if(need_ipopt)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
endif()

if(FLEXROUTE_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(FLEXROUTE_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()
