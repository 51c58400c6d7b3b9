# The bad-input corpus (cases/, listed in manifest.tsv) is checked twice:
#  - test_badinput (GoogleTest, ReaderBadInputTest.cpp): readScenario + World::build on every case,
#    against the stage (reader / world / later) and message substring the manifest gives;
#  - badinput.<case> (one ctest per line, when the flexroute CLI exists): `flexroute route <case>
#    -o <fresh dir>` within 5 s, with the expected exit status, message substring, and no partial
#    output (nothing at all for exit 2). The sanitized build (FLEXROUTE_SANITIZE) runs several
#    times slower, so there the limit is 20 s: the same bound on a 4x slower program.
set(FLEXROUTE_BADINPUT_MANIFEST ${CMAKE_CURRENT_SOURCE_DIR}/manifest.tsv)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${FLEXROUTE_BADINPUT_MANIFEST})

add_executable(test_badinput ReaderBadInputTest.cpp)
target_link_libraries(test_badinput PRIVATE flexroute::scenarios GTest::gtest GTest::gtest_main)
target_compile_definitions(test_badinput PRIVATE
  FLEXROUTE_BADINPUT_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  FLEXROUTE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FLEXROUTE_BINARY_DIR="${PROJECT_BINARY_DIR}")
flexroute_compile_options(test_badinput)
gtest_discover_tests(test_badinput DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# The mutation fuzzer over the library scenarios (MutationFuzzTest.cpp): a fixed budget of mutants per
# scenario through validate's checks, the first few accepted ones routed and verified.
add_executable(test_mutation MutationFuzzTest.cpp)
target_link_libraries(test_mutation PRIVATE flexroute::result GTest::gtest GTest::gtest_main)
target_compile_definitions(test_mutation PRIVATE FLEXROUTE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
flexroute_compile_options(test_mutation)
# GCC 12's <regex> warns falsely (maybe-uninitialized in _Compiler::_M_disjunction, GCC PR 105562)
# when built with the sanitizers; -Werror would stop the sanitized build on it.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(test_mutation PRIVATE -Wno-maybe-uninitialized)
endif()
gtest_discover_tests(test_mutation DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 LABELS badinput)

if(TARGET flexroute)
  set(time_limit 5)
  if(FLEXROUTE_SANITIZE)
    set(time_limit 20)
  endif()
  file(STRINGS ${FLEXROUTE_BADINPUT_MANIFEST} manifest_lines)
  foreach(line IN LISTS manifest_lines)
    if(line MATCHES "^#" OR line STREQUAL "")
      continue()
    endif()
    string(REPLACE "\t" ";" fields "${line}")
    list(LENGTH fields field_count)
    if(NOT field_count EQUAL 4)
      message(FATAL_ERROR "manifest.tsv: expected 4 tab-separated fields, got ${field_count}: ${line}")
    endif()
    list(GET fields 0 case_file)
    list(GET fields 1 expected_exit)
    list(GET fields 3 expected_message)
    string(MAKE_C_IDENTIFIER "${case_file}" case_id)
    set(case_time_limit ${time_limit})
    if(case_file MATCHES "^refine-")  # the rod may search 2-5 s before it gives up on an extreme material
      math(EXPR case_time_limit "${time_limit} * 3")
    endif()
    add_test(NAME badinput.${case_file}
      COMMAND ${CMAKE_COMMAND}
        -DFLEXROUTE=$<TARGET_FILE:flexroute>
        -DSCENARIO=${CMAKE_CURRENT_SOURCE_DIR}/cases/${case_file}
        -DEXPECTED_EXIT=${expected_exit}
        -DEXPECTED_MESSAGE=${expected_message}
        -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work/${case_id}
        -DTIME_LIMIT=${case_time_limit}
        -P ${CMAKE_CURRENT_SOURCE_DIR}/RunBadInput.cmake)
    set_tests_properties(badinput.${case_file} PROPERTIES TIMEOUT 30 LABELS badinput)
  endforeach()

  # Cases generated at test time (generated.tsv; generate.py writes them into the build tree).
  set(generated_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
  add_test(NAME badinput.generate COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/generate.py ${generated_dir})
  set_tests_properties(badinput.generate PROPERTIES FIXTURES_SETUP badinput_generated LABELS badinput)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/generated.tsv)
  file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/generated.tsv generated_lines)
  foreach(line IN LISTS generated_lines)
    if(line MATCHES "^#" OR line STREQUAL "")
      continue()
    endif()
    string(REPLACE "\t" ";" fields "${line}")
    list(GET fields 0 case_file)
    list(GET fields 1 expected_exit)
    list(GET fields 3 expected_message)
    string(MAKE_C_IDENTIFIER "${case_file}" case_id)
    add_test(NAME badinput.generated.${case_file}
      COMMAND ${CMAKE_COMMAND}
        -DFLEXROUTE=$<TARGET_FILE:flexroute>
        -DSCENARIO=${generated_dir}/${case_file}
        -DEXPECTED_EXIT=${expected_exit}
        -DEXPECTED_MESSAGE=${expected_message}
        -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work/generated_${case_id}
        -DTIME_LIMIT=${time_limit}
        -P ${CMAKE_CURRENT_SOURCE_DIR}/RunBadInput.cmake)
    set_tests_properties(badinput.generated.${case_file} PROPERTIES TIMEOUT 30 LABELS badinput
                         FIXTURES_REQUIRED badinput_generated)
  endforeach()
endif()

# The bad-input corpus of `flexroute verify` (tests/badinput/verify_cases.py): doctored route.json files
# and route paths that are not files, each with its exit status and message (issue 20, finding 13).
if(TARGET flexroute)
  execute_process(COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/verify_cases.py - - list
                  OUTPUT_VARIABLE verify_cases OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE listed)
  if(NOT listed EQUAL 0)
    message(FATAL_ERROR "tests/badinput/verify_cases.py list failed")
  endif()
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/verify_cases.py)
  foreach(case IN LISTS verify_cases)
    add_test(NAME badinput.verify.${case}
      COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/verify_cases.py $<TARGET_FILE:flexroute>
              ${CMAKE_CURRENT_BINARY_DIR}/verify/${case} ${case})
    set_tests_properties(badinput.verify.${case} PROPERTIES TIMEOUT 300 LABELS badinput)
    if(FLEXROUTE_SANITIZE)  # verify_cases.py then allows 100 s instead of 20 s
      set_tests_properties(badinput.verify.${case} PROPERTIES ENVIRONMENT FLEXROUTE_SANITIZED=1)
    endif()
  endforeach()
endif()
