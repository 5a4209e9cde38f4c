skateproof_test(certify_test SOURCES certify_test.cpp LIBS skateproof::certify LABELS "certify;interval")
