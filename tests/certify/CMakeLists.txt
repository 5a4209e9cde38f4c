skateproof_test(certify_test SOURCES certify_test.cpp LIBS skateproof::certify LABELS "certify;interval")
skateproof_test(table_test SOURCES table_test.cpp LIBS skateproof::certify skateproof::model LABELS certify)
skateproof_test(paving_test SOURCES paving_test.cpp LIBS skateproof::certify skateproof::model cli_map
                LABELS certify)
target_compile_definitions(paving_test PRIVATE SKATEPROOF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
skateproof_test(region_test SOURCES region_test.cpp LIBS skateproof::certify skateproof::model cli_map TBB::tbb
                LABELS "certify;interval")
target_compile_definitions(region_test PRIVATE SKATEPROOF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
skateproof_test(map_cell_test SOURCES map_cell_test.cpp LIBS skateproof::certify LABELS certify)
