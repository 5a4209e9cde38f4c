// Fuzz target: the runs.rec result file (montecarlo --resume, merge), read_record_file.
#include <cstddef>
#include <cstdint>
#include <string>

#include "harness.hpp"
#include "skateproof/sim/campaign/campaign.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = skateproof::fuzz::write_input("runs.rec", data, size);
  skateproof::fuzz::input_errors_only([&] { (void)skateproof::campaign::read_record_file(path); });
  return 0;
}
