# The checker's tests. They may use the writer and the certifier (to make genuine
# certificates); the checker library itself never does.
skateproof_test(checker_test
  SOURCES det_hg_test.cpp format_test.cpp coverage_test.cpp mutation_test.cpp
  LIBS skateproof::checker skateproof::certify skateproof::model)
target_compile_definitions(checker_test PRIVATE SKATEPROOF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
