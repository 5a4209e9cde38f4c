// (13), (16) and (31) checked by differentiating g̃, z_g and z_ξ along random motions with
// forward-mode autodiff in t: each state component moves along its own vector field at t = 0,
// so the autodiff derivative at t = 0 is the true time derivative the paper's formula claims.
#include <catch2/catch.hpp>
#include <random>

#include "skateproof/scalar/autodiff.hpp"
#include "support/tolerances.hpp"
#include "skateproof/transverse/first_subsystem.hpp"
#include "skateproof/transverse/second_subsystem.hpp"

using namespace skateproof;
using skateproof::test::close;
using AD1 = AD<1, double>;

namespace {
constexpr double kPi = 3.141592653589793;
}

TEST_CASE("(13): ġ̃ along (10)'s pose equations", "[transverse]") {
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int i = 0; i < 200; ++i) {
    const Vec3<double> g0(u(rng), u(rng), u(rng)), gr0(u(rng), u(rng), u(rng)),
        ur(u(rng), u(rng), u(rng));
    const double x4 = u(rng), x5 = u(rng);
    const AD1 t = ad_variable<1, double>(0.0, 0);
    // ġ = R̄(θ)(x5, 0, x4 x5) (3)+(10); ġ_r = R̄(θ_r) u_r (12).
    const Vec3<double> gdot = lie::rot_bar(g0(2)) * Vec3<double>(x5, 0, x4 * x5);
    const Vec3<double> grdot = lie::rot_bar(gr0(2)) * ur;
    Vec3<AD1> g, gr;
    for (int k = 0; k < 3; ++k) {
      g(k) = g0(k) + t * gdot(k);
      gr(k) = gr0(k) + t * grdot(k);
    }
    const Vec3<AD1> gt = transverse::pose_error(gr, g);
    const Vec3<double> gtv(gt(0).value(), gt(1).value(), gt(2).value());
    const Vec3<double> rhs =
        Vec3<double>(std::cos(gtv(2)), std::sin(gtv(2)), x4) * x5 + transverse::p_g(gtv, ur);
    for (int k = 0; k < 3; ++k) CHECK(close(gt(k).derivatives()(0), rhs(k)));
  }
}

