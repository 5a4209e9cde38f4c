// Fuzz target: the grid TOML (data/grids/*.toml), load_grid and its expansion.
#include <cstddef>
#include <cstdint>
#include <string>

#include "harness.hpp"
#include "skateproof/model/grid.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = skateproof::fuzz::write_input("grid.toml", data, size);
  skateproof::fuzz::input_errors_only([&] { (void)skateproof::model::load_grid(path); });
  return 0;
}
