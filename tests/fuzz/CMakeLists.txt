# libFuzzer targets (clang only, FLEXROUTE_FUZZ=ON; .ci/fuzz builds them in build-fuzz/ and runs them).
# For coverage feedback from the libraries, configure with
# CMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link,address" as .ci/fuzz does.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "FLEXROUTE_FUZZ needs clang (libFuzzer); the fuzz targets are skipped")
  return()
endif()

foreach(fuzzer scenario_reader_fuzzer mesh_loader_fuzzer)
  add_executable(${fuzzer} ${fuzzer}.cpp)
  target_link_libraries(${fuzzer} PRIVATE flexroute::scenarios)
  target_compile_options(${fuzzer} PRIVATE -fsanitize=fuzzer,address -fno-omit-frame-pointer)
  target_link_options(${fuzzer} PRIVATE -fsanitize=fuzzer,address)
  flexroute_compile_options(${fuzzer})
endforeach()

# route.json as `flexroute verify` reads and checks it (the seeds: corpus/route, make_route_seeds.py).
add_executable(route_json_fuzzer route_json_fuzzer.cpp)
target_link_libraries(route_json_fuzzer PRIVATE flexroute::result)
target_compile_options(route_json_fuzzer PRIVATE -fsanitize=fuzzer,address -fno-omit-frame-pointer)
target_link_options(route_json_fuzzer PRIVATE -fsanitize=fuzzer,address)
flexroute_compile_options(route_json_fuzzer)
