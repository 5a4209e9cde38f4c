# cmake -DEXPECT=<code> -DCMD=<exe|arg|arg...> [-DMATCH=<regex on stdout+stderr>]
#       [-DFILE=<path> -DFILE_MATCH=<regex on its contents>] -P expect_exit.cmake
# Runs CMD ('|' separates arguments) and fails unless its exit code is exactly EXPECT
# (and the output / FILE match), so a must-fail gate check cannot pass by crashing.
string(REPLACE "|" ";" _cmd "${CMD}")
if(DEFINED FILE)
  file(REMOVE "${FILE}")
endif()
execute_process(COMMAND ${_cmd} RESULT_VARIABLE _rc OUTPUT_VARIABLE _out ERROR_VARIABLE _err)
message("${_out}${_err}")
if(NOT "${_rc}" STREQUAL "${EXPECT}")
  message(FATAL_ERROR "exit code ${_rc}, expected ${EXPECT}")
endif()
if(DEFINED MATCH AND NOT "${_out}${_err}" MATCHES "${MATCH}")
  message(FATAL_ERROR "output does not match '${MATCH}'")
endif()
if(DEFINED FILE)
  file(READ "${FILE}" _text)
  if(NOT "${_text}" MATCHES "${FILE_MATCH}")
    message(FATAL_ERROR "${FILE} does not match '${FILE_MATCH}'")
  endif()
endif()
