# The project's own CI gate: `skateproof check` over data/params, in CTest.
# Every shipped set must pass; the sets in data/params/invalid/ must fail with the exact
# exit code (1 violated / below margin, 2 malformed), so CI proves the gate can fail.
# The include graph runs one way (checks/layers.cmake); the fixture in layers-bad/ (an upward
# include, and the checker including the formulas) must be refused, so the check can fail.
add_test(NAME layers:include-graph
         COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR}/src/skateproof
                 -DDOC=${PROJECT_SOURCE_DIR}/docs/architecture.md
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/layers.cmake)
add_test(NAME layers:must-fail
         COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_CURRENT_SOURCE_DIR}/layers-bad
                 -DDOC=${CMAKE_CURRENT_SOURCE_DIR}/layers-bad/architecture.md
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/layers.cmake)
set_tests_properties(layers:must-fail PROPERTIES PASS_REGULAR_EXPRESSION
  "certify/upward.hpp \\(certify\\) includes sim/closed_loop.hpp.*checker/shared.hpp includes transverse.*architecture.md: certify/ uses 'model', the code includes 'sim'.*no row for the layer checker/")
set_tests_properties(layers:include-graph layers:must-fail PROPERTIES LABELS layers TIMEOUT 60)

if(NOT TARGET skateproof)
  return()
endif()
set(_data ${PROJECT_SOURCE_DIR}/data)
set(_expect ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)

