skateproof_test(sim_test SOURCES plant_test.cpp closed_loop_test.cpp report_test.cpp output_test.cpp
                LIBS skateproof::sim)
target_compile_definitions(sim_test PRIVATE SKATEPROOF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# simulate: --t-end, --no-plots, --convergence and the CSV rows at a jump (docs/simulate-csv.md).
add_test(NAME cli:simulate
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:skateproof> -DROOT=${PROJECT_SOURCE_DIR}
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/simulate-work
                 -P ${PROJECT_SOURCE_DIR}/checks/simulate_cli.cmake)
set_tests_properties(cli:simulate PROPERTIES LABELS "cli;sim" TIMEOUT 300)
