#pragma once
/// Decimal spelling of bounds that stays a bound: a lower bound is rounded down and an upper
/// bound up at the shown number of significant digits (MPFR's %RDg / %RUg on the exact double).
/// A value meant as an estimate, not a bound, uses nearest().
#include <string>

namespace skateproof::io {

std::string lower(double x, int significant = 6);    ///< largest shown decimal <= x
std::string upper(double x, int significant = 6);    ///< smallest shown decimal >= x
std::string nearest(double x, int significant = 6);  ///< round to nearest (estimates only)

/// The shortest decimal that reads back as exactly x (std::to_chars): for values, such as
/// parameters, that must round-trip, not for bounds shown at fewer digits.
std::string shortest(double x);

/// "[lower(lo), upper(hi)]": an interval shown outward.
std::string outward(double lo, double hi, int significant = 6);

}  // namespace skateproof::io
