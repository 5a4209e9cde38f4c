skateproof_test(certify_test SOURCES certify_test.cpp LIBS skateproof::certify LABELS "certify;interval")
skateproof_test(table_test SOURCES table_test.cpp LIBS skateproof::certify skateproof::model LABELS certify)
skateproof_test(paving_test SOURCES paving_test.cpp LIBS skateproof::certify skateproof::model LABELS certify)
target_compile_definitions(paving_test PRIVATE SKATEPROOF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
skateproof_test(region_test SOURCES region_test.cpp LIBS skateproof::certify skateproof::model TBB::tbb
                LABELS "certify;interval")
target_compile_definitions(region_test PRIVATE SKATEPROOF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
