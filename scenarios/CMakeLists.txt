# flexroute::scenarios — scenario files and their settings, obstacles (meshes read by meshes/), the collision World
# (FCL, kept out of the public headers) and the distance field. No OMPL.
file(GLOB FLEXROUTE_SCENARIOS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
flexroute_library(scenarios
  SOURCES ${FLEXROUTE_SCENARIOS_SOURCES}
  PUBLIC_DEPS flexroute::geometry flexroute::meshes
  PRIVATE_DEPS flexroute::materials fcl yaml-cpp Threads::Threads)
