skateproof_test(reference_test SOURCES reference_test.cpp LIBS skateproof::reference)
target_compile_definitions(reference_test PRIVATE SKATEPROOF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
