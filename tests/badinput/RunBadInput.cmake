# cmake -DFLEXROUTE=<exe> -DSCENARIO=<file> -DEXPECTED_EXIT=<n> -DEXPECTED_MESSAGE=<text> -DWORK_DIR=<dir>
#       [-DTIME_LIMIT=<s>] -P RunBadInput.cmake
# Runs `flexroute route SCENARIO -o WORK_DIR/out` (TIME_LIMIT s, default 5) in a fresh WORK_DIR and checks the exit
# status, that the message contains EXPECTED_MESSAGE (stderr for exit 2, stdout + stderr otherwise),
# that exit 2 leaves no output directory content at all, and that no run leaves a partial file; then that
# `flexroute validate SCENARIO` agrees (exit 2 with the same message, or exit 0) and that a solved route
# passes `flexroute verify`.
foreach(var FLEXROUTE SCENARIO EXPECTED_EXIT EXPECTED_MESSAGE WORK_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "RunBadInput.cmake: -D${var}= is required")
  endif()
endforeach()
if(NOT DEFINED TIME_LIMIT)
  set(TIME_LIMIT 5)
endif()
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
set(out_dir ${WORK_DIR}/out)
execute_process(
  COMMAND ${FLEXROUTE} route ${SCENARIO} -o ${out_dir} --quiet
  RESULT_VARIABLE status
  OUTPUT_VARIABLE out
  ERROR_VARIABLE err
  TIMEOUT ${TIME_LIMIT})
set(problems "")
if(NOT status STREQUAL EXPECTED_EXIT)
  string(APPEND problems "exit status '${status}', expected ${EXPECTED_EXIT}\n")
endif()
if(EXPECTED_EXIT STREQUAL "2")
  set(searched "${err}")
else()
  set(searched "${out}${err}")
endif()
string(FIND "${searched}" "${EXPECTED_MESSAGE}" at)
if(at EQUAL -1)
  string(APPEND problems "the message does not contain '${EXPECTED_MESSAGE}'\n")
endif()
file(GLOB_RECURSE written LIST_DIRECTORIES false RELATIVE ${WORK_DIR} ${WORK_DIR}/*)
file(GLOB_RECURSE hidden LIST_DIRECTORIES false RELATIVE ${WORK_DIR} ${WORK_DIR}/.* ${WORK_DIR}/*/.*)
list(APPEND written ${hidden})
if(EXPECTED_EXIT STREQUAL "2" AND written)
  string(APPEND problems "invalid input left files behind: ${written}\n")
endif()
file(GLOB staging LIST_DIRECTORIES true RELATIVE ${WORK_DIR} ${WORK_DIR}/.*flexroute-*)
if(staging)
  string(APPEND problems "staging folders left behind: ${staging}\n")
endif()
foreach(file IN LISTS written)
  if(file MATCHES "partial")
    string(APPEND problems "partial output left behind: ${file}\n")
  endif()
endforeach()
if(NOT EXPECTED_EXIT STREQUAL "2" AND status MATCHES "^[01]$" AND NOT EXISTS ${out_dir}/route.json)
  string(APPEND problems "no route.json written for exit ${status}\n")
endif()
# A solved case's route must pass `flexroute verify` (every solved bad input is still a correct route).
if(status STREQUAL "0" AND EXISTS ${out_dir}/route.json)
  execute_process(
    COMMAND ${FLEXROUTE} verify ${SCENARIO} ${out_dir}/route.json --quiet
    RESULT_VARIABLE verify_status
    OUTPUT_VARIABLE verify_out
    ERROR_VARIABLE verify_err
    TIMEOUT ${TIME_LIMIT})
  if(NOT verify_status STREQUAL "0")
    string(APPEND problems "the solved route does not verify (exit '${verify_status}'):\n${verify_out}${verify_err}\n")
  endif()
endif()
# `validate` runs every check `route` makes before work starts: it must agree (exit 2 with the same
# message for invalid input, exit 0 for anything route accepts).
execute_process(
  COMMAND ${FLEXROUTE} validate ${SCENARIO} --quiet
  RESULT_VARIABLE validate_status
  OUTPUT_VARIABLE validate_out
  ERROR_VARIABLE validate_err
  TIMEOUT ${TIME_LIMIT})
if(EXPECTED_EXIT STREQUAL "2")
  string(FIND "${validate_err}" "${EXPECTED_MESSAGE}" validate_at)
  if(NOT validate_status STREQUAL "2" OR validate_at EQUAL -1)
    string(APPEND problems "validate disagrees with route: exit '${validate_status}' (expected 2 and '${EXPECTED_MESSAGE}'): ${validate_err}\n")
  endif()
elseif(NOT validate_status STREQUAL "0")
  string(APPEND problems "validate disagrees with route: exit '${validate_status}', expected 0: ${validate_err}\n")
endif()
if(problems)
  message(FATAL_ERROR "${SCENARIO}:\n${problems}--- stdout:\n${out}--- stderr:\n${err}")
endif()
message(STATUS "ok: exit ${status}, message contains '${EXPECTED_MESSAGE}'")
