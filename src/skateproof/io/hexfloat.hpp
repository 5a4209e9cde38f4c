#pragma once
/// Exact, locale-independent spelling of doubles: C's `%a` form ("0x1.8p+1", "-0x0p+0"), the
/// one spelling certificates and record files use, written and read with std::to_chars /
/// std::from_chars (printf/strtod depend on the C locale).
#include <charconv>
#include <cmath>
#include <optional>
#include <string>
#include <string_view>

namespace skateproof::io {

/// The shortest hex spelling of a finite x, with the `0x` prefix of `%a`. Non-finite x gives
/// "inf", "-inf" or "nan", which from_hex rejects.
inline std::string to_hex(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char b[64];
  const bool neg = std::signbit(x);
  auto [end, ec] = std::to_chars(b, b + sizeof b, neg ? -x : x, std::chars_format::hex);
  return std::string(neg ? "-0x" : "0x") + std::string(b, static_cast<std::size_t>(end - b));
}

/// Parses `[-]0x<hex digits>[.<hex digits>]p<[+-]exponent>` exactly; nullopt for anything
/// else, including non-finite values and a value that overflows.
inline std::optional<double> from_hex(std::string_view s) {
  bool neg = false;
  if (!s.empty() && s.front() == '-') {
    neg = true;
    s.remove_prefix(1);
  }
  if (s.size() < 3 || s[0] != '0' || (s[1] != 'x' && s[1] != 'X')) return std::nullopt;
  s.remove_prefix(2);
  if (s.empty() || s.front() == '-' || s.front() == '+') return std::nullopt;
  double x = 0;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), x, std::chars_format::hex);
  if (ec != std::errc() || p != s.data() + s.size() || !std::isfinite(x)) return std::nullopt;
  return neg ? -x : x;
}

/// Whether s is exactly the spelling to_hex gives its value (one spelling per value).
inline bool is_canonical_hex(std::string_view s) {
  const auto x = from_hex(s);
  return x && to_hex(*x) == s;
}

}  // namespace skateproof::io
