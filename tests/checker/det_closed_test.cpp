// The checker's closed-form transcription of det H̄_g (det_closed.cpp; Coq det_Hg_bar_Nd,
// Nd_Nc) against its raw 3×3 determinant (det_hg.cpp), against a 256-bit Arb evaluation
// written here from the Coq text, and on claims that are false by a hair.
#include <arb.h>
#include <catch2/catch.hpp>

#include <array>
#include <chrono>
#include <initializer_list>
#include <cmath>
#include <limits>
#include <queue>
#include <random>

#include "skateproof/certify/certificate.hpp"
#include "skateproof/checker/det_closed.hpp"
#include "skateproof/checker/det_hg.hpp"
#include "skateproof/checker/verify.hpp"
#include "skateproof/model/params.hpp"
#include "scaffold.hpp"

namespace {

using skateproof::checker::CaseParams;
using skateproof::checker::DetClosed;
using skateproof::checker::DetHg;
using skateproof::checker::UnitBox;

CaseParams paper(int mu, int sign) { return {0.15, 2.0, 0.8, 0.64, mu, sign, -1.0, 1.0}; }

// Other parameter sets too, so a slip cancelled by the paper's values cannot hide.
const CaseParams kSets[] = {paper(0, 1),
                            paper(1, 1),
                            paper(0, -1),
                            paper(1, -1),
                            {0.3, -1.1, 0.9, 0.5, 1, 1, -1, 1},
                            {-0.2, 0.7, 1.3, -2.0, 0, -1, -0.5, 2},
                            {1.5, 0.4, -0.3, 0.9, 1, 1, 0.25, 0.375}};

constexpr slong kHp = 256;

// det H̄_g at unit point u from the Coq text (Skateproof.v: Nc, w, den) at 256 bits:
//   Nc = e1e2e3e4/4 + e1²e2e4/3 s1 s2 − e1²e2²e3/12 c1 s1 c2,
//   w = fc3 + η̄ fc1, fc1 = e1 (s1 + μ) + e3 (s2 + μ), fc3 = e1e2/4 sin 2α1 − e4 c2,
//   den = (1 + w²) √(1 + w²).
struct Hp {
  arb_t v;
  Hp(const CaseParams& p, const std::array<double, 3>& u) {
    arb_init(v);
    arb_t e1, e2, e3, e4, mu, a1, a2, eta, s1, c1, s2, c2, s21, t, n, w, fc1, d;
    arb_t* all[] = {&e1, &e2, &e3, &e4,  &mu, &a1, &a2, &eta, &s1,
                    &c1, &s2, &c2, &s21, &t,  &n,  &w,  &fc1, &d};
    for (auto* x : all) arb_init(*x);
    arb_set_d(e1, p.eps_sign * p.eps1);
    arb_set_d(e2, p.eps2);
    arb_set_d(e3, p.eps_sign * p.eps3);
    arb_set_d(e4, p.eps4);
    arb_set_si(mu, p.mu);
    arb_const_pi(t, kHp);
    arb_mul_2exp_si(t, t, 1);
    arb_set_d(n, u[0]);  // exact
    arb_mul(a1, t, n, kHp);
    arb_set_d(n, u[1]);
    arb_mul(a2, t, n, kHp);
    arb_set_d(eta, p.eta_hi);
    arb_set_d(n, p.eta_lo);
    arb_sub(eta, eta, n, kHp);
    arb_set_d(w, u[2]);
    arb_mul(eta, eta, w, kHp);
    arb_add(eta, eta, n, kHp);
    arb_sin_cos(s1, c1, a1, kHp);
    arb_sin_cos(s2, c2, a2, kHp);
    arb_mul_2exp_si(t, a1, 1);
    arb_sin(s21, t, kHp);
    // Nc: three monomials, each a product of factors over an integer.
    auto monomial = [&](arb_t out, std::initializer_list<arb_srcptr> f, unsigned long q) {
      arb_one(out);
      for (arb_srcptr x : f) arb_mul(out, out, x, kHp);
      arb_div_ui(out, out, q, kHp);
    };
    monomial(n, {e1, e2, e3, e4}, 4);
    monomial(t, {e1, e1, e2, e4, s1, s2}, 3);
    arb_add(n, n, t, kHp);
    monomial(t, {e1, e1, e2, e2, e3, c1, s1, c2}, 12);
    arb_sub(n, n, t, kHp);
    // fc1, w
    arb_add(t, s1, mu, kHp);
    arb_mul(fc1, e1, t, kHp);
    arb_add(t, s2, mu, kHp);
    arb_addmul(fc1, e3, t, kHp);
    monomial(w, {e1, e2, s21}, 4);
    arb_submul(w, e4, c2, kHp);
    arb_addmul(w, eta, fc1, kHp);
    // den
    arb_sqr(d, w, kHp);
    arb_add_ui(d, d, 1, kHp);
    arb_sqrt(t, d, kHp);
    arb_mul(d, d, t, kHp);
    arb_div(v, n, d, kHp);
    for (auto* x : all) arb_clear(*x);
  }
  ~Hp() { arb_clear(v); }
  Hp(const Hp&) = delete;
  Hp& operator=(const Hp&) = delete;
  double lo() const { return end(false); }
  double hi() const { return end(true); }
  double rad() const { return mag_get_d(arb_radref(v)); }

