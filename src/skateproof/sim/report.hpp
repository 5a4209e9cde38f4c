#pragma once
/// `skateproof control`: the controller at one closed-loop state, every intermediate quantity
/// as JSON (keys of DESIGN.md).
#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>

#include "skateproof/sim/scenario.hpp"

namespace skateproof::sim {

struct ControlQuery {
  double t = 0;
  ClState<double> s;  // DESIGN.md order
};

/// The largest state file read (64 KiB; a state is about 300 bytes): larger is an InputError.
inline constexpr std::size_t kMaxStateBytes = std::size_t{64} << 10;

/// Parses the state JSON of DESIGN.md (keys t, x[7], g_r[3], alpha[2], beta, eta_bar,
/// eta_bar_dot, theta_bar; nothing else); throws InputError `FILE: KEY: problem`, also for a
/// text longer than kMaxStateBytes.
ControlQuery parse_control_query(const std::string& file, const std::string& text);

/// The JSON report at (t, s): mode is the right limit at a breakpoint, saturation min(1, ·).
nlohmann::ordered_json control_report(const Scenario& sc, const ControlQuery& q);

}  // namespace skateproof::sim
