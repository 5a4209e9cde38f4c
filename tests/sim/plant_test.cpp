// The physical plant of Secs. II–III against the reduced model (10) and the energy balance.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "skateproof/scalar/autodiff.hpp"
#include "skateproof/sim/plant.hpp"

namespace {

using namespace skateproof;

// The physical accelerations come from a 4×4 LU solve with entries up to m = 50 and 1/l²;
// the map (8)–(9) and (10) are a few products. Differences are rounding: 1e-10 relative to
// the size of the derivative (floor 1e-10) is ~10⁵ ulps, far below any modelling slip.
constexpr double kModelRel = 1e-10;

const model::PlantParams kPaper{50.0, 0.3, 0.1, 3.0};

sim::Vec7 random_physical(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  sim::Vec7 s;
  for (int i = 0; i < 7; ++i) s(i) = 2 * u(rng);
  s(sim::pidx::phi) = 1.2 * u(rng);  // |φ| < π/2
  return s;
}

// d/dt of the map (8)–(9) along the physical flow, by forward-mode autodiff of to_model10's
// formulas (written again here on AD so the map is differentiated, not re-derived).
sim::Vec7 mapped_derivative(const model::PlantParams& p, const sim::Vec7& s, const sim::Vec7& ds) {
  using A = AD<1, double>;
  auto v = [&](int i) { return A(s(i), Eigen::Matrix<double, 1, 1>(ds(i))); };
  const A eta = tan(v(sim::pidx::phi)) / p.l;
  const A th_dot = eta * v(sim::pidx::v_x);
  const A x6 = -(p.Jb / p.m) * ((1 + p.J / p.Jb) * th_dot + v(sim::pidx::psi_dot));
  const A x7 = -(p.Jb / p.m) * ((1 + p.J / p.Jb) * v(sim::pidx::theta) + v(sim::pidx::psi));
  sim::Vec7 d;
  d << ds(sim::pidx::x), ds(sim::pidx::y), ds(sim::pidx::theta), eta.derivatives()(0),
      ds(sim::pidx::v_x), x6.derivatives()(0), x7.derivatives()(0);
  return d;
}

}  // namespace

TEST_CASE("maps (8)-(9) round-trip", "[sim][plant]") {
  std::mt19937 rng(89);
  for (int k = 0; k < 100; ++k) {
    const sim::Vec7 s = random_physical(rng);
    REQUIRE((sim::from_model10(kPaper, sim::to_model10(kPaper, s)) - s).norm() <
            1e-12 * (1 + s.norm()));
  }
}

TEST_CASE("physical plant mapped by (8)-(9) gives (10) with u1 (8), u2 (7)", "[sim][plant]") {
  std::mt19937 rng(10);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (double k : {0.0, 25.0}) {
    for (int n = 0; n < 200; ++n) {
      const sim::Vec7 s = random_physical(rng);
      const double phi_dot = 5 * u(rng), tau = 300 * u(rng);
      const sim::Vec7 ds = sim::physical_rhs(kPaper, k, s, phi_dot, tau);
      const sim::Vec7 lhs = mapped_derivative(kPaper, s, ds);
      const double c = std::cos(s(sim::pidx::phi));
      const double eta = std::tan(s(sim::pidx::phi)) / kPaper.l;
      const double u1 = phi_dot / (kPaper.l * c * c);  // (8)
      const double u2 = -1 / kPaper.m / (1 + kPaper.J / kPaper.m * eta * eta) *
                        (tau + kPaper.J * phi_dot / (kPaper.l * c * c) * s(sim::pidx::v_x));  // (7)
      const sim::Vec7 rhs = sim::model10_rhs(kPaper, k, sim::to_model10(kPaper, s), u1, u2);
      INFO("k = " << k);
      REQUIRE((lhs - rhs).norm() <= kModelRel * (1 + rhs.norm()));
    }
  }
}

namespace {
// dE/dt along the physical flow with friction k, by autodiff of (2); also returns E.
std::pair<double, double> energy_and_rate(double k, const sim::Vec7& s, double phi_dot,
                                          double tau) {
  using A = AD<1, double>;
  const sim::Vec7 ds = sim::physical_rhs(kPaper, k, s, phi_dot, tau);
  auto v = [&](int i) { return A(s(i), Eigen::Matrix<double, 1, 1>(ds(i))); };
  const A th_dot = tan(v(sim::pidx::phi)) / kPaper.l * v(sim::pidx::v_x);
  const A w = th_dot + v(sim::pidx::psi_dot);
  const A E = 0.5 * kPaper.m * v(sim::pidx::v_x) * v(sim::pidx::v_x) +
              0.5 * kPaper.J * th_dot * th_dot + 0.5 * kPaper.Jb * w * w;
  return {E.value(), E.derivatives()(0)};
}
}  // namespace

TEST_CASE("energy (2): dE/dt = tau_psi psi_dot + F v_x; constraints do no work", "[sim][plant]") {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (double k : {0.0, 25.0}) {
    for (int n = 0; n < 200; ++n) {
      const sim::Vec7 s = random_physical(rng);
      const double phi_dot = 5 * u(rng), tau = 300 * u(rng);
      const auto [E, rate] = energy_and_rate(k, s, phi_dot, tau);
      REQUIRE(std::fabs(E - sim::kinetic_energy(kPaper, s)) < 1e-12 * (1 + E));
      const double F = sim::friction_force(k, std::cos(s(sim::pidx::phi)), s(sim::pidx::v_x));
      const double power = tau * s(sim::pidx::psi_dot) + F * s(sim::pidx::v_x);
      INFO("k = " << k);
      REQUIRE(std::fabs(rate - power) <= kModelRel * (1 + std::fabs(power) + E));
    }
  }
}
