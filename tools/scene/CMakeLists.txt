# flexroute::scene — procedural, seeded scene generators (the engine bay of issue 3) writing a binary
# STL and its flexroute-scenario/1 file; the program flexroute-make-scene drives them.
file(GLOB FLEXROUTE_SCENE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
flexroute_library(scene
  SOURCES ${FLEXROUTE_SCENE_SOURCES}
  PUBLIC_DEPS flexroute::scenarios flexroute::statespace Eigen3::Eigen)

add_executable(flexroute-make-scene ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
target_link_libraries(flexroute-make-scene PRIVATE flexroute::scene)
flexroute_compile_options(flexroute-make-scene)

if(FLEXROUTE_BUILD_BENCHMARKS)
  add_executable(bench_scene_generator ${CMAKE_CURRENT_SOURCE_DIR}/bench/scene_generator.cpp)
  target_link_libraries(bench_scene_generator PRIVATE flexroute::scene benchmark::benchmark)
  flexroute_compile_options(bench_scene_generator)
endif()
