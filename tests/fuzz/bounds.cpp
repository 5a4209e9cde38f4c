// Fuzz target: the bounds reference TOML (data/bounds/*.toml), load_bounds_input.
#include <cstddef>
#include <cstdint>
#include <string>

#include "harness.hpp"
#include "skateproof/appendix/bounds.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = skateproof::fuzz::write_input("bounds.toml", data, size);
  skateproof::fuzz::input_errors_only([&] { (void)skateproof::bounds::load_bounds_input(path); });
  return 0;
}
