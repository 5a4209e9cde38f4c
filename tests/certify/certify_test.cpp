// The certifier: soundness (L never above a dense-sampled minimum), verdicts on sets that
// satisfy or violate (38), transverse or not, a sign change too small for a coarse grid, and
// determinism across thread counts.
#include <catch2/catch.hpp>
#include <Eigen/LU>
#include <cfloat>
#include <chrono>
#include <cmath>
#include <limits>
#include <random>
#include <tuple>

#include "skateproof/certify/certify.hpp"
#include "skateproof/bnb/search.hpp"
#include "skateproof/transverse/first_subsystem.hpp"

using namespace skateproof;
using namespace skateproof::certify;
using namespace skateproof::bnb;

namespace {

constexpr double kPi = 3.141592653589793;

// The reason as `skateproof certify` words it (cli/certify_json.hpp).
std::string reason(const CaseResult& c) {
  return undecided_reason(c, BudgetNames{"--max-boxes", "--max-seconds"});
}

struct Det {
  transverse::FcParams<double> p;
  template <typename T>
  T operator()(const std::array<T, 3>& x) const {
    const transverse::FcParams<T> q{lit<T>(p.eps1), lit<T>(p.eps2), lit<T>(p.eps3), lit<T>(p.eps4),
                                    lit<T>(p.mu)};
    return det_H_g_bar(q, x[0], x[1], x[2]);
  }
};

BoxDomain<3> domain(double lo, double hi) {
  BoxDomain<3> d;
  d.axis[0] = Axis{Interval(0.0), interval_two_pi()};
  d.axis[1] = d.axis[0];
  d.axis[2] = Axis{Interval(lo), Interval(hi)};
  return d;
}

// Dense grid minimum of det in double: an upper bound of the true minimum (up to rounding).
double sampled_min(const transverse::FcParams<double>& p, double lo, double hi, int n) {
  double m = INFINITY;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k <= 8; ++k)
        m = std::min(m, det_H_g_bar(p, 2 * kPi * i / n, 2 * kPi * j / n, lo + (hi - lo) * k / 8));
  return m;
}

model::Params make_params(double e1, double e2, double e3, double e4, double lo, double hi) {
  model::Params p;
  p.source = "test";
  p.plant = {50, 0.3, 0.1, 3};
  p.transverse = {e1, e2, e3, e4, 0.6, 0.6, {0, 1}, true};
  p.domain = {lo, hi};
  return p;
}

CertifyOptions small_budget() {
  CertifyOptions o;
  o.tolerance = 0.5;
  o.max_boxes = 60'000;
  o.max_seconds = 1e9;  // boxes decide, so the test is deterministic
  return o;
}

}  // namespace

TEST_CASE("L is never above a dense-sampled minimum (random sets, every form)", "[certify]") {
  std::mt19937_64 rng(2018);
  std::uniform_real_distribution<double> ue(0.1, 1.0), us(-1.0, 1.0);
  for (int t = 0; t < 6; ++t) {
    const transverse::FcParams<double> p{ue(rng) * (us(rng) < 0 ? -1 : 1), 2 * ue(rng), ue(rng),
                                         ue(rng), double(t % 2)};
    const double lo = -ue(rng), hi = ue(rng);
    const double smin = sampled_min(p, lo, hi, 60);
    for (Form f : {Form::kNatural, Form::kMeanValue, Form::kBest}) {
      EngineOptions e;
      e.tolerance = 0.01;
      e.max_boxes = 4000;
      e.max_seconds = 1e9;
      e.form = f;
      e.init_levels = {3, 3, 1};
      const auto r = minimize<3>(Det{p}, domain(lo, hi), e);
      INFO("set " << t << " form " << int(f) << " L=" << r.min_lower << " sampled min=" << smin);
      CHECK(r.min_lower <= smin);
      // U is a proven value at u_point: the double evaluation there lies below it (up to
      // the few ulps the double evaluation itself may be off, 1e-15 relative to O(1) terms).
      CHECK(det_H_g_bar(p, r.u_point[0], r.u_point[1], r.u_point[2]) <= r.min_upper + 1e-15);
      // Every leaf bound is below the sampled values inside the leaf: check at leaf centres.
      const BoxDomain<3> dom = domain(lo, hi);
      for (size_t i = 0; i < r.leaves.size(); i += 7) {
        std::array<double, 3> m;
        for (int d = 0; d < 3; ++d) m[d] = median(dom.extent(r.leaves[i].cell, d));
        CHECK(r.leaves[i].lower <= det_H_g_bar(p, m[0], m[1], m[2]));
      }
    }
  }
}

