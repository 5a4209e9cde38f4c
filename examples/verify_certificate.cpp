// verify_certificate CERT [PARAMS.toml]: a proof certificate (proofs/FORMAT.md) checked by the
// independent checker, which shares no code with the certifier (Arb balls, closed form of
// det H_g_bar). With PARAMS.toml it also requires that the certificate was made from that
// file (a stale certificate is invalid). Exit code: 0 valid, 1 invalid, 2 unreadable.
#include <iostream>

#include "skateproof/checker/verify.hpp"
#include "skateproof/io/decimal.hpp"

int main(int argc, char** argv) {
  if (argc != 2 && argc != 3) {
    std::cerr << "usage: verify_certificate CERT [PARAMS.toml]\n";
    return 2;
  }
  using namespace skateproof;
  checker::VerifyOptions options;
  if (argc == 3) options.params_file = argv[2];
  const checker::VerifyReport rep = checker::verify_certificate_file(argv[1], options);
  std::cout << "certificate: " << argv[1] << "\n";
  if (rep.exit_code != 0) {
    std::cout << (rep.exit_code == 1 ? "invalid: " : "unreadable: ") << rep.reason << "\n";
    return rep.exit_code;
  }
  std::cout << "valid: " << rep.cases << " cases, " << rep.boxes << " boxes, " << rep.bisected_boxes
            << " bisected\n"
            << "margin: |det H_g_bar| >= " << io::lower(rep.L) << " on the whole domain\n";
  return 0;
}
