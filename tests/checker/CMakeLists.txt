# The checker's tests. They may use the writer and the certifier (to make genuine
# certificates); the checker library itself never does. The writer's source is compiled
# into checker_test directly so that the format tests do not depend on the rest of the
# certify layer.
skateproof_test(checker_test
  SOURCES det_hg_test.cpp det_closed_test.cpp format_test.cpp coverage_test.cpp norm_claim_test.cpp
          ${PROJECT_SOURCE_DIR}/src/skateproof/certify/certificate.cpp
  LIBS skateproof::checker skateproof::model)
target_compile_definitions(checker_test PRIVATE SKATEPROOF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# genuine certificates from the branch and bound (~45 s).
if(TARGET skateproof::appendix)
  skateproof_test(checker_kappa_test
    SOURCES kappa_test.cpp
    LIBS skateproof::checker skateproof::appendix skateproof::certify skateproof::model
    LABELS slow)
  target_compile_definitions(checker_kappa_test PRIVATE SKATEPROOF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
# controller (22)'s records (kappa22, rho22) from a genuine small certificate (~5 s in all).
if(TARGET skateproof::appendix)
  skateproof_test(checker_kappa22_test
    SOURCES kappa22_test.cpp
    LIBS skateproof::checker skateproof::appendix skateproof::certify skateproof::model)
  target_compile_definitions(checker_kappa22_test PRIVATE SKATEPROOF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
if(TARGET skateproof::certify)
  skateproof_test(checker_mutation_test
    SOURCES mutation_test.cpp binding_test.cpp
    LIBS skateproof::checker skateproof::certify skateproof::gate skateproof::model
    LABELS slow)
  target_compile_definitions(checker_mutation_test PRIVATE SKATEPROOF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
