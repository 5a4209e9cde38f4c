// Fuzz target: the map slice TOML (data/maps/*.toml), load_slice.
#include <cstddef>
#include <cstdint>
#include <string>

#include "harness.hpp"
#include "skateproof/cli/slice_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = skateproof::fuzz::write_input("slice.toml", data, size);
  skateproof::fuzz::input_errors_only([&] { (void)skateproof::cli::load_slice(path); });
  return 0;
}
