# The branch and bound and the paver on toy functions of known minimum, the enclosure forms
# against MPFR at sampled points (interval: rounding modes, which valgrind does not honour).
skateproof_test(bnb_test SOURCES search_test.cpp forms_test.cpp paver_test.cpp
                LIBS skateproof::bnb PkgConfig::MPFR LABELS "bnb;interval")
