# bounds_test runs certify and the suprema of the sharp bounds (about 20 s of CPU: slow).
skateproof_test(bounds_test SOURCES bounds_test.cpp LIBS skateproof::appendix skateproof::model
                LABELS "appendix;slow")
skateproof_test(coupling_test SOURCES coupling_test.cpp LIBS skateproof::appendix skateproof::control
                LABELS appendix)
