# Shared by cli_refusals.cmake and cli_grammar.cmake (include()d; EXE and WORK set).
# expect(<name> <code> <regex on stdout+stderr> <arg>...): the exit code and the output; exit 2
# (bad input or usage) must also be one line on stderr (CLI11's usage errors add a "Run with
# --help" line, which is allowed) and nothing on stdout, unless EXPECT_MANY_LINES is set (a
# usage text, a check run whose verdicts go to stdout). Sets _failures, _last_out, _last_err.
function(expect name code match)
  execute_process(COMMAND "${EXE}" ${ARGN} WORKING_DIRECTORY "${WORK}"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  set(_why "")
  if(NOT rc EQUAL code)
    set(_why "exit ${rc}, want ${code}")
  elseif(NOT "${out}${err}" MATCHES "${match}")
    set(_why "output does not match '${match}'")
  elseif(code EQUAL 2 AND NOT EXPECT_MANY_LINES)
    string(REGEX REPLACE "Run with --help for more information\\.\n$" "" _e "${err}")
    if(NOT out STREQUAL "" OR NOT _e MATCHES "^[^\n]+\n$")
      set(_why "bad input must be one line on stderr and nothing on stdout")
    endif()
  endif()
  if(_why)
    set(_failures "${_failures}\n${name}: ${_why}; stdout '${out}', stderr '${err}'" PARENT_SCOPE)
  endif()
  set(_last_out "${out}" PARENT_SCOPE)
  set(_last_err "${err}" PARENT_SCOPE)
endfunction()
