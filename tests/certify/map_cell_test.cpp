// The wire format of a map cell between MPI ranks (src/skateproof/certify/map_cell.hpp):
// every field survives encode_cell/decode_cell exactly, and a malformed message is refused.
#include "skateproof/certify/map_cell.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <stdexcept>

using namespace skateproof;
using certify::CellStatus;
using certify::MapCell;

namespace {

// Every field compared; a field added to MapCell must be added here and to the wire format.
bool same(const MapCell& a, const MapCell& b) {
  auto bits = [](double x, double y) { return std::signbit(x) == std::signbit(y) && x == y; };
  return a.depth == b.depth && a.ix == b.ix && a.iy == b.iy && bits(a.x_lo, b.x_lo) &&
         bits(a.x_hi, b.x_hi) && bits(a.y_lo, b.y_lo) && bits(a.y_hi, b.y_hi) &&
         a.status == b.status && a.sign == b.sign && bits(a.margin, b.margin) &&
         bits(a.det_lower, b.det_lower) && bits(a.alpha_pos[0], b.alpha_pos[0]) &&
         bits(a.alpha_pos[1], b.alpha_pos[1]) && bits(a.alpha_neg[0], b.alpha_neg[0]) &&
         bits(a.alpha_neg[1], b.alpha_neg[1]) && a.boxes == b.boxes &&
         a.by_theorem == b.by_theorem && a.bnb_decided == b.bnb_decided;
}

// A cell with every field away from its default, doubles that no short decimal spells.
MapCell full_cell(CellStatus st) {
  MapCell c;
  c.depth = 7;
  c.ix = 4'000'000'001u;
  c.iy = 123;
  c.x_lo = 0.1;
  c.x_hi = std::nextafter(0.1, 1.0);
  c.y_lo = -1.0 / 3.0;
  c.y_hi = std::numeric_limits<double>::denorm_min();
  c.status = st;
  c.sign = -1;
  c.margin = 2.0 / 3.0;
  c.det_lower = 1e-300;
  c.alpha_pos = {3.141592653589793, 1e-17};
  c.alpha_neg = {-0.0, 6.283185307179586};
  c.boxes = 18'446'744'073'709'551'615ull;
  c.by_theorem = true;
  c.bnb_decided = true;
  return c;
}

}  // namespace

TEST_CASE("map cell: every field survives the wire format", "[map][wire]") {
  for (CellStatus st :
       {CellStatus::kTransverse, CellStatus::kNotTransverse, CellStatus::kUndecided}) {
    const MapCell c = full_cell(st);
    const MapCell d = certify::decode_cell(certify::encode_cell(c));
    CHECK(same(c, d));
    // The check sees a lost field: a default cell differs from the full one in every field.
    CHECK_FALSE(same(MapCell{}, c));
  }
  // Booleans each way, and a default cell.
  MapCell c = full_cell(CellStatus::kTransverse);
  c.by_theorem = false;
  CHECK(same(certify::decode_cell(certify::encode_cell(c)), c));
  c.by_theorem = true;
  c.bnb_decided = false;
  CHECK(same(certify::decode_cell(certify::encode_cell(c)), c));
  CHECK(same(certify::decode_cell(certify::encode_cell(MapCell{})), MapCell{}));
}

TEST_CASE("map cell: a malformed message is refused", "[map][wire]") {
  const std::string good = certify::encode_cell(full_cell(CellStatus::kTransverse));
  CHECK_THROWS_AS(certify::decode_cell(good.substr(0, good.rfind(' '))), std::logic_error);
  std::string bad_status = good;
  // The status is the 8th word.
  std::size_t p = 0;
  for (int w = 0; w < 7; ++w) p = bad_status.find(' ', p) + 1;
  bad_status[p] = '3';
  CHECK_THROWS_AS(certify::decode_cell(bad_status), std::logic_error);
  std::string bad_number = good;
  bad_number[bad_number.find(' ', bad_number.find(' ', bad_number.find(' ') + 1) + 1) + 1] = 'z';
  CHECK_THROWS_AS(certify::decode_cell(bad_number), std::logic_error);
}