 private:
  double end(bool upper) const {  // the ball's end, rounded outward to a double
    arf_t e;
    arf_init(e);
    if (upper)
      arb_get_ubound_arf(e, v, kHp);
    else
      arb_get_lbound_arf(e, v, kHp);
    const double d = arf_get_d(e, upper ? ARF_RND_CEIL : ARF_RND_FLOOR);
    arf_clear(e);
    return d;
  }
};

UnitBox random_box(std::mt19937_64& rng, int la1, int la2, int le) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int l[3] = {la1, la2, le};
  UnitBox b;
  for (int d = 0; d < 3; ++d) {
    const double w = std::ldexp(1.0, -l[d]);
    b.lo[d] = std::floor(unit(rng) / w) * w;
    b.hi[d] = b.lo[d] + w;
  }
  return b;
}

// A point of the box: its corners and η̄ ends included, where minima of |det| tend to be.
std::array<double, 3> point_in(std::mt19937_64& rng, const UnitBox& b, int s) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::array<double, 3> u;
  for (int d = 0; d < 3; ++d) {
    const int corner = (s >> d) & 1;
    u[d] = s < 8 ? (corner ? b.hi[d] : b.lo[d]) : b.lo[d] + unit(rng) * (b.hi[d] - b.lo[d]);
  }
  return u;
}

}  // namespace

TEST_CASE("det_closed: the closed form and the raw determinant agree in Arb", "[checker]") {
  std::mt19937_64 rng(20261212);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (const auto& p : kSets) {
    const DetClosed closed(p);
    const DetHg raw(p);
    for (int n = 0; n < 2000; ++n) {
      const std::array<double, 3> u = {unit(rng), unit(rng), unit(rng)};
      const auto c = closed.at_unit_point(u);
      const auto r = raw.at_unit_point(u);
      INFO("u = " << u[0] << ", " << u[1] << ", " << u[2] << ": closed [" << c[0] << ", " << c[1]
                  << "], raw [" << r[0] << ", " << r[1] << "]");
      REQUIRE(c[0] <= c[1]);
      REQUIRE(c[1] - c[0] <= 1e-15 * std::max(1.0, std::fabs(c[0])));  // both tight ...
      REQUIRE(r[1] - r[0] <= 1e-14 * std::max(1.0, std::fabs(r[0])));
      REQUIRE(c[0] <= r[1]);  // ... and overlapping: the two transcriptions agree
      REQUIRE(r[0] <= c[1]);
    }
  }
}

TEST_CASE("det_closed: N does not depend on mu, and sign(det) = sign(N)", "[checker]") {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (const auto& p : kSets) {
    CaseParams q = p;
    q.mu = 1 - p.mu;
    const DetClosed a(p), b(q);
    for (int n = 0; n < 500; ++n) {
      const double u1 = unit(rng), u2 = unit(rng);
      const auto na = a.numerator_at_unit_point(u1, u2), nb = b.numerator_at_unit_point(u1, u2);
      REQUIRE(na[0] == nb[0]);
      REQUIRE(na[1] == nb[1]);
      const auto v = a.at_unit_point({u1, u2, unit(rng)});
      if (na[0] > 0) REQUIRE(v[0] > 0);
      if (na[1] < 0) REQUIRE(v[1] < 0);
    }
  }
}

