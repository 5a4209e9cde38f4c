# cmake -DLEDGER=<proofs/CLAIMS.md> -DSOURCE=<repository root> -DBUILD=<build dir> -DCTEST=<ctest>
#       -P claims.cmake
# Runs every command of the ledger from the repository root and fails when one no longer shows
# what its row says. A row ends in two machine-read cells: | `COMMAND` | `EXIT ~ TEXT` |, EXIT
# the expected exit status and TEXT a substring of stdout + stderr (empty: any output). In
# COMMAND, `build` names the build directory (replaced by BUILD) and `ctest` is CTEST, run with
# --no-tests=error.
file(STRINGS "${LEDGER}" _lines ENCODING UTF-8)
set(_rows 0)
set(_failed "")
# file(STRINGS) splits a line at ';', so a row's last element holds its last two cells.
foreach(_l IN LISTS _lines)
  if(NOT _l MATCHES "\\| `([^`]+)` \\| `([0-9]+) ~ ?([^`]*)` \\|$")
    continue()
  endif()
  set(_cmd "${CMAKE_MATCH_1}")
  set(_rc_want "${CMAKE_MATCH_2}")
  set(_text "${CMAKE_MATCH_3}")
  math(EXPR _rows "${_rows} + 1")
  separate_arguments(_argv UNIX_COMMAND "${_cmd}")
  set(_run "")
  foreach(_a IN LISTS _argv)
    if(_a STREQUAL "build")
      set(_a "${BUILD}")
    elseif(_a MATCHES "^build/(.*)$")
      set(_a "${BUILD}/${CMAKE_MATCH_1}")
    elseif(_a STREQUAL "ctest" AND _run STREQUAL "")
      set(_a "${CTEST}")
    endif()
    list(APPEND _run "${_a}")
  endforeach()
  # A test that is not registered (coqc missing, a test renamed) fails the row: ctest alone
  # says "No tests were found" and exits 0.
  list(GET _run 0 _first)
  if(_first STREQUAL "${CTEST}")
    list(APPEND _run --no-tests=error)
  endif()
  # Rows that cite the same command share one run of it (a slow test is cited by two rows).
  string(MD5 _key "${_cmd}")
  if(DEFINED _rc_${_key})
    set(_rc "${_rc_${_key}}")
    set(_all "${_all_${_key}}")
  else()
    execute_process(COMMAND ${_run} WORKING_DIRECTORY "${SOURCE}" RESULT_VARIABLE _rc
                    OUTPUT_VARIABLE _out ERROR_VARIABLE _err TIMEOUT 600)
    set(_all "${_out}${_err}")
    set(_rc_${_key} "${_rc}")
    set(_all_${_key} "${_all}")
  endif()
  string(FIND "${_all}" "${_text}" _at)
  if(NOT _rc STREQUAL _rc_want OR _at EQUAL -1)
    string(APPEND _failed "\n  ${_cmd}: exit ${_rc} (want ${_rc_want}), "
                          "output ${_at} for \"${_text}\":\n${_all}")
    message("FAIL ${_cmd}")
  else()
    message("ok   ${_cmd}")
  endif()
endforeach()
if(_rows LESS 40)
  message(FATAL_ERROR "${LEDGER}: only ${_rows} machine-readable rows (a format change?)")
endif()
if(NOT _failed STREQUAL "")
  message(FATAL_ERROR "ledger rows that no longer hold:${_failed}")
endif()
message("all ${_rows} ledger rows hold")
