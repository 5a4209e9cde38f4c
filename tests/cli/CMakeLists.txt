skateproof_test(printed_bounds_test SOURCES printed_bounds_test.cpp
                LIBS skateproof::certify skateproof::model skateproof::campaign cli_map PkgConfig::GMP LABELS print)
target_compile_definitions(printed_bounds_test PRIVATE SKATEPROOF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
skateproof_test(slice_file_test SOURCES slice_file_test.cpp LIBS cli_map LABELS map)
target_compile_definitions(slice_file_test PRIVATE SKATEPROOF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
skateproof_test(printed_cli_test SOURCES printed_cli_test.cpp LIBS PkgConfig::GMP
                nlohmann_json::nlohmann_json LABELS "print;cli")
target_compile_definitions(printed_cli_test PRIVATE SKATEPROOF_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           SKATEPROOF_BINARY="$<TARGET_FILE:skateproof>")
add_dependencies(printed_cli_test skateproof)
