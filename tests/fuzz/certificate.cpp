// Fuzz target: the certificate reader and checker (verify-certificate FILE), with the soundness
// oracle (oracle.hpp) on every accepted certificate. Its mutator is certificate_mutator.cpp.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "cert_model.hpp"
#include "harness.hpp"
#include "oracle.hpp"
#include "skateproof/checker/verify.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = skateproof::fuzz::write_input("input.cert", data, size);
  skateproof::checker::VerifyOptions options;
  options.threads = 1;  // libFuzzer runs one input at a time; the result is thread-independent
  const auto report = skateproof::checker::verify_certificate_file(path, options);
  if (report.exit_code < 0 || report.exit_code > 2) {
    std::fprintf(stderr, "checker: exit code %d outside 0..2\n", report.exit_code);
    std::abort();
  }
  // SKATEPROOF_FUZZ_VERBOSE=1: each verdict on stderr, to see how often inputs are accepted.
  static const bool verbose = std::getenv("SKATEPROOF_FUZZ_VERBOSE") != nullptr;
  if (verbose)
    std::fprintf(stderr, "checker: exit %d %s\n", report.exit_code, report.reason.c_str());
  if (report.exit_code != 0) return 0;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto model = skateproof::fuzz::parse_model(text);
  if (!model) {
    std::fprintf(stderr, "oracle: the checker accepted a text the oracle cannot read\n");
    std::abort();
  }
  if (auto failure = skateproof::fuzz::oracle_failure(*model)) {
    std::fprintf(stderr, "oracle: accepted certificate whose claim is false: %s\n",
                 failure->c_str());
    std::abort();
  }
  return 0;
}
