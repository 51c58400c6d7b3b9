# flexroute::common — the vocabulary every room shares and nothing else: the error types, pi and
# infinity, deterministic number formatting, and the StopToken that long computations poll.
file(GLOB FLEXROUTE_COMMON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
flexroute_library(common
  SOURCES ${FLEXROUTE_COMMON_SOURCES}
  PUBLIC_DEPS Boost::boost)
