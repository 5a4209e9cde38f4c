skateproof_test(model_test SOURCES params_test.cpp LIBS skateproof::model LABELS model)
target_compile_definitions(model_test PRIVATE SKATEPROOF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
