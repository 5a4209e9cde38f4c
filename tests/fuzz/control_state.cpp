// Fuzz target: the `control --state` JSON (DESIGN.md), parse_control_query, then the controller
// report at that state for the paper's scenario (what `skateproof control` prints).
#include <cstddef>
#include <cstdint>
#include <string>

#include "harness.hpp"
#include "skateproof/sim/report.hpp"
#include "skateproof/sim/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const skateproof::sim::Scenario scenario = skateproof::sim::load_scenario(
      skateproof::fuzz::data_dir() + "/scenarios/paper-section5.toml");
  const std::string text(reinterpret_cast<const char*>(data), size);
  skateproof::fuzz::input_errors_only([&] {
    const skateproof::sim::ControlQuery q =
        skateproof::sim::parse_control_query("state.json", text);
    (void)skateproof::sim::control_report(scenario, q).dump();
  });
  return 0;
}
