# cmake -DEXE=<skateproof> -DROOT=<repo> -DWORK=<dir> -P simulate_cli.cmake
# `simulate`'s overrides and outputs (docs/simulate-csv.md): --t-end ends the run there (and
# out of the chart's range is bad input, exit 2), --no-plots writes no script and no figure,
# the CSV has both one-sided rows at a jump, --convergence names the worst component and its
# threshold and its exit code says the same as its words.
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
set(_sc "${ROOT}/data/scenarios/paper-section5-nominal.toml")

execute_process(COMMAND "${EXE}" simulate "${_sc}" --t-end 6 --no-plots --out "${WORK}/a"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT err STREQUAL "wrote ${WORK}/a (timeseries.csv, summary.txt, summary.json)\n"
   OR NOT out MATCHES "t in \\[0, 6\\]")
  message(FATAL_ERROR "--t-end 6 --no-plots: exit ${rc}, stdout '${out}', stderr '${err}'")
endif()
if(EXISTS "${WORK}/a/plots.gp" OR EXISTS "${WORK}/a/fig3d_torque.png")
  message(FATAL_ERROR "--no-plots: a script or figure was written")
endif()
file(STRINGS "${WORK}/a/timeseries.csv" rows)
list(GET rows 0 header)
list(GET rows -1 last)
if(NOT header MATCHES "^t \\[s\\],side,x \\[m\\]," OR NOT header MATCHES ",tau_psi \\[N m\\],")
  message(FATAL_ERROR "CSV header without units: '${header}'")
endif()
if(NOT last MATCHES "^6,0,")
  message(FATAL_ERROR "--t-end 6: the last row is '${last}'")
endif()
list(FILTER rows INCLUDE REGEX "^5,")
list(LENGTH rows n5)
if(NOT n5 EQUAL 2 OR NOT rows MATCHES "^5,-1,.*;5,1,")
  message(FATAL_ERROR "the jump at t = 5: rows '${rows}'")
endif()

foreach(bad 100 0 -1)
  execute_process(COMMAND "${EXE}" simulate "${_sc}" --t-end ${bad} --out "${WORK}/b${bad}"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 2 OR NOT err MATCHES "^[^\n]*--t-end: must be > 0[^\n]*\n$"
     OR EXISTS "${WORK}/b${bad}/timeseries.csv")
    message(FATAL_ERROR "--t-end ${bad}: exit ${rc}, stdout '${out}', stderr '${err}'")
  endif()
endforeach()

execute_process(COMMAND "${EXE}" simulate "${_sc}" --t-end 2 --no-plots --convergence
                        --out "${WORK}/c"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT out MATCHES "convergence [^\n]*: worst component [a-z_0-9]+, difference [^\n]* at t = [^\n]* s against its threshold [^\n]*: (NOT )?converged\n")
  message(FATAL_ERROR "--convergence: exit ${rc}, stdout '${out}', stderr '${err}'")
endif()
if((out MATCHES "NOT converged" AND NOT rc EQUAL 3) OR (NOT out MATCHES "NOT converged" AND NOT rc EQUAL 0))
  message(FATAL_ERROR "--convergence: exit ${rc} against its words '${out}'")
endif()

find_program(_gnuplot gnuplot)
if(_gnuplot)
  execute_process(COMMAND "${EXE}" simulate "${ROOT}/data/scenarios/paper-section5-saturated.toml"
                          --t-end 6 --out "${WORK}/d"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  foreach(f fig2_reference fig4a_trajectory fig4b_pose_errors fig4c_angles fig4d_torque fig4e_phi_dot)
    if(NOT rc EQUAL 0 OR NOT EXISTS "${WORK}/d/${f}.png" OR NOT EXISTS "${WORK}/d/${f}.svg")
      message(FATAL_ERROR "plots: exit ${rc}, ${f} missing, stderr '${err}'")
    endif()
  endforeach()
  file(READ "${WORK}/d/fig4d_torque.svg" svg)
  if(NOT svg MATCHES "τ_max = 300 N m" OR NOT svg MATCHES "Fig. 4\\(d\\)")
    message(FATAL_ERROR "fig4d_torque.svg: no tau_max line or title")
  endif()
endif()
