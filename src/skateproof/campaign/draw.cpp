#include "skateproof/campaign/draw.hpp"

#include <cmath>
#include <numbers>
#include <random>

namespace skateproof::campaign {

RunSpec draw_run(const Campaign& c, long index) {
  RunSpec r;
  r.index = index;
  r.seed = run_seed(c.seed, static_cast<std::uint64_t>(index));
  std::mt19937_64 gen(r.seed);
  auto u = [&] { return unit_uniform(gen()); };
  for (std::size_t i = 0; i < r.initial.size(); ++i) r.initial[i] = c.initial[i].at(u());
  const ReferenceSpec& rs = c.reference;
  const double wsum = rs.weights[0] + rs.weights[1] + rs.weights[2] + rs.weights[3];
  const double reg = c.control.eta_reg;
  double t0 = 0;
  for (int k = 0; k <= rs.pieces; ++k) {
    const bool last = k == rs.pieces;
    // Fixed draw count per piece (kind, duration, three components), whatever the kind.
    const double uk = u() * wsum, ud = u();
    const double a = 2 * u() - 1, b = 2 * u() - 1, w = 2 * u() - 1;
    std::size_t kind = 0;
    double acc = 0;
    for (std::size_t j = 0; j < 4; ++j) {
      if (!(rs.weights[j] > 0)) continue;
      kind = j;  // the last positive weight also takes uk at the top edge (rounding)
      acc += rs.weights[j];
      if (uk < acc) break;
    }
    double u1 = 0, u2 = 0, u3 = 0;
    const double M = rs.u_r_max;
    switch (static_cast<RefKind>(kind)) {
      case RefKind::kFixed:
        break;
      case RefKind::kRotation:
        u3 = rs.u_r3_max * w;
        break;
      case RefKind::kFeasible:
        u1 = M * a;
        u3 = rs.u_r3_max * w;
        break;
      case RefKind::kInfeasible: {
        u1 = M * a;
        u2 = M * b;
        const double n = std::hypot(u1, u2);
        if (n > M) {
          u1 *= M / n;
          u2 *= M / n;
        }
        u3 = rs.u_r3_max * w;
        break;
      }
    }
    // |u_r| ≤ M, and |η*| = |u3 u1|/(u1² + reg) ≤ eta_star_max: clip u3.
    double u3_max = std::sqrt(std::max(0.0, M * M - u1 * u1 - u2 * u2));
    if (u1 != 0) u3_max = std::min(u3_max, rs.eta_star_max * (u1 * u1 + reg) / std::fabs(u1));
    u3 = std::clamp(u3, -u3_max, u3_max);
    RefPiece p;
    p.t0 = t0;
    p.t1 = last ? c.t_end : t0 + rs.piece_duration.at(ud);
    for (int j = 0; j < 3; ++j) {
      const double v = j == 0 ? u1 : j == 1 ? u2 : u3;
      if (v != 0) p.u[std::size_t(j)].push_back(RefTerm{v});
    }
    t0 = p.t1;
    r.pieces.push_back(p);
    r.kinds += kRefKindLetters[kind];
  }
  return r;
}

sim::Scenario make_scenario(const Campaign& c, const RunSpec& r) {
  sim::Scenario sc;
  sc.source = c.source + "#" + std::to_string(r.index);
  sc.params_path = c.params_path;
  sc.params = c.params;
  sc.reference.source = sc.source;
  sc.reference.pieces = r.pieces;
  sc.control = c.control;
  sc.plant = sim::PlantKind::kNominal;
  sc.friction_k = c.friction_k;
  for (int i = 0; i < 7; ++i) sc.initial_physical(i) = r.initial[std::size_t(i)];
  const sim::Vec7 x10 = sim::to_model10(c.control.plant, sc.initial_physical);
  sc.initial.setZero();
  for (int i = 0; i < 7; ++i) sc.initial(i) = x10(i);
  sc.initial(idx::a1) = r.initial[7];
  sc.initial(idx::a2) = r.initial[8];
  sc.initial(idx::beta) = r.initial[9];
  sc.initial(idx::theta_bar) = r.initial[2];  // θ̄(0) = θ(0); η̄, η̄̇ at rest; g_r = 0
  sc.abs_tol = c.abs_tol;
  sc.rel_tol = c.rel_tol;
  sc.dt0 = c.dt0;
  sc.t_start = 0;
  sc.t_end = c.t_end;
  sc.sample = c.sample;
  return sc;
}

}  // namespace skateproof::campaign
