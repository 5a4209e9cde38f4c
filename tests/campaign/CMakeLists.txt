skateproof_test(campaign_test SOURCES campaign_test.cpp LIBS skateproof::campaign)
target_compile_definitions(campaign_test PRIVATE SKATEPROOF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Runs certify for the predicted bounds (seconds in Release): excluded from the ASan pass.
skateproof_test(campaign_bounds_test SOURCES campaign_bounds_test.cpp LIBS skateproof::campaign
                LABELS slow)
target_compile_definitions(campaign_bounds_test PRIVATE SKATEPROOF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# No silent drop (issue 26): a campaign whose claimed z_g and g~ bounds cannot be checked on its
# runs (kappa (|eps5| + |z_xi(t1)|) >= 1 at the window start) exits 3 and names the runs.
set(_unchecked_out ${CMAKE_CURRENT_BINARY_DIR}/mc-unchecked)
add_test(NAME montecarlo:unchecked-bounds:clean COMMAND ${CMAKE_COMMAND} -E rm -rf ${_unchecked_out})
add_test(NAME montecarlo:unchecked-bounds
         COMMAND ${CMAKE_COMMAND} -DEXPECT=3
                 "-DCMD=$<TARGET_FILE:skateproof>|montecarlo|${CMAKE_CURRENT_SOURCE_DIR}/unchecked-bounds.toml|--out|${_unchecked_out}|--threads|2"
                 "-DMATCH=NOT CHECKED: run 0 seed [0-9a-f]+ .*z_g g_tilde.*3 run\\(s\\) leave a claimed bound unchecked \\(runs 0,1,2\\)"
                 -P ${PROJECT_SOURCE_DIR}/checks/expect_exit.cmake)
set_tests_properties(montecarlo:unchecked-bounds:clean PROPERTIES LABELS montecarlo
                     FIXTURES_SETUP mc-unchecked)
# ~20 s on 2 cores (the runs from |x|, |y| ~ 1000 are stiff): label slow.
set_tests_properties(montecarlo:unchecked-bounds PROPERTIES LABELS "montecarlo;slow" TIMEOUT 120
                     FIXTURES_REQUIRED mc-unchecked)
# Verdicts from enclosures (issue 26): exp_neg against MPFR, the window bounds on Interval, and
# a validated 0.03 s run from z_xi ~ 0 ([slow]: a few seconds, excluded from the ASan pass).
skateproof_test(campaign_validated_test SOURCES validated_test.cpp
                LIBS skateproof::campaign PkgConfig::MPFR)
target_compile_definitions(campaign_validated_test PRIVATE SKATEPROOF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
