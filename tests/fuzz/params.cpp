// Fuzz target: the parameter TOML (data/params/*.toml), load_params.
#include <cstddef>
#include <cstdint>
#include <string>

#include "harness.hpp"
#include "skateproof/model/params.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = skateproof::fuzz::write_input("params.toml", data, size);
  skateproof::fuzz::input_errors_only([&] { (void)skateproof::model::load_params(path); });
  return 0;
}
