# flexroute::materials — elastic materials and circular cross-sections: the section stiffnesses
# (EI, GJ, EA, GA with Cowper's shear coefficient) and the mass per length follow from E, G or ν,
# density and the radii; named presets with documented sources (docs/materials.md). Needs only common/.
file(GLOB FLEXROUTE_MATERIALS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
flexroute_library(materials
  SOURCES ${FLEXROUTE_MATERIALS_SOURCES}
  PUBLIC_DEPS flexroute::common)
