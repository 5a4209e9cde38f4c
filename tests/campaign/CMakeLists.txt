skateproof_test(campaign_test SOURCES campaign_test.cpp LIBS skateproof::campaign)
target_compile_definitions(campaign_test PRIVATE SKATEPROOF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Runs certify for the predicted bounds (seconds in Release): excluded from the ASan pass.
skateproof_test(campaign_bounds_test SOURCES campaign_bounds_test.cpp LIBS skateproof::campaign
                LABELS slow)
target_compile_definitions(campaign_bounds_test PRIVATE SKATEPROOF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
