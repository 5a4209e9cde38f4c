// Fuzz target: the Monte-Carlo campaign TOML (data/campaigns/*.toml), load_campaign.
#include <cstddef>
#include <cstdint>
#include <string>

#include "harness.hpp"
#include "skateproof/campaign/campaign.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = skateproof::fuzz::write_input("campaign.toml", data, size);
  skateproof::fuzz::input_errors_only([&] { (void)skateproof::campaign::load_campaign(path); });
  return 0;
}
