#include "skateproof/io/decimal.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <mpfr.h>

namespace skateproof::io {
namespace {

std::string spell(double x, int significant, char mode) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  mpfr_t m;
  mpfr_init2(m, 53);
  mpfr_set_d(m, x, MPFR_RNDN);  // exact: 53 bits hold every double
  const char fmt[] = {'%', '.', '*', 'R', mode, 'g', '\0'};
  char* out = nullptr;
  const int n = mpfr_asprintf(&out, fmt, significant, m);
  mpfr_clear(m);
  std::string s = n >= 0 && out ? std::string(out, static_cast<std::size_t>(n)) : "nan";
  if (out) mpfr_free_str(out);
  return s;
}

}  // namespace

std::string lower(double x, int significant) { return spell(x, significant, 'D'); }
std::string upper(double x, int significant) { return spell(x, significant, 'U'); }
std::string nearest(double x, int significant) { return spell(x, significant, 'N'); }
std::string shortest(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char b[32];
  const auto r = std::to_chars(b, b + sizeof b, x);
  return std::string(b, r.ptr);
}
std::string outward(double lo, double hi, int significant) {
  return "[" + lower(lo, significant) + ", " + upper(hi, significant) + "]";
}

}  // namespace skateproof::io
