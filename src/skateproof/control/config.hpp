#pragma once
/// Everything the controller of Secs. IV–V reads: plant constants, transverse-function
/// parameters, gains, filters, switching rule and saturation. Loaded from a scenario file
/// (src/skateproof/sim/scenario.hpp); the paper's values are in data/scenarios/paper-section5.toml.
#include <Eigen/Core>
#include <limits>

#include "skateproof/model/params.hpp"

namespace skateproof {

struct ControlConfig {
  model::PlantParams plant;  // m, l, J, J_b (Sec. II)
  // ε1..ε6 of (37), (39): the scenario's parameter set, with the μ values and sign switch it
  // certifies (which the switching rule below should stay within).
  model::TransverseConfig transverse;
  int step1 = 24;  // (22) or (24): x5*, α̇
  int step2 = 33;  // (32) or (33): u1, u2, β̇
  Eigen::Matrix3d K_g = Eigen::Matrix3d::Identity(), W_g = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d K_xi = Eigen::Matrix3d::Identity(), W_xi = Eigen::Matrix3d::Identity();
  double eps_g = 0.01, eps_xi = 0.01;
  double k7 = 10;  // (26)
  // η̄_r filter (Sec. V): η̄̈ = −a η̄̇ − b (η̄ − η*), η* = θ̇_r u_r1 / (u_r1² + reg).
  double eta_a = 2, eta_b = 1, eta_reg = 0.01;
  // θ̄ filter (Sec. V): θ̄̇ = A tanh(B (θ − θ̄)).
  double theta_A = 3, theta_B = 2;
  // (ε1, ε3, μ) switch (Sec. V): low mode (ε1, ε3, mu_low) when |u_r1| < threshold, else
  // (s ε1, s ε3, mu_high) with s = sgn(u_r1) if sign_switch, else s = 1. (The controller's
  // rule, from the scenario; transverse.sign_switch says whether the set certifies s = −1.)
  double threshold = 0.1;
  int mu_low = 0, mu_high = 1;
  bool sign_switch = true;
  // Saturation (Sec. V): (u1, u2, β̇) scaled by τ_max/|τ_ψ^c| when below one; ∞ = none.
  double tau_max = std::numeric_limits<double>::infinity();
};

/// The (ε1, ε3, μ) in force (Sec. V).
struct Mode {
  double eps1 = 0, eps3 = 0, mu = 0;
  bool operator==(const Mode&) const = default;
};

/// The mode for a given u_r1: low when |u_r1| < threshold.
inline Mode mode_for(const ControlConfig& c, double u_r1) {
  const model::TransverseConfig& e = c.transverse;
  if (u_r1 < c.threshold && u_r1 > -c.threshold) return {e.eps1, e.eps3, double(c.mu_low)};
  const double s = (c.sign_switch && u_r1 < 0) ? -1.0 : 1.0;
  return {s * e.eps1, s * e.eps3, double(c.mu_high)};
}

}  // namespace skateproof
