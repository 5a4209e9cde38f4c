// The certificate target's structure-aware mutator (libFuzzer builds only): it keeps inputs
// well formed, so that the checker's expensive checks and the oracle are reached often.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <random>
#include <string>

#include "cert_model.hpp"

extern "C" std::size_t LLVMFuzzerMutate(std::uint8_t* data, std::size_t size, std::size_t max_size);

// Most mutations are made on the parsed certificate and re-serialised with its derived fields
// recomputed; one in eight (and any input the model cannot read) gets libFuzzer's byte mutations,
// so the reader's syntax checks are still exercised.
extern "C" std::size_t LLVMFuzzerCustomMutator(std::uint8_t* data, std::size_t size,
                                               std::size_t max_size, unsigned int seed) {
  std::mt19937_64 rng(seed);
  auto model =
      skateproof::fuzz::parse_model(std::string_view(reinterpret_cast<const char*>(data), size));
  if (!model || rng() % 8 == 0) return LLVMFuzzerMutate(data, size, max_size);
  skateproof::fuzz::mutate(*model, rng);
  const std::string out = skateproof::fuzz::serialise(*model, rng() % 16 != 0);
  if (out.size() > max_size) return LLVMFuzzerMutate(data, size, max_size);
  std::memcpy(data, out.data(), out.size());
  return out.size();
}