TEST_CASE("det_closed: box enclosures contain the 256-bit value at points of the box",
          "[checker]") {
  std::mt19937_64 rng(11);
  const double inf = std::numeric_limits<double>::infinity();
  // α levels from the whole period to 2^-8; η̄ cells from the whole range to 2^-6.
  const int levels[][3] = {{0, 0, 0}, {1, 2, 0}, {2, 2, 0}, {3, 3, 0}, {4, 3, 0},
                           {5, 5, 0}, {3, 5, 2}, {4, 5, 4}, {6, 6, 6}, {8, 7, 3}};
  int strict = 0;
  for (const auto& p : kSets) {
    const DetClosed det(p);
    for (const auto& l : levels)
      for (int n = 0; n < 6; ++n) {
        const UnitBox b = random_box(rng, l[0], l[1], l[2]);
        const double lo = det.lower_bound(b, 1, inf).lower;    // det ≥ lo on b
        const double hi = -det.lower_bound(b, -1, inf).lower;  // det ≤ hi on b
        REQUIRE(lo <= hi);
        for (int s = 0; s < 40; ++s) {
          const auto u = point_in(rng, b, s);
          const Hp v(p, u);
          INFO("box level " << l[0] << " " << l[1] << " " << l[2] << ", point " << u[0] << " "
                            << u[1] << " " << u[2] << ": [" << lo << ", " << hi << "] vs " << v.lo()
                            << " ± " << v.rad());
          REQUIRE(v.rad() < 1e-60);
          REQUIRE(lo <= v.lo());
          REQUIRE(v.hi() <= hi);
          strict += lo < v.lo() && v.hi() < hi;
        }
      }
  }
  CHECK(strict > 0);
}

TEST_CASE("det_closed: enclosures converge quadratically on shrinking boxes", "[checker]") {
  const double inf = std::numeric_limits<double>::infinity();
  for (const auto& p : kSets) {
    const DetClosed det(p);
    const std::array<double, 3> u0 = {0.3, 0.55, 0.0};
    const int sign = det.at_unit_point(u0)[0] > 0 ? 1 : -1;  // this set's sign of det at u0
    REQUIRE(det.at_unit_point(u0)[sign > 0 ? 0 : 1] * sign > 0);
    double prev = inf;
    for (int l = 6; l <= 14; l += 2) {  // boxes from 0.1 rad: the asymptotic regime
      const double w = std::ldexp(1.0, -l);
      UnitBox b;
      for (int d = 0; d < 2; ++d) {
        b.lo[d] = std::floor(u0[d] / w) * w;
        b.hi[d] = b.lo[d] + w;
      }
      b.lo[2] = 0;
      b.hi[2] = 0;                                            // one η̄ end: a 2-D function of α
      const double lo = det.lower_bound(b, sign, inf).lower;  // sign·det ≥ lo on b
      // The smallest corner value bounds the box's minimum from above (for small boxes the
      // minimum is at a corner where the gradient does not vanish).
      double corner = inf;
      for (int s = 0; s < 4; ++s) {
        const auto v =
            det.at_unit_point({s & 1 ? b.hi[0] : b.lo[0], s & 2 ? b.hi[1] : b.lo[1], 0.0});
        corner = std::min(corner, sign > 0 ? v[1] : -v[0]);
      }
      const double gap = corner - lo;
      INFO("set eps1 " << p.eps1 << ", sign " << sign << ", level " << l << ": gap " << gap
                       << ", previous " << prev);
      REQUIRE(gap >= 0);
      // Box 4× smaller: the second-order form's gap ~16× smaller; ask for 8×, until rounding.
      REQUIRE((gap < prev / 8 || gap < 1e-15));
      prev = gap;
    }
  }
}

TEST_CASE("det_closed: a claim above the value at one point of the box is rejected", "[checker]") {
  std::mt19937_64 rng(5);
  for (const auto& p : kSets) {
    const DetClosed det(p);
    for (int n = 0; n < 40; ++n) {
      const UnitBox b = random_box(rng, n % 4, (n / 4) % 4, n % 3);
      // The smallest 256-bit value over sampled points (corners and η̄ ends first).
      double m = std::numeric_limits<double>::infinity();
      int sign = 0;
      for (int s = 0; s < 64; ++s) {
        const Hp v(p, point_in(rng, b, s));
        if (sign == 0) sign = v.lo() > 0 ? 1 : -1;
        m = std::min(m, sign > 0 ? v.hi() : -v.lo());
      }
      if (!(m > 0)) continue;  // det changes sign on the box: any positive claim is false
      for (int e : {1, 20, 40}) {
        const double claim = m * (1 + std::ldexp(1.0, -e));  // false: above sign·det at a point
        const auto c = det.confirm(b, sign, claim, 40, 4096);
        INFO("set " << p.eps1 << ", box " << n << ", claim " << claim << " (+2^-" << e << ")");
        REQUIRE_FALSE(c.confirmed);
      }
      // And the opposite sign is refuted at once.
      const auto o = det.confirm(b, -sign, 1e-300, 40, 4096);
      REQUIRE_FALSE(o.confirmed);
      REQUIRE(o.refuted);
    }
  }
}

