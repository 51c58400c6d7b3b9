# Google Benchmark programs: tools/bench/<name>.cpp -> bench_<name>. Figures go in docs/performance.md.
function(flexroute_benchmark name)
  add_executable(bench_${name} ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cpp)
  target_link_libraries(bench_${name} PRIVATE ${ARGN} benchmark::benchmark)
  flexroute_compile_options(bench_${name})
endfunction()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/steering.cpp)
  flexroute_benchmark(steering flexroute::statespace)
endif()
