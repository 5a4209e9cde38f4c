#pragma once
/// Outputs of `skateproof simulate`: CSV time series, gnuplot figures in the layout of the
/// paper's Fig. 2 and Figs. 3/4 (a)–(e), and a one-screen text summary.
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "skateproof/sim/closed_loop.hpp"

namespace skateproof::sim {

/// The CSV header: one `name [unit]` per column (docs/simulate-csv.md).
std::string csv_header();

/// Writes the samples as CSV (header line, then one row per sample; two rows, side −1 and +1,
/// at each jump when the run kept them).
void write_csv(std::ostream& os, const SimResult& r);

/// One phase of the summary: a piece [t0, t1) of the reference chart (a left-limit row at t1
/// and a right-limit row at t0 belong to it), the largest and the last |g~12| = |(g~1, g~2)| (m)
/// and |g~3| (rad) over its samples.
struct PhaseSummary {
  double t0 = 0, t1 = 0, max_g12 = 0, max_g3 = 0, end_g12 = 0, end_g3 = 0;
};

/// The phases of the chart that hold samples, in order (the table of write_summary). A run
/// that ends inside a piece (--t-end) ends its last phase there: t1 = the time reached.
std::vector<PhaseSummary> phase_summary(const Scenario& sc, const SimResult& r);

/// The chart's breakpoints the run crossed: those strictly between t_start and the time reached.
int breakpoints_crossed(const Scenario& sc, const SimResult& r);

/// The (eps1, eps3, mu) mode switches the run crossed, likewise (SimStats counts the chart's).
int mode_switches_crossed(const Scenario& sc, const SimResult& r);

/// Per-phase pose errors and extreme values, for the text summary.
void write_summary(std::ostream& os, const Scenario& sc, const SimResult& r);

/// The same as one JSON object (DIR/summary.json, docs/formats-outputs.md#simulate); a
/// non-finite value is null.
nlohmann::ordered_json summary_json(const Scenario& sc, const SimResult& r);

/// The gnuplot script of fig2 and fig_a..fig_e (PNG and SVG), reading timeseries.csv from its
/// own folder: titles say what is shown and for which scenario, axes carry units, spiky
/// signals get a second, clipped panel.
std::string plot_script(const Scenario& sc, const SimResult& r);

/// Writes DIR/plots.gp and renders it with gnuplot (argument vector, io/process.hpp). Returns
/// false (and leaves the script) if gnuplot is unavailable or fails.
bool write_plots(const std::string& dir, const Scenario& sc, const SimResult& r);

}  // namespace skateproof::sim