TEST_CASE("verdicts: (38) holds and transverse", "[certify]") {
  // η̄_r ≡ 0 (a flat range) keeps the test fast: sampled min of det = 0.025 for all cases.
  const model::Params p = make_params(0.5, 1.0, 1.0, 0.6, 0.0, 0.0);
  REQUIRE(model::condition_38(0.5, 1.0, 1.0, 0.6));
  const CertifyResult r = certify::certify(p, small_budget());
  CHECK(r.verdict == Verdict::kCertified);
  for (const auto& c : r.cases) {
    CHECK(c.verdict == Verdict::kCertified);
    CHECK(c.sign == 1);
    CHECK(c.min_abs_lower > 0);
    CHECK(c.min_abs_lower <= c.min_abs_upper);
  }
  CHECK(r.det_Hxi_contains_half_eps5_eps6);
}

TEST_CASE("hypothesis 2: det H_xi = eps5 eps6 / 2, its sign exact where the product underflows",
          "[certify]") {
  // Lemma det_H_xi_const (coq/Skateproof.v): det H_xi = eps5 eps6 / 2 != 0 for every beta. With
  // eps5 = eps6 = 1e-200 the value 5e-401 underflows binary64; it is still not 0, so hypothesis 2
  // holds and the verdict is decided by hypothesis 1 (it once was FAIL or undecided, after the
  // whole time budget of a search that could never separate the values from 0).
  model::Params p = make_params(0.5, 1.0, 1.0, 0.6, 0.0, 0.0);
  for (const auto& [e5, e6, sign] : {std::tuple{1e-200, 1e-200, 1}, std::tuple{-1e-200, 1e-200, -1},
                                     std::tuple{0.6, 0.6, 1}, std::tuple{0.6, -2.5, -1}}) {
    CAPTURE(e5, e6);
    p.transverse.eps5 = e5;
    p.transverse.eps6 = e6;
    const auto t0 = std::chrono::steady_clock::now();
    const CertifyResult r = certify::certify(p, small_budget());
    CHECK(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < 10);
    CHECK(r.verdict == Verdict::kCertified);
    CHECK(r.det_Hxi_sign == sign);
    CHECK(r.det_Hxi_contains_half_eps5_eps6);
    // Outward: the nearest double of e5 e6 / 2 lies in the enclosure, as the exact value does.
    const double half = e5 * e6 / 2;  // nearest; may underflow to 0 or a subnormal
    CHECK(r.det_Hxi_lower <= half);
    CHECK(half <= r.det_Hxi_upper);
    if (std::fabs(half) >= DBL_MIN) {  // a normal value: enclosed to within an ulp or two
      CHECK(r.det_Hxi_lower == Approx(half).epsilon(1e-15));
      CHECK(r.det_Hxi_upper == Approx(half).epsilon(1e-15));
      CHECK(r.det_Hxi_lower * sign > 0);
    } else {  // the sign holds although the enclosure reaches 0
      CHECK(r.det_Hxi_upper - r.det_Hxi_lower <= 2 * std::numeric_limits<double>::denorm_min());
      CHECK((sign > 0 ? r.det_Hxi_lower : -r.det_Hxi_upper) == 0);
    }
    // The cross-check's search over beta encloses the same value.
    CHECK(r.det_Hxi_search_lower <= r.det_Hxi_upper);
    CHECK(r.det_Hxi_lower <= r.det_Hxi_search_upper);
  }
}

TEST_CASE("verdicts: (38) fails but the set is still transverse", "[certify]") {
  // |ε4| = 0.1 < |ε2| / (2(3/|ε1| − 4/|ε3|)) = 0.15, yet det H̄_g > 0 everywhere: (38) is
  // sufficient, not necessary (sampled min ≈ 4e-4 over η̄ ∈ [−1, 1]; here η̄_r ≡ 0).
  REQUIRE_FALSE(model::condition_38(0.15, 2.0, 0.3, 0.1));
  const model::Params p = make_params(0.15, 2.0, 0.3, 0.1, 0.0, 0.0);
  const CertifyResult r = certify::certify(p, small_budget());
  CHECK(r.verdict == Verdict::kCertified);
  CHECK_FALSE(r.condition_38);
}

