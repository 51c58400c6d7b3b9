# One GoogleTest executable per library folder: tests/<folder>/*.cpp -> test_<folder>.
include(GoogleTest)

function(flexroute_test_folder folder)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(test_${folder} ${sources})
  target_link_libraries(test_${folder} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
  target_compile_definitions(test_${folder} PRIVATE
    FLEXROUTE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FLEXROUTE_BINARY_DIR="${PROJECT_BINARY_DIR}")
  flexroute_compile_options(test_${folder})
  gtest_discover_tests(test_${folder} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

flexroute_test_folder(statespace flexroute::statespace)
flexroute_test_folder(scenarios flexroute::scenarios fcl)
if(TARGET flexroute_planners)
  flexroute_test_folder(planners flexroute::planners)
endif()
if(TARGET flexroute_rod)
  flexroute_test_folder(rod flexroute::rod)
endif()
flexroute_test_folder(tools flexroute_scene)
target_link_libraries(test_tools PRIVATE yaml-cpp)
