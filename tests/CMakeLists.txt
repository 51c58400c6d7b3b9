# One GoogleTest executable per library folder: tests/<folder>/*.cpp -> test_<folder>.
include(GoogleTest)

function(flexroute_test_folder folder)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(test_${folder} ${sources})
  target_link_libraries(test_${folder} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
  target_include_directories(test_${folder} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(test_${folder} PRIVATE
    FLEXROUTE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FLEXROUTE_BINARY_DIR="${PROJECT_BINARY_DIR}")
  flexroute_compile_options(test_${folder})
  gtest_discover_tests(test_${folder} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

# A test folder links the room it tests (and what that room links); tests may include each other's
# support headers as "<folder>/<Name>TestSupport.h".
flexroute_test_folder(geometry flexroute::geometry)
flexroute_test_folder(statespace flexroute::statespace)
flexroute_test_folder(materials flexroute::materials)
flexroute_test_folder(scenarios flexroute::scenarios fcl assimp::assimp)
flexroute_test_folder(planners flexroute::planners)
flexroute_test_folder(rod flexroute::rod)
flexroute_test_folder(optimizers flexroute::optimizers)
flexroute_test_folder(refinement flexroute::refinement)
flexroute_test_folder(loop flexroute::loop flexroute::outputs)
flexroute_test_folder(result flexroute::result)
flexroute_test_folder(outputs flexroute::outputs z)
flexroute_test_folder(scenes flexroute::scenes yaml-cpp)
flexroute_test_folder(benchmark flexroute::benchmark)
add_subdirectory(badinput)
if(FLEXROUTE_FUZZ)
  add_subdirectory(fuzz)
endif()
add_subdirectory(package)
add_subdirectory(cli)
