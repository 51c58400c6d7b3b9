# Programs only: the flexroute command line, the OMPL benchmark program and the Google benchmarks.
add_executable(flexroute
  flexroute/main.cpp flexroute/Options.cpp flexroute/OutputDirectory.cpp flexroute/Progress.cpp
  flexroute/RouteCommand.cpp flexroute/RoutingChecks.cpp flexroute/ValidateCommand.cpp flexroute/VerifyCommand.cpp
  flexroute/MakeSceneCommand.cpp flexroute/MakeSceneArguments.cpp)
target_link_libraries(flexroute PRIVATE flexroute::outputs flexroute::scenes Boost::program_options)
flexroute_compile_options(flexroute)

# flexroute-bench runs ompl::tools::Benchmark on scenarios and summarises the results. Debian's
# ompl-demos ships the log -> SQLite converter; run it by its own shebang.
find_program(FLEXROUTE_OMPL_BENCHMARK_STATISTICS ompl_benchmark_statistics
  HINTS /usr/bin /usr/share/ompl/demos)
if(NOT FLEXROUTE_OMPL_BENCHMARK_STATISTICS)
  message(WARNING "ompl_benchmark_statistics not found (Debian package ompl-demos): flexroute-bench will fail to convert logs")
  set(FLEXROUTE_OMPL_BENCHMARK_STATISTICS ompl_benchmark_statistics)
endif()
add_executable(flexroute-bench flexroute-bench/main.cpp)
target_link_libraries(flexroute-bench PRIVATE flexroute::benchmark)
target_compile_definitions(flexroute-bench PRIVATE
  FLEXROUTE_BENCHMARK_STATISTICS="${FLEXROUTE_OMPL_BENCHMARK_STATISTICS}"
  FLEXROUTE_BENCH_SUMMARIZE="${CMAKE_CURRENT_SOURCE_DIR}/flexroute-bench/summarize.py")
flexroute_compile_options(flexroute-bench)

if(FLEXROUTE_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
