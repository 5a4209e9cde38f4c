#pragma once
/// The two plants of Secs. II–III.
///
/// Physical model: state p = (x, y, θ, φ, v_x, ψ, ψ̇), inputs φ̇ and τ_ψ, from the Lagrange
/// equations (5)–(6) with the rolling constraint (4) and an optional longitudinal friction
/// F = −k cos φ v_x (Sec. V). The accelerations and λ1 are solved from the four linear
/// equations (rows 1, 3, 4 of (6) and the time derivative of (4)), not from the reduced form
/// (7)–(10): the reduction is what the tests check. Row 2 of (6) is not needed: it only fixes
/// λ2, which is m θ̇ v_x, not 0 as the paper says (proofs/friction.md).
///
/// Nominal model (10) with inputs u1, u2, plus the friction term of proofs/friction.md:
/// ẋ5 = x4 u2 + F/(m + J x4²), ẋ6 = u2 − J x4 F/(m (m + J x4²)).
#include <Eigen/Core>

#include "skateproof/model/params.hpp"

namespace skateproof::sim {

using Vec7 = Eigen::Matrix<double, 7, 1>;

namespace pidx {
inline constexpr int x = 0, y = 1, theta = 2, phi = 3, v_x = 4, psi = 5, psi_dot = 6;
}

/// F = −k cos φ v_x (Sec. V).
inline double friction_force(double k, double cos_phi, double v_x) { return -k * cos_phi * v_x; }

/// Physical plant derivative; lambda1 (if non-null) receives the constraint multiplier.
Vec7 physical_rhs(const model::PlantParams& p, double k, const Vec7& s, double phi_dot,
                  double tau_psi, double* lambda1 = nullptr);

/// (8)–(9): physical state → model-(10) coordinates (x, y, θ, η, v_x, ψ̄̇, ψ̄).
Vec7 to_model10(const model::PlantParams& p, const Vec7& s);
/// The inverse map (|φ| < π/2).
Vec7 from_model10(const model::PlantParams& p, const Vec7& x);

/// Model (10) with the friction term; F computed from cos φ = 1/√(1 + (l x4)²).
Vec7 model10_rhs(const model::PlantParams& p, double k, const Vec7& x, double u1, double u2);

/// Kinetic energy (2) of a physical state (v_y = 0).
double kinetic_energy(const model::PlantParams& p, const Vec7& s);

}  // namespace skateproof::sim
