# Interval tests depend on hardware rounding modes: label "interval" so that a valgrind
# pass can exclude them (ctest -LE interval); valgrind does not honour rounding modes.
skateproof_test(scalar_test SOURCES autodiff_test.cpp interval_test.cpp interval_eigen_test.cpp
                interval_fold_test.cpp interval_promises_test.cpp
                LIBS skateproof::scalar PkgConfig::MPFR LABELS interval)
# Deliberately built without -frounding-math: documents the unsound constant folding. clang
# warns that this overrides skateproof::scalar's -ffp-model=strict, which is the point here.
set_source_files_properties(interval_fold_test.cpp PROPERTIES COMPILE_OPTIONS
  "-fno-rounding-math;$<$<CXX_COMPILER_ID:Clang>:-Wno-overriding-t-option>")
# Series<C> (taylor.hpp): known series and containment; MPFR enclosures of the exact rationals.
skateproof_test(taylor_test SOURCES taylor_test.cpp LIBS skateproof::scalar LABELS interval)
