# flexroute::optimizers — derivative-free and constrained minimisation of a few design variables:
# Nelder–Mead (Lagarias et al. 1998) and Ipopt (kept out of the public headers). Knows no rod.
file(GLOB FLEXROUTE_OPTIMIZERS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
flexroute_library(optimizers
  SOURCES ${FLEXROUTE_OPTIMIZERS_SOURCES}
  PUBLIC_DEPS flexroute::common Eigen3::Eigen
  PRIVATE_DEPS PkgConfig::IPOPT)
