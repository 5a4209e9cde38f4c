# The validated integrator on known solutions (a few seconds): interval code, label interval.
skateproof_test(validated_test SOURCES lohner_test.cpp closed_loop_test.cpp tape_test.cpp
                LIBS skateproof::validated skateproof::io PkgConfig::MPFR LABELS interval)
target_compile_definitions(validated_test PRIVATE SKATEPROOF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# simulate --validated (docs/validated.md): a short Sec. V run on model (10) encloses its horizon
# (exit 0); the physical plant is refused as bad input (exit 2, one line).
add_test(NAME simulate:validated-short
         COMMAND ${CMAKE_COMMAND} -DEXPECT=0
                 "-DCMD=$<TARGET_FILE:skateproof>|simulate|${CMAKE_CURRENT_SOURCE_DIR}/section5-model10.toml|--validated|--t-end|0.05"
                 "-DMATCH=validated: [0-9]+ steps, horizon 0.05 of 0.05 s, pose width at the end [0-9.e+-]+ m"
                 -P ${PROJECT_SOURCE_DIR}/checks/expect_exit.cmake)
add_test(NAME simulate:validated-refuses-physical
         COMMAND ${CMAKE_COMMAND} -DEXPECT=2
                 "-DCMD=$<TARGET_FILE:skateproof>|simulate|${PROJECT_SOURCE_DIR}/data/scenarios/paper-section5-nominal.toml|--validated"
                 "-DMATCH=paper-section5-nominal.toml: plant: --validated: the plant is physical"
                 -P ${PROJECT_SOURCE_DIR}/checks/expect_exit.cmake)
set_tests_properties(simulate:validated-short simulate:validated-refuses-physical PROPERTIES
                     LABELS "validated;interval" TIMEOUT 60)
# What simulate --validated writes (validated/band.hpp): outward decimals (GMP), and the CSV of
# a 0.02 s run on the Sec. V scenario on model (10) with the float run inside its band (~2 s).
skateproof_test(validated_band_test SOURCES band_test.cpp
                LIBS skateproof::validated skateproof::io PkgConfig::GMP LABELS "validated;interval;cli")
target_compile_definitions(validated_band_test PRIVATE SKATEPROOF_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           SKATEPROOF_BINARY="$<TARGET_FILE:skateproof>"
                           SKATEPROOF_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}")
add_dependencies(validated_band_test skateproof)
# simulate --validated with an --out that is a file: bad input before any work (exit 2, one line).
add_test(NAME simulate:validated-bad-out
         COMMAND ${CMAKE_COMMAND} -DEXPECT=2
                 "-DCMD=$<TARGET_FILE:skateproof>|simulate|${CMAKE_CURRENT_SOURCE_DIR}/section5-model10.toml|--validated|--out|${PROJECT_SOURCE_DIR}/data/examples/state.json"
                 "-DMATCH=^[^\n]*state.json: --out: exists and is not a directory\n$"
                 -P ${PROJECT_SOURCE_DIR}/checks/expect_exit.cmake)
set_tests_properties(simulate:validated-bad-out PROPERTIES LABELS "validated;cli" TIMEOUT 60)
