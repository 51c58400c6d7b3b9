# Install/export block: `cmake --install <build> --prefix P` puts headers, the flexroute libraries and
# the CMake package `flexroute` (namespaced targets flexroute::<name>, umbrella flexroute::flexroute,
# version file) under P. Libraries are static by default: the config therefore re-finds every
# private dependency (fcl, yaml-cpp, nlohmann_json, Threads, Ipopt via pkg-config), which
# static linking of consumers needs, and exports the flexroute_ompl INTERFACE wrapper of OMPL (as flexroute::flexroute_ompl).
include(CMakePackageConfigHelpers)

get_property(FLEXROUTE_PACKAGE_LIBRARIES GLOBAL PROPERTY FLEXROUTE_INSTALLED_LIBRARIES)
add_library(flexroute_umbrella INTERFACE)
set_target_properties(flexroute_umbrella PROPERTIES EXPORT_NAME flexroute)
foreach(lib ${FLEXROUTE_PACKAGE_LIBRARIES})
  target_link_libraries(flexroute_umbrella INTERFACE flexroute_${lib})
endforeach()
add_library(flexroute::flexroute ALIAS flexroute_umbrella)
install(TARGETS flexroute_umbrella flexroute_ompl EXPORT flexrouteTargets)

set(FLEXROUTE_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/flexroute)
install(EXPORT flexrouteTargets NAMESPACE flexroute:: DESTINATION ${FLEXROUTE_CMAKE_DIR})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/flexrouteConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/flexrouteConfig.cmake INSTALL_DESTINATION ${FLEXROUTE_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/flexrouteConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/flexrouteConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/flexrouteConfigVersion.cmake
  DESTINATION ${FLEXROUTE_CMAKE_DIR})
