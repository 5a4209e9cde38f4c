#include "skateproof/design/outputs.hpp"

#include <cmath>
#include <sstream>

#include "skateproof/io/decimal.hpp"

namespace skateproof::design {
namespace {

std::string lo(double x) { return io::lower(x, 6); }
std::string up(double x) { return io::upper(x, 6); }
std::string v(double x) { return io::shortest(x); }

void comments(std::ostream& os, const std::vector<std::string>& header) {
  for (const auto& h : header) os << "# " << h << "\n";
}

// Letters, digits, '-', '_' and '.' only: a name that is safe inside a gnuplot string.
std::string plain(const std::string& s) {
  std::string o;
  for (char c : s)
    o +=
        (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.') ? c : '_';
  return o;
}

}  // namespace

std::string front_csv(const std::vector<FrontRow>& rows, const std::vector<std::string>& header) {
  std::ostringstream os;
  comments(os, header);
  os << "point,eps1,eps2,eps3,eps4,eps5,eps6,margin_lower,limsup_g_upper,limsup_z_g_upper,"
        "kappa_upper,kappa_eps5_upper,inv_Hg_upper,f_g_upper,det_Hxi_lower,binding,params,"
        "certificate,check\n";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Point& p = rows[i].point;
    os << i + 1;
    for (double e : p.eps) os << "," << v(e);
    os << "," << lo(p.margin) << "," << up(p.limsup_g) << "," << up(p.limsup_z_g) << ","
       << up(p.kappa) << "," << up(p.kappa_eps5) << "," << up(p.inv_Hg) << "," << up(p.f_g) << ","
       << lo(p.det_Hxi) << "," << p.reason << "," << rows[i].params << "," << rows[i].certificate
       << ",\"" << rows[i].check << "\"\n";
  }
  return os.str();
}

std::string front_markdown(const std::vector<FrontRow>& rows, const std::vector<Compared>& cmp,
                           const std::vector<std::string>& header) {
  std::ostringstream os;
  os << "# Pareto front of proven parameter sets\n\n";
  for (const auto& h : header) os << h << "  \n";
  os << "\nEvery bound is proven and rounded outward: L = min |det H_g_bar| from below, the "
        "others from above (docs/design.md).\n\n"
        "| # | eps1 | eps2 | eps3 | eps4 | eps5 | eps6 | L >= | limsup abs(g~) <= | kappa "
        "abs(eps5) "
        "<= | sup abs(f_g) <= | det H_xi >= | binding | check |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Point& p = rows[i].point;
    os << "| " << i + 1;
    for (double e : p.eps) os << " | " << v(e);
    os << " | " << lo(p.margin) << " | " << up(p.limsup_g) << " | " << up(p.kappa_eps5) << " | "
       << up(p.f_g) << " | " << lo(p.det_Hxi) << " | " << p.reason << " | `" << rows[i].check
       << "` |\n";
  }
  if (!cmp.empty()) {
    os << "\nCompared sets, under the same class and gains:\n\n"
          "| set | L >= | limsup abs(g~) <= | regime |\n|---|---|---|---|\n";
    for (const auto& c : cmp)
      os << "| " << c.name << " | " << lo(c.margin) << " | "
         << (c.limsup_g ? up(*c.limsup_g) : std::string("none")) << " | " << c.regime << " |\n";
  }
  return os.str();
}

std::string points_csv(const SearchResult& r, const std::vector<std::string>& header) {
  std::ostringstream os;
  comments(os, header);
  os << "round,k1,k2,k3,k4,eps1,eps2,eps3,eps4,eps5,eps6,status,margin_lower,limsup_g_upper,"
        "kappa_eps5_upper,boxes,reason\n";
  for (std::size_t i = 0; i < r.points.size(); ++i) {
    const Point& p = r.points[i];
    os << r.round_of[i];
    for (auto k : p.k) os << "," << k;
    for (double e : p.eps) os << "," << v(e);
    const bool f = p.status == Status::kFeasible;
    const bool b = f || p.status == Status::kInfeasible;
    os << "," << to_string(p.status) << "," << (b ? lo(p.margin) : "") << ","
       << (f ? up(p.limsup_g) : "") << "," << (f ? up(p.kappa_eps5) : "") << "," << p.boxes << ",\""
       << p.reason << "\"\n";
  }
  return os.str();
}

std::string front_gnuplot(const std::vector<Compared>& cmp, const std::string& png_terminal) {
  std::ostringstream g;
  g << "# skateproof design: limsup |g~| against the margin L (docs/design.md)\n"
    << "set terminal " << png_terminal << " size 1200,800 enhanced\nset output 'front.png'\n"
    << "set datafile separator ','\nset datafile commentschars '#'\n"
    << "set logscale xy\nset grid\nset key top left box opaque\n"
    << "set xlabel 'certified margin L = min |det H_g| (lower bound)'\n"
    << "set ylabel 'proven limsup |g̃| (upper bound)'\n"
    << "set title 'Pareto front of proven parameter sets (skateproof design)'\n";
  std::ostringstream marks, plots;
  int n = 0;
  for (const auto& c : cmp) {
    ++n;
    if (c.limsup_g) {
      g << "$cmp" << n << " << EOD\n" << v(c.margin) << "," << v(*c.limsup_g) << "\nEOD\n";
      plots << ", $cmp" << n << " using 1:2 with points pt " << 4 + 2 * (n % 4) << " ps 2.5 lw 2 "
            << "title '" << plain(c.name) << " (shipped)'";
    } else {
      marks << "set arrow from " << v(c.margin) << ", graph 0 to " << v(c.margin)
            << ", graph 1 nohead dt 2 lw 2 lc rgb '#aa0000'\n"
            << "set label '" << plain(c.name) << ": " << plain(c.regime)
            << " (no proven limsup)' at " << v(c.margin)
            << ", graph 0.97 right rotate by 90 offset -1,0 tc rgb '#aa0000'\n";
    }
  }
  g << marks.str()
    << "plot 'points.csv' using (strcol(12) eq 'feasible' ? $13 : 1/0):14 with points "
       "pt 7 ps 0.6 lc rgb '#bbbbbb' title 'feasible points evaluated', \\\n"
    << "     'front.csv' using 8:9 with linespoints pt 7 ps 1.2 lc rgb '#0044aa' "
       "title 'Pareto front'"
    << plots.str() << "\nunset output\n";
  return g.str();
}

}  // namespace skateproof::design
