# flexroute::outputs — the engineer-facing files of a route: bend table, clearance plots and profiles,
# tube meshes (STL, glTF), VTK PolyData, the three.js viewer and the Markdown report, all from the typed
# route result (flexroute::result), never from route.json text. Every writer returns the file
# contents; the command line writes them atomically. nlohmann_json builds the glTF header and the
# viewer's embedded scene, nothing else.
file(GLOB FLEXROUTE_OUTPUTS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
flexroute_library(outputs
  SOURCES ${FLEXROUTE_OUTPUTS_SOURCES}
  PUBLIC_DEPS flexroute::result
  PRIVATE_DEPS nlohmann_json::nlohmann_json)

# The viewer inlines three.js from Debian's libjs-three at run time (no network access at view time).
find_file(FLEXROUTE_THREE_JS three.min.js PATHS /usr/share/javascript/three NO_DEFAULT_PATH)
find_file(FLEXROUTE_ORBIT_CONTROLS_JS OrbitControls.js PATHS /usr/share/javascript/three/examples/js/controls
          NO_DEFAULT_PATH)
if(NOT FLEXROUTE_THREE_JS)
  set(FLEXROUTE_THREE_JS /usr/share/javascript/three/three.min.js)
  message(STATUS "three.min.js not found (install libjs-three); viewer.html needs it at run time")
endif()
if(NOT FLEXROUTE_ORBIT_CONTROLS_JS)
  set(FLEXROUTE_ORBIT_CONTROLS_JS "")
endif()
target_compile_definitions(flexroute_outputs PRIVATE
  FLEXROUTE_THREE_JS_PATH="${FLEXROUTE_THREE_JS}"
  FLEXROUTE_ORBIT_CONTROLS_JS_PATH="${FLEXROUTE_ORBIT_CONTROLS_JS}")
