# flexroute::planners — the routing roadmap (DirectionGrid, SpatialGrid, Stencil), the R³ sweep, the
# roadmap search strategies and the NominalRouter of the paper's Algorithm 1; its OMPL face: the
# GridRouter planner, the routing objective (Eq. 12) and the World's validity checker.
file(GLOB FLEXROUTE_PLANNERS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
flexroute_library(planners
  SOURCES ${FLEXROUTE_PLANNERS_SOURCES}
  PUBLIC_DEPS flexroute::scenarios flexroute::statespace flexroute_ompl
  PRIVATE_DEPS flexroute::optimizers Threads::Threads)
