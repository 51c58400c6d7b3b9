# Tests that need whole programs or cmake itself: the short OMPL benchmark and the installed package.
if(TARGET flexroute-bench)
  add_test(NAME ompl_bench.short_benchmark_all_planners
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_bench.py $<TARGET_FILE:flexroute-bench>
            ${PROJECT_SOURCE_DIR}/scenarios/open-box.yaml ${CMAKE_CURRENT_BINARY_DIR}/bench-out)
  set_tests_properties(ompl_bench.short_benchmark_all_planners PROPERTIES TIMEOUT 120)
endif()

add_test(NAME package.consumer_builds_and_solves
  COMMAND ${CMAKE_COMMAND} -DBINARY_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer.cmake)
set_tests_properties(package.consumer_builds_and_solves PROPERTIES TIMEOUT 600)
