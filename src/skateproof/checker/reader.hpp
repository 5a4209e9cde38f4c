#pragma once
/// Strict reader of proofs/FORMAT.md. Only syntax is judged here; src/skateproof/checker/verify.cpp
/// judges meaning. Shares no code with the writer (src/skateproof/certify/certificate.cpp).
#include <array>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace skateproof::checker {

/// Cells have level ≤ kMaxLevel per dimension, so they scale to integers below 2^32.
inline constexpr unsigned kMaxLevel = 32;

struct Cell {
  std::array<unsigned, 3> level{};
  std::array<std::uint64_t, 3> index{};  // range k < 2^level is a coverage check, not syntax
  double bound = 0;
  std::size_t line = 0;
};

struct CaseRecord {
  int mu = 0, eps_sign = 0, det_sign = 0;
  double L = 0, U = 0;
  std::vector<Cell> cells;
  std::size_t line = 0;
};

/// An Appendix constant (docs/certificate.md) for the case `case_index` and η̄ ∈ [eta_lo,
/// eta_hi]; each cell claims the quantity ≤ bound on it, and `upper` is the largest bound.
/// kKappa24: κ of controller (24) for W_g (upper triangle), every cell with l3 = 0 (the
/// whole η̄ range). The others are cells of α × η̄ (η̄ unit coordinates over [eta_lo,
/// eta_hi]), W unused: kInvHg ‖H̄_g⁻¹‖_F (≥ ‖H̄_g⁻¹‖₂), kFg |f_g|, kX4 |x4*|, kDfDeta
/// |∂f_g/∂η̄|, kF12 |f_12|, kSigma1 |A_g H̄_g e1|, and the lower-order terms of §6 for the
/// question's class and gains, kQ0, kBeta1, kBeta0 (kappa.hpp); for controller (22) (§7),
/// kKappa22 (κ22 for the question's K_g = diag(k, k, k3) and |u_r3| ≤ u_r3_max) and kRho22
/// (ρ22), both cells of α × η̄. Their names in the file are constant_kind_name's.
enum class ConstantKind {
  kKappa24,
  kInvHg,
  kFg,
  kX4,
  kDfDeta,
  kF12,
  kSigma1,
  kQ0,
  kBeta1,
  kBeta0,
  kKappa22,
  kRho22
};
inline constexpr std::size_t kConstantKinds = 12;
/// "kappa24", "inv_hg", "f_g", "x4_star", "dfg_deta", "f12", "sigma1", "q0", "beta1", "beta0",
/// "kappa22", "rho22".
const char* constant_kind_name(ConstantKind k);
struct ConstantRecord {
  ConstantKind kind = ConstantKind::kKappa24;
  std::size_t case_index = 0;
  double eta_lo = 0, eta_hi = 0;
  std::array<double, 6> W{};
  double upper = 0;
  std::vector<Cell> cells;
  std::size_t line = 0;
};

/// The `question` line of the constants section: what every record is about (the bounds
/// reference's class |η̄| ≤ E and its step-1 gains, as docs/certificate.md gives them). For
/// controller (22) W is I and eps_g 0 (it has neither; verify.cpp requires exactly those).
struct Question {
  int step1 = 24;
  double eta_lo = 0, eta_hi = 0;
  double u_r_max = 0, u_r3_max = 0, eta_bar_dot_max = 0;
  std::array<double, 9> K{};  // row-major
  std::array<double, 6> W{};  // upper triangle
  double eps_g = 0;
  std::size_t line = 0;
};

struct Certificate {
  std::uint64_t params_file_hash = 0;      // recorded
  std::uint64_t params_values_hash = 0;    // recorded
  std::uint64_t values_hash_computed = 0;  // FNV-1a 64 of the `param` lines as read
  double m = 0, l = 0, J = 0, Jb = 0;
  std::array<double, 6> eps{};
  std::vector<int> mu;
  bool sign_switch = false;
  double eta_lo = 0, eta_hi = 0, min_margin = 0;
  double domain_eta_lo = 0, domain_eta_hi = 0;  // the `domain` line
  double result_L = 0;
  std::vector<CaseRecord> cases;
  std::vector<ConstantRecord> constants;  // optional section
  Question question;                      // of the constants section (when it exists)
};

/// Malformed content: the certificate is invalid (exit 1). what() is "line N: format: ...".
class FormatError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};
/// Not a certificate at all (bad magic or version): bad input (exit 2).
class NotACertificate : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Limits against inputs that would exhaust time or memory before any claim is judged. The
/// paper's certificate has 1796 boxes in 62 kB; a box costs about 30 µs and 150 bytes to check,
/// so 2^20 boxes (about 30 s and 160 MB) is the most a certificate may hold, in all cases
/// together, and 64 MiB (some 2 M box lines) the most its file may weigh.
inline constexpr std::size_t kMaxBoxes = std::size_t{1} << 20;
inline constexpr std::size_t kMaxCertificateBytes = std::size_t{64} << 20;
/// Beyond a limit above: not checked, bad input (exit 2). what() is "line N: limit: ..." (or
/// "(file): limit: ...").
class TooLarge : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

Certificate parse_certificate(std::string_view text);

/// FNV-1a 64 (the format's hash; the checker's own implementation).
std::uint64_t fnv1a64(std::string_view bytes);

/// `%a` of x, the spelling the format requires.
std::string hex_double(double x);

}  // namespace skateproof::checker
