skateproof_test(sim_test SOURCES plant_test.cpp closed_loop_test.cpp report_test.cpp
                LIBS skateproof::sim)
target_compile_definitions(sim_test PRIVATE SKATEPROOF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_subdirectory(campaign)
