#include "skateproof/appendix/bounds.hpp"

#include <cmath>
#include <limits>

#include "skateproof/model/params.hpp"
#include "skateproof/io/toml_check.hpp"

namespace skateproof::bounds {

namespace {

using tomlcheck::fail;
namespace bn = boost::numeric;

double lo(const Interval& x) { return bn::lower(x); }
double hi(const Interval& x) { return bn::upper(x); }

/// A class bound read from decimal text: the double one ulp above, so that the value meant
/// by the text is certainly below it.
double up_one_ulp(double x) { return std::nextafter(x, std::numeric_limits<double>::infinity()); }

Mat3 gain_matrix(const std::string& file, const toml::table& t, const std::string& name) {
  const std::string key = "control." + name;
  const toml::node& n = tomlcheck::require(file, t, "control", name);
  const auto* a = n.as_array();
  if (!a || a->size() != 3) fail(file, key, "expected 3 numbers (diagonal) or 3 rows of 3");
  Mat3 m{};
  for (std::size_t i = 0; i < 3; ++i) {
    if (const auto* row = (*a)[i].as_array()) {
      if (row->size() != 3) fail(file, key, "each row needs 3 numbers");
      for (std::size_t j = 0; j < 3; ++j) m[i][j] = tomlcheck::number(file, key, (*row)[j]);
    } else {
      m[i][i] = tomlcheck::number(file, key, (*a)[i]);
    }
  }
  return m;
}

double nonneg(const std::string& file, const toml::table& t, const std::string& name) {
  const double x = tomlcheck::require_number(file, t, "reference_class", name);
  if (x < 0) fail(file, "reference_class." + name, "must be non-negative");
  return x;
}

Interval sym(const Mat3& a, std::size_t i, std::size_t j) {
  return (Interval(a[i][j]) + Interval(a[j][i])) / Interval(2.0);
}

}  // namespace

BoundsInput load_bounds_input(const std::string& path) {
  const toml::table root = tomlcheck::parse(path);
  tomlcheck::reject_unknown(path, root, "", {"description", "reference_class", "control"});
  BoundsInput in;
  in.source = path;
  if (const toml::node* d = root.get("description")) {
    if (!d->as_string()) fail(path, "description", "expected a string");
    in.description = d->as_string()->get();
  }
  const toml::table& rc = tomlcheck::require_table(path, root, "", "reference_class");
  tomlcheck::reject_unknown(path, rc, "reference_class",
                            {"u_r_max", "u_r3_max", "eta_bar_max", "eta_bar_dot_max"});
  ReferenceClass& r = in.reference;
  r.u_r_max = nonneg(path, rc, "u_r_max");
  r.u_r3_max = rc.get("u_r3_max") ? nonneg(path, rc, "u_r3_max") : r.u_r_max;
  if (r.u_r3_max > r.u_r_max) fail(path, "reference_class.u_r3_max", "exceeds u_r_max");
  r.eta_bar_max = nonneg(path, rc, "eta_bar_max");
  r.eta_bar_dot_max = nonneg(path, rc, "eta_bar_dot_max");
  r.u_r_max = up_one_ulp(r.u_r_max);
  r.u_r3_max = up_one_ulp(r.u_r3_max);
  r.eta_bar_dot_max = up_one_ulp(r.eta_bar_dot_max);

  const toml::table& ct = tomlcheck::require_table(path, root, "", "control");
  tomlcheck::reject_unknown(path, ct, "control", {"step1", "K_g", "W_g"});
  const long long s = tomlcheck::integer(path, "control.step1",
                                         tomlcheck::require(path, ct, "control", "step1"));
  if (s != 22 && s != 24) fail(path, "control.step1", "expected 22 or 24");
  in.gains.step1 = static_cast<int>(s);
  in.gains.K_g = gain_matrix(path, ct, "K_g");
  if (in.gains.step1 == 24) {
    in.gains.W_g = gain_matrix(path, ct, "W_g");
  } else {
    if (ct.get("W_g")) fail(path, "control.W_g", "only used by step1 = 24");
    for (std::size_t i = 0; i < 3; ++i) in.gains.W_g[i][i] = 1.0;
  }
  return in;
}

BoundsResult compute(const CertifiedConstants& k, const BoundsInput& in) {
  const std::string& file = in.source;
  const ReferenceClass& rc = in.reference;
  if (-rc.eta_bar_max < k.eta_lo || rc.eta_bar_max > k.eta_hi)
    fail(file, "reference_class.eta_bar_max",
         "the class leaves the certified domain of eta_bar [" + std::to_string(k.eta_lo) + ", " +
             std::to_string(k.eta_hi) + "]");
  BoundsResult r;
  const Interval one(1.0), two(2.0);
  r.eps_f = Interval(k.eps_f);
  r.eps_h = Interval(k.eps_h);
  const Interval ef1 = one + r.eps_f;

  // λ_min of the symmetric part of K_g (zᵀK_g z = zᵀ S z): Gershgorin lower bound.
  const Mat3& K = in.gains.K_g;
  double lam = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < 3; ++i) {
    Interval g = sym(K, i, i);
    for (std::size_t j = 0; j < 3; ++j)
      if (j != i) g -= bn::abs(sym(K, i, j));
    lam = std::min(lam, lo(g));
  }
  if (!(lam > 0))
    fail(file, "control.K_g", "no positive lower bound on lambda_min((K_g + K_g^T)/2) (Gershgorin)");
  r.lambda_min = Interval(lam, lam);
  // ‖K‖₂ ≤ sqrt(‖K‖₁ ‖K‖∞).
  Interval n1(0.0), ninf(0.0);
  for (std::size_t i = 0; i < 3; ++i) {
    Interval row(0.0), col(0.0);
    for (std::size_t j = 0; j < 3; ++j) {
      row += bn::abs(Interval(K[i][j]));
      col += bn::abs(Interval(K[j][i]));
    }
    ninf = bn::max(ninf, row);
    n1 = bn::max(n1, col);
  }
  r.K_norm = sqrt(n1 * ninf);

