# flexroute::statespace — construction-segment geometry, routes, steering and the OMPL state spaces
# over R³×S². Knows nothing of obstacles.
file(GLOB FLEXROUTE_STATESPACE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
flexroute_library(statespace
  SOURCES ${FLEXROUTE_STATESPACE_SOURCES}
  PUBLIC_DEPS Eigen3::Eigen flexroute_ompl)
