#pragma once
/// The text of a result message between the ranks of one MPI job (dist/transport.hpp): words
/// separated by spaces, doubles as the hex of their exact bits (both ends are the same build, so
/// a value comes back bit for bit), "-" for an absent optional value. The wire formats of the
/// results themselves live beside their types (certify/table.hpp, certify/paving.hpp,
/// campaign/records.hpp).
#include <bit>
#include <cstdint>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>

#include "skateproof/io/hash.hpp"

namespace skateproof::io {

/// A double as the 16 hex digits of its bits.
inline std::string wire_bits(double x) { return hex64(std::bit_cast<std::uint64_t>(x)); }
/// An optional double: wire_bits, or "-".
inline std::string wire_bits(const std::optional<double>& x) {
  return x ? wire_bits(*x) : std::string("-");
}

/// Reads the words of one message in order. A message is written by this program, so a short
/// or malformed one is a bug (std::logic_error), not bad input.
class WireReader {
 public:
  explicit WireReader(const std::string& s) : is_(s) {}
  std::string word() {
    std::string w;
    if (!(is_ >> w)) throw std::logic_error("distribute: short result message");
    return w;
  }
  double real() { return from_bits(word()); }
  std::optional<double> maybe() {
    const std::string w = word();
    if (w == "-") return std::nullopt;
    return from_bits(w);
  }
  unsigned long long whole() { return std::stoull(word()); }
  /// True when every word was read: a message with words left over is malformed too.
  bool done() {
    std::string w;
    return !(is_ >> w);
  }

 private:
  static double from_bits(const std::string& w) {
    const auto u = parse_hex64(w);
    if (!u) throw std::logic_error("distribute: malformed number in a result message");
    return std::bit_cast<double>(*u);
  }
  std::istringstream is_;
};

}  // namespace skateproof::io
