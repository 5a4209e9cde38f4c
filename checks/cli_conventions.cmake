# cmake -DEXE=<skateproof> -DROOT=<repo> -DWORK=<dir> -P cli_conventions.cmake
# DESIGN.md's exit contract where a result can be non-finite: a non-finite result is never a
# success. `control` at a state with a huge eta_bar: its JSON still goes to stdout (nulls show
# which quantities overflowed), one line on stderr names the first, and the exit code is 3.
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
set(_state "${WORK}/huge-eta.json")
file(WRITE "${_state}" [=[{"t": 7.25, "x": [0.1, -0.2, 0.3, 0.4, 1.1, 0.05, -0.02],
  "g_r": [0.5, 0.1, 0.2], "alpha": [0.3, -1.0], "beta": 0.7,
  "eta_bar": 1e300, "eta_bar_dot": 0.01, "theta_bar": 0.25}
]=])
execute_process(COMMAND "${EXE}" control "${ROOT}/data/scenarios/paper-section5-nominal.toml"
                        --state "${_state}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 3 OR NOT out MATCHES "\"u\": \\[" OR NOT err MATCHES "^[^\n]*huge-eta.json: \\(state\\): [^\n]* is not finite at this state[^\n]*\n$")
  message(FATAL_ERROR "control at a huge eta_bar: exit ${rc}, stdout '${out}', stderr '${err}'")
endif()
# The same state with eta_bar = 0.2 is an ordinary success: exit 0, nothing on stderr.
file(READ "${_state}" _text)
string(REPLACE "1e300" "0.2" _text "${_text}")
file(WRITE "${_state}" "${_text}")
execute_process(COMMAND "${EXE}" control "${ROOT}/data/scenarios/paper-section5-nominal.toml"
                        --state "${_state}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT err STREQUAL "" OR out MATCHES "null")
  message(FATAL_ERROR "control at eta_bar = 0.2: exit ${rc}, stdout '${out}', stderr '${err}'")
endif()
