# FLEXROUTE_SANITIZE=ON builds every target that follows (libraries, tools, tests) with
# AddressSanitizer and UndefinedBehaviorSanitizer. .ci/sanitize configures build-asan this way and
# runs the test suite with halt_on_error, so any finding fails the run.
option(FLEXROUTE_SANITIZE "Build everything with -fsanitize=address,undefined" OFF)

if(FLEXROUTE_SANITIZE)
  set(FLEXROUTE_SANITIZER_FLAGS -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_compile_options(${FLEXROUTE_SANITIZER_FLAGS})
  add_link_options(${FLEXROUTE_SANITIZER_FLAGS})
endif()

# FLEXROUTE_FUZZ=ON (clang only) adds the libFuzzer targets of tests/fuzz; see .ci/fuzz.
option(FLEXROUTE_FUZZ "Build the libFuzzer targets in tests/fuzz (clang)" OFF)
