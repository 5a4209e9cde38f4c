#pragma once
/// Outputs of `skateproof simulate`: CSV time series, gnuplot figures in the layout of the
/// paper's Fig. 2 and Figs. 3/4 (a)–(e), and a one-screen text summary.
#include <ostream>
#include <string>

#include "skateproof/sim/closed_loop.hpp"

namespace skateproof {

/// Writes the samples as CSV (header line, then one row per sample).
void write_csv(std::ostream& os, const SimResult& r);

/// Per-phase pose errors and extreme values, for the text summary.
void write_summary(std::ostream& os, const Scenario& sc, const SimResult& r);

/// Writes DIR/<name>.gp and renders fig2 and fig_a..fig_e (PNG and SVG) with gnuplot reading
/// DIR/timeseries.csv. Returns false (and leaves the scripts) if gnuplot is unavailable.
bool write_plots(const std::string& dir, const std::string& title);

}  // namespace skateproof
