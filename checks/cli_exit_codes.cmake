# cmake -DEXE=<skateproof> -DROOT=<repo> -DWORK=<dir> -P cli_exit_codes.cmake
# The exit-code contract (docs/, DESIGN.md: 0 success, 1 violated, 2 bad input or usage,
# 3 undecided or incomplete, 4 a bug) for the usual user mistakes: each case must give its code,
# one line on stderr that matches, and no output written. Output paths that a shell would
# misread (a quote, $(...), spaces, a newline) must work, and run nothing.
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
set(_failures "")

# expect(<name> <code> <stderr regex> <arg>...)
function(expect name code match)
  execute_process(COMMAND "${EXE}" ${ARGN} WORKING_DIRECTORY "${ROOT}"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL code OR NOT err MATCHES "${match}")
    set(_failures "${_failures}\n${name}: exit ${rc} (want ${code}), stderr '${err}'" PARENT_SCOPE)
  endif()
endfunction()

set(_scen "${ROOT}/data/scenarios/paper-section5-nominal.toml")
set(_camp "${ROOT}/data/campaigns/paper-section5.toml")
file(WRITE "${WORK}/a-file" "not a directory\n")

# --out that cannot be an output directory: refused before any work, exit 2, one line.
expect(simulate-out-is-file 2 "a-file: --out: exists and is not a directory\n$"
       simulate "${_scen}" --out "${WORK}/a-file")
expect(montecarlo-out-is-file 2 "a-file: --out: exists and is not a directory\n$"
       montecarlo "${_camp}" --out "${WORK}/a-file")
expect(table-out-proc-self 2 "/proc/self: --out: cannot write in this directory"
       table "${ROOT}/data/grids/small.toml" --out /proc/self)
expect(map-out-proc-self 2 "/proc/self/map: --out: cannot write in /proc/self"
       map "${ROOT}/data/slices/small.toml" --out /proc/self/map --no-plots)
expect(merge-out-is-file 2 "a-file: --out: exists and is not a directory\n$"
       merge "${WORK}/a-file" --out "${WORK}/a-file")
expect(export-coq-out-is-file 2 "a-file: --out: exists and is not a directory\n$"
       export-coq "${ROOT}/data/params/paper-section5.toml" --out "${WORK}/a-file")
# A directory where a file is expected.
expect(verify-certificate-directory 2 "not a regular file"
       verify-certificate "${WORK}")
expect(verify-params-directory 2 "not a regular file"
       verify-certificate "${ROOT}/proofs/certificates/paper-section5.cert" --params "${WORK}")
# Every TOML reader goes through io's one parse path: a key path of 60 000 parts (which once
# overflowed toml++'s stack) is one line and exit 2 in each, the checker's own reader included.
set(_deep "${ROOT}/tests/fuzz/regressions")
set(_too_deep ": \\(file\\): a key path has more than 64 parts\n$")
foreach(_kind dotted-key table-header)
  expect(params-deep-${_kind} 2 "^[^\n]*deep-${_kind}.toml${_too_deep}"
         certify "${_deep}/params/deep-${_kind}.toml")
  expect(grid-deep-${_kind} 2 "^[^\n]*deep-${_kind}.toml${_too_deep}"
         table "${_deep}/grid/deep-${_kind}.toml" --out "${WORK}/deep-table")
  expect(slice-deep-${_kind} 2 "^[^\n]*deep-${_kind}.toml${_too_deep}"
         map "${_deep}/slice/deep-${_kind}.toml" --out "${WORK}/deep-map" --no-plots)
  expect(checker-params-deep-${_kind} 2 "^[^\n]*deep-${_kind}.toml${_too_deep}"
         verify-certificate "${ROOT}/proofs/certificates/paper-section5.cert"
         --params "${_deep}/checker_params/deep-${_kind}.toml")
  expect(scenario-deep-${_kind} 2 "^[^\n]*deep-${_kind}.toml${_too_deep}"
         simulate "${_deep}/scenario/deep-${_kind}.toml" --out "${WORK}/deep-sim" --no-plots)
endforeach()
foreach(_d deep-table deep-map deep-sim)
  if(EXISTS "${WORK}/${_d}")
    set(_failures "${_failures}\na refused deep-key command wrote ${WORK}/${_d}")
  endif()
endforeach()
# Usage: a mistyped subcommand names the nearest one; ranges say what they accept.
expect(mistyped-subcommand 2 "unknown subcommand 'certfy'; did you mean 'certify'\\?" certfy x)
expect(tolerance-zero 2 "--tolerance: must be >= 1e-09 and <= 1, got 0"
       certify "${ROOT}/data/params/paper-section5.toml" --tolerance 0)
expect(threads-negative 2 "--threads: must be a whole number from 0 to 4096, got '-1'"
       certify "${ROOT}/data/params/paper-section5.toml" --threads -1)
expect(threads-huge 2 "--threads: must be a whole number from 0 to 4096, got '1e300'"
       table "${ROOT}/data/grids/small.toml" --threads 1e300)
# A non-finite trajectory (absurd integrator tolerances) is no result: exit 3, never "0.0000".
file(READ "${_scen}" _text)
string(REPLACE "\"../" "\"${ROOT}/data/" _text "${_text}")
string(REGEX REPLACE "abs_tol = [^\n]*" "abs_tol = 1e6" _text "${_text}")
string(REGEX REPLACE "rel_tol = [^\n]*" "rel_tol = 1e6" _text "${_text}")
file(WRITE "${WORK}/absurd.toml" "${_text}")
expect(simulate-nonfinite 3 "absurd.toml: \\(result\\): (the trajectory is not finite|the final state is not finite|the run stopped)"
       simulate "${WORK}/absurd.toml" --out "${WORK}/absurd-out" --no-plots)
file(GLOB _left "${WORK}/a-file*")
list(LENGTH _left _n)
if(NOT _n EQUAL 1)
  set(_failures "${_failures}\nrefused commands left files beside a-file: ${_left}")
endif()

# Hostile output paths: gnuplot gets an argument vector, so the plot is made and nothing runs.
set(_odd "${WORK}/it's $(touch pwned) a dir\nwith a newline")
file(MAKE_DIRECTORY "${_odd}")
execute_process(COMMAND "${EXE}" map "${ROOT}/data/slices/small.toml" --out "${_odd}/small"
                WORKING_DIRECTORY "${WORK}" RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT EXISTS "${_odd}/small.csv" OR NOT EXISTS "${_odd}/small.png")
  set(_failures "${_failures}\nmap into an odd directory: exit ${rc}, stderr '${err}'")
endif()
# 2 s of the run make every figure the 70 s run makes (what is tested is the path, not the run).
execute_process(COMMAND "${EXE}" simulate "${_scen}" --t-end 2 --out "${_odd}/sim"
                WORKING_DIRECTORY "${WORK}" RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
file(GLOB _pngs "${_odd}/sim/*.png")
list(LENGTH _pngs _npngs)
if(NOT rc EQUAL 0 OR NOT _npngs EQUAL 6)  # Fig. 2 and Fig. 3a-e
  set(_failures "${_failures}\nsimulate into an odd directory: exit ${rc}, stderr '${err}'")
endif()
if(EXISTS "${WORK}/pwned" OR EXISTS "${ROOT}/pwned")
  set(_failures "${_failures}\na shell ran part of an output path")
endif()

if(_failures)
  message(FATAL_ERROR "exit-code contract broken:${_failures}")
endif()
message("every case gave its exit code and message")
