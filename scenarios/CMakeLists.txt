# flexroute::scenarios — scenario files and their settings, obstacles and meshes, the collision World
# (FCL, kept out of the public headers) and the distance field. No OMPL.
file(GLOB FLEXROUTE_SCENARIOS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
flexroute_library(scenarios
  SOURCES ${FLEXROUTE_SCENARIOS_SOURCES}
  PUBLIC_DEPS flexroute::geometry
  PRIVATE_DEPS flexroute::materials fcl yaml-cpp nlohmann_json::nlohmann_json Threads::Threads)
