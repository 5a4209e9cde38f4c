#include "skateproof/validated/band.hpp"

#include <algorithm>
#include <sstream>

#include "skateproof/io/decimal.hpp"
#include "skateproof/io/files.hpp"
#include "skateproof/io/process.hpp"
#include "skateproof/sim/gnuplot.hpp"
#include "skateproof/transverse/first_subsystem.hpp"

namespace skateproof::validated {

namespace {

// Digits of the CSV's bounds: 17 significant digits tell every double apart, so a band 1e-14
// wide around 1 m is still seen as a band, not a point.
constexpr int kDigits = 17;

// A sample at the end t1 of a step: the dense output there and the set after the step both
// enclose every solution at t1.
IVec<kLoopDim> at_end(const StepEnclosure<kLoopDim>& e) {
  IVec<kLoopDim> a = e.at(e.t1);
  for (int i = 0; i < kLoopDim; ++i)
    a[std::size_t(i)] = intersect_or(a[std::size_t(i)], e.end[std::size_t(i)]);
  return a;
}

BandRow row_of(double t0, double t1, const IVec<kLoopDim>& x) {
  return BandRow{t0, t1, band_quantities(x), pose_width(x)};
}

}  // namespace

std::array<Interval, kBandQuantities> band_quantities(const IVec<kLoopDim>& x) {
  const auto s = [&](int i) { return x[std::size_t(i)]; };
  const Vec3<Interval> g(s(idx::x1), s(idx::x2), s(idx::x3));
  const Vec3<Interval> g_r(s(idx::xr), s(idx::yr), s(idx::thr));
  const Vec3<Interval> gt = transverse::pose_error(g_r, g);
  return {g(0), g(1), g(2), g_r(0), g_r(1), gt(0), gt(1), gt(2)};
}

double pose_width(const IVec<kLoopDim>& x) {
  return std::max({width(x[idx::x1]), width(x[idx::x2]), width(x[idx::x3])});
}

std::string band_csv_header() {
  std::string h = "t0 [s],t1 [s]";
  for (int i = 0; i < kBandQuantities; ++i)
    for (const char* end : {"_lo", "_hi"})
      h += std::string(",") + kBandNames[std::size_t(i)] + end + " [" + kBandUnits[std::size_t(i)] +
           "]";
  return h + ",pose_width [m]";
}

std::string band_csv_row(const BandRow& r) {
  std::string s = io::shortest(r.t0) + "," + io::shortest(r.t1);
  for (const Interval& q : r.q) {
    const double lo = q.lower() == 0 ? 0.0 : q.lower();  // "0", not "-0"
    s += "," + io::lower(lo, kDigits) + "," + io::upper(q.upper(), kDigits);
  }
  return s + "," + io::upper(r.pose_width, kDigits);
}

std::string band_csv(const std::vector<BandRow>& rows) {
  std::string s = band_csv_header() + "\n";
  for (const BandRow& r : rows) s += band_csv_row(r) + "\n";
  return s;
}

BandSampler::BandSampler(double t_start, double period) : t_start_(t_start), period_(period) {}

void BandSampler::merge(const StepEnclosure<kLoopDim>& e, double ta, double tb) {
  const std::array<Interval, kBandQuantities> q = band_quantities(e.over(ta, tb));
  const double w = pose_width(tb == e.t1 ? at_end(e) : e.at(tb));
  if (!open_) {
    acc_.q = q;
    acc_.pose_width = w;
    open_ = true;
    return;
  }
  for (int i = 0; i < kBandQuantities; ++i)
    acc_.q[std::size_t(i)] = hull(acc_.q[std::size_t(i)], q[std::size_t(i)]);
  acc_.pose_width = std::max(acc_.pose_width, w);
}

void BandSampler::close_cell(double t1, const IVec<kLoopDim>& at_t1) {
  acc_.t0 = grid(cell_);
  acc_.t1 = t1;
  rows_.push_back(acc_);
  open_ = false;
  rows_.push_back(row_of(t1, t1, at_t1));
}

void BandSampler::add(const StepEnclosure<kLoopDim>& e) {
  if (!started_) {
    rows_.push_back(row_of(e.t0, e.t0, e.at(e.t0)));
    started_ = true;
  }
  double from = e.t0;
  while (from < e.t1) {
    const double c1 = grid(cell_ + 1);
    if (c1 > e.t1) {
      merge(e, from, e.t1);
      break;
    }
    merge(e, from, c1);
    close_cell(c1, c1 == e.t1 ? at_end(e) : e.at(c1));
    ++cell_;
    from = c1;
  }
  last_end_ = at_end(e);
  last_t1_ = e.t1;
}

void BandSampler::finish(double t_reached) {
  if (open_ && t_reached == last_t1_) close_cell(t_reached, last_end_);
}

std::string band_plot_script(const sim::Scenario& sc, const LoopRun& run) {
  using sim::gnuplot::quote;
  const auto column = [](int k) { return "column(" + std::to_string(k) + ")"; };
  // Columns: t0 1, t1 2, quantity i: lo 3 + 2i, hi 4 + 2i, pose_width 19.
  const auto lo = [&](int i) { return column(3 + 2 * i); };
  const auto hi = [&](int i) { return column(4 + 2 * i); };
  const auto mid = [&](int i) { return "(" + lo(i) + " + " + hi(i) + ") / 2"; };
  // A cell row has t0 < t1, a sample row t0 = t1; the other rows give NaN (missing).
  const auto on_cells = [](const std::string& e) {
    return "(column(1) < column(2) ? " + e + " : NaN)";
  };
  const auto on_samples = [](const std::string& e) {
    return "(column(1) == column(2) ? " + e + " : NaN)";
  };
  // The boxes of the cell rows: x from xa to xb, y from quantity i's lo to hi; with their border,
  // so that a box thinner than a pixel still shows as a line.
  const auto boxes = [&](const std::string& xm, const std::string& xa, const std::string& xb, int i,
                         const std::string& color) {
    return "'enclosure.csv' using " + on_cells(xm) + ":(" + mid(i) + "):(" + xa + "):(" + xb +
           "):(" + lo(i) + "):(" + hi(i) + ") with boxxyerror fs solid 0.4 border lc rgb '" +
           color + "' fc rgb '" + color + "'";
  };
  std::string what = sim::gnuplot::what(sc, run.t_reached);
  if (!run.complete) what += "; the validated run stopped there";
  const std::string proven =
      "band: a proven enclosure of all solutions of model (10) from this initial state";
  const sim::gnuplot::EventMarks marks = sim::gnuplot::event_marks(sc, run.t_reached);
  std::ostringstream gp;
  gp << "# gnuplot script written by skateproof simulate --validated; run from this folder:\n"
     << "# gnuplot plots.gp. Columns of enclosure.csv: docs/simulate-csv.md#validated. Sample\n"
     << "# rows have t0 = t1, cell rows t0 < t1; each plot reads the rows of one kind, the\n"
     << "# others give NaN, read as missing (so lines join across them).\n"
     << sim::gnuplot::preamble() << "set datafile missing NaN\n";
  const int x = 0, y = 1, xr = 3, yr = 4, g1 = 5, g2 = 6, g3 = 7;
  gp << sim::gnuplot::figure(
      "fig3a_trajectory_band",
      "Fig. 3(a), validated: skateboard position (x, y) and reference position", what, "",
      "set size ratio -1\nset xlabel 'x (m)'\nset ylabel 'y (m)'\nplot " +
          boxes(mid(x), lo(x), hi(x), y, "blue") +
          " title '(x, y) over each sample period (boxes)', 'enclosure.csv' using " +
          on_samples(mid(x)) + ":(" + mid(y) +
          ") with points pt 7 ps 0.5 lc rgb 'blue' title '(x, y) at the samples (dots)', "
          "'enclosure.csv' using " +
          on_samples(mid(xr)) + ":(" + mid(yr) +
          ") with linespoints pt 6 ps 0.8 pi 100 dt 3 lw 2 lc rgb 'black' title "
          "'reference frame (x_r, y_r), circles every 100 samples'\n",
      proven);
  const std::string t_mid = "(column(1) + column(2)) / 2";
  gp << sim::gnuplot::figure(
      "fig3b_pose_errors_band",
      "Fig. 3(b), validated: pose error g̃ = (g̃1, g̃2, g̃3), in the reference frame", what,
      marks.arrows,
      sim::gnuplot::with_key_on_last_plot(
          "set xlabel 't (s)'\nset ylabel 'g̃1, g̃2 (m);  g̃3 (rad)'\nplot " +
              boxes(t_mid, "column(1)", "column(2)", g1, "blue") + " title 'g̃1 (m)', " +
              boxes(t_mid, "column(1)", "column(2)", g2, "red") + " title 'g̃2 (m)', " +
              boxes(t_mid, "column(1)", "column(2)", g3, "dark-green") + " title 'g̃3 (rad)'\n",
          marks.key),
      proven + " (a box per sample period)");
  gp << sim::gnuplot::figure(
      "pose_width", "Width of the validated enclosure of the pose (widest of x, y, θ), log scale",
      what, marks.arrows,
      sim::gnuplot::with_key_on_last_plot(
          "set xlabel 't (s)'\nset ylabel 'pose width (m)'\nset logscale y\n"
          "set format y '%.0e'\nplot 'enclosure.csv' using " +
              on_samples("column(1)") +
              ":19 with linespoints pt 7 ps 0.4 lw 1.5 lc rgb 'blue' title " +
              quote("pose width at the samples (m), rounded up") + "\n",
          marks.key) +
          "unset logscale y\nset format y '% h'\n",
      "the width of the band of Figs. 3(a), 3(b), mostly far below a pixel there");
  return gp.str();
}

bool write_band_plots(const std::string& dir, const sim::Scenario& sc, const LoopRun& run) {
  io::write_file_atomic(dir + "/plots.gp", band_plot_script(sc, run));
  return io::run_gnuplot(dir, "plots.gp");
}

}  // namespace skateproof::validated