  // ρ_W = sqrt((W⁻¹)₁₁ λ_max(W)) ≥ 1 (proofs/appendix-bounds.md, step (24)).
  r.rho_W = one;
  if (in.gains.step1 == 24) {
    const Mat3& W = in.gains.W_g;
    for (std::size_t i = 0; i < 3; ++i)
      for (std::size_t j = 0; j < i; ++j)
        if (W[i][j] != W[j][i]) fail(file, "control.W_g", "must be symmetric");
    const auto w = [&](std::size_t i, std::size_t j) { return Interval(W[i][j]); };
    const Interval m1 = w(0, 0), m2 = w(0, 0) * w(1, 1) - w(0, 1) * w(1, 0);
    const Interval cof11 = w(1, 1) * w(2, 2) - w(1, 2) * w(2, 1);
    const Interval det = w(0, 0) * cof11 - w(0, 1) * (w(1, 0) * w(2, 2) - w(1, 2) * w(2, 0)) +
                         w(0, 2) * (w(1, 0) * w(2, 1) - w(1, 1) * w(2, 0));
    if (!(bn::interval_lib::cergt(m1, 0.0) && bn::interval_lib::cergt(m2, 0.0) &&
          bn::interval_lib::cergt(det, 0.0)))
      fail(file, "control.W_g", "not proven positive definite (leading minors)");
    Interval lmax(0.0);
    for (std::size_t i = 0; i < 3; ++i) {
      Interval g = w(i, i);
      for (std::size_t j = 0; j < 3; ++j)
        if (j != i) g += bn::abs(w(i, j));
      lmax = bn::max(lmax, g);
    }
    r.rho_W = bn::max(one, sqrt(cof11 / det * lmax));
  }

  // ‖B_g⁻¹‖ = ‖H̄_g⁻¹ A_g⁻¹ R̄ᵀ‖ ≤ sup‖H̄_g⁻¹‖ (1 + ε_f)   (21), (17): A_g⁻¹ = 2I − A_g.
  r.B_inv = Interval(k.inv_Hg_norm) * ef1;
  // |p_g| ≤ M + M3 (|z_g| + ε_f)   (14), (15);  |q_g| ≤ (1+ε_f)(D |η̄̇| + |p_g|)   (21), (46).
  const Interval M(rc.u_r_max), M3(rc.u_r3_max), D(k.dfg_deta_norm), ed(rc.eta_bar_dot_max);
  const Interval c1_22 = r.B_inv * (r.K_norm + ef1 * M3);
  const Interval c0_22 = r.B_inv * ef1 * (D * ed + M + M3 * r.eps_f);
  r.c_22 = bn::max(c1_22, c0_22);
  r.c_24 = r.rho_W * r.c_22;
  const bool s24 = in.gains.step1 == 24;
  r.c1 = s24 ? r.rho_W * c1_22 : c1_22;
  r.c0 = s24 ? r.rho_W * c0_22 : c0_22;
  r.c = s24 ? r.c_24 : r.c_22;

