# Google Benchmark programs: tools/bench/<name>.cpp -> bench_<name>. Figures go in docs/performance.md.
function(flexroute_benchmark name)
  add_executable(bench_${name} ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cpp)
  target_link_libraries(bench_${name} PRIVATE ${ARGN} benchmark::benchmark)
  flexroute_compile_options(bench_${name})
endfunction()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/steering.cpp)
  flexroute_benchmark(steering flexroute::statespace)
endif()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/world.cpp)
  flexroute_benchmark(world flexroute::scenarios assimp::assimp)
endif()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/router.cpp AND TARGET flexroute_planners)
  flexroute_benchmark(router flexroute::planners flexroute::scene)
  target_compile_definitions(bench_router PRIVATE FLEXROUTE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/refine.cpp AND TARGET flexroute_rod)
  flexroute_benchmark(refine flexroute::rod)
endif()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/rod.cpp AND TARGET flexroute_rod)
  flexroute_benchmark(rod flexroute::rod)
endif()
