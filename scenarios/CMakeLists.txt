# flexroute::scenarios — scenario files, obstacles and meshes, the collision world (FCL, kept out of
# the public headers), the distance field and the OMPL validity glue.
file(GLOB FLEXROUTE_SCENARIOS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
flexroute_library(scenarios
  SOURCES ${FLEXROUTE_SCENARIOS_SOURCES}
  PUBLIC_DEPS flexroute::statespace
  PRIVATE_DEPS fcl yaml-cpp nlohmann_json::nlohmann_json assimp::assimp Threads::Threads)
