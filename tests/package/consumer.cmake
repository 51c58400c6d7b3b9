# Installs the build into a temporary prefix, builds examples/consumer against it and runs it.
# CONSUMER_CXX_FLAGS (optional): compile and link flags for the consumer; a sanitized build
# (FLEXROUTE_SANITIZE) passes its -fsanitize flags, which its static libraries need at link time.
# CONSUMER_SECONDS (default 20): the consumer's planning time limit.
file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
if(NOT DEFINED CONSUMER_SECONDS)
  set(CONSUMER_SECONDS 20)
endif()
function(step)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  message(STATUS "${out}")
endfunction()
step(${CMAKE_COMMAND} --install ${BINARY_DIR} --prefix ${prefix})
if(NOT EXISTS ${prefix}/lib/cmake/flexroute/flexrouteConfig.cmake
   OR NOT EXISTS ${prefix}/lib/cmake/flexroute/flexrouteConfigVersion.cmake
   OR NOT EXISTS ${prefix}/include/flexroute/statespace/RouteStateSpace.h)
  message(FATAL_ERROR "the install lacks the package config or the headers")
endif()
step(${CMAKE_COMMAND} -S ${SOURCE_DIR}/examples/consumer -B ${WORK_DIR}/build -DCMAKE_PREFIX_PATH=${prefix}
     -DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_FLAGS=${CONSUMER_CXX_FLAGS}")
step(${CMAKE_COMMAND} --build ${WORK_DIR}/build -j2)
step(${WORK_DIR}/build/flexroute-consumer ${SOURCE_DIR}/scenarios/open-box.yaml ${CONSUMER_SECONDS})
