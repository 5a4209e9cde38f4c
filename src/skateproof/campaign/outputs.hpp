#pragma once
/// The files of a finished campaign: summary.json, runs.csv, the histograms and their
/// plot.
#include <string>
#include <vector>
#include <nlohmann/json.hpp>

#include "skateproof/campaign/run.hpp"

namespace skateproof::campaign {

/// Writes DIR/runs.csv, DIR/summary.json (each via tmp + rename) and the histograms
/// (DIR/histograms.gp, hist_<quantity>.png/.svg); returns false if gnuplot failed.
bool write_outputs(const std::string& dir, const nlohmann::ordered_json& meta,
                   const std::vector<RunRecord>& records, const nlohmann::ordered_json& summary);

}  // namespace skateproof::campaign
