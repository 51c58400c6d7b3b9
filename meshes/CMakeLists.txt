# flexroute::meshes — triangle surfaces from mesh files: flexroute's own readers of STL, OBJ, PLY,
# OFF and glTF 2.0, each within the caps of MeshLimits. Knows no scenario, no FCL, no OMPL.
file(GLOB FLEXROUTE_MESHES_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
flexroute_library(meshes
  SOURCES ${FLEXROUTE_MESHES_SOURCES}
  PUBLIC_DEPS flexroute::common Eigen3::Eigen
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
