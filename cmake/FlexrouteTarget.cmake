include(GNUInstallDirs)

# Common compile settings for every flexroute target.
function(flexroute_compile_options target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  # __FILE__ (OMPL's log macros) and debug info name sources relative to the trees, so that no
  # installed file holds a build- or source-tree path (the binary tree's map wins inside the source tree).
  target_compile_options(${target} PRIVATE -ffile-prefix-map=${PROJECT_SOURCE_DIR}/= -ffile-prefix-map=${PROJECT_BINARY_DIR}/=)
  if(FLEXROUTE_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  # -Wsubobject-linkage flags anonymous-namespace types used by classes of a header; in a unity
  # build (.ci turns it on) every source is included like a header, so each test fixture would warn.
  if(CMAKE_UNITY_BUILD AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${target} PRIVATE -Wno-subobject-linkage)
  endif()
endfunction()

# flexroute_library(NAME SOURCES... PUBLIC_DEPS... PRIVATE_DEPS...) declares flexroute_<name> with alias
# flexroute::<name>, public headers in <folder>/include; static or shared as BUILD_SHARED_LIBS says.
function(flexroute_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(flexroute_${name} ${ARG_SOURCES})
  add_library(flexroute::${name} ALIAS flexroute_${name})
  set_target_properties(flexroute_${name} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME flexroute_${name})
  target_include_directories(flexroute_${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:include>)
  target_link_libraries(flexroute_${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  flexroute_compile_options(flexroute_${name})
  # Installed shared rooms find the rooms they link beside them (a consumer's RUNPATH does not reach
  # a library's own dependencies), wherever the tree is moved.
  set_target_properties(flexroute_${name} PROPERTIES INSTALL_RPATH "$ORIGIN")
  flexroute_install_library(${name} "${ARG_PUBLIC_DEPS}" "${ARG_PRIVATE_DEPS}")
endfunction()

# Every flexroute_<name> library installs with its public headers into its own export set
# flexroute-<name>-targets, so that find_package(flexroute COMPONENTS <name>) loads only the rooms
# asked for and finds only their dependencies (FlexroutePackage.cmake). Records per room the rooms it
# links (FLEXROUTE_<name>_ROOMS) and the other targets it links (FLEXROUTE_<name>_PUBLIC_TARGETS,
# FLEXROUTE_<name>_PRIVATE_TARGETS), which the package config turns into find_dependency calls.
function(flexroute_install_library name public private)
  install(TARGETS flexroute_${name} EXPORT flexroute-${name}-targets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
    INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  set_property(GLOBAL APPEND PROPERTY FLEXROUTE_INSTALLED_LIBRARIES ${name})
  set(rooms "")
  set(public_targets "")
  set(private_targets "")
  foreach(kind public private)
    foreach(dep ${${kind}})
      if(dep MATCHES "^flexroute::(.+)$")
        list(APPEND rooms ${CMAKE_MATCH_1})
      else()
        list(APPEND ${kind}_targets ${dep})
      endif()
    endforeach()
  endforeach()
  set_property(GLOBAL PROPERTY FLEXROUTE_${name}_ROOMS "${rooms}")
  set_property(GLOBAL PROPERTY FLEXROUTE_${name}_PUBLIC_TARGETS "${public_targets}")
  set_property(GLOBAL PROPERTY FLEXROUTE_${name}_PRIVATE_TARGETS "${private_targets}")
endfunction()
