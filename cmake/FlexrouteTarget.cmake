include(GNUInstallDirs)

# Common compile settings for every flexroute target.
function(flexroute_compile_options target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  if(FLEXROUTE_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  # -Wsubobject-linkage flags anonymous-namespace types used by classes of a header; in a unity
  # build (.ci turns it on) every source is included like a header, so each test fixture would warn.
  if(CMAKE_UNITY_BUILD AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${target} PRIVATE -Wno-subobject-linkage)
  endif()
endfunction()

# flexroute_library(NAME SOURCES... DEPS...) declares flexroute_<name> with alias flexroute::<name>,
# public headers in <folder>/include.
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
  flexroute_install_library(${name})
endfunction()

# Every flexroute_<name> library installs into the export set flexrouteTargets (see
# FlexroutePackage.cmake), with its public headers.
function(flexroute_install_library name)
  install(TARGETS flexroute_${name} EXPORT flexrouteTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
    INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  set_property(GLOBAL APPEND PROPERTY FLEXROUTE_INSTALLED_LIBRARIES ${name})
endfunction()
