# Helpers of the package tests (cmake -P scripts).

# step(COMMAND...): runs the command; stops the test with its output when it fails.
function(step)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  message(STATUS "${out}")
endfunction()

# expect_no_tree_paths(PREFIX PATH...): no file under PREFIX (text or binary) contains any PATH.
function(expect_no_tree_paths prefix)
  foreach(path ${ARGN})
    execute_process(COMMAND grep -rlF ${path} ${prefix} RESULT_VARIABLE rc OUTPUT_VARIABLE files)
    if(rc EQUAL 0)
      message(FATAL_ERROR "installed files hold the path ${path}:\n${files}")
    elseif(NOT rc EQUAL 1)
      message(FATAL_ERROR "grep failed (${rc}) on ${prefix}")
    endif()
  endforeach()
endfunction()