  // ε̄_h = λ_min / (c (1 + ε_f))   (50), corrected (factor 2 of (42)).
  r.eps_h_bar = r.lambda_min / (r.c * ef1);
  r.factor = r.eps_h_bar / r.eps_h;
  r.proven = bn::interval_lib::cerlt(r.eps_h, r.eps_h_bar);

  // (49).
  r.limsup_x4 = r.eps_h;
  r.limsup_x5 = r.eps_h * ef1;
  if (r.proven) {
    // limsup |z_g| ≤ (1+ε_f)[ε_h(1+ε_f)(1+ε_f+ε_h) + c ε_h] / (λ_min − c(1+ε_f)ε_h).
    const Interval num = ef1 * (r.eps_h * ef1 * (ef1 + r.eps_h) + r.c * r.eps_h);
    const Interval den = r.lambda_min - r.c * ef1 * r.eps_h;
    r.limsup_z_g = num / den;
    r.limsup_g = r.limsup_z_g + r.eps_f;
    r.limsup_g_fg = r.limsup_z_g + Interval(k.f_g_sup);
  } else {
    const double inf = std::numeric_limits<double>::infinity();
    r.limsup_z_g = r.limsup_g = r.limsup_g_fg = Interval(0.0, inf);
  }
  return r;
}

nlohmann::json to_json(const BoundsResult& r, const CertifiedConstants& k, const BoundsInput& in) {
  const auto up = [](const Interval& x) { return hi(x); };
  nlohmann::json j;
  j["bounds_file"] = in.source;
  j["description"] = in.description;
  j["regime"] = r.proven ? "proven" : "outside";
  j["step1"] = in.gains.step1;
  j["inputs"] = {{"eps_f_upper", k.eps_f},
                 {"f_g_sup_upper", k.f_g_sup},
                 {"eps_h_upper", k.eps_h},
                 {"inv_Hg_norm_upper", k.inv_Hg_norm},
                 {"dfg_deta_norm_upper", k.dfg_deta_norm},
                 {"eta_bar_domain", {k.eta_lo, k.eta_hi}},
                 {"u_r_max", in.reference.u_r_max},
                 {"u_r3_max", in.reference.u_r3_max},
                 {"eta_bar_max", in.reference.eta_bar_max},
                 {"eta_bar_dot_max", in.reference.eta_bar_dot_max}};
  j["lambda_min_lower"] = lo(r.lambda_min);
  j["K_g_norm_upper"] = up(r.K_norm);
  j["rho_W_upper"] = up(r.rho_W);
  j["B_inv_norm_upper"] = up(r.B_inv);
  j["c1_upper"] = up(r.c1);
  j["c0_upper"] = up(r.c0);
  j["c_22_upper"] = up(r.c_22);
  j["c_24_upper"] = up(r.c_24);
  j["c_upper"] = up(r.c);
  j["eps_h_bar_lower"] = lo(r.eps_h_bar);
  j["factor_lower"] = lo(r.factor);
  j["proven"] = r.proven;
  j["limsup_x4_tilde_upper"] = up(r.limsup_x4);
  j["limsup_x5_tilde_upper"] = up(r.limsup_x5);
  if (r.proven) {
    j["limsup_z_g_upper"] = up(r.limsup_z_g);
    j["limsup_g_tilde_upper"] = up(r.limsup_g);
    j["limsup_g_tilde_upper_with_sup_f_g"] = up(r.limsup_g_fg);
  } else {
    j["limsup_z_g_upper"] = nullptr;
    j["limsup_g_tilde_upper"] = nullptr;
    j["limsup_g_tilde_upper_with_sup_f_g"] = nullptr;
  }
  return j;
}

}  // namespace skateproof::bounds
