# flexroute::geometry — construction segments, curve pieces, routes, manufacturing rules, poses and the
# exact steering between two poses. Plain Eigen: no OMPL, no obstacles.
file(GLOB FLEXROUTE_GEOMETRY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
flexroute_library(geometry
  SOURCES ${FLEXROUTE_GEOMETRY_SOURCES}
  PUBLIC_DEPS flexroute::common Eigen3::Eigen)
