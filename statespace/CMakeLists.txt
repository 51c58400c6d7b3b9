# flexroute::statespace — the OMPL state spaces S², R³×S² and the route space whose motions are
# construction segments, with its motion validator. Knows nothing of obstacles.
file(GLOB FLEXROUTE_STATESPACE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
flexroute_library(statespace
  SOURCES ${FLEXROUTE_STATESPACE_SOURCES}
  PUBLIC_DEPS flexroute::geometry flexroute_ompl)
