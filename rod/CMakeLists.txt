# flexroute::rod — discrete Cosserat rod statics (paper §4.1): the component held at its ports in
# equilibrium under gravity and contact, solved by Newton. Knows routes, not the world (contact goes
# through the ContactField interface). Needs only geometry/, materials/ and common/: usable without the
# routing stack (no OMPL, FCL, yaml-cpp, assimp or Ipopt).
file(GLOB FLEXROUTE_ROD_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
flexroute_library(rod
  SOURCES ${FLEXROUTE_ROD_SOURCES}
  PUBLIC_DEPS flexroute::geometry flexroute::materials Eigen3::Eigen)
