#include "skateproof/certify/map_cell.hpp"

#include <sstream>
#include <stdexcept>

#include "skateproof/io/wire.hpp"

namespace skateproof::certify {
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
  o << c.depth << ' ' << c.ix << ' ' << c.iy << ' ' << io::wire_bits(c.x_lo) << ' '
    << io::wire_bits(c.x_hi) << ' ' << io::wire_bits(c.y_lo) << ' ' << io::wire_bits(c.y_hi) << ' '
    << int(c.status) << ' ' << c.sign << ' ' << io::wire_bits(c.margin) << ' '
    << io::wire_bits(c.det_lower) << ' ' << io::wire_bits(c.alpha_pos[0]) << ' '
    << io::wire_bits(c.alpha_pos[1]) << ' ' << io::wire_bits(c.alpha_neg[0]) << ' '
    << io::wire_bits(c.alpha_neg[1]) << ' ' << c.boxes << ' ' << int(c.by_theorem) << ' '
    << int(c.bnb_decided);
  return o.str();
}

MapCell decode_cell(const std::string& s) {
  io::WireReader f(s);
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
  if (!f.done()) throw std::logic_error("distribute: a map cell message with words left over");
  return c;
}

}  // namespace skateproof::certify
