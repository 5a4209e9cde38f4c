// certify_params PARAMS.toml: hypotheses 1 and 2 of Prop. 4.1 for one parameter set, as
// `skateproof certify` decides them, and the proven margin min |det H_g_bar| (19) over the
// cases. Exit code: 0 certified, 1 violated, 3 undecided, 2 bad input.
#include <algorithm>
#include <exception>
#include <iostream>
#include <limits>

#include "skateproof/certify/certify.hpp"
#include "skateproof/io/decimal.hpp"
#include "skateproof/model/params.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: certify_params PARAMS.toml\n";
    return 2;
  }
  using namespace skateproof;
  try {
    const model::Params params = model::load_params(argv[1]);
    const certify::CertifyOptions options;  // the verdict only (no max |det|)
    const certify::CertifyResult r = certify::certify(params, options);

    std::cout << "parameter set: " << params.source << "\n";
    double margin = std::numeric_limits<double>::infinity();
    for (const certify::CaseResult& c : r.cases) {
      std::cout << "  mu = " << c.mu << ", (eps1, eps3) sign " << (c.eps_sign > 0 ? "+" : "-")
                << ": " << certify::to_string(c.verdict);
      if (c.verdict == certify::Verdict::kCertified) {
        // L is proven below the minimum, U is |det| proven at one point: [L, U] encloses it.
        std::cout << ", min |det H_g_bar| in " << io::outward(c.min_abs_lower, c.min_abs_upper);
        margin = std::min(margin, c.min_abs_lower);
      }
      std::cout << "\n";
    }
    // Hypothesis 2: det H_xi(beta) = eps5 eps6 / 2 for every beta (Sec. IV.C).
    std::cout << "det H_xi in " << io::outward(r.det_Hxi_lower, r.det_Hxi_upper) << "\n";
    std::cout << "verdict: " << certify::to_string(r.verdict) << "\n";
    if (r.verdict == certify::Verdict::kCertified)
      std::cout << "margin: |det H_g_bar| >= " << io::lower(margin) << "\n";
    return certify::exit_code(r.verdict);
  } catch (const std::exception& e) {
    std::cerr << "certify_params: " << e.what() << "\n";
    return 2;
  }
}
