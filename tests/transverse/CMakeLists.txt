skateproof_test(transverse_test SOURCES transverse_test.cpp first_subsystem_test.cpp symmetry_test.cpp
                LIBS skateproof::transverse LABELS transverse)
skateproof_test(formula_harness_test SOURCES formula_harness_test.cpp
                LIBS skateproof::transverse LABELS "transverse;formula")