TEST_CASE("verdicts: a violated set yields a verified witness", "[certify]") {
  // ε3 = ε1 violates (38) and det H̄_g changes sign (sampled range ≈ [−0.0024, 0.0168]).
  const model::Params p = make_params(0.15, 2.0, 0.15, 0.64, -1.0, 1.0);
  const CertifyResult r = certify::certify(p, small_budget());
  CHECK(r.verdict == Verdict::kViolated);
  CHECK(exit_code(r.verdict) == 1);
  for (const auto& c : r.cases) {
    REQUIRE(c.verdict == Verdict::kViolated);
    REQUIRE(c.witness);
    const transverse::FcParams<double> fp{c.eps_sign * 0.15, 2.0, c.eps_sign * 0.15, 0.64,
                                          double(c.mu)};
    const auto& w = *c.witness;
    CHECK(det_H_g_bar(fp, w.positive[0], w.positive[1], w.positive[2]) > 0);
    CHECK(det_H_g_bar(fp, w.negative[0], w.negative[1], w.negative[2]) < 0);
  }
}

TEST_CASE("a sign change too small for a coarse grid is still found", "[certify]") {
  // ε4 = 0.05: det H̄_g dips to about −4.7e-5 against a maximum of 6e-3; an 8×8×3 grid at
  // cell centres sees only positive values (its minimum is about 7e-4).
  const transverse::FcParams<double> fp{0.15, 2.0, 0.8, 0.05, 0.0};
  double coarse = INFINITY;
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j)
      for (double e : {-1.0, 0.0, 1.0})
        coarse =
            std::min(coarse, det_H_g_bar(fp, 2 * kPi * (i + 0.5) / 8, 2 * kPi * (j + 0.5) / 8, e));
  REQUIRE(coarse > 0);
  model::Params p = make_params(0.15, 2.0, 0.8, 0.05, -1.0, 1.0);
  p.transverse.mu = {0};
  p.transverse.sign_switch = false;
  const CertifyResult r = certify::certify(p, small_budget());
  CHECK(r.verdict == Verdict::kViolated);
}

TEST_CASE("the margin depends on the eta_bar range", "[certify]") {
  // For (0.5, 1, 1, 0.6), μ = 1: sampled min of det is 0.0242 for η̄ ∈ [−0.05, 0.05] but
  // 0.0057 for [−0.6, 0.6]. Both certify; each L lies below its own sampled minimum, and the
  // wide range's proven point value U lies below the narrow range's sampled minimum.
  auto run = [](double lo, double hi) {
    model::Params p = make_params(0.5, 1.0, 1.0, 0.6, lo, hi);
    p.transverse.mu = {1};
    p.transverse.sign_switch = false;
    return certify::certify(p, small_budget());
  };
  const auto rn = run(-0.05, 0.05), rw = run(-0.6, 0.6);
  REQUIRE(rn.verdict == Verdict::kCertified);
  REQUIRE(rw.verdict == Verdict::kCertified);
  const double smin_narrow = sampled_min({0.5, 1.0, 1.0, 0.6, 1.0}, -0.05, 0.05, 60);
  const double smin_wide = sampled_min({0.5, 1.0, 1.0, 0.6, 1.0}, -0.6, 0.6, 60);
  REQUIRE(smin_wide < 0.5 * smin_narrow);
  CHECK(rn.cases[0].min_abs_lower <= smin_narrow);
  CHECK(rw.cases[0].min_abs_lower <= smin_wide);
  CHECK(rw.cases[0].min_abs_upper < smin_narrow);
}

