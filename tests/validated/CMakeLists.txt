# The validated integrator on known solutions (a few seconds): interval code, label interval.
skateproof_test(validated_test SOURCES lohner_test.cpp closed_loop_test.cpp
                LIBS skateproof::validated skateproof::io PkgConfig::MPFR LABELS interval)
target_compile_definitions(validated_test PRIVATE SKATEPROOF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
