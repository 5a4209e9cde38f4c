skateproof_test(coq_export_test SOURCES export_test.cpp LIBS skateproof::coq skateproof::certify skateproof::model LABELS coq-export)
target_compile_definitions(coq_export_test PRIVATE SKATEPROOF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
