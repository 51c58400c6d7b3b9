# flexroute::omplbench — the routing objective, the planner registry and the SimpleSetup of a
# scenario; flexroute-bench runs ompl::tools::Benchmark on scenarios and summarises the results.
set(FLEXROUTE_OMPLBENCH_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/src/RoutingObjective.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/RoutingProblem.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/PlannerRegistry.cpp)
if(TARGET flexroute_planners)
  set(FLEXROUTE_OMPLBENCH_PLANNERS flexroute::planners)
endif()
flexroute_library(omplbench
  SOURCES ${FLEXROUTE_OMPLBENCH_SOURCES}
  PUBLIC_DEPS flexroute::scenarios flexroute::statespace flexroute_ompl
  PRIVATE_DEPS ${FLEXROUTE_OMPLBENCH_PLANNERS})
if(TARGET flexroute_planners)
  target_compile_definitions(flexroute_omplbench PRIVATE FLEXROUTE_HAVE_GRIDROUTER=1)
endif()

# Debian's ompl-demos ships the log -> SQLite converter; run it by its own shebang.
find_program(FLEXROUTE_OMPL_BENCHMARK_STATISTICS ompl_benchmark_statistics
  HINTS /usr/bin /usr/share/ompl/demos)
if(NOT FLEXROUTE_OMPL_BENCHMARK_STATISTICS)
  message(WARNING "ompl_benchmark_statistics not found (Debian package ompl-demos): flexroute-bench will fail to convert logs")
  set(FLEXROUTE_OMPL_BENCHMARK_STATISTICS ompl_benchmark_statistics)
endif()

add_executable(flexroute-bench ${CMAKE_CURRENT_SOURCE_DIR}/src/BenchmarkMain.cpp)
target_link_libraries(flexroute-bench PRIVATE flexroute::omplbench)
target_compile_definitions(flexroute-bench PRIVATE
  FLEXROUTE_BENCHMARK_STATISTICS="${FLEXROUTE_OMPL_BENCHMARK_STATISTICS}"
  FLEXROUTE_BENCH_SUMMARIZE="${CMAKE_CURRENT_SOURCE_DIR}/summarize.py")
flexroute_compile_options(flexroute-bench)
