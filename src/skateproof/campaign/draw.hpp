#pragma once
/// Drawing run i of a campaign (initial state, reference pieces) from its own seed.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "skateproof/reference/reference.hpp"
#include "skateproof/sim/scenario.hpp"
#include "skateproof/campaign/spec.hpp"

namespace skateproof::campaign {

/// One drawn run.
struct RunSpec {
  long index = 0;
  std::uint64_t seed = 0;
  std::array<double, 10> initial{};
  std::vector<RefPiece> pieces;
  std::string kinds;  // one letter per piece (kRefKindLetters)
};

RunSpec draw_run(const Campaign& c, long index);

/// The simulation scenario of a drawn run (nominal plant).
sim::Scenario make_scenario(const Campaign& c, const RunSpec& r);

}  // namespace skateproof::campaign
