# A shared-library build of the lower rooms (common, geometry, statespace), configured with fcl,
# yaml-cpp, nlohmann_json, assimp and pkg-config (Ipopt) hidden from find_package, installed into a
# temporary prefix; then examples/statespace-consumer is configured against it with the same
# packages hidden — it needs only OMPL, Eigen and Boost — built, and run.
# GENERATOR, COMPILER, LAUNCHER (may be empty): the parent build's generator, C++ compiler and
# compiler launcher; CONSUMER_CXX_FLAGS as in consumer.cmake.
file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
include(${CMAKE_CURRENT_LIST_DIR}/PackageTestSupport.cmake)
set(hidden -DCMAKE_DISABLE_FIND_PACKAGE_fcl=ON -DCMAKE_DISABLE_FIND_PACKAGE_yaml-cpp=ON
    -DCMAKE_DISABLE_FIND_PACKAGE_nlohmann_json=ON -DCMAKE_DISABLE_FIND_PACKAGE_assimp=ON
    -DCMAKE_DISABLE_FIND_PACKAGE_PkgConfig=ON)
set(toolchain -G ${GENERATOR} -DCMAKE_CXX_COMPILER=${COMPILER} "-DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER}")

step(${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${WORK_DIR}/shared ${toolchain} -DCMAKE_BUILD_TYPE=Release
     -DBUILD_SHARED_LIBS=ON -DFLEXROUTE_ROOMS=common,geometry,statespace -DFLEXROUTE_BUILD_TESTS=OFF
     -DFLEXROUTE_BUILD_BENCHMARKS=OFF -DFLEXROUTE_BUILD_TOOLS=OFF "-DCMAKE_CXX_FLAGS=${CONSUMER_CXX_FLAGS}" ${hidden})
step(${CMAKE_COMMAND} --build ${WORK_DIR}/shared -j2)
step(${CMAKE_COMMAND} --install ${WORK_DIR}/shared --prefix ${prefix})
foreach(room common geometry statespace)
  if(NOT EXISTS ${prefix}/lib/libflexroute_${room}.so OR EXISTS ${prefix}/lib/libflexroute_${room}.a)
    message(FATAL_ERROR "the install lacks the shared library of ${room} (or holds a static one)")
  endif()
endforeach()
expect_no_tree_paths(${prefix} ${SOURCE_DIR} ${WORK_DIR}/shared)

step(${CMAKE_COMMAND} -S ${SOURCE_DIR}/examples/statespace-consumer -B ${WORK_DIR}/build ${toolchain}
     -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_FLAGS=${CONSUMER_CXX_FLAGS}" ${hidden})
step(${CMAKE_COMMAND} --build ${WORK_DIR}/build -j2)
step(${WORK_DIR}/build/flexroute-statespace-consumer)
