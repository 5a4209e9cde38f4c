#pragma once
/// Outputs of `skateproof simulate`: CSV time series, gnuplot figures in the layout of the
/// paper's Fig. 2 and Figs. 3/4 (a)–(e), and a one-screen text summary.
#include <ostream>
#include <string>

#include "skateproof/sim/closed_loop.hpp"

namespace skateproof::sim {

/// The CSV header: one `name [unit]` per column (docs/simulate-csv.md).
std::string csv_header();

/// Writes the samples as CSV (header line, then one row per sample; two rows, side −1 and +1,
/// at each jump when the run kept them).
void write_csv(std::ostream& os, const SimResult& r);

/// Per-phase pose errors and extreme values, for the text summary.
void write_summary(std::ostream& os, const Scenario& sc, const SimResult& r);

/// The gnuplot script of fig2 and fig_a..fig_e (PNG and SVG), reading timeseries.csv from its
/// own folder: titles say what is shown and for which scenario, axes carry units, spiky
/// signals get a second, clipped panel.
std::string plot_script(const Scenario& sc, const SimResult& r);

/// Writes DIR/plots.gp and renders it with gnuplot (argument vector, io/process.hpp). Returns
/// false (and leaves the script) if gnuplot is unavailable or fails.
bool write_plots(const std::string& dir, const Scenario& sc, const SimResult& r);

}  // namespace skateproof::sim
