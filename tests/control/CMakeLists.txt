skateproof_test(control_test SOURCES controller_test.cpp controller_file_test.cpp
                LIBS skateproof::control skateproof::sim skateproof::campaign)
target_compile_definitions(control_test PRIVATE SKATEPROOF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
