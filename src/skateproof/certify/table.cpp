#include "skateproof/certify/table.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>

namespace skateproof::io {
namespace {

std::string num(double x, const char* f = "%.9g") {
  char b[64];
  std::snprintf(b, sizeof b, f, x);
  return b;
}
std::string opt(const std::optional<double>& x, const char* f = "%.9g") {
  return x ? num(*x, f) : std::string();
}

std::vector<std::string> cells(const TableRow& r, bool md) {
  const auto& t = r.params.transverse;
  const char* f = md ? "%.6g" : "%.9g";
  return {num(t.eps1, f),
          num(t.eps2, f),
          num(t.eps3, f),
          num(t.eps4, f),
          num(t.eps5, f),
          num(t.eps6, f),
          std::to_string(t.mu.empty() ? 0 : t.mu.front()),
          t.sign_switch ? "yes" : "no",
          num(r.params.domain.eta_lo, f),
          num(r.params.domain.eta_hi, f),
          r.condition_38 ? "yes" : "no",
          r.verdict,
          opt(r.L, f),
          opt(r.U, f),
          opt(r.max_abs_upper, f),
          std::to_string(r.boxes),
          num(r.seconds, "%.4f")};
}

const std::vector<std::string> kColumns{
    "eps1", "eps2",         "eps3",    "eps4", "eps5", "eps6",        "mu",    "sign_switch", "eta_lo",
    "eta_hi", "condition_38", "verdict", "L",    "U",    "max_abs_det", "boxes", "seconds"};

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

void write_file_atomic(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    f << text;
    f.flush();
    if (!f) {
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      throw InputError(path + ": (file): cannot write");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw InputError(path + ": (file): cannot write: " + ec.message());
}

}  // namespace skateproof::io
