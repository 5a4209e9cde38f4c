#pragma once
/// The JSON object of `skateproof certify --json` (DESIGN.md), and the words of the options
/// that set certify's budgets: output, so it lives with the program, not in the proof room.
#include <nlohmann/json.hpp>

#include "skateproof/appendix/domain.hpp"
#include "skateproof/certify/certify.hpp"

namespace skateproof::certify {

/// The command-line flags of CertifyOptions::max_boxes and max_seconds, which an undecided
/// case's reason names.
inline const BudgetNames kBudgetFlags{"--max-boxes", "--max-seconds"};

/// The verdict, det H̄_g and det H_ξ, the Appendix suprema over the certified domain (`suprema`,
/// null when not computed: `sup` null) and each case, as `skateproof certify --json` prints them.
nlohmann::json to_json(const CertifyResult& r, const appendix::DomainSuprema* sup,
                       const model::Params& params);

}  // namespace skateproof::certify
