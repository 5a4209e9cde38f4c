skateproof_test(bounds_test SOURCES bounds_test.cpp LIBS skateproof::appendix skateproof::model LABELS appendix)
