#pragma once
/// The fuzzer's own model of a certificate (proofs/FORMAT.md): a tolerant parser, a serialiser
/// that recomputes the derived fields (minima, values hash), and the structure-aware mutations.
/// Written apart from src/skateproof/checker/reader.cpp and src/skateproof/certify/certificate.cpp,
/// so that the oracle (oracle.hpp) does not read a claim through the code it judges.
#include <array>
#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <string_view>
#include <vector>

namespace skateproof::fuzz {

struct CertBox {
  std::array<unsigned, 3> level{};
  std::array<std::uint64_t, 3> index{};
  double bound = 0;
};

struct CertCase {
  int mu = 0, eps_sign = 1, det_sign = 1;
  double L = 0, U = 0;
  std::vector<CertBox> boxes;
};

/// A constant record (docs/certificate.md): kappa24 (with W_g), κ ≤ bound on each α cell
/// (l3 = 0), or a 3-D record (inv_hg, f_g, x4_star, dfg_deta, f12, sigma1, q0, beta1, beta0)
/// on cells of α × η̄.
struct CertConstant {
  std::string kind = "kappa24";  // one of those ten (the model re-spells others as kappa24)
  std::size_t case_index = 0;
  double eta_lo = 0, eta_hi = 0;
  std::array<double, 6> W{};  // w11 w12 w13 w22 w23 w33
  double upper = 0;
  std::vector<CertBox> boxes;
};

/// The constants section's `question` line: the class, range and step-1 gains.
struct CertQuestion {
  long long step1 = 24;
  double eta_lo = 0, eta_hi = 0, u_r_max = 0, u_r3_max = 0, eta_bar_dot_max = 0;
  std::array<double, 9> K{};
  std::array<double, 6> W{};
  double eps_g = 0;
};

struct CertModel {
  std::string file_hash = "0000000000000000";  // kept verbatim (no params file when fuzzing)
  std::uint64_t values_hash = 0;               // as recorded
  double m = 0, l = 0, J = 0, Jb = 0;
  std::array<double, 6> eps{};
  std::vector<int> mu;
  bool sign_switch = false;
  double eta_lo = 0, eta_hi = 0, min_margin = 0;
  double domain_lo = 0, domain_hi = 0;  // the `domain` line
  double result_L = 0;
  std::vector<CertCase> cases;
  std::vector<CertConstant> constants;  // the optional constants section
  CertQuestion question;                // its question line
};

/// FNV-1a 64 (the format's hash), a third implementation (certify and checker have theirs).
std::uint64_t fnv1a64(std::string_view bytes);

/// The 14 `param` lines of m, each with its '\n', as the format spells them.
std::string param_lines(const CertModel& c);

/// Parses any text close enough to the format; nothing when it is not (the fuzzer then falls
/// back to byte mutations). Accepts more than the checker does: it judges nothing.
std::optional<CertModel> parse_model(std::string_view text);

/// The text of c. With `repair`: boxes in canonical order, each case's L the minimum of its
/// bounds, U ≥ L, result L the minimum over cases, the domain line equal to domain.eta_bar and
/// the values hash recomputed, and each constant record's boxes in order with `upper` their
/// largest bound, so that a mutation reaches the checker's expensive checks.
std::string serialise(CertModel c, bool repair);

/// Applies one to three structure-aware mutations (box bounds, box splits and merges, cells,
/// cases, parameter values, constant records).
void mutate(CertModel& c, std::mt19937_64& rng);

/// Lower corners on the 2^-32 grid: the canonical order's key.
std::array<std::uint64_t, 3> corner(const CertBox& b);

}  // namespace skateproof::fuzz