TEST_CASE("results do not depend on the thread count", "[certify]") {
  const model::Params p = make_params(0.5, 1.0, 1.0, 0.6, -0.2, 0.2);
  CertifyOptions o1 = small_budget(), o2 = small_budget();
  o1.threads = 1;
  o2.threads = 2;
  const auto r1 = certify::certify(p, o1);
  const auto r2 = certify::certify(p, o2);
  REQUIRE(r1.cases.size() == r2.cases.size());
  for (size_t i = 0; i < r1.cases.size(); ++i) {
    CHECK(r1.cases[i].min_abs_lower == r2.cases[i].min_abs_lower);
    CHECK(r1.cases[i].min_abs_upper == r2.cases[i].min_abs_upper);
    CHECK(r1.cases[i].boxes == r2.cases[i].boxes);
    CHECK(r1.cases[i].leaves.size() == r2.cases[i].leaves.size());
  }
}

namespace {
struct Sq {  // (x − 1/3)²
  template <typename T>
  T operator()(const std::array<T, 1>& x) const {
    return sqr(T(x[0] - lit<T>(1.0) / lit<T>(3.0)));
  }
};
}  // namespace

TEST_CASE("a box at the depth limit does not end the search and is reported as such", "[certify]") {
  // (x − 1/3)² on [0, 1]: the box holding 1/3 (not dyadic) keeps the bound 0 below the target
  // U(1 − tol) > 0 at every level; at level kMaxLevel it is set aside and the rest of [0, 1]
  // is searched to the end. Neither budget is reached.
  BoxDomain<1> d;
  d.axis[0] = Axis{Interval(0.0), Interval(1.0)};
  EngineOptions o;
  o.tolerance = 0.01;
  o.max_boxes = 100'000;
  o.max_seconds = 1e9;
  const auto r = minimize<1>(Sq{}, d, o);
  CHECK(r.stop == Stop::kDepthLimit);
  CHECK(r.depth_limited >= 1);
  CHECK(r.depth_limited <= 2);
  CHECK(r.boxes < o.max_boxes);
  CHECK(r.min_lower <= 0.0);  // the true minimum is 0
  CHECK(r.min_upper > 0.0);
  int deep = 0;
  for (const auto& l : r.leaves) deep += l.cell.level[0] == kMaxLevel;
  CHECK(deep >= 1);
}

namespace {

// |det H̄_g| at a point by the 3×3 determinant (not the closed form the certifier uses), in
// interval arithmetic: the lower end of |enclosure| is below the true |det|.
double abs_det_lower(const model::Params& p, int mu, int eps_sign, const std::array<double, 3>& q) {
  const auto& t = p.transverse;
  const transverse::FcParams<Interval> fp{Interval(eps_sign * t.eps1), Interval(t.eps2),
                                          Interval(eps_sign * t.eps3), Interval(t.eps4),
                                          Interval(double(mu))};
  const Interval v = det_H_g_bar(fp, Interval(q[0]), Interval(q[1]), Interval(q[2]));
  return v.lower() > 0 ? v.lower() : v.upper() < 0 ? -v.upper() : 0.0;
}

}  // namespace

TEST_CASE("undecided results: U is an upper bound of |det| at its point, the reason is exact",
          "[certify]") {
  SECTION("eps ~ 1e-82: det underflows, its sign guess too") {
    // N(α) ≈ ε1ε2ε3ε4/4 + (ε1²ε2ε4/3) s1 s2 ~ 1e-329 is below binary64's smallest subnormal
    // (at 1e-81 it is ~1e-322, a few hundred subnormal ulps: certified, rightly): no enclosure
    // separates det from 0. ε4 < 0 makes det < 0, so the sign guess + is wrong; its signed
    // point values used to give U <= 0 < |det|.
    const model::Params p = make_params(0.15e-82, 2e-82, 0.8e-82, -0.64e-82, -1.0, 1.0);
    CertifyOptions o = small_budget();
    o.max_boxes = 20'000;
    const CertifyResult r = certify::certify(p, o);
    CHECK(r.verdict == Verdict::kUndecided);
    CHECK(exit_code(r.verdict) == 3);
    for (const auto& c : r.cases) {
      INFO("mu " << c.mu << " sign " << c.eps_sign << ": " << reason(c));
      CHECK(c.verdict == Verdict::kUndecided);
      CHECK(c.min_abs_upper > 0.0);
      CHECK(c.min_abs_upper >= abs_det_lower(p, c.mu, c.eps_sign, c.U_point));
      CHECK(reason(c).find("underflow") != std::string::npos);
      CHECK((c.undecided.margin_underflows || c.undecided.det_underflows));
      CHECK(c.undecided.region == RegionVerdict::kTransverse);
      // x = 16/3 and z = −2.1e82: transverse by the theorem, and the message says so.
      CHECK(reason(c).find("the set is transverse") != std::string::npos);
    }
  }
  SECTION("a budget that is reached is named") {
    const model::Params p = make_params(0.15, 2.0, 0.8, 0.64, -1.0, 1.0);
    CertifyOptions o = small_budget();
    o.tolerance = 1e-9;
    o.max_boxes = 64;
    const CertifyResult r = certify::certify(p, o);
    for (const auto& c : r.cases) {
      if (c.verdict != Verdict::kUndecided) continue;  // certified despite the budget
      CHECK(c.stop == Stop::kBoxBudget);
      CHECK(c.undecided.cause == UndecidedCause::kBoxBudget);
      CHECK(c.undecided.max_boxes == 64);
      CHECK(reason(c).find("box budget reached (64 boxes per case") == 0);
      CHECK(c.min_abs_upper >= abs_det_lower(p, c.mu, c.eps_sign, c.U_point));
    }
  }
}

