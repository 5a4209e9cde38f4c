#include "skateproof/certify/certificate.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <tuple>

#include "skateproof/io/files.hpp"
#include "skateproof/io/hash.hpp"
#include "skateproof/io/hexfloat.hpp"
#include "skateproof/model/params.hpp"

namespace skateproof {
namespace {

constexpr unsigned kMaxLevel = 32;  // proofs/FORMAT.md: levels ≤ 32, so cells scale to 2^32

// The %a spelling is exact and round-trips; the checker insists on it.
std::string hex(double x) {
  if (!std::isfinite(x)) throw std::invalid_argument("certificate: non-finite value");
  return io::to_hex(x);
}

using io::hex64;

// The `param` lines in their fixed order; their bytes are what params_values_fnv1a64 hashes.
std::string param_lines(const model::Params& p) {
  std::string s;
  auto put = [&](const char* key, const std::string& value) {
    s += "param ";
    s += key;
    s += ' ';
    s += value;
    s += '\n';
  };
  put("plant.m", hex(p.plant.m));
  put("plant.l", hex(p.plant.l));
  put("plant.J", hex(p.plant.J));
  put("plant.Jb", hex(p.plant.Jb));
  const auto& t = p.transverse;
  put("transverse.eps1", hex(t.eps1));
  put("transverse.eps2", hex(t.eps2));
  put("transverse.eps3", hex(t.eps3));
  put("transverse.eps4", hex(t.eps4));
  put("transverse.eps5", hex(t.eps5));
  put("transverse.eps6", hex(t.eps6));
  std::string mu;
  for (int m : t.mu) {  // not `(… ? "" : " ") + …`: a false -Wrestrict in g++ 12 -O3
    if (!mu.empty()) mu += ' ';
    mu += std::to_string(m);
  }
  put("transverse.mu", mu);
  put("transverse.sign_switch", t.sign_switch ? "1" : "0");
  put("domain.eta_bar", hex(p.domain.eta_lo) + " " + hex(p.domain.eta_hi));
  put("gate.min_margin", hex(p.min_margin));
  return s;
}

// Lower corner scaled to 2^32 per dimension: the canonical order of FORMAT.md.
std::tuple<std::uint64_t, std::uint64_t, std::uint64_t, std::uint8_t, std::uint8_t, std::uint8_t>
order_key(const CertBox& b) {
  auto k = [&](int d) { return std::uint64_t{b.index[d]} << (kMaxLevel - b.level[d]); };
  return {k(0), k(1), k(2), b.level[0], b.level[1], b.level[2]};
}

void check_box(const CertBox& b) {
  for (int d = 0; d < 3; ++d) {
    if (b.level[d] > kMaxLevel) throw std::invalid_argument("certificate: cell level > 32");
    if (std::uint64_t{b.index[d]} >= (std::uint64_t{1} << b.level[d]))
      throw std::invalid_argument("certificate: cell index >= 2^level");
  }
}

// Box lines in canonical order.
void put_boxes(std::string& s, std::vector<CertBox> boxes) {
  for (const auto& b : boxes) check_box(b);
  std::stable_sort(boxes.begin(), boxes.end(),
                   [](const CertBox& a, const CertBox& b) { return order_key(a) < order_key(b); });
  for (const auto& b : boxes) {
    for (int d = 0; d < 3; ++d) s += std::to_string(b.level[d]) + ' ';
    for (int d = 0; d < 3; ++d) s += std::to_string(b.index[d]) + ' ';
    s += hex(b.bound);
    s += '\n';
  }
}

// The record's kind as the file spells it (docs/certificate.md).
const char* kind_name(ConstantCertificate::Kind k) {
  switch (k) {
    case ConstantCertificate::Kind::kKappa24:
      return "kappa24";
    case ConstantCertificate::Kind::kInvHg:
      return "inv_hg";
    case ConstantCertificate::Kind::kFg:
      return "f_g";
    case ConstantCertificate::Kind::kX4:
      return "x4_star";
    case ConstantCertificate::Kind::kDfDeta:
      return "dfg_deta";
    case ConstantCertificate::Kind::kF12:
      return "f12";
    case ConstantCertificate::Kind::kSigma1:
      return "sigma1";
    case ConstantCertificate::Kind::kQ0:
      return "q0";
    case ConstantCertificate::Kind::kBeta1:
      return "beta1";
    case ConstantCertificate::Kind::kBeta0:
      return "beta0";
    case ConstantCertificate::Kind::kKappa22:
      return "kappa22";
    case ConstantCertificate::Kind::kRho22:
      return "rho22";
  }
  throw std::invalid_argument("certificate: unknown constant kind");
}

}  // namespace

std::string certificate_text(const model::Params& params, const std::string& params_file_text,
                             const std::vector<CaseCertificate>& cases,
                             const std::vector<ConstantCertificate>& constants,
                             const AppendixQuestion& q) {
  const std::string plines = param_lines(params);
  std::string s;
  s.reserve(64 * 1024);
  s += "skateproof-certificate 1\n";
  s += "claim det_Hg_bar_bounded_away_from_zero\n";
  s += "params_file_fnv1a64 " + hex64(io::fnv1a64(params_file_text)) + "\n";
  s += "params_values_fnv1a64 " + hex64(io::fnv1a64(plines)) + "\n";
  s += plines;
  s += "domain alpha1 0 2pi alpha2 0 2pi eta_bar " + hex(params.domain.eta_lo) + " " +
       hex(params.domain.eta_hi) + "\n";
  double result = cases.empty() ? 0.0 : cases.front().L;
  for (const auto& c : cases) result = std::min(result, c.L);
  s += "result L " + hex(result) + "\n";
  s += "cases " + std::to_string(cases.size()) + "\n";
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const CaseCertificate& c = cases[i];
    if (c.mu != 0 && c.mu != 1) throw std::invalid_argument("certificate: mu must be 0 or 1");
    if ((c.eps_sign != 1 && c.eps_sign != -1) || (c.det_sign != 1 && c.det_sign != -1))
      throw std::invalid_argument("certificate: signs must be +1 or -1");
    s += "case " + std::to_string(i) + " mu " + std::to_string(c.mu) + " eps_sign " +
         std::to_string(c.eps_sign) + " det_sign " + std::to_string(c.det_sign) + " L " + hex(c.L) +
         " U " + hex(c.U) + " boxes " + std::to_string(c.boxes.size()) + "\n";
    put_boxes(s, c.boxes);
  }
  if (!constants.empty()) {
    s += "constants " + std::to_string(constants.size()) + "\n";
    if (q.step1 != 22 && q.step1 != 24)
      throw std::invalid_argument("certificate: the question's step1 must be 22 or 24");
    s += "question step1 " + std::to_string(q.step1) + " eta_bar " + hex(q.eta_lo) + " " +
         hex(q.eta_hi) + " u_r_max " + hex(q.u_r_max) + " u_r3_max " + hex(q.u_r3_max) +
         " eta_bar_dot_max " + hex(q.eta_bar_dot_max) + " K_g";
    for (double k : q.K_g) s += " " + hex(k);
    s += " W_g";
    for (double w : q.W_g) s += " " + hex(w);
    s += " eps_g " + hex(q.eps_g) + "\n";
    for (std::size_t i = 0; i < constants.size(); ++i) {
      const ConstantCertificate& k = constants[i];
      if (k.case_index >= cases.size())
        throw std::invalid_argument("certificate: constant record names no case");
      if (k.eta_lo != q.eta_lo || k.eta_hi != q.eta_hi)
        throw std::invalid_argument("certificate: constant record over another eta_bar range");
      double upper = 0;
      for (const auto& b : k.boxes) {
        if (!(b.bound >= 0)) throw std::invalid_argument("certificate: negative constant bound");
        if (k.kind == ConstantCertificate::Kind::kKappa24 && (b.level[2] != 0 || b.index[2] != 0))
          throw std::invalid_argument(
              "certificate: constant cell not over the whole eta_bar range");
        upper = std::max(upper, b.bound);
      }
      const bool kappa = k.kind == ConstantCertificate::Kind::kKappa24;
      s += "constant " + std::to_string(i) + " " + kind_name(k.kind) + " case " +
           std::to_string(k.case_index) + " eta_bar " + hex(k.eta_lo) + " " + hex(k.eta_hi);
      if (kappa) {
        s += " W_g";
        for (double w : k.W) s += " " + hex(w);
      }
      s += " upper " + hex(upper) + " boxes " + std::to_string(k.boxes.size()) + "\n";
      put_boxes(s, k.boxes);
    }
  }
  s += "end\n";
  return s;
}

void write_certificate(const std::string& path, const model::Params& params,
                       const std::string& params_file_text,
                       const std::vector<CaseCertificate>& cases,
                       const std::vector<ConstantCertificate>& constants,
                       const AppendixQuestion& question) {
  const std::string text = certificate_text(params, params_file_text, cases, constants, question);
  io::write_file_atomic(path, text);
}

}  // namespace skateproof
