# Install/export block: `cmake --install <build> --prefix P` puts headers, the flexroute libraries, the
# programs with their data (share/flexroute) and the CMake package `flexroute` under P.
#
# find_package(flexroute [COMPONENTS room...]) loads the asked rooms and the rooms they link, each
# from its own export file, and finds only their dependencies: the public ones always, the private
# ones only for static libraries (a static consumer links them; a shared library carries its own).
# So `COMPONENTS statespace` needs OMPL, Eigen and Boost only. Without COMPONENTS every room and the
# umbrella target flexroute::flexroute are loaded. The table of rooms and dependencies is generated
# here from the flexroute_library() declarations.
include(CMakePackageConfigHelpers)

get_property(FLEXROUTE_PACKAGE_LIBRARIES GLOBAL PROPERTY FLEXROUTE_INSTALLED_LIBRARIES)
set(FLEXROUTE_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/flexroute)

# OMPL's INTERFACE wrapper travels with the lowest room that links it.
install(TARGETS flexroute_ompl EXPORT flexroute-statespace-targets)

set(FLEXROUTE_PACKAGE_TABLE "")
foreach(lib ${FLEXROUTE_PACKAGE_LIBRARIES})
  get_property(rooms GLOBAL PROPERTY FLEXROUTE_${lib}_ROOMS)
  get_property(public GLOBAL PROPERTY FLEXROUTE_${lib}_PUBLIC_TARGETS)
  get_property(private GLOBAL PROPERTY FLEXROUTE_${lib}_PRIVATE_TARGETS)
  set(targets ${public})
  if(NOT BUILD_SHARED_LIBS)
    list(APPEND targets ${private})
  endif()
  string(APPEND FLEXROUTE_PACKAGE_TABLE "set(_flexroute_${lib}_rooms ${rooms})\nset(_flexroute_${lib}_targets ${targets})\n")
  install(EXPORT flexroute-${lib}-targets NAMESPACE flexroute:: DESTINATION ${FLEXROUTE_CMAKE_DIR})
endforeach()

add_library(flexroute_umbrella INTERFACE)
set_target_properties(flexroute_umbrella PROPERTIES EXPORT_NAME flexroute)
foreach(lib ${FLEXROUTE_PACKAGE_LIBRARIES})
  target_link_libraries(flexroute_umbrella INTERFACE flexroute_${lib})
endforeach()
add_library(flexroute::flexroute ALIAS flexroute_umbrella)
install(TARGETS flexroute_umbrella EXPORT flexroute-umbrella-targets)
install(EXPORT flexroute-umbrella-targets NAMESPACE flexroute:: DESTINATION ${FLEXROUTE_CMAKE_DIR})

if(BUILD_SHARED_LIBS)
  set(FLEXROUTE_LIBRARY_KIND "as shared libraries")
else()
  set(FLEXROUTE_LIBRARY_KIND "as static libraries")
endif()
list(JOIN FLEXROUTE_PACKAGE_LIBRARIES ", " FLEXROUTE_PACKAGE_ROOM_NAMES)
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/flexrouteConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/flexrouteConfig.cmake INSTALL_DESTINATION ${FLEXROUTE_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/flexrouteConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/flexrouteConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/flexrouteConfigVersion.cmake
  DESTINATION ${FLEXROUTE_CMAKE_DIR})
