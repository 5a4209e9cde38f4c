// Fuzz target: the parameter TOML (data/params/*.toml), load_params. A set that loads names
// each mu once (a repeated mu would certify the same cases twice): that is a finding.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "harness.hpp"
#include "skateproof/model/params.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = skateproof::fuzz::write_input("params.toml", data, size);
  skateproof::fuzz::input_errors_only([&] {
    std::vector<int> mu = skateproof::model::load_params(path).transverse.mu;
    std::sort(mu.begin(), mu.end());
    if (std::adjacent_find(mu.begin(), mu.end()) != mu.end()) {
      std::fprintf(stderr, "params: %s loads with a repeated mu\n", path.c_str());
      std::abort();
    }
  });
  return 0;
}
