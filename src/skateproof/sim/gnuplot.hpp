#pragma once
/// The pieces of `simulate`'s gnuplot scripts that every figure of a run shares (the float
/// run's, sim/output.cpp, and the validated band's, validated/band.cpp): quoting, the script's
/// head, the chart's event lines on a time axis, the title lines, and one figure as PNG and SVG.
#include <string>

#include "skateproof/sim/scenario.hpp"

namespace skateproof::sim::gnuplot {

/// A gnuplot single-quoted string: '' is a quote; control characters become spaces.
std::string quote(const std::string& s);

/// x at 4 significant digits (positions of event lines, axis ranges: not bounds).
std::string num(double x);

/// The settings after the script's comment lines: UTF-8, the CSV separator, a faint grid, the
/// key above the data, offsets and the left margin.
std::string preamble();

/// The second title line: the scenario's description and file, and the time range when the
/// run ends before the scenario's t_end.
std::string what(const Scenario& sc, double t_reached);

/// The event lines of a time plot over (t_start, t_reached]: the chart's breakpoints (dashed
/// orange) and the (ε1, ε3, μ) mode switches (solid purple) as `set arrow` commands, and their
/// key entries, to append to a plot command ("" when there are none).
struct EventMarks {
  std::string arrows, key;
};
EventMarks event_marks(const Scenario& sc, double t_reached);

/// `body` with `key` appended to its last plot command (the lower panel of a two-panel
/// figure gets the event keys).
std::string with_key_on_last_plot(std::string body, const std::string& key);

/// One figure written twice, NAME.png (pngcairo) and NAME.svg, 1000 × 650: the title
/// line, the `subtitle` line when not empty, and the `what` line above the plot, then `arrows`
/// and `body` (which ends with its plot commands).
std::string figure(const std::string& name, const std::string& title, const std::string& what,
                   const std::string& arrows, const std::string& body,
                   const std::string& subtitle = "");

}  // namespace skateproof::sim::gnuplot
