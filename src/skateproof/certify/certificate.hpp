#pragma once
/// Proof certificates for |det H̄_g| ≥ L (Sec. IV.B, (18)–(19), (35)–(37)); format:
/// proofs/FORMAT.md. This is the only certify-side code that touches certificates; the checker
/// (src/checker) reads them with its own code.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace skateproof {

struct CertBox {                       // a dyadic cell of the domain
  std::array<std::uint8_t, 3> level;   // per dimension: α1, α2, η̄
  std::array<std::uint32_t, 3> index;  // cell k in [0, 2^level)
  double bound;                        // proven: sign * det H̄_g ≥ bound > 0 on the cell
};
// cell coordinates: α_i ∈ 2π·[k/2^ℓ, (k+1)/2^ℓ]; η̄ ∈ lo + (hi−lo)·[k/2^ℓ, (k+1)/2^ℓ] (lo, hi the
// file's doubles, evaluated rigorously)
struct CaseCertificate {
  int mu;        // 0 or 1
  int eps_sign;  // +1: (ε1, ε3) as in the file; −1: (−ε1, −ε3)
  int det_sign;  // +1 or −1: the proven sign of det H̄_g
  double L;      // claimed: min over boxes of bound (a proven lower bound of |det|)
  double U;      // smallest |det| found at a point (informative)
  std::vector<CertBox> boxes;
};
/// The question the Appendix constant records answer (docs/certificate.md, the `question`
/// line): the bounds reference's class |η̄| ≤ E (eta_lo = −E, eta_hi = E), class constants and
/// step-1 gains, as the bounds file's reader holds them (control/bounds_file.hpp: the class
/// constants and ε_g one ulp above their decimal text). Every record is about exactly this.
struct AppendixQuestion {
  int step1 = 24;
  double eta_lo = 0, eta_hi = 0;
  double u_r_max = 0, u_r3_max = 0, eta_bar_dot_max = 0;
  std::array<double, 9> K_g{};  // row-major
  std::array<double, 6> W_g{};  // upper triangle w11 w12 w13 w22 w23 w33
  double eps_g = 0;
};
/// An Appendix constant (docs/certificate.md) on case `case_index` and η̄ ∈ [eta_lo, eta_hi]
/// (the question's range): κ of controller (24) for W_g (upper triangle w11 w12 w13 w22 w23
/// w33), each box an α cell with level 0 and index 0 in η̄ (the whole range) claiming κ ≤ bound
/// on it; or a pointwise quantity, each box a cell of α × η̄ claiming the quantity ≤ bound on it.
struct ConstantCertificate {
  /// kappa24: κ of (24) for W_g, cells over the whole η̄ range. Cells of α × η̄ (W unused):
  /// inv_hg ‖H̄_g⁻¹‖_F, f_g |f_g|, x4_star |x4*|, dfg_deta |∂f_g/∂η̄|, f12 |f_12|, sigma1
  /// |A_g H̄_g e1|, and the lower-order terms of §6 with the question's class and gains: q0,
  /// beta1, beta0; for controller (22) (§7, K_g = diag(k, k, k3) of the question), kappa22
  /// (κ22, cells of α × η̄) and rho22 (ρ22).
  enum class Kind {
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
  } kind = Kind::kKappa24;
  std::size_t case_index = 0;
  double eta_lo = 0, eta_hi = 0;
  std::array<double, 6> W{};
  std::vector<CertBox> boxes;
};
namespace model {
struct Params;  // from "model/params.hpp"
}
/// Writes the certificate atomically (temp file + rename); throws InputError on I/O failure.
void write_certificate(const std::string& path, const model::Params& params,
                       const std::string& params_file_text,
                       const std::vector<CaseCertificate>& cases,
                       const std::vector<ConstantCertificate>& constants = {},
                       const AppendixQuestion& question = {});

/// The certificate text write_certificate writes (boxes sorted canonically). Throws
/// std::invalid_argument for a cell the format cannot hold (level > 32, index ≥ 2^level,
/// non-finite bound), a case with mu ∉ {0,1} or a sign ∉ {−1,+1}, or a constant record
/// naming no case, with a negative bound, a cell not over the whole η̄ range, or an η̄ range
/// other than the question's.
std::string certificate_text(const model::Params& params, const std::string& params_file_text,
                             const std::vector<CaseCertificate>& cases,
                             const std::vector<ConstantCertificate>& constants = {},
                             const AppendixQuestion& question = {});

}  // namespace skateproof
