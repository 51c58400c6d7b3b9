# FLEXROUTE_SANITIZE=ON builds every target that follows (libraries, tools, tests) with
# AddressSanitizer and UndefinedBehaviorSanitizer (leak checking included); the first finding ends
# the program with an error. .ci/sanitize configures build-asan this way and runs the whole test
# suite, so any finding fails the run.
#
# The test programs' own sources (targets defined in tests/ and tests/badinput/) are compiled
# without instrumentation but linked with the sanitizer runtimes: what the suite checks is the
# library and tool code they call, which keeps every check. Instrumenting the heavy GoogleTest/Eigen
# template code of the tests nearly doubled their compile time and slowed their brute-force
# references, and CI time is what bounds this run.
#
# FLEXROUTE_SANITIZED=1 is defined for every target: the library code never looks at it; a few
# heavy tests use it to check the same assertions on fewer random samples (each says so), since
# sanitized code runs several times slower.
option(FLEXROUTE_SANITIZE "Build everything with -fsanitize=address,undefined" OFF)

if(FLEXROUTE_SANITIZE)
  set(FLEXROUTE_SANITIZER_FLAGS -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_compile_options(${FLEXROUTE_SANITIZER_FLAGS})
  add_link_options(${FLEXROUTE_SANITIZER_FLAGS})
  set(in_tests "$<STREQUAL:$<TARGET_PROPERTY:SOURCE_DIR>,${PROJECT_SOURCE_DIR}/tests>")
  set(in_badinput "$<STREQUAL:$<TARGET_PROPERTY:SOURCE_DIR>,${PROJECT_SOURCE_DIR}/tests/badinput>")
  add_compile_options("$<$<OR:${in_tests},${in_badinput}>:-fno-sanitize=all>")
  unset(in_tests)
  unset(in_badinput)
  add_compile_definitions(FLEXROUTE_SANITIZED=1)
  # The same flags as one string, for tests that build an outside project against the install
  # (tests/package): its static libraries need the sanitizer runtimes at link time.
  list(JOIN FLEXROUTE_SANITIZER_FLAGS " " FLEXROUTE_SANITIZER_FLAGS_STRING)
endif()

# FLEXROUTE_FUZZ=ON (clang only) adds the libFuzzer targets of tests/fuzz; see .ci/fuzz.
option(FLEXROUTE_FUZZ "Build the libFuzzer targets in tests/fuzz (clang)" OFF)
