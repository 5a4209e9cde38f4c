# The validated integrator on known solutions (a few seconds): interval code, label interval.
skateproof_test(validated_test SOURCES lohner_test.cpp LIBS skateproof::validated PkgConfig::MPFR LABELS interval)
