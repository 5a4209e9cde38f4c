#include "skateproof/certify/map_cell.hpp"

#include <bit>
#include <sstream>
#include <stdexcept>

#include "skateproof/io/hash.hpp"

namespace skateproof::certify {
namespace {

// Doubles travel as their exact bits.
std::string bits(double x) { return io::hex64(std::bit_cast<std::uint64_t>(x)); }

class Fields {
 public:
  explicit Fields(const std::string& s) : is_(s) {}
  std::string word() {
    std::string w;
    if (!(is_ >> w)) throw std::logic_error("distribute: short result message");
    return w;
  }
  double real() {
    const auto u = io::parse_hex64(word());
    if (!u) throw std::logic_error("distribute: malformed number in a result message");
    return std::bit_cast<double>(*u);
  }
  unsigned long long whole() { return std::stoull(word()); }

 private:
  std::istringstream is_;
};

}  // namespace

const char* to_string(CellStatus s) {
  switch (s) {
    case CellStatus::kTransverse:
      return "transverse";
    case CellStatus::kNotTransverse:
      return "not_transverse";
    default:
      return "undecided";
  }
}

std::string encode_cell(const MapCell& c) {
  std::ostringstream o;
  o << c.depth << ' ' << c.ix << ' ' << c.iy << ' ' << bits(c.x_lo) << ' ' << bits(c.x_hi) << ' '
    << bits(c.y_lo) << ' ' << bits(c.y_hi) << ' ' << int(c.status) << ' ' << c.sign << ' '
    << bits(c.margin) << ' ' << bits(c.det_lower) << ' ' << bits(c.alpha_pos[0]) << ' '
    << bits(c.alpha_pos[1]) << ' ' << bits(c.alpha_neg[0]) << ' ' << bits(c.alpha_neg[1]) << ' '
    << c.boxes << ' ' << int(c.by_theorem) << ' ' << int(c.bnb_decided);
  return o.str();
}

MapCell decode_cell(const std::string& s) {
  Fields f(s);
  MapCell c;
  c.depth = int(f.whole());
  c.ix = std::uint32_t(f.whole());
  c.iy = std::uint32_t(f.whole());
  c.x_lo = f.real();
  c.x_hi = f.real();
  c.y_lo = f.real();
  c.y_hi = f.real();
  const auto st = f.whole();
  if (st > 2) throw std::logic_error("distribute: malformed cell status");
  c.status = CellStatus(st);
  c.sign = std::stoi(f.word());
  c.margin = f.real();
  c.det_lower = f.real();
  c.alpha_pos = {f.real(), f.real()};
  c.alpha_neg = {f.real(), f.real()};
  c.boxes = f.whole();
  c.by_theorem = f.whole() != 0;
  c.bnb_decided = f.whole() != 0;
  return c;
}

}  // namespace skateproof::certify
