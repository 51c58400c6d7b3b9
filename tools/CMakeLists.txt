# The command line and generators.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/flexroute/main.cpp)
  file(GLOB FLEXROUTE_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/flexroute/*.cpp)
  add_executable(flexroute ${FLEXROUTE_CLI_SOURCES})
  target_link_libraries(flexroute PRIVATE flexroute::scenarios nlohmann_json::nlohmann_json Boost::program_options)
  flexroute_compile_options(flexroute)
endif()

if(FLEXROUTE_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
add_subdirectory(scene)
