# cmake -DEXE=<skateproof> -DROOT=<source dir> -DWORK=<scratch dir> -P montecarlo_tolerance.cmake
# The verdict must not depend on the integrator tolerance (issue 26): the cut of
# data/campaigns/proven-regime.toml in checks/campaigns/tolerance-cut.toml must exit 0 at
# abs_tol = rel_tol = 1e-5, 1e-6 and 1e-8. Under the old fixed slack it exited 1 at 1e-5 and
# 1e-6; refereeing (docs/campaigns.md) must find the run above the x4 bound attained within
# its estimated error, so the 1e-5 and 1e-6 runs must also say they refereed it.
file(READ "${ROOT}/checks/campaigns/tolerance-cut.toml" _text)
string(REPLACE "\"../../data/" "\"${ROOT}/data/" _text "${_text}")
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
set(_failed "")
foreach(_tol 1e-5 1e-6 1e-8)
  string(REGEX REPLACE "\nabs_tol = [^\n]*" "\nabs_tol = ${_tol}" _t "${_text}")
  string(REGEX REPLACE "\nrel_tol = [^\n]*" "\nrel_tol = ${_tol}" _t "${_t}")
  if(NOT _t MATCHES "\nabs_tol = ${_tol}\n" OR NOT _t MATCHES "\nrel_tol = ${_tol}\n")
    message(FATAL_ERROR "tolerance-cut.toml: abs_tol/rel_tol lines not found")
  endif()
  set(_file "${WORK}/tolerance-${_tol}.toml")
  file(WRITE "${_file}" "${_t}")
  execute_process(COMMAND "${EXE}" montecarlo "${_file}" --out "${WORK}/out-${_tol}" --threads 1
                  RESULT_VARIABLE _rc OUTPUT_VARIABLE _out ERROR_VARIABLE _err)
  message("--- abs_tol = rel_tol = ${_tol}: exit ${_rc}\n${_out}")
  if(NOT "${_rc}" STREQUAL "0")
    list(APPEND _failed "${_tol} (exit ${_rc})")
  elseif(NOT _tol STREQUAL "1e-8" AND NOT _out MATCHES "refereed: 1 run\\(s\\)[^\n]* 1 attained")
    list(APPEND _failed "${_tol} (the run above the x4 bound was not refereed as attained)")
  endif()
endforeach()
if(_failed)
  message(FATAL_ERROR "the verdict depends on the tolerance: ${_failed}")
endif()
