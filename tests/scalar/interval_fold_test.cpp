// Why the build sets -frounding-math: this file is compiled WITHOUT it (see
// tests/scalar/CMakeLists.txt). g++ then evaluates Interval(1)/Interval(3) at compile
// time in round-to-nearest, so both bounds become RN(1/3): a degenerate interval that
// misses 1/3. Interval code must never be built without -frounding-math.
#include <catch2/catch.hpp>

#include "skateproof/scalar/interval.hpp"

namespace {
// flatten: inline every call, as the optimiser may do in any caller; then g++ sees the
// constants through the rounding code.
[[gnu::flatten]] skateproof::Interval one_third() {
  return skateproof::Interval(1.0) / skateproof::Interval(3.0);
}
}  // namespace

TEST_CASE("without -frounding-math, constant intervals are folded unsoundly", "[interval]") {
  const skateproof::Interval third = one_third();
  const bool degenerate = !(third.lower() < third.upper());
#if defined(SKATEPROOF_FOLD_TEST_EXPECT_SOUND)
  // Built by tests/package as a consumer of the installed package, without -fno-rounding-math:
  // the flags skateproof::scalar hands on must keep the enclosure sound.
  CHECK_FALSE(degenerate);
#elif defined(__GNUC__) && !defined(__clang__) && __GNUC__ == 12 && defined(__OPTIMIZE__) && \
    !defined(__SANITIZE_ADDRESS__)
  // Reproduced with g++ 12.2 at -O1 and -O2 (Debian 12). Under AddressSanitizer the
  // instrumentation keeps g++ from folding the division, so there it is only reported.
  CHECK(degenerate);
#else
  if (degenerate) WARN("this compiler folds intervals without -frounding-math");
#endif
  // The library itself is built with the flag: its run-time self-test still passes.
  CHECK(skateproof::rounding_self_test());
}
