# flexroute::refinement — the LocalRefiner of the paper's §4.2–4.3: tunes the length scale and the end
# twists of the sagging rod with an optimiser until it is collision-free and within its bend limit;
# the World as the rod's contact field.
file(GLOB FLEXROUTE_REFINEMENT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
flexroute_library(refinement
  SOURCES ${FLEXROUTE_REFINEMENT_SOURCES}
  PUBLIC_DEPS flexroute::rod flexroute::optimizers flexroute::scenarios)
