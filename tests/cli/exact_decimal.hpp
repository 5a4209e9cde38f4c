#pragma once
// Exact comparison of a printed decimal with a double: both become GMP rationals (a decimal
// string and a binary64 value are both exact rationals), so "printed lower bound <= value" is
// decided without any rounding.
#include <gmp.h>

#include <cctype>
#include <optional>
#include <string>

namespace skateproof::testing {

// Sign of (decimal - x), or nullopt when s is not a finite decimal number.
inline std::optional<int> compare_decimal(const std::string& s, double x) {
  std::size_t i = 0;
  bool neg = false;
  if (i < s.size() && (s[i] == '-' || s[i] == '+')) neg = s[i++] == '-';
  std::string digits;
  long exp10 = 0;
  bool any = false, dot = false;
  for (; i < s.size(); ++i) {
    const char c = s[i];
    if (std::isdigit(static_cast<unsigned char>(c))) {
      digits += c;
      any = true;
      if (dot) --exp10;
    } else if (c == '.' && !dot) {
      dot = true;
    } else {
      break;
    }
  }
  if (!any) return std::nullopt;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    std::size_t used = 0;
    try {
      exp10 += std::stol(s.substr(i + 1), &used);
    } catch (...) {
      return std::nullopt;
    }
    i += 1 + used;
  }
  if (i != s.size()) return std::nullopt;
  mpq_t d, v;
  mpq_inits(d, v, nullptr);
  mpz_t num, pow;
  mpz_inits(num, pow, nullptr);
  mpz_set_str(num, digits.c_str(), 10);
  if (neg) mpz_neg(num, num);
  mpz_ui_pow_ui(pow, 10, static_cast<unsigned long>(exp10 < 0 ? -exp10 : exp10));
  if (exp10 >= 0) {
    mpz_mul(num, num, pow);
    mpq_set_z(d, num);
  } else {
    mpq_set_num(d, num);
    mpq_set_den(d, pow);
    mpq_canonicalize(d);
  }
  mpq_set_d(v, x);  // exact
  const int c = mpq_cmp(d, v);
  mpz_clears(num, pow, nullptr);
  mpq_clears(d, v, nullptr);
  return c < 0 ? -1 : c > 0 ? 1 : 0;
}

// The printed text is a lower bound of x: decimal <= x exactly.
inline bool is_lower_bound(const std::string& s, double x) {
  const auto c = compare_decimal(s, x);
  return c && *c <= 0;
}
inline bool is_upper_bound(const std::string& s, double x) {
  const auto c = compare_decimal(s, x);
  return c && *c >= 0;
}

}  // namespace skateproof::testing
