skateproof_test(io_test SOURCES coq_export_test.cpp LIBS skateproof::io skateproof::model LABELS io)
target_compile_definitions(io_test PRIVATE SKATEPROOF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
skateproof_test(io_table_test SOURCES table_test.cpp LIBS skateproof::io skateproof::model LABELS io)
skateproof_test(io_bounds_test SOURCES bounds_test.cpp LIBS skateproof::io skateproof::model LABELS io)
