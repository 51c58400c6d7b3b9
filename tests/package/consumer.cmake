# Installs the build into a temporary prefix, checks that no installed file holds the source or build
# tree's path, builds examples/consumer against the install and runs it (its own validity checker,
# GridRouter, RRTConnect and a registry planner, no scenario file), then runs the installed
# `flexroute validate` on a scenario to show the programs run from the install tree.
# CONSUMER_CXX_FLAGS (optional): compile and link flags for the consumer; a sanitized build
# (FLEXROUTE_SANITIZE) passes its -fsanitize flags, which its static libraries need at link time.
# CONSUMER_SECONDS (default 20): the consumer's planning time limit per planner.
file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
if(NOT DEFINED CONSUMER_SECONDS)
  set(CONSUMER_SECONDS 20)
endif()
include(${CMAKE_CURRENT_LIST_DIR}/PackageTestSupport.cmake)

step(${CMAKE_COMMAND} --install ${BINARY_DIR} --prefix ${prefix})
foreach(installed lib/cmake/flexroute/flexrouteConfig.cmake lib/cmake/flexroute/flexrouteConfigVersion.cmake
        include/flexroute/statespace/RouteStateSpace.h bin/flexroute bin/flexroute-bench share/flexroute/summarize.py)
  if(NOT EXISTS ${prefix}/${installed})
    message(FATAL_ERROR "the install lacks ${installed}")
  endif()
endforeach()
expect_no_tree_paths(${prefix} ${SOURCE_DIR} ${BINARY_DIR})

step(${CMAKE_COMMAND} -S ${SOURCE_DIR}/examples/consumer -B ${WORK_DIR}/build -DCMAKE_PREFIX_PATH=${prefix}
     -DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_FLAGS=${CONSUMER_CXX_FLAGS}")
step(${CMAKE_COMMAND} --build ${WORK_DIR}/build -j2)
step(${WORK_DIR}/build/flexroute-consumer ${CONSUMER_SECONDS})
step(${prefix}/bin/flexroute validate --quiet ${SOURCE_DIR}/scenarios/open-box.yaml)
