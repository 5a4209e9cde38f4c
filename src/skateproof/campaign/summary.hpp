#pragma once
/// Statistics of a campaign (quantiles, observed/predicted ratios, histograms) and
/// their printout.
#include <ostream>
#include <vector>
#include <nlohmann/json.hpp>

#include "skateproof/campaign/run.hpp"

namespace skateproof::campaign {

/// The summary of a set of runs (sorted by index; any order in): depends only on the meta
/// and the records, so an unsharded run and a merge of shards give identical bytes.
nlohmann::ordered_json summarize(const nlohmann::ordered_json& meta,
                                 std::vector<RunRecord> records);
/// Prints the summary for people (violations first, with their seeds) and returns the exit
/// code (DESIGN.md): 1 when a claimed bound is violated, 3 when runs are missing or stopped
/// by the step budget, else 0.
int print_summary(const nlohmann::ordered_json& summary, std::ostream& os);

}  // namespace skateproof::campaign
