// The formula harness (support/formula_harness.hpp) over every formula entry point of
// transverse/, each with its other arguments fixed, at special and seeded random points of the
// paper's set (both μ and signs) and of seeded random sets. The closed forms' agreement with
// their definitions and the hand derivatives' with autodiff are tested in transverse_test.cpp.
#include <catch2/catch.hpp>
#include <random>
#include <vector>

#include "skateproof/transverse/first_subsystem.hpp"
#include "skateproof/transverse/second_subsystem.hpp"
#include "skateproof/transverse/transverse.hpp"
#include "support/formula_harness.hpp"

using namespace skateproof;
using skateproof::test::check_formula;

namespace {

constexpr double kPi = 3.141592653589793;

// The arguments an entry point does not take as harness inputs.
struct Setting {
  transverse::FcParams<double> p;
  transverse::HParams<double> h;
  Vec3<double> z_g, p_g, z_xi;
  double eta_dot;
};

template <typename T>
transverse::FcParams<T> lift(const transverse::FcParams<double>& p) {
  return {lit<T>(p.eps1), lit<T>(p.eps2), lit<T>(p.eps3), lit<T>(p.eps4), lit<T>(p.mu)};
}
template <typename T>
transverse::HParams<T> lift(const transverse::HParams<double>& h) {
  return {lit<T>(h.eps5), lit<T>(h.eps6)};
}
template <typename T>
Vec3<T> lift(const Vec3<double>& v) {
  return Vec3<T>(lit<T>(v(0)), lit<T>(v(1)), lit<T>(v(2)));
}

// Appends a matrix's entries (column-major) to out.
template <typename T, typename M>
void put(std::vector<T>& out, const M& m) {
  for (Eigen::Index j = 0; j < m.cols(); ++j)
    for (Eigen::Index i = 0; i < m.rows(); ++i) out.push_back(m(i, j));
}

// Each formula: kIn inputs, kOut outputs, `inputs(alpha1, alpha2, eta, beta)` the harness
// point for the setting's (α, η̄, β).

struct FcFormula {  // (37) and its hand derivative ∂f_c/∂α
  static constexpr int kIn = 2, kOut = 12;
  static constexpr const char* kName = "f_c (37)";
  Setting s;
  template <typename T>
  std::vector<T> operator()(const std::array<T, kIn>& x) const {
    std::vector<T> o;
    put(o, f_c(lift<T>(s.p), x[0], x[1]));
    put(o, df_c_dalpha(lift<T>(s.p), x[0], x[1]));
    return o;
  }
  std::array<double, kIn> inputs(double a1, double a2, double, double) const { return {a1, a2}; }
};

struct PsiFormula {  // (36) and ∂Ψ/∂f_c, ∂Ψ/∂η̄, at f_c = f_c(α)
  static constexpr int kIn = 5, kOut = 24;
  static constexpr const char* kName = "Psi (36)";
  Setting s;
  template <typename T>
  std::vector<T> operator()(const std::array<T, kIn>& x) const {
    const Vec4<T> fc(x[0], x[1], x[2], x[3]);
    std::vector<T> o;
    put(o, transverse::Psi(fc, x[4]));
    put(o, transverse::dPsi_dfc(fc, x[4]));
    put(o, transverse::dPsi_deta(fc, x[4]));
    return o;
  }
  std::array<double, kIn> inputs(double a1, double a2, double eta, double) const {
    const Vec4<double> fc = f_c(s.p, a1, a2);
    return {fc(0), fc(1), fc(2), fc(3), eta};
  }
};

struct TransverseFormula {  // f (35): f_g, x4* and their partial derivatives
  static constexpr int kIn = 3, kOut = 16;
  static constexpr const char* kName = "f, x4* (35)";
  Setting s;
  template <typename T>
  std::vector<T> operator()(const std::array<T, kIn>& x) const {
    const transverse::TransverseValue<T> v = transverse_value(lift<T>(s.p), x[0], x[1], x[2]);
    std::vector<T> o;
    put(o, v.f_g);
    o.push_back(v.x4_star);
    put(o, v.df_g_dalpha);
    put(o, v.df_g_deta);
    put(o, v.dx4_dalpha);
    o.push_back(v.dx4_deta);
    return o;
  }
  std::array<double, kIn> inputs(double a1, double a2, double eta, double) const {
    return {a1, a2, eta};
  }
};

struct PsiValueFormula {  // f_g, x4* and ∂f_g/∂η̄ of (35) without α-derivatives
  static constexpr int kIn = 3, kOut = 7;
  static constexpr const char* kName = "psi_value (35)";
  Setting s;
  template <typename T>
  std::vector<T> operator()(const std::array<T, kIn>& x) const {
    const transverse::PsiValue<T> v =
        psi_value(lift<T>(s.p), transverse::fc_trig(x[0], x[1]), x[2]);
    std::vector<T> o;
    put(o, v.f_g);
    o.push_back(v.x4_star);
    put(o, v.df_g_deta);
    return o;
  }
  std::array<double, kIn> inputs(double a1, double a2, double eta, double) const {
    return {a1, a2, eta};
  }
};

struct HFormula {  // (39) and dh/dβ
  static constexpr int kIn = 1, kOut = 6;
  static constexpr const char* kName = "h (39)";
  Setting s;
  template <typename T>
  std::vector<T> operator()(const std::array<T, kIn>& x) const {
    std::vector<T> o;
    put(o, h_fn(lift<T>(s.h), x[0]));
    put(o, dh_dbeta(lift<T>(s.h), x[0]));
    return o;
  }
  std::array<double, kIn> inputs(double, double, double, double beta) const { return {beta}; }
};

struct HgBarFormula {  // H̄_g (19)
  static constexpr int kIn = 3, kOut = 9;
  static constexpr const char* kName = "H_g_bar (19)";
  Setting s;
  template <typename T>
  std::vector<T> operator()(const std::array<T, kIn>& x) const {
    std::vector<T> o;
    put(o, H_g_bar(transverse_value(lift<T>(s.p), x[0], x[1], x[2])));
    return o;
  }
  std::array<double, kIn> inputs(double a1, double a2, double eta, double) const {
    return {a1, a2, eta};
  }
};

struct DetFormula {  // det H̄_g: by cofactors, the closed form, N(α), the closed form at two ends
  static constexpr int kIn = 3, kOut = 5;
  static constexpr const char* kName = "det H_g_bar (19), closed form";
  Setting s;
  template <typename T>
  std::vector<T> operator()(const std::array<T, kIn>& x) const {
    const transverse::FcParams<T> p = lift<T>(s.p);
    const std::array<T, 2> ends =
        det_H_g_bar_closed_ends(p, x[0], x[1], T(x[2] - lit<T>(0.25)), x[2], lit<T>(1));
    return {det_H_g_bar(p, x[0], x[1], x[2]), det_H_g_bar_closed(p, x[0], x[1], x[2]),
            det_H_g_bar_numerator(p, x[0], x[1]), ends[0], ends[1]};
  }
  std::array<double, kIn> inputs(double a1, double a2, double eta, double) const {
    return {a1, a2, eta};
  }
};

struct HgInvFormula {  // N(α) H̄_g⁻¹ in closed form
  static constexpr int kIn = 3, kOut = 9;
  static constexpr const char* kName = "N H_g_bar^-1 (19), closed form";
  Setting s;
  template <typename T>
  std::vector<T> operator()(const std::array<T, kIn>& x) const {
    std::vector<T> o;
    put(o, H_g_bar_inverse_times_N(lift<T>(s.p), x[0], x[1], x[2]));
    return o;
  }
  std::array<double, kIn> inputs(double a1, double a2, double eta, double) const {
    return {a1, a2, eta};
  }
};

struct AgFormula {  // A_g (17) at f_g = f_g(α, η̄)
  static constexpr int kIn = 3, kOut = 9;
  static constexpr const char* kName = "A_g (17)";
  Setting s;
  template <typename T>
  std::vector<T> operator()(const std::array<T, kIn>& x) const {
    std::vector<T> o;
    put(o, transverse::A_g(Vec3<T>(x[0], x[1], x[2])));
    return o;
  }
  std::array<double, kIn> inputs(double a1, double a2, double eta, double) const {
    const Vec3<double> f = transverse_value(s.p, a1, a2, eta).f_g;
    return {f(0), f(1), f(2)};
  }
};

struct BgFormula {  // B_g (21), in (α, η̄, z_g3)
  static constexpr int kIn = 4, kOut = 9;
  static constexpr const char* kName = "B_g (21)";
  Setting s;
  template <typename T>
  std::vector<T> operator()(const std::array<T, kIn>& x) const {
    const Vec3<T> zg(lit<T>(s.z_g(0)), lit<T>(s.z_g(1)), x[3]);
    std::vector<T> o;
    put(o, B_g(zg, transverse_value(lift<T>(s.p), x[0], x[1], x[2])));
    return o;
  }
  std::array<double, kIn> inputs(double a1, double a2, double eta, double beta) const {
    return {a1, a2, eta, beta};
  }
};

struct QgFormula {  // q_g (21), in (α, η̄, z_g3)
  static constexpr int kIn = 4, kOut = 3;
  static constexpr const char* kName = "q_g (21)";
  Setting s;
  template <typename T>
  std::vector<T> operator()(const std::array<T, kIn>& x) const {
    const Vec3<T> zg(lit<T>(s.z_g(0)), lit<T>(s.z_g(1)), x[3]);
    std::vector<T> o;
    put(o, q_g(zg, transverse_value(lift<T>(s.p), x[0], x[1], x[2]), lit<T>(s.eta_dot),
               lift<T>(s.p_g)));
    return o;
  }
  std::array<double, kIn> inputs(double a1, double a2, double eta, double beta) const {
    return {a1, a2, eta, beta};
  }
};

struct HxiFormula {  // H_ξ (31) at h(β), h'(β)
  static constexpr int kIn = 1, kOut = 9;
  static constexpr const char* kName = "H_xi (31)";
  Setting s;
  template <typename T>
  std::vector<T> operator()(const std::array<T, kIn>& x) const {
    const transverse::HParams<T> h = lift<T>(s.h);
    std::vector<T> o;
    put(o, transverse::H_xi(h_fn(h, x[0]), dh_dbeta(h, x[0])));
    return o;
  }
  std::array<double, kIn> inputs(double, double, double, double beta) const { return {beta}; }
};

struct AxiFormula {  // A_ξ (31), in (z_ξ1, β)
  static constexpr int kIn = 2, kOut = 9;
  static constexpr const char* kName = "A_xi (31)";
  Setting s;
  template <typename T>
  std::vector<T> operator()(const std::array<T, kIn>& x) const {
    const Vec3<T> zxi(x[0], lit<T>(s.z_xi(1)), lit<T>(s.z_xi(2)));
    std::vector<T> o;
    put(o, transverse::A_xi(zxi, h_fn(lift<T>(s.h), x[1])));
    return o;
  }
  std::array<double, kIn> inputs(double, double, double, double beta) const {
    return {s.z_xi(0), beta};
  }
};

struct BxiFormula {  // B_ξ (31), in (z_ξ1, β)
  static constexpr int kIn = 2, kOut = 9;
  static constexpr const char* kName = "B_xi (31)";
  Setting s;
  template <typename T>
  std::vector<T> operator()(const std::array<T, kIn>& x) const {
    const transverse::HParams<T> h = lift<T>(s.h);
    const Vec3<T> zxi(x[0], lit<T>(s.z_xi(1)), lit<T>(s.z_xi(2)));
    std::vector<T> o;
    put(o, transverse::B_xi(zxi, h_fn(h, x[1]), dh_dbeta(h, x[1])));
    return o;
  }
  std::array<double, kIn> inputs(double, double, double, double beta) const {
    return {s.z_xi(0), beta};
  }
};

struct QxiFormula {  // q_ξ (31), in (p_ξ, β)
  static constexpr int kIn = 4, kOut = 3;
  static constexpr const char* kName = "q_xi (31)";
  Setting s;
  template <typename T>
  std::vector<T> operator()(const std::array<T, kIn>& x) const {
    std::vector<T> o;
    put(o, transverse::q_xi(Vec3<T>(x[0], x[1], x[2]), h_fn(lift<T>(s.h), x[3])));
    return o;
  }
  std::array<double, kIn> inputs(double, double, double, double beta) const {
    return {s.p_g(0), s.p_g(1), s.p_g(2), beta};
  }
};

// The paper's set (both μ, both signs of (ε1, ε3)), then seeded random sets.
std::vector<Setting> settings() {
  std::vector<Setting> v;
  const Vec3<double> zg(0.3, -0.2, 0.4), pg(-1.0, 0.25, 0.5), zxi(0.1, -0.3, 0.2);
  for (double mu : {0.0, 1.0})
    for (double sg : {1.0, -1.0})
      v.push_back({{0.15 * sg, 2.0, 0.8 * sg, 0.64, mu}, {0.04, 0.5}, zg, pg, zxi, 0.3});
  std::mt19937_64 rng(2018);
  std::uniform_real_distribution<double> ue(-1.5, 1.5), up(0.05, 2.5);
  for (int i = 0; i < 4; ++i)
    v.push_back({{ue(rng), up(rng), ue(rng), up(rng), double(i % 2)},
                 {ue(rng), ue(rng)},
                 Vec3<double>(ue(rng), ue(rng), ue(rng)),
                 Vec3<double>(ue(rng), ue(rng), ue(rng)),
                 Vec3<double>(ue(rng), ue(rng), ue(rng)),
                 ue(rng)});
  return v;
}

// Special points (α at 0, π/2, π; η̄ at 0 and ±0.7; β at 0, π/2), then seeded random ones.
std::vector<std::array<double, 4>> points(std::mt19937_64& rng) {
  std::vector<std::array<double, 4>> v;
  for (double a1 : {0.0, kPi / 2, kPi})
    for (double a2 : {0.0, kPi / 2})
      for (double eta : {-0.7, 0.0, 0.7}) v.push_back({a1, a2, eta, a1 + a2});
  std::uniform_real_distribution<double> ua(0.0, 2 * kPi), ue(-1.5, 1.5);
  for (int i = 0; i < 6; ++i) v.push_back({ua(rng), ua(rng), ue(rng), ua(rng)});
  return v;
}

}  // namespace

TEMPLATE_TEST_CASE(
    "formula harness: containment, convergence, autodiff vs double and vs "
    "central differences",
    "[transverse][harness]", FcFormula, PsiFormula, TransverseFormula, PsiValueFormula, HFormula,
    HgBarFormula, DetFormula, HgInvFormula, AgFormula, BgFormula, QgFormula, HxiFormula, AxiFormula,
    BxiFormula, QxiFormula) {
  std::mt19937_64 rng(37);
  int checked = 0;
  for (const Setting& s : settings()) {
    const TestType f{s};
    for (const auto& q : points(rng)) {
      const auto x = f.inputs(q[0], q[1], q[2], q[3]);
      check_formula(f, x, std::string(TestType::kName), rng);
      ++checked;
    }
  }
  CHECK(checked == 8 * 24);
}
