// Fuzz target: the scenario TOML (data/scenarios/*.toml) and the files it names, load_scenario.
#include <cstddef>
#include <cstdint>
#include <string>

#include "harness.hpp"
#include "skateproof/sim/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = skateproof::fuzz::write_input("scenario.toml", data, size);
  skateproof::fuzz::input_errors_only([&] { (void)skateproof::sim::load_scenario(path); });
  return 0;
}
