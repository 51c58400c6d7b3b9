# The house rules (docs/architecture.md) against the code: includes follow the target links, no cycle,
# the documented table equals the CMake links, no FCL/Ipopt in public headers, no library under tools/.
add_test(NAME architecture.layering
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.py ${PROJECT_SOURCE_DIR})
