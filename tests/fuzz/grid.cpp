// Fuzz target: the grid TOML (data/grids/*.toml), load_grid and its expansion. A grid that
// loads never lists the same parameter set twice (a repeated mu, eps or eta_bar range would
// certify and print every such set twice): that is a finding, like a crash.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <tuple>
#include <vector>

#include "harness.hpp"
#include "skateproof/model/grid.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = skateproof::fuzz::write_input("grid.toml", data, size);
  skateproof::fuzz::input_errors_only([&] {
    const auto sets = skateproof::model::load_grid(path);
    using Key = std::tuple<double, double, double, double, double, double, int, double, double>;
    std::vector<Key> keys;
    keys.reserve(sets.size());
    for (const auto& p : sets) {
      const auto& t = p.transverse;
      keys.emplace_back(t.eps1, t.eps2, t.eps3, t.eps4, t.eps5, t.eps6, t.mu.at(0), p.domain.eta_lo,
                        p.domain.eta_hi);
    }
    std::sort(keys.begin(), keys.end());
    if (std::adjacent_find(keys.begin(), keys.end()) != keys.end()) {
      std::fprintf(stderr, "grid: %s loads with a parameter set listed twice\n", path.c_str());
      std::abort();
    }
  });
  return 0;
}
