#include "skateproof/certify/table.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <stdexcept>
#include <string>

#include "skateproof/io/decimal.hpp"
#include "skateproof/io/wire.hpp"

namespace skateproof::certify {
namespace {

// Parameters are values: the shortest decimal that reads back as the same double. L is a lower
// bound, U and max |det| are upper bounds: each is rounded outward at the shown digits.
std::vector<std::string> cells(const TableRow& r, bool md) {
  const auto& t = r.params.transverse;
  const int digits = md ? 6 : 9;
  const auto v = [](double x) { return io::shortest(x); };
  const auto lo = [&](const std::optional<double>& x) {
    return x ? io::lower(*x, digits) : std::string();
  };
  const auto up = [&](const std::optional<double>& x) {
    return x ? io::upper(*x, digits) : std::string();
  };
  return {v(t.eps1),
          v(t.eps2),
          v(t.eps3),
          v(t.eps4),
          v(t.eps5),
          v(t.eps6),
          std::to_string(t.mu.empty() ? 0 : t.mu.front()),
          t.sign_switch ? "yes" : "no",
          v(r.params.domain.eta_lo),
          v(r.params.domain.eta_hi),
          r.condition_38 ? "yes" : "no",
          r.verdict,
          lo(r.min_abs_lower),
          up(r.min_abs_upper),
          up(r.max_abs_upper),
          std::to_string(r.boxes)};
}

const std::vector<std::string> kColumns{
    "eps1",   "eps2",   "eps3",         "eps4",    "eps5", "eps6", "mu",          "sign_switch",
    "eta_lo", "eta_hi", "condition_38", "verdict", "L",    "U",    "max_abs_det", "boxes"};

}  // namespace

void write_csv(std::ostream& os, const std::vector<TableRow>& rows,
               const std::vector<std::string>& header) {
  for (const auto& h : header) os << "# " << h << "\n";
  for (std::size_t i = 0; i < kColumns.size(); ++i) os << (i ? "," : "") << kColumns[i];
  os << "\n";
  for (const auto& r : rows) {
    const auto c = cells(r, false);
    for (std::size_t i = 0; i < c.size(); ++i) os << (i ? "," : "") << c[i];
    os << "\n";
  }
}

void write_markdown(std::ostream& os, const std::vector<TableRow>& rows,
                    const std::vector<std::string>& header) {
  for (const auto& h : header) os << h << "  \n";
  os << "\nL: proven lower bound of min |det H_g_bar| over T^2 x [eta_lo, eta_hi] (19), over both "
        "signs of (eps1, eps3) when sign_switch; U: smallest |det| proven at a point.\n\n|";
  for (const auto& c : kColumns) os << " " << c << " |";
  os << "\n|";
  for (std::size_t i = 0; i < kColumns.size(); ++i) os << "---|";
  os << "\n";
  for (const auto& r : rows) {
    os << "|";
    for (const auto& c : cells(r, true)) os << " " << c << " |";
    os << "\n";
  }
}

TableRow table_row(const model::Params& p, const CertifyOptions& co) {
  const CertifyResult r = certify(p, co);
  TableRow row;
  row.params = p;
  row.condition_38 = r.condition_38;
  row.verdict = to_string(r.verdict);
  row.boxes = r.boxes;
  row.seconds = r.seconds;
  if (r.verdict == Verdict::kCertified) {
    double L = 1e300, U = 1e300, M = 0;
    for (const auto& c : r.cases) {
      L = std::min(L, c.min_abs_lower);
      U = std::min(U, c.min_abs_upper);
      M = std::max(M, c.max_abs_upper);
    }
    row.min_abs_lower = L;
    row.min_abs_upper = U;
    if (co.max_det) row.max_abs_upper = M;
  } else {
    // U: the smallest |det| proven at a point (0 for a proven sign change).
    std::optional<double> U;
    for (const auto& c : r.cases) {
      const double u = c.verdict == Verdict::kViolated ? 0.0 : c.min_abs_upper;
      if (std::isfinite(u) && (u > 0 || c.verdict == Verdict::kViolated))
        U = U ? std::min(*U, u) : u;
    }
    row.min_abs_upper = U;
  }
  return row;
}

std::vector<TableRow> build_table(const std::vector<model::Params>& sets, const CertifyOptions& co,
                                  const TableHooks& hooks) {
  std::vector<TableRow> rows(sets.size());
  std::atomic<std::size_t> done{0};
  std::mutex report;
  tbb::parallel_for(std::size_t(0), sets.size(), [&](std::size_t i) {
    if (hooks.cancel && hooks.cancel->load()) {
      const auto& t = sets[i].transverse;
      rows[i].params = sets[i];
      rows[i].condition_38 = model::condition_38(t.eps1, t.eps2, t.eps3, t.eps4);
      rows[i].verdict = "interrupted";
      return;
    }
    rows[i] = table_row(sets[i], co);
    const std::size_t d = ++done;
    if (hooks.progress) {
      const std::lock_guard<std::mutex> lock(report);
      hooks.progress(d, sets.size());
    }
  });
  return rows;
}

std::string to_wire(const TableRow& r) {
  return std::to_string(int(r.condition_38)) + ' ' + r.verdict + ' ' +
         io::wire_bits(r.min_abs_lower) + ' ' + io::wire_bits(r.min_abs_upper) + ' ' +
         io::wire_bits(r.max_abs_upper) + ' ' + std::to_string(r.boxes) + ' ' +
         io::wire_bits(r.seconds);
}

TableRow table_row_from_wire(const std::string& s, const model::Params& p) {
  io::WireReader f(s);
  TableRow r;
  r.params = p;
  r.condition_38 = f.whole() != 0;
  r.verdict = f.word();
  r.min_abs_lower = f.maybe();
  r.min_abs_upper = f.maybe();
  r.max_abs_upper = f.maybe();
  r.boxes = f.whole();
  r.seconds = f.real();
  if (!f.done()) throw std::logic_error("distribute: a table row message with words left over");
  return r;
}

}  // namespace skateproof::certify
