# flexroute::loop — the closed routing loop of the paper's Fig. 2: NominalRouter, then LocalRefiner on
# the sagging component, then the feedback update of Algorithm 2. Sits above planners/ and refinement/.
file(GLOB FLEXROUTE_LOOP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
flexroute_library(loop
  SOURCES ${FLEXROUTE_LOOP_SOURCES}
  PUBLIC_DEPS flexroute::planners flexroute::refinement)
