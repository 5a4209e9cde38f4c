// Fuzz target: the runs.rec result file (montecarlo --resume, merge), read_record_file and then
// summarize.
#include <cstddef>
#include <cstdint>
#include <string>

#include "harness.hpp"
#include "skateproof/campaign/campaign.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = skateproof::fuzz::write_input("runs.rec", data, size);
  // What --resume and merge do with a file that reads: summarise its records from its meta.
  skateproof::fuzz::input_errors_only([&] {
    const auto rf = skateproof::campaign::read_record_file(path);
    (void)skateproof::campaign::summarize(rf.meta, rf.records);
  });
  return 0;
}