TEST_CASE("a thin region: U stays above |det| at its point", "[certify]") {
  // ε3 within a few ulps of 4ε1/3, the region's edge |x| = 4/3: det H̄_g (nearly) vanishes on a
  // sliver, far below the enclosures' resolution. Whatever the verdict, U is never below |det|
  // at U's point, a violation has a witness, and undecided says why.
  const double e1 = 0.15;
  double e3 = 0.2;
  for (int k = 0; k < 3; ++k) e3 = std::nextafter(e3, 0.0);
  int undecided = 0;
  for (int k = 0; k < 7; ++k, e3 = std::nextafter(e3, 1.0)) {
    model::Params p = make_params(e1, 2.0, e3, 0.64, -1.0, 1.0);
    p.transverse.mu = {1};
    p.transverse.sign_switch = false;
    CertifyOptions o = small_budget();
    o.max_boxes = 20'000;
    const CertifyResult r = certify::certify(p, o);
    const CaseResult& c = r.cases.at(0);
    INFO("eps3 " << e3 << " verdict " << to_string(c.verdict) << " U " << c.min_abs_upper << ": "
                 << reason(c));
    if (c.verdict == Verdict::kViolated) {
      CHECK(c.witness);
      CHECK(c.min_abs_upper == 0.0);
    } else {
      CHECK(c.min_abs_upper >= abs_det_lower(p, c.mu, c.eps_sign, c.U_point));
      if (c.verdict == Verdict::kUndecided) {
        // The sliver's boxes reach the depth limit long before the box budget: the search goes
        // on elsewhere and says so (it used to stop at the first such box, "budget").
        ++undecided;
        CHECK(c.stop == Stop::kDepthLimit);
        CHECK(c.undecided.cause == UndecidedCause::kDepthLimit);
        CHECK(c.depth_limited > 0);
        CHECK(c.boxes < o.max_boxes);
        CHECK(reason(c).find("boxes at the depth limit (dyadic level 31") != std::string::npos);
      }
    }
  }
  CHECK(undecided > 0);  // measured: 6 of the 7 sets
}

TEST_CASE("eps ~ 1e100: scaled by homogeneity, the transverse set is certified", "[certify]") {
  // ε1, ε3, ε4 of the paper times 2^332 ≈ 8.7e99: the same x = ε3/ε1 and z = ε4/(ε1ε2), so
  // transverse; unscaled, N(α) and w² overflow binary64.
  const double k = std::ldexp(1.0, 332);
  const model::Params p = make_params(0.15 * k, 2.0, 0.8 * k, 0.64 * k, -1.0, 1.0);
  const CertifyResult r = certify::certify(p, small_budget());
  CHECK(r.verdict == Verdict::kCertified);
  for (const auto& c : r.cases) {
    INFO("mu " << c.mu << " sign " << c.eps_sign << ": " << reason(c));
    CHECK(c.verdict == Verdict::kCertified);
    CHECK(c.min_abs_lower > 0);
    CHECK(c.min_abs_lower <= c.min_abs_upper);
    CHECK(c.min_abs_upper >= abs_det_lower(p, c.mu, c.eps_sign, c.U_point));
  }
}
