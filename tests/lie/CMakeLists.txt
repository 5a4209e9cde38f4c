skateproof_test(lie_test SOURCES lie_test.cpp LIBS skateproof::lie Eigen3::Eigen LABELS lie)
