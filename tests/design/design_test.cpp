// The design search (src/skateproof/design/): the spec's one-line errors, the lattice, the
// claim the search rests on (the bounds' suprema do not depend on eps5, eps6, so rebinding them
// gives exactly what `bounds` computes at the new values, and the limsup grows with |eps6|),
// the theorem's rejection before any branch and bound, the Pareto front and the refinement.
#include <catch2/catch.hpp>

#include <algorithm>
#include <string>

#include "skateproof/design/search.hpp"
#include "skateproof/design/spec.hpp"

using namespace skateproof;
using namespace skateproof::design;

namespace {

const std::string kSrc = SKATEPROOF_SOURCE_DIR;
// A path in data/design/ (not read: the text is given), so that "../bounds/..." resolves.
const std::string kPath = kSrc + "/data/design/test-spec.toml";

std::string spec_text(const std::string& transverse_extra = "", const std::string& tail = "") {
  return "bounds = \"../bounds/proven-regime.toml\"\n"
         "[plant]\nm = 50.0\nl = 0.3\nJ = 0.1\nJb = 3.0\n"
         "[transverse]\neps1 = [0.1, 0.2]\neps2 = 2.0\neps3 = [0.2, 1.0]\neps4 = 0.64\n"
         "eps5 = [0.02, 0.06]\neps6 = [0.3, 0.6]\nmu = [0, 1]\nsign_switch = true\n" +
         transverse_extra +
         "[domain]\neta_bar = [-1.0, 1.0]\n"
         "[constraints]\nmin_margin = 1e-3\nrho = 0.9\nmin_det_Hxi = 0.006\n" +
         tail;
}

std::string error_of(const std::string& text) {
  try {
    parse_spec(text, kPath);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  REQUIRE(at != std::string::npos);
  return s.replace(at, from.size(), to);
}

}  // namespace

TEST_CASE("spec: a valid spec is read with its ranges and defaults", "[design]") {
  const Spec s = parse_spec(spec_text(), kPath);
  CHECK(s.eps[0].searched());
  CHECK_FALSE(s.eps[1].searched());
  CHECK(s.eps[2].lo == 0.2);
  CHECK(s.eps[2].hi == 1.0);
  CHECK(s.constraints.rho == 0.9);
  CHECK(s.search.grid == 3);
  CHECK(s.base.transverse.eps1 == 0.1);  // the range's lower end
  CHECK(s.bounds.reference.eta_bar_max == 0.89);
}

TEST_CASE("spec: bad input is one line naming the file and the key", "[design]") {
  const std::string f = kPath + ": ";
  CHECK(error_of(replaced(spec_text(), "eps3 = [0.2, 1.0]", "eps3 = [1.0, 0.2]")) ==
        f + "transverse.eps3: a searched range needs lo < hi (a fixed value: a number)");
  CHECK(error_of(replaced(spec_text(), "eps3 = [0.2, 1.0]", "eps3 = [-0.2, 1.0]")) ==
        f + "transverse.eps3: a searched range must be positive: [lo, hi] with 0 < lo");
  CHECK(error_of(replaced(spec_text(), "eps2 = 2.0", "eps2 = 0")) ==
        f + "transverse.eps2: must be non-zero");
  CHECK(error_of(replaced(spec_text(), "rho = 0.9", "rho = 1.0")) ==
        f + "constraints.rho: must be > 0 and < 1");
  CHECK(error_of(replaced(spec_text(), "Jb = 3.0", "Jb = -3.0")) ==
        f + "plant.Jb: must be positive");
  CHECK(error_of(spec_text("", "[search]\ngrid = 1\n")) == f + "search.grid: must be from 2 to 17");
  CHECK(error_of(spec_text("", "[search]\nseed = 1\n")) == f + "search.seed: unknown key");
  CHECK(error_of("objectives = [\"effort\"]\n" + spec_text()) ==
        f + "objectives: \"effort\": no proven bound on the control inputs is derived "
            "(docs/design.md)");
  CHECK(error_of(replaced(spec_text(), "bounds = \"../bounds/proven-regime.toml\"\n", "")) ==
        f + "bounds: missing key");
  CHECK(error_of(replaced(spec_text(), "proven-regime.toml", "no-such.toml"))
            .find("no-such.toml: (file):") != std::string::npos);
}

TEST_CASE("search: lattice ends are the range's ends exactly", "[design]") {
  const Spec s = parse_spec(spec_text(), kPath);  // grid 3, rounds 2: N = 8
  const auto lo = eps_at(s, {0, 0, 0, 0});
  const auto hi = eps_at(s, {8, 0, 8, 0});
  CHECK(lo[0] == 0.1);
  CHECK(hi[0] == 0.2);
  CHECK(hi[2] == 1.0);
  CHECK(eps_at(s, {4, 0, 4, 0})[0] == 0.15);  // a short decimal
  CHECK(hi[1] == 2.0);                        // fixed
}

TEST_CASE("search: outside the region the theorem decides, with no branch and bound", "[design]") {
  const Spec s = parse_spec(spec_text(), kPath);
  // eps1 = 0.2, eps3 = 0.2: eps3/eps1 = 1 < 4/3.
  const Point p = evaluate(s, {8, 0, 0, 0});
  CHECK(p.status == Status::kNotTransverse);
  CHECK(p.boxes == 0);
  CHECK(p.reason.find("transverse_iff_region") != std::string::npos);
}

TEST_CASE("search: eps5, eps6 rebound give exactly the bounds computed at them", "[design]") {
  model::Params p = model::load_params(kSrc + "/data/params/proven-regime.toml");
  const bounds::BoundsInput in =
      bounds::load_bounds_input(kSrc + "/data/bounds/proven-regime.toml");
  certify::CertifyOptions co;
  co.max_boxes = 200'000;
  co.max_seconds = 1e9;
  const auto a = bounds::certify_then_compute(p, in, co);  // eps5 = 0.04, eps6 = 0.6
  REQUIRE(a.bounds);
  p.transverse.eps5 = 0.03;
  p.transverse.eps6 = 0.45;
  const auto b = bounds::certify_then_compute(p, in, co);
  REQUIRE(b.bounds);
  const bounds::BoundsResult r = with_eps56(*a.bounds, 0.03, 0.45);
  CHECK(r.regime == bounds::Regime::kProven);
  CHECK(r.limsup_g == b.bounds->limsup_g);  // the same interval operations on the same inputs
  CHECK(r.limsup_z_g == b.bounds->limsup_z_g);
  CHECK(r.kappa_eps5_upper == b.bounds->kappa_eps5_upper);
  CHECK(r.limsup_x5 == b.bounds->limsup_x5);
  // Nondecreasing in |eps6| and |eps5| (docs/design.md); steps of 10 % are far above the
  // 1e-6 relative tolerance of X5's branch and bound, so the computed bounds grow too.
  CHECK(with_eps56(*a.bounds, 0.03, 0.5).limsup_g > r.limsup_g);
  CHECK(with_eps56(*a.bounds, 0.033, 0.45).limsup_g > r.limsup_g);
  // Above 1/kappa the regime is not proven and no limsup is claimed.
  CHECK(with_eps56(*a.bounds, 0.2, 0.45).regime != bounds::Regime::kProven);
  CHECK_FALSE(std::isfinite(with_eps56(*a.bounds, 0.2, 0.45).limsup_g));
}

TEST_CASE("search: the Pareto front keeps the non-dominated feasible points", "[design]") {
  const Spec s = parse_spec(spec_text(), kPath);
  auto pt = [](double L, double g, Status st = Status::kFeasible) {
    Point p;
    p.margin = L;
    p.limsup_g = g;
    p.status = st;
    return p;
  };
  const std::vector<Point> pts{
      pt(1, 10), pt(2, 20), pt(1.5, 25), pt(0.5, 5), pt(3, 1, Status::kInfeasible), pt(2, 20)};
  // (1.5, 25) is dominated by (2, 20); the second (2, 20) repeats the first.
  CHECK(pareto_front(s, pts) == std::vector<std::size_t>{1, 0, 3});
  Spec one = s;
  one.objectives.margin = false;
  CHECK(pareto_front(one, pts) == std::vector<std::size_t>{3});
}

TEST_CASE("search: rounds refine around the front, deterministically", "[design]") {
  Spec s = parse_spec(spec_text("", "[search]\ngrid = 3\nrounds = 2\n"), kPath);
  std::vector<std::size_t> sizes;
  // A synthetic objective: limsup grows with k1 and margin with k3, so the front is the line
  // k1 = 0; every round must add axis neighbours of front points at the halved step only.
  const BatchEvaluate fake = [&](const std::vector<Lattice>& ks) {
    sizes.push_back(ks.size());
    std::vector<Point> out;
    for (const auto& k : ks) {
      Point p;
      p.k = k;
      p.status = Status::kFeasible;
      p.limsup_g = 1 + k[0];
      p.margin = 1 + k[2];
      out.push_back(p);
    }
    return out;
  };
  const SearchResult r = search(s, fake);
  REQUIRE(sizes.size() == 3);
  CHECK(sizes[0] == 9);  // 3 x 3 over eps1, eps3
  // The front of round 0 is the single best point (k1 = 0, k3 = 8): its new neighbours at
  // step 2 are (2, 8) and (0, 6).
  CHECK(sizes[1] == 2);
  for (std::size_t i = 0; i < r.points.size(); ++i) {
    CHECK(r.points[i].k[1] == 0);
    CHECK(r.points[i].k[3] == 0);
    if (r.round_of[i] == 2) CHECK((r.points[i].k[0] % 2 == 1 || r.points[i].k[2] % 2 == 1));
  }
  REQUIRE(r.front.size() == 1);
  CHECK(r.points[r.front[0]].k == Lattice{0, 0, 8, 0});
  const SearchResult again = search(s, fake);
  REQUIRE(again.points.size() == r.points.size());
  for (std::size_t i = 0; i < r.points.size(); ++i) CHECK(again.points[i].k == r.points[i].k);
}
