# cmake -DEXE=<skateproof> -DWORK=<dir> -DEXPECT_SCRIPT=expect_exit.cmake -P certify_undecided.cmake
# certify and check say exactly why a set is undecided (exit 3), and scale what they can:
# (1) eps ~ 1e-82: det H_g_bar underflows binary64; the message says so and cites the theorem;
# (2) eps ~ 1e100 with the paper's x = eps3/eps1, z = eps4/(eps1 eps2): certified (exit 0) by
#     the homogeneity of det H_g_bar, not "undecided" by overflow;
# (3) a box budget and (4) a time budget that are reached are named as such;
# (5) the gate's message carries the same reason.
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
function(params name e1 e2 e3 e4)
  file(WRITE "${WORK}/${name}.toml" "[plant]\nm = 50.0\nl = 0.3\nJ = 0.1\nJb = 3.0\n\n"
       "[transverse]\neps1 = ${e1}\neps2 = ${e2}\neps3 = ${e3}\neps4 = ${e4}\neps5 = 0.6\n"
       "eps6 = 0.6\nmu = [0, 1]\nsign_switch = true\n\n[domain]\neta_bar = [-1.0, 1.0]\n")
endfunction()
params(tiny 0.15e-82 2e-82 0.8e-82 -0.64e-82)
params(huge 1.5e99 2.0 8e99 6.4e99)
# near: transverse (z = eps4/(eps1 eps2) = 0.173 > 0.1694, the region's bound at x = 16/3) but thin,
# so a small budget leaves it undecided; certified with the default budget.
params(near 0.15 2.0 0.8 0.052)

function(expect code match)
  execute_process(COMMAND ${CMAKE_COMMAND} -DEXPECT=${code} "-DCMD=${ARGN}" "-DMATCH=${match}"
                          -P "${EXPECT_SCRIPT}" RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "expected exit ${code} and '${match}' from ${ARGN}")
  endif()
endfunction()

expect(3 "undecided: .*below binary64's normal range.*\\(underflow\\).*the set is transverse"
       "${EXE}|certify|${WORK}/tiny.toml|--max-boxes|20000")
expect(0 "Verdict: certified" "${EXE}|certify|${WORK}/huge.toml|--no-constants")
expect(3 "undecided: box budget reached \\(64 boxes per case, --max-boxes\\)"
       "${EXE}|certify|${WORK}/near.toml|--max-boxes|64")
expect(3 "undecided: time budget reached \\(1e-06 s per case, --max-seconds\\)"
       "${EXE}|certify|${WORK}/near.toml|--max-seconds|0.000001")
# The gate with certify's budget flags: the same reason, named with the same flag.
expect(3 "tiny.toml: UNDECIDED: .* not decided: box budget reached \\(20000 boxes per case, --max-boxes\\).*\\(underflow\\)"
       "${EXE}|check|--certify|${WORK}/tiny.toml|--max-boxes|20000")