file(GLOB _shipped CONFIGURE_DEPENDS ${_data}/params/*.toml)
# gate:pass certifies afresh (~0.1 s a set); gate:ci is the gate exactly as CI runs it, which
# verifies the committed certificate with the independent checker (tens of seconds, the same
# work as proofs/' certificate_<set> test, hence the same label 'certificate').
foreach(f IN LISTS _shipped)
  get_filename_component(stem ${f} NAME_WE)
  add_test(NAME gate:pass:${stem} COMMAND skateproof check --certify ${f})
  set_tests_properties(gate:pass:${stem} PROPERTIES LABELS gate TIMEOUT 60)
  add_test(NAME gate:ci:${stem} COMMAND skateproof check ${f})
  set_tests_properties(gate:ci:${stem} PROPERTIES LABELS certificate TIMEOUT 600)
endforeach()

# name, file, expected exit code, regex the one-line reason must match
function(gate_must_fail name file code match)
  add_test(NAME gate:fail:${name}
           COMMAND ${CMAKE_COMMAND} -DEXPECT=${code} "-DCMD=$<TARGET_FILE:skateproof>|check|${file}"
                   "-DMATCH=${match}" -P ${_expect})
  set_tests_properties(gate:fail:${name} PROPERTIES LABELS gate TIMEOUT 60)
endfunction()
gate_must_fail(sign-change ${_data}/params/invalid/sign-change.toml 1
               "sign-change.toml: FAIL: transversality violated.*case mu=.*det H_g_bar > 0 at.*< 0 at")
gate_must_fail(margin-too-high ${_data}/params/invalid/margin-too-high.toml 1
               "margin-too-high.toml: FAIL: .*below min_margin 0.01")
gate_must_fail(malformed ${_data}/params/invalid/malformed.toml 2
               "malformed.toml: transverse.eps4: expected a number")

# The Appendix regime gate ([gate] appendix = "proven"): the Sec. V set with it is transverse
# but outside (κ|ε5| ≥ 6 at a verified point): exit 1; the proven-regime set passes with its
# κ|ε5| in the JUnit case; and a current certificate with records for that question decides
# from the re-verified records, with no bounds computed.
gate_must_fail(outside-regime ${_data}/params/invalid/outside-regime.toml 1
               "outside-regime.toml: FAIL: outside the proven Appendix regime for .*paper-section5.toml: outside: kappa [|]eps5[|] >= 6.0[0-9]* >= 1 at a verified point")
add_test(NAME gate:appendix-proven
         COMMAND ${CMAKE_COMMAND} -DEXPECT=0
                 "-DCMD=$<TARGET_FILE:skateproof>|check|--certify|${_data}/params/proven-regime.toml|--junit|${CMAKE_CURRENT_BINARY_DIR}/gate-regime.xml"
                 "-DMATCH=proven-regime.toml: ok: .*Appendix regime for .*proven-regime.toml: proven: kappa [|]eps5[|] <= 0.40[0-9]* < 1 .*[(]computed now[)]"
                 -DFILE=${CMAKE_CURRENT_BINARY_DIR}/gate-regime.xml
                 "-DFILE_MATCH=<property name=\"kappa_eps5_upper\" value=\"0.40[0-9]*\"/>"
                 -P ${_expect})
set_tests_properties(gate:appendix-proven PROPERTIES LABELS gate TIMEOUT 120)
add_test(NAME gate:appendix-records
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:skateproof> -DROOT=${PROJECT_SOURCE_DIR}
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/regime-work -DEXPECT_SCRIPT=${_expect}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/regime_records.cmake)
set_tests_properties(gate:appendix-records PROPERTIES LABELS "gate;certificate" TIMEOUT 300)

# JUnit: a good and a bad set together give exit 1 and one <failure> in the XML.
add_test(NAME gate:junit
         COMMAND ${CMAKE_COMMAND} -DEXPECT=1
                 "-DCMD=$<TARGET_FILE:skateproof>|check|--certify|${_data}/params/paper-section5.toml|${_data}/params/invalid/sign-change.toml|--junit|${CMAKE_CURRENT_BINARY_DIR}/gate-junit.xml"
                 -DFILE=${CMAKE_CURRENT_BINARY_DIR}/gate-junit.xml
                 "-DFILE_MATCH=tests=\"2\" failures=\"1\".*<system-out>.*paper-section5.toml: ok.*<failure message=\".*sign-change.toml: FAIL"
                 -P ${_expect})
set_tests_properties(gate:junit PROPERTIES LABELS gate TIMEOUT 60)

# Tables: regenerate the small grid's table and compare with the committed one.
# Run with 1 and 2 threads: the table must not depend on the thread count.
foreach(n 1 2)
  add_test(NAME table:small:threads${n}
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:skateproof> -DGRID=${_data}/grids/small.toml
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/tables${n} -DTHREADS=${n}
                   -DEXPECTED=${_data}/tables/small.csv
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/table_compare.cmake)
  set_tests_properties(table:small:threads${n} PROPERTIES LABELS "gate;table" TIMEOUT 60)
endforeach()
# A malformed grid is bad input: exit 2 and one line.
add_test(NAME table:bad-grid
         COMMAND ${CMAKE_COMMAND} -DEXPECT=2
                 "-DCMD=$<TARGET_FILE:skateproof>|table|${CMAKE_CURRENT_SOURCE_DIR}/bad-grid.toml|--out|${CMAKE_CURRENT_BINARY_DIR}"
                 "-DMATCH=bad-grid.toml: grid.eps2.count: expected an integer" -P ${_expect})
set_tests_properties(table:bad-grid PROPERTIES LABELS "gate;table" TIMEOUT 60)

# Certificates: a stale one (params file edited) is not used, the set is certified instead;
# a tampered one (claimed L changed) fails the gate with exit 1.
add_test(NAME gate:certificate-stale-or-tampered
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:skateproof> -DROOT=${PROJECT_SOURCE_DIR}
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cert-work -DEXPECT_SCRIPT=${_expect}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/certificate_cases.cmake)
set_tests_properties(gate:certificate-stale-or-tampered PROPERTIES LABELS gate TIMEOUT 60)

# Maps: regenerate the small slice's map with 1 and 2 threads and compare its
# cells with the committed CSV exactly; a malformed slice is bad input (exit 2, one line).
foreach(n 1 2)
  add_test(NAME map:small:threads${n}
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:skateproof> -DSLICE=${_data}/slices/small.toml
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/maps${n}/small -DTHREADS=${n}
                   -DEXPECTED=${_data}/maps/small.csv
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/map_compare.cmake)
  set_tests_properties(map:small:threads${n} PROPERTIES LABELS "gate;map" TIMEOUT 120)
endforeach()
add_test(NAME map:bad-slice
         COMMAND ${CMAKE_COMMAND} -DEXPECT=2
                 "-DCMD=$<TARGET_FILE:skateproof>|map|${CMAKE_CURRENT_SOURCE_DIR}/bad-slice.toml|--out|${CMAKE_CURRENT_BINARY_DIR}/bad-slice|--no-plots"
                 "-DMATCH=bad-slice.toml: refine.max_depth: expected an integer in \\[1, 20\\]" -P ${_expect})
set_tests_properties(map:bad-slice PROPERTIES LABELS "gate;map" TIMEOUT 60)
# Ctrl-C keeps what is done: table and map, sent SIGINT mid-run, exit 3 and keep every finished
# row and decided cell exactly as the committed outputs have them.
add_test(NAME cli:interrupt-keeps-results
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/interrupt_cases.sh $<TARGET_FILE:skateproof>
                 ${_data} ${CMAKE_CURRENT_BINARY_DIR}/interrupt-work)
set_tests_properties(cli:interrupt-keeps-results PROPERTIES LABELS "gate;table;map" TIMEOUT 120)

# Monte-Carlo (proofs/appendix-bounds.md §8): the short sharp-regime campaign passes with all
# four finite-window bounds claimed, and must fail, naming the violating runs and their seeds,
# with a deliberately wrong bound (κ replaced by −40κ: the claimed z_g bound collapses) and
# with a broken controller (−K_g in step 1 against the bounds of +K_g).
set(_mc ${CMAKE_CURRENT_SOURCE_DIR}/campaigns/short-proven.toml)
foreach(_case ok wrong-bound broken-controller)
  if(_case STREQUAL "ok")
    set(_code 0)
    set(_hook "")
    set(_match "runs: 4 of 4 finished, 4 ok")
  elseif(_case STREQUAL "wrong-bound")
    set(_code 1)
    set(_hook "|--test-hook|kappa-scale=-40")
    set(_match "VIOLATION: run [0-9]+ seed [0-9a-f]+ .*z_g observed/bound")
  else()
    set(_code 1)
    # One run is enough (each of the four violates, |z_g| up to 16x its bound): the cheapest.
    set(_hook "|--test-hook|negate-K_g|--shard|4/4")
    set(_match "VIOLATION: run [0-9]+ seed [0-9a-f]+ ")
  endif()
  set(_out ${CMAKE_CURRENT_BINARY_DIR}/mc-${_case})
  add_test(NAME montecarlo:${_case}
           COMMAND ${CMAKE_COMMAND} -E rm -rf ${_out})
  add_test(NAME montecarlo:${_case}:run
           COMMAND ${CMAKE_COMMAND} -DEXPECT=${_code}
                   "-DCMD=$<TARGET_FILE:skateproof>|montecarlo|${_mc}|--out|${_out}|--threads|2${_hook}"
                   "-DMATCH=${_match}" -P ${_expect})
  set_tests_properties(montecarlo:${_case} PROPERTIES LABELS montecarlo FIXTURES_SETUP mc-${_case})
  set_tests_properties(montecarlo:${_case}:run PROPERTIES LABELS "montecarlo;slow" TIMEOUT 300
                       FIXTURES_REQUIRED mc-${_case})
endforeach()

# The verdict does not depend on the integrator tolerance (issue 26): a 1-run cut of
# data/campaigns/proven-regime.toml exits 0 at abs_tol = rel_tol = 1e-5, 1e-6 and 1e-8 (the old
# fixed slack gave exit 1 at 1e-5 and 1e-6), its run above the x4 bound refereed as attained
# within the estimated error (docs/campaigns.md). About 6 s of CPU.
add_test(NAME montecarlo:tolerance-independent
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:skateproof> -DROOT=${PROJECT_SOURCE_DIR}
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/mc-tolerance
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/montecarlo_tolerance.cmake)
# Over 120 s under ASan: slow, so the sanitizer pass skips it (the refereeing's unit tests in
# tests/campaign run there).
set_tests_properties(montecarlo:tolerance-independent PROPERTIES LABELS "montecarlo;slow" TIMEOUT 300)

# montecarlo --validated (issue 26) on checks/campaigns/validated-cut.toml: 1 run of 0.03 s
# through the validated integrator (about 3 s of CPU each; slow: the ASan pass skips them).
#   honest:    x4, x5 hold on the enclosures; z_g, g~ unresolved (kappa (|eps5| + delta) < 1
#              is not proven at delta = |z_xi(t1)| ~ 0.75), exit 3;
#   violated:  kappa scaled by -40 (a deliberately wrong bound): z_g proven violated, exit 1;
#   stopped:   a 10-step budget for the validated run: unresolved, naming the run, exit 3;
#   bad-n:     N not a whole number in [0, runs], exit 2 (before any work).
set(_vc ${CMAKE_CURRENT_SOURCE_DIR}/campaigns/validated-cut.toml)
foreach(_case honest violated stopped bad-n bad-range)
  set(_args "|--validated|1")
  if(_case STREQUAL "honest")
    set(_code 3)
    set(_match "x4_tilde: 1 holds, 0 attained within w, 0 violated, 0 unresolved.*x5_tilde: 1 holds.*VALIDATED UNRESOLVED: run 0 seed [0-9a-f]+: z_g: precondition not proven")
  elseif(_case STREQUAL "violated")
    set(_code 1)
    set(_args "${_args}|--test-hook|kappa-scale=-40")
    set(_match "VALIDATED VIOLATION: run 0 seed [0-9a-f]+: z_g above its bound by at least [0-9.]+ .*a proven counterexample")
  elseif(_case STREQUAL "stopped")
    set(_code 3)
    set(_args "${_args}|--test-hook|validated-max-steps=10")
    set(_match "VALIDATED UNRESOLVED: run 0 seed [0-9a-f]+: x4_tilde: the validated run stopped: step budget reached \\(validated horizon")
  elseif(_case STREQUAL "bad-n")
    set(_code 2)
    set(_args "|--validated|nan")
    set(_match "--validated: nan: expected a whole number of runs in \\[0, 2\\]")
  else()
    set(_code 2)
    set(_args "|--validated|3")
    set(_match "--validated: 3: must be in \\[0, 2\\]")
  endif()
  set(_out ${CMAKE_CURRENT_BINARY_DIR}/mc-validated-${_case})
  add_test(NAME montecarlo:validated-${_case}:clean COMMAND ${CMAKE_COMMAND} -E rm -rf ${_out})
  add_test(NAME montecarlo:validated-${_case}
           COMMAND ${CMAKE_COMMAND} -DEXPECT=${_code}
                   "-DCMD=$<TARGET_FILE:skateproof>|montecarlo|${_vc}|--out|${_out}|--threads|2${_args}"
                   "-DMATCH=${_match}" -P ${_expect})
  set_tests_properties(montecarlo:validated-${_case}:clean PROPERTIES LABELS montecarlo
                       FIXTURES_SETUP mc-validated-${_case})
  set(_labels "montecarlo;slow")
  if(_case MATCHES "^bad")
    set(_labels montecarlo)
  endif()
  set_tests_properties(montecarlo:validated-${_case} PROPERTIES LABELS "${_labels}" TIMEOUT 120
                       FIXTURES_REQUIRED mc-validated-${_case})
endforeach()
# --validated is refused under MPI (one line, exit 2, before any work): label mpi.
if(SKATEPROOF_MPI AND MPIEXEC_EXECUTABLE)
  add_test(NAME mpi:montecarlo-validated-refused
           COMMAND ${CMAKE_COMMAND} -DEXPECT=2
                   "-DCMD=${MPIEXEC_EXECUTABLE}|--oversubscribe|-np|2|$<TARGET_FILE:skateproof>|montecarlo|${_vc}|--out|${CMAKE_CURRENT_BINARY_DIR}/mc-validated-mpi|--validated|1"
                   "-DMATCH=--validated: not under MPI" -P ${_expect})
  set_tests_properties(mpi:montecarlo-validated-refused PROPERTIES LABELS mpi TIMEOUT 60
                       ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
endif()

# A non-finite result is never a success (exit 3, one line on stderr): control at a huge eta_bar.
add_test(NAME cli:non-finite-is-not-success
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:skateproof> -DROOT=${PROJECT_SOURCE_DIR}
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli-work
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_conventions.cmake)
set_tests_properties(cli:non-finite-is-not-success PROPERTIES LABELS cli TIMEOUT 60)

# Undecided is said exactly (underflow, box or time budget), and eps ~ 1e100 is scaled.
add_test(NAME cli:certify-undecided-reasons
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:skateproof> -DEXPECT_SCRIPT=${_expect}
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/undecided-work
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/certify_undecided.cmake)
# ~60 s (the eps ~ 1e100 set: 30 ms a box), hence slow: the sanitizer pass skips it.
set_tests_properties(cli:certify-undecided-reasons PROPERTIES LABELS "cli;gate;slow" TIMEOUT 300)

# The exit-code contract for the usual mistakes (--out a file or /proc/self, a directory as a
# certificate, a mistyped subcommand, out-of-range options) and hostile output paths.
add_test(NAME cli:exit-codes
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:skateproof> -DROOT=${PROJECT_SOURCE_DIR}
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli-exit-codes
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_exit_codes.cmake)
set_tests_properties(cli:exit-codes PROPERTIES LABELS cli TIMEOUT 300)

# Refusals that once were successes: export-coq on a violated or undecided set or with another
# file's certificate, verify-certificate --params on an invalid file, det H_xi underflowing,
# NaN / negative / wrapped option values, a grid with a repeated mu.
include(${CMAKE_CURRENT_SOURCE_DIR}/cli_refusals_tests.cmake)

# README.md: every command block runs in a scratch copy of the repository and must print what
# the README shows, timings masked (checks/readme.cmake); an altered copy must be refused.
foreach(_mode run must-fail)
  set(_mf OFF)
  if(_mode STREQUAL "must-fail")
    set(_mf ON)
  endif()
  add_test(NAME readme:${_mode}
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:skateproof> -DROOT=${PROJECT_SOURCE_DIR}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/readme-${_mode} -DMUST_FAIL=${_mf}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/readme.cmake)
  set_tests_properties(readme:${_mode} PROPERTIES LABELS readme TIMEOUT 300)
endforeach()

# Every other doc the same way, one test each (doc:<path>): docs/*.md, proofs/README.md,
# data/*/README.md, examples/ and its folders' README.md. A doc without command blocks still has
# its links checked and every sh/console/bash block must be run or marked skip with a reason.
file(GLOB _docs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/docs/*.md ${PROJECT_SOURCE_DIR}/proofs/README.md
     ${PROJECT_SOURCE_DIR}/data/*/README.md ${PROJECT_SOURCE_DIR}/examples/README.md
     ${PROJECT_SOURCE_DIR}/examples/*/README.md)
foreach(_doc IN LISTS _docs)
  file(RELATIVE_PATH _rel ${PROJECT_SOURCE_DIR} ${_doc})
  string(REPLACE "/" "_" _slug "${_rel}")
  add_test(NAME doc:${_rel}
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:skateproof> -DROOT=${PROJECT_SOURCE_DIR}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/doc-${_slug} -DREADME=${_doc} -DALLOW_NONE=ON
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/readme.cmake)
  set_tests_properties(doc:${_rel} PROPERTIES LABELS readme TIMEOUT 300)
endforeach()

# MPI runs against one process (label mpi).
include(${CMAKE_CURRENT_SOURCE_DIR}/mpi_tests.cmake)

# The design search (docs/design.md): a small spec's front, each point re-checked alone; a bad
# spec is one line and exit 2.
add_test(NAME design:small-front
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:skateproof>
                 -DSPEC=${PROJECT_SOURCE_DIR}/tests/design/small-spec.toml
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/design-small -P ${CMAKE_CURRENT_SOURCE_DIR}/design.cmake)
set_tests_properties(design:small-front PROPERTIES LABELS design TIMEOUT 300
                     FIXTURES_SETUP design-small)
if(SKATEPROOF_MPI AND MPIEXEC_EXECUTABLE)
  add_test(NAME design:mpi
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:skateproof>
                   -DSPEC=${PROJECT_SOURCE_DIR}/tests/design/small-spec.toml
                   -DMPIEXEC=${MPIEXEC_EXECUTABLE} -DREF=${CMAKE_CURRENT_BINARY_DIR}/design-small
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/design-mpi
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/design.cmake)
  # OpenMPI refuses to run as root unless told (checks/mpi_tests.cmake).
  set_tests_properties(design:mpi PROPERTIES LABELS "design;mpi" TIMEOUT 300
                       FIXTURES_REQUIRED design-small
                       ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
endif()
add_test(NAME design:bad-spec
         COMMAND ${CMAKE_COMMAND} -DEXPECT=2
                 "-DCMD=$<TARGET_FILE:skateproof>|design|${CMAKE_CURRENT_SOURCE_DIR}/design-bad.toml|--out|${CMAKE_CURRENT_BINARY_DIR}/design-bad"
                 "-DMATCH=design-bad.toml: constraints.rho: must be > 0 and < 1" -P ${_expect})
set_tests_properties(design:bad-spec PROPERTIES LABELS design TIMEOUT 60)