TEST_CASE("(16): ż_g = R̄(z3) A_g (H_g [x5; α̇] − ∂f_g/∂t + R̄(−z3) p_g)", "[transverse]") {
  // This is what decides the layout of H_g (18), which the OCR garbles.
  std::mt19937_64 rng(16);
  std::uniform_real_distribution<double> u(-2.0, 2.0), ua(0.0, 2 * kPi), up(0.1, 2.0);
  for (int i = 0; i < 300; ++i) {
    const transverse::FcParams<double> p{u(rng), up(rng), u(rng), up(rng), double(i % 2)};
    const Vec3<double> g0(u(rng), u(rng), u(rng)), gr0(u(rng), u(rng), u(rng)),
        ur(u(rng), u(rng), u(rng));
    const double x4 = u(rng), x5 = u(rng), a10 = ua(rng), a20 = ua(rng), eta0 = u(rng);
    const double ad1 = u(rng), ad2 = u(rng), etad = u(rng);
    const AD1 t = ad_variable<1, double>(0.0, 0);
    const Vec3<double> gdot = lie::rot_bar(g0(2)) * Vec3<double>(x5, 0, x4 * x5);
    const Vec3<double> grdot = lie::rot_bar(gr0(2)) * ur;
    Vec3<AD1> g, gr;
    for (int k = 0; k < 3; ++k) {
      g(k) = g0(k) + t * gdot(k);
      gr(k) = gr0(k) + t * grdot(k);
    }
    const transverse::FcParams<AD1> pa{AD1(p.eps1), AD1(p.eps2), AD1(p.eps3), AD1(p.eps4),
                                       AD1(p.mu)};
    const transverse::TransverseValue<AD1> tva =
        transverse_value(pa, AD1(a10 + t * ad1), AD1(a20 + t * ad2), AD1(eta0 + t * etad));
    const Vec3<AD1> z = transverse::z_g(transverse::pose_error(gr, g), tva.f_g);

    const transverse::TransverseValue<double> tv = transverse_value(p, a10, a20, eta0);
    const Vec3<double> gt = transverse::pose_error(gr0, g0);
    const Vec3<double> zv = transverse::z_g(gt, tv.f_g);
    const Vec3<double> v(x5, ad1, ad2);
    const Vec3<double> rhs = lie::rot_bar(zv(2)) * transverse::A_g(tv.f_g) *
                             (transverse::H_g(x4, tv.f_g, tv.df_g_dalpha) * v -
                              tv.df_g_deta * etad + lie::rot_bar(-zv(2)) * transverse::p_g(gt, ur));
    for (int k = 0; k < 3; ++k) CHECK(close(z(k).derivatives()(0), rhs(k), 1e-11, 1e-11));
    // (20)–(21): the same derivative as B_g v + q_g when x4 = x4*.
    const Mat3<double> bg = B_g(zv, tv);
    const Vec3<double> qg = q_g(zv, tv, etad, transverse::p_g(gt, ur));
    const Vec3<double> rhs2 =
        lie::rot_bar(zv(2)) * transverse::A_g(tv.f_g) *
        (H_g_bar(tv) * v - tv.df_g_deta * etad + lie::rot_bar(-zv(2)) * transverse::p_g(gt, ur));
    const Vec3<double> rhs21 = bg * v + qg;
    for (int k = 0; k < 3; ++k) CHECK(close(rhs2(k), rhs21(k), 1e-11, 1e-11));
    CHECK(close(transverse::det3(bg), transverse::det3(H_g_bar(tv)), 1e-11,
                1e-11));  // det R̄ = det A_g = 1
  }
}

TEST_CASE("(28) and (31): ξ̇ and ż_ξ along (25)", "[transverse]") {
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int i = 0; i < 300; ++i) {
    const Vec3<double> x0(u(rng), u(rng), u(rng)), xs0(u(rng), u(rng), u(rng)),
        xsd(u(rng), u(rng), u(rng));
    const double u1 = u(rng), u2 = u(rng), beta0 = 3 * u(rng), betad = u(rng);
    const transverse::HParams<double> hp{u(rng), u(rng)};
    const AD1 t = ad_variable<1, double>(0.0, 0);
    // (25): ẋ4 = u1, ẋ5 = x4 u2, ẋ6 = u2.
    const Vec3<AD1> x(x0(0) + t * u1, x0(1) + t * (x0(0) * u2), x0(2) + t * u2);
    const Vec3<AD1> xs(xs0(0) + t * xsd(0), xs0(1) + t * xsd(1), xs0(2) + t * xsd(2));
    const Vec3<AD1> xia = transverse::xi(x, xs);
    const Vec3<double> xv = transverse::xi(x0, xs0);
    const Vec3<double> pxi = transverse::p_xi(xv, xs0(0), xsd);
    const Vec3<double> rhs28 = Vec3<double>(u1, xv(0) * u2, u2) + pxi;
    for (int k = 0; k < 3; ++k) CHECK(close(xia(k).derivatives()(0), rhs28(k), 1e-11, 1e-11));

    const transverse::HParams<AD1> hpa{AD1(hp.eps5), AD1(hp.eps6)};
    const Vec3<AD1> za = transverse::z_xi(xia, h_fn(hpa, AD1(beta0 + t * betad)));
    const Vec3<double> h = h_fn(hp, beta0), dh = dh_dbeta(hp, beta0);
    const Vec3<double> zv = transverse::z_xi(xv, h);
    const Vec3<double> rhs31 =
        transverse::B_xi(zv, h, dh) * Vec3<double>(u1, u2, betad) + transverse::q_xi(pxi, h);
    for (int k = 0; k < 3; ++k) CHECK(close(za(k).derivatives()(0), rhs31(k), 1e-11, 1e-11));
  }
}
