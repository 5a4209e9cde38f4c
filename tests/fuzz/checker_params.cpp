// Fuzz target: the independent checker's own parameter reader (verify-certificate --params),
// checker::read_param_values. It reads through io's one TOML path, like load_params.
#include <cstddef>
#include <cstdint>
#include <string>

#include "harness.hpp"
#include "skateproof/checker/param_values.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = skateproof::fuzz::write_input("checker-params.toml", data, size);
  try {
    (void)skateproof::checker::read_param_values(path);
  } catch (const skateproof::checker::ParamsFileError&) {  // the checker's exit 2
  }
  return 0;
}
