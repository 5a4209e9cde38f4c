# Runs certify and bounds for two parameter sets (a few seconds): the rest is synthetic.
skateproof_test(design_test SOURCES design_test.cpp LIBS skateproof::design)
target_compile_definitions(design_test PRIVATE SKATEPROOF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