namespace {

// Rigorous min of sign·det over the box to relative 1e-9: best-first branch and bound on the
// checker's own box bounds (emulates a certifier whose bounds are exact minima).
double near_min(const DetClosed& det, const UnitBox& box, int sign) {
  struct Item {
    double lower;
    UnitBox b;
    int widest;
    bool operator<(const Item& o) const { return lower > o.lower; }
  };
  const double inf = std::numeric_limits<double>::infinity();
  auto point = [&](const UnitBox& b) {
    const auto v =
        det.at_unit_point({0.5 * (b.lo[0] + b.hi[0]), 0.5 * (b.lo[1] + b.hi[1]), b.lo[2]});
    const auto w =
        det.at_unit_point({0.5 * (b.lo[0] + b.hi[0]), 0.5 * (b.lo[1] + b.hi[1]), b.hi[2]});
    return std::min(sign > 0 ? v[1] : -v[0], sign > 0 ? w[1] : -w[0]);
  };
  std::priority_queue<Item> q;
  auto push = [&](const UnitBox& b) {
    const auto bb = det.lower_bound(b, sign, inf);
    q.push({bb.lower, b, bb.widest});
  };
  double upper = point(box);
  push(box);
  while (true) {
    const Item it = q.top();
    if (upper - it.lower <= 1e-9 * upper) return it.lower;
    q.pop();
    UnitBox lo = it.b, hi = it.b;
    const double m = 0.5 * (it.b.lo[it.widest] + it.b.hi[it.widest]);
    lo.hi[it.widest] = m;
    hi.lo[it.widest] = m;
    for (const auto& c : {lo, hi}) {
      upper = std::min(upper, point(c));
      push(c);
    }
  }
}

}  // namespace

TEST_CASE("det_closed: coarse certificates with near-exact bounds are accepted",
          "[checker][slow]") {
  // The certifier (η̄ undivided, coarse in α): every box bound is its true minimum
  // (to 1e-9) weakened by a relative slack; a uniform α grid of 2^l × 2^l cells per case.
  using namespace skateproof;
  const std::string file = std::string(SKATEPROOF_SOURCE_DIR) + "/data/params/paper-section5.toml";
  const model::Params prm = model::load_params(file);
  for (int level : {0, 2, 4}) {
    std::vector<CaseCertificate> exact;
    for (int mu : prm.transverse.mu)
      for (int sign : {1, -1}) {
        const DetClosed det({prm.transverse.eps1, prm.transverse.eps2, prm.transverse.eps3,
                             prm.transverse.eps4, mu, sign, prm.domain.eta_lo, prm.domain.eta_hi});
        CaseCertificate c{mu,
                          sign,
                          1,
                          std::numeric_limits<double>::infinity(),
                          std::numeric_limits<double>::infinity(),
                          {}};
        const std::uint32_t n = 1u << level;
        for (std::uint32_t i = 0; i < n; ++i)
          for (std::uint32_t j = 0; j < n; ++j) {
            CertBox b{{std::uint8_t(level), std::uint8_t(level), 0}, {i, j, 0}, 0};
            b.bound = near_min(det, test::unit_of(b), 1);
            c.boxes.push_back(b);
          }
        exact.push_back(std::move(c));
      }
    for (double slack : {1e-3, 1e-6, 1e-8}) {
      auto cases = exact;
      for (auto& c : cases) {
        for (auto& b : c.boxes) b.bound *= 1 - slack;
        c.L = c.boxes.front().bound;
        for (const auto& b : c.boxes) c.L = std::min(c.L, b.bound);
        c.U = c.L * (1 + 2 * slack);
      }
      const std::string text = certificate_text(prm, test::slurp(file), cases);
      const auto t0 = std::chrono::steady_clock::now();
      const auto rep = checker::verify_certificate_text(text, checker::VerifyOptions{});
      const double secs =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      WARN("coarse certificate, alpha level "
           << level << ", slack " << slack << ": exit " << rep.exit_code << ", " << rep.boxes
           << " boxes, " << rep.evaluations << " evaluations, " << rep.bisected_boxes
           << " bisected, " << secs << " s");
      INFO(rep.reason);
      REQUIRE(rep.exit_code == 0);
    }
    // The same certificate with one bound raised past its box's minimum is rejected.
    auto bad = exact;
    auto& b = bad[2].boxes[bad[2].boxes.size() / 3];
    b.bound *= 1 + 1e-6;
    for (auto& c : bad) {
      c.L = c.boxes.front().bound;
      for (const auto& x : c.boxes) c.L = std::min(c.L, x.bound);
      c.U = c.L;
    }
    const auto r = checker::verify_certificate_text(certificate_text(prm, test::slurp(file), bad),
                                                    checker::VerifyOptions{});
    INFO(r.reason);
    REQUIRE(r.exit_code == 1);
    REQUIRE(r.reason.find("bound: claimed") != std::string::npos);
  }
}
