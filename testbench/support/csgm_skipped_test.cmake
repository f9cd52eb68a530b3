# csgm_skipped_test(NAME <test> REASON <text> [LABELS <l>...]): registers a test that cannot run
# here (a tool is missing) so that CTest lists it as skipped with the reason, instead of leaving it
# out: the command prints "SKIPPED: <reason>" and exits with 77, the test's SKIP_RETURN_CODE.
# `ctest` then shows "***Skipped" and the reason in the output (ctest --output-on-failure -V).
#
# csgm_tool_usable(<var> <path>): <var> is TRUE when <path> names an existing program (a cache
# entry set to a path that is gone, or a NOTFOUND, counts as missing).
if(COMMAND csgm_skipped_test)
  return()
endif()

function(csgm_skipped_test)
  cmake_parse_arguments(A "" "NAME;REASON" "LABELS" ${ARGN})
  if(NOT A_NAME OR NOT A_REASON)
    message(FATAL_ERROR "csgm_skipped_test needs NAME and REASON")
  endif()
  add_test(NAME ${A_NAME} COMMAND sh -c "echo 'SKIPPED: ${A_REASON}'; exit 77")
  set_tests_properties(${A_NAME} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 10)
  if(A_LABELS)
    set_tests_properties(${A_NAME} PROPERTIES LABELS "${A_LABELS}")
  endif()
endfunction()

function(csgm_tool_usable var path)
  if(path AND EXISTS "${path}" AND NOT IS_DIRECTORY "${path}")
    set(${var} TRUE PARENT_SCOPE)
  else()
    set(${var} FALSE PARENT_SCOPE)
  endif()
endfunction()
