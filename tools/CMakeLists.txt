# The command line and generators.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/flexroute/main.cpp)
  set(FLEXROUTE_CLI_SOURCES main.cpp Options.cpp OutputDirectory.cpp Progress.cpp RouteCommand.cpp RouteJson.cpp
      ValidateCommand.cpp MakeSceneCommand.cpp VerifyCommand.cpp RefinedJson.cpp)
  list(TRANSFORM FLEXROUTE_CLI_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/flexroute/)
  add_executable(flexroute ${FLEXROUTE_CLI_SOURCES})
  target_link_libraries(flexroute PRIVATE flexroute::loop flexroute_writers flexroute::scene nlohmann_json::nlohmann_json
    Boost::program_options)
  flexroute_compile_options(flexroute)
endif()

if(FLEXROUTE_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
add_subdirectory(scene)
add_subdirectory(writers)
add_subdirectory(ompl-bench)
