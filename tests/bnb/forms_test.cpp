// The enclosure forms of bnb/forms.hpp against MPFR: on random cells of each toy's domain,
// the exact F (256 bits) at sampled points of the box is never below the form's lower bound,
// and every point value the form logged encloses the exact F at its point.
#include "skateproof/bnb/forms.hpp"

#include <catch2/catch.hpp>

#include <random>

#include "toys.hpp"

using namespace skateproof;
using namespace skateproof::bnb;

namespace {

constexpr std::uint64_t kSeed = 0x5ca7eb0a7dull;

// A random cell of level 0..12 per dimension.
template <int D>
Cell<D> random_cell(std::mt19937_64& rng) {
  Cell<D> c;
  for (int d = 0; d < D; ++d) {
    c.level[d] = std::uint8_t(rng() % 13);
    c.index[d] = std::uint32_t(rng() % (std::uint64_t{1} << c.level[d]));
  }
  return c;
}

// Counts the violations on `boxes` random cells: sampled points below `lower` (what the form
// claims, shifted by `claim_shift` to show that the check can fail), and logged point values
// that miss the exact value.
template <typename F, typename Form_>
std::pair<int, int> violations(const Form_& form, int boxes, double claim_shift) {
  constexpr std::size_t K = kComponents<2, F>;
  std::mt19937_64 rng(kSeed);
  const F fn;
  const BoxDomain<2> dom = F::domain();
  int below = 0, missed = 0;
  for (int n = 0; n < boxes; ++n) {
    const Cell<2> c = random_cell<2>(rng);
    PointLog<2, K> log;
    Box<2> b;
    Enclosure e{};
    {
      const UpwardRoundingScope upward;
      b = box_of(dom, c);
      e = form(fn, b, dom, log);
    }
    REQUIRE(e.split >= 0);
    REQUIRE(e.split < 2);
    REQUIRE(log.n >= 1);
    const double claim = e.lower + claim_shift * (width(b.x[0]) + width(b.x[1]));
    std::uniform_real_distribution<double> u0(b.x[0].lower(), b.x[0].upper()),
        u1(b.x[1].lower(), b.x[1].upper());
    toys::Mp v;
    for (int s = 0; s < 64; ++s) {
      // Corners and random points.
      const std::array<double, 2> q =
          s < 4 ? std::array<double, 2>{s & 1 ? b.x[0].upper() : b.x[0].lower(),
                                        s & 2 ? b.x[1].upper() : b.x[1].lower()}
                : std::array<double, 2>{u0(rng), u1(rng)};
      F::mp(v.v, q);
      below += mpfr_cmp_d(v.v, claim) < 0;
    }
    for (int i = 0; i < log.n; ++i) {
      F::mp(v.v, log.pts[i].q);
      missed += mpfr_cmp_d(v.v, log.pts[i].lo) < 0 || mpfr_cmp_d(v.v, log.pts[i].up) > 0;
    }
  }
  return {below, missed};
}

// Every form, as a function of (fn, box, domain, log).
template <typename F>
void check_forms() {
  constexpr std::size_t K = kComponents<2, F>;
  const auto natural = [](const F& fn, const Box<2>& b, const BoxDomain<2>&, PointLog<2, K>& log) {
    return natural_form<2, K>(fn, b, log);
  };
  const auto mean_value = [](const F& fn, const Box<2>& b, const BoxDomain<2>& dom,
                             PointLog<2, K>& log) {
    const auto g = gradient_enclosure<2>(fn, b);
    return weakest(mean_value_form<2>(g, b, b.m, value_at<2, K>(fn, b.m, log), dom, false));
  };
  const auto baumann = [](const F& fn, const Box<2>& b, const BoxDomain<2>& dom,
                          PointLog<2, K>& log) {
    const auto g = gradient_enclosure<2>(fn, b);
    const auto c = baumann_centre<2>(g, b);
    return weakest(mean_value_form<2>(g, b, c, value_at<2, K>(fn, c, log), dom, true));
  };
  const auto taylor2 = [](const F& fn, const Box<2>& b, const BoxDomain<2>& dom,
                          PointLog<2, K>& log) {
    // Target +inf: the Taylor form is tried on every component.
    return enclose<2, K>(fn, Form::kTaylor2, b, dom, INFINITY, log);
  };
  const auto taylor2_only = [](const F& fn, const Box<2>& b, const BoxDomain<2>&,
                               PointLog<2, K>& log) {
    // The face Taylor form alone (from bounds of −inf, so it always replaces them).
    const auto g = gradient_enclosure<2>(fn, b);
    Bounds<K> bd;
    bd.lower.fill(-INFINITY);
    bd.split.fill(0);
    value_at<2, K>(fn, b.m, log);
    taylor2_face_form<2, K>(fn, b, g, INFINITY, bd, log);
    return weakest(bd);
  };
  const auto check = [](const char* what, const auto& form) {
    INFO(what);
    const auto [below, missed] = violations<F>(form, 300, 0.0);
    CHECK(below == 0);
    CHECK(missed == 0);
    // The same check catches a bound raised by the boxes' width: it can fail.
    CHECK(violations<F>(form, 300, 1.0).first > 0);
  };
  check("natural", natural);
  check("mean-value", mean_value);
  check("Baumann", baumann);
  check("taylor2", taylor2);
  check("taylor2 alone", taylor2_only);
}

}  // namespace

TEST_CASE("forms: every form encloses the bowl (MPFR at sampled points)", "[bnb][forms]") {
  check_forms<toys::Bowl>();
}

TEST_CASE("forms: every form encloses the sum of cosines (MPFR at sampled points)",
          "[bnb][forms]") {
  check_forms<toys::Cosines>();
}

TEST_CASE("forms: every form encloses the two-component edge function (MPFR)", "[bnb][forms]") {
  check_forms<toys::Edge>();
}

TEST_CASE("forms: Baumann's centre is the low end where F increases", "[bnb][forms]") {
  const toys::Edge fn;
  const UpwardRoundingScope upward;
  Cell<2> c;
  c.level = {2, 2};
  c.index = {1, 3};  // x ∈ [0.875, 1.25], y ∈ [0.5, 1]: x + y² increases in both
  const Box<2> b = box_of(toys::Edge::domain(), c);
  const auto ctr = baumann_centre<2>(gradient_enclosure<2>(fn, b), b);
  CHECK(ctr[0] == b.x[0].lower());
  CHECK(ctr[1] == b.x[1].lower());
}
