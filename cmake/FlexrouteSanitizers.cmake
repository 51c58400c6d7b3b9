# FLEXROUTE_SANITIZE=ON builds every target that follows (libraries, tools, tests) with
# AddressSanitizer and UndefinedBehaviorSanitizer (leak checking included); the first finding ends
# the program with an error. .ci/sanitize configures build-asan this way and runs the whole test
# suite, so any finding fails the run.
#
# The test programs themselves (targets defined in tests/ and tests/badinput/) leave out two of
# UBSan's checks, null and alignment: they instrument every reference binding of the heavy
# GoogleTest/Eigen template code there, which doubles the tests' compile time and slows their
# brute-force references. The library and tool code the tests exercise keeps every check, and a
# null dereference in a test still stops it under ASan (SEGV report). The tests must keep ASan
# itself: Eigen allocates differently when __SANITIZE_ADDRESS__ is defined (no reliance on malloc's
# alignment), so a vector made in an uninstrumented test and freed in the library is a bad free.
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
  add_compile_options("$<$<OR:${in_tests},${in_badinput}>:-fno-sanitize=null,alignment>")
  unset(in_tests)
  unset(in_badinput)
  add_compile_definitions(FLEXROUTE_SANITIZED=1)
  # The same flags as one string, for tests that build an outside project against the install
  # (tests/package): its static libraries need the sanitizer runtimes at link time.
  list(JOIN FLEXROUTE_SANITIZER_FLAGS " " FLEXROUTE_SANITIZER_FLAGS_STRING)
endif()

# FLEXROUTE_FUZZ=ON (clang only) adds the libFuzzer targets of tests/fuzz; see .ci/fuzz.
option(FLEXROUTE_FUZZ "Build the libFuzzer targets in tests/fuzz (clang)" OFF)
