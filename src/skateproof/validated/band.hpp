#pragma once
/// What `simulate --validated` writes (docs/simulate-csv.md#validated): the enclosures of a
/// validated run of the closed loop sampled on the scenario's time grid, with the enclosure over
/// each grid cell between two samples (so nothing between samples is lost), as enclosure.csv
/// with its decimals rounded outward, and the band figures drawn from it (Fig. 3(a) and 3(b) of
/// the paper with the band, and the pose width on a log scale).
#include <array>
#include <string>
#include <vector>

#include "skateproof/validated/closed_loop.hpp"

namespace skateproof::validated {

/// The enclosed quantities of a row, in the CSV's order: the pose g = (x, y, θ) (model (10),
/// inertial), the reference frame's position (x_r, y_r), and the pose error g̃ = g_r⁻¹ • g (12)
/// by transverse::pose_error on Interval.
inline constexpr int kBandQuantities = 8;
inline constexpr std::array<const char*, kBandQuantities> kBandNames = {
    "x", "y", "theta", "x_r", "y_r", "gt1", "gt2", "gt3"};
inline constexpr std::array<const char*, kBandQuantities> kBandUnits = {"m", "m", "rad", "m",
                                                                        "m", "m", "m",   "rad"};

/// The quantities on a box of closed-loop states (every solution in the box has its values in
/// them).
std::array<Interval, kBandQuantities> band_quantities(const IVec<kLoopDim>& x);

/// The pose width of a box: the widest of its x, y, θ enclosures (rounded up).
double pose_width(const IVec<kLoopDim>& x);

/// One row of enclosure.csv: every solution's quantities at t0 (a sample row, t0 = t1) or at
/// every t in [t0, t1] (a cell row, t0 < t1). pose_width: of the sample's box; of a cell row, the
/// widest pose width at the ends of the steps (or parts of steps) inside the cell, i.e. the
/// set's width there, not the motion over the cell.
struct BandRow {
  double t0 = 0, t1 = 0;
  std::array<Interval, kBandQuantities> q{};
  double pose_width = 0;
};

/// The CSV header: `t0 [s],t1 [s],x_lo [m],x_hi [m],...,pose_width [m]`.
std::string band_csv_header();
/// One row: t0 and t1 exact (shortest round trip), each lower bound rounded down and each
/// upper bound (and pose_width) rounded up at 17 significant digits (io::lower, io::upper).
std::string band_csv_row(const BandRow& r);
/// Header and rows, one a line.
std::string band_csv(const std::vector<BandRow>& rows);

/// Turns the steps of a run, fed in order, into rows: a sample row at each grid time
/// t_start + k·period (the grid of the float run's samples) the run reaches, and between two
/// consecutive samples the cell row over them, the hull of the steps' enclosures over their
/// parts of the cell (StepEnclosure::over). finish() closes the last cell at the horizon
/// reached when it is not a grid time (a cell row and a sample row there).
class BandSampler {
 public:
  BandSampler(double t_start, double period);
  void add(const StepEnclosure<kLoopDim>& e);
  void finish(double t_reached);
  const std::vector<BandRow>& rows() const { return rows_; }

 private:
  double grid(long k) const { return t_start_ + period_ * double(k); }
  void merge(const StepEnclosure<kLoopDim>& e, double ta, double tb);
  void close_cell(double t1, const IVec<kLoopDim>& at_t1);

  double t_start_, period_;
  long cell_ = 0;  // the open cell starts at grid(cell_)
  bool started_ = false, open_ = false;
  BandRow acc_;                // the open cell's hull so far (open_)
  IVec<kLoopDim> last_end_{};  // the last step's enclosure at its end, last_t1_
  double last_t1_ = 0;
  std::vector<BandRow> rows_;
};

/// The gnuplot script of the band figures (reading enclosure.csv from its own folder):
/// fig3a_trajectory_band, fig3b_pose_errors_band and pose_width, each PNG and SVG. The titles
/// say that the band is a proven enclosure of model (10)'s solutions from the scenario's initial
/// state, for the run's horizon (and why it stopped, if it did).
std::string band_plot_script(const sim::Scenario& sc, const LoopRun& run);

/// Writes DIR/plots.gp and renders it with gnuplot (io::run_gnuplot, an argument vector).
/// Returns false (and leaves the script) if gnuplot is unavailable or fails.
bool write_band_plots(const std::string& dir, const sim::Scenario& sc, const LoopRun& run);

}  // namespace skateproof::validated
