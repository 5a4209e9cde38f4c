#include "skateproof/sim/plant.hpp"

#include <Eigen/LU>
#include <cmath>

namespace skateproof::sim {

Vec7 physical_rhs(const model::PlantParams& p, double k, const Vec7& s, double phi_dot,
                  double tau_psi, double* lambda1) {
  using namespace pidx;
  const double th = s(theta), ph = s(phi), v = s(v_x);
  const double c = std::cos(ph), sn = std::sin(ph), l = p.l;
  const double F = friction_force(k, c, v);
  // Unknowns (v̇_x, θ̈, ψ̈, λ1):
  //   m v̇_x − sin φ λ1 = F                       (6), row 1 (with the friction force)
  //   (J + Jb) θ̈ + Jb ψ̈ + l cos φ λ1 = 0         (6), row 3
  //   Jb θ̈ + Jb ψ̈ = τ_ψ                          (6), row 4
  //   θ̈ − (tan φ / l) v̇_x = φ̇ v_x /(l cos²φ)     d/dt of (4): θ̇ = tan φ v_x / l
  Eigen::Matrix4d A;
  A << p.m, 0, 0, -sn, 0, p.J + p.Jb, p.Jb, l * c, 0, p.Jb, p.Jb, 0, -std::tan(ph) / l, 1, 0, 0;
  const Eigen::Vector4d b(F, 0, tau_psi, phi_dot * v / (l * c * c));
  const Eigen::Vector4d a = A.partialPivLu().solve(b);
  if (lambda1) *lambda1 = a(3);
  Vec7 d;
  d(x) = std::cos(th) * v;
  d(y) = std::sin(th) * v;
  d(theta) = std::tan(ph) / l * v;  // (4)
  d(phi) = phi_dot;
  d(v_x) = a(0);
  d(psi) = s(psi_dot);
  d(psi_dot) = a(2);
  return d;
}

Vec7 to_model10(const model::PlantParams& p, const Vec7& s) {
  using namespace pidx;
  Vec7 out;  // not x: that would shadow pidx::x (clang -Wshadow)
  const double eta = std::tan(s(phi)) / p.l;
  const double theta_dot = eta * s(v_x);
  out(0) = s(pidx::x);
  out(1) = s(pidx::y);
  out(2) = s(theta);
  out(3) = eta;
  out(4) = s(v_x);
  out(5) = -(p.Jb / p.m) * ((1 + p.J / p.Jb) * theta_dot + s(psi_dot));  // d/dt of (9)
  out(6) = -(p.Jb / p.m) * ((1 + p.J / p.Jb) * s(theta) + s(psi));       // (9)
  return out;
}

Vec7 from_model10(const model::PlantParams& p, const Vec7& x) {
  using namespace pidx;
  Vec7 s;
  s(pidx::x) = x(0);
  s(pidx::y) = x(1);
  s(theta) = x(2);
  s(phi) = std::atan(p.l * x(3));
  s(v_x) = x(4);
  s(psi) = -(p.m / p.Jb) * x(6) - (1 + p.J / p.Jb) * x(2);
  s(psi_dot) = -(p.m / p.Jb) * x(5) - (1 + p.J / p.Jb) * x(3) * x(4);
  return s;
}

Vec7 model10_rhs(const model::PlantParams& p, double k, const Vec7& x, double u1, double u2) {
  const double cos_phi = 1 / std::sqrt(1 + p.l * p.l * x(3) * x(3));
  const double F = friction_force(k, cos_phi, x(4));
  const double den = p.m + p.J * x(3) * x(3);
  Vec7 d;
  d(0) = std::cos(x(2)) * x(4);  // (10)
  d(1) = std::sin(x(2)) * x(4);
  d(2) = x(3) * x(4);
  d(3) = u1;
  d(4) = x(3) * u2 + F / den;                // proofs/friction.md
  d(5) = u2 - p.J * x(3) * F / (p.m * den);  // proofs/friction.md
  d(6) = x(5);
  return d;
}

double kinetic_energy(const model::PlantParams& p, const Vec7& s) {
  using namespace pidx;
  const double theta_dot = std::tan(s(phi)) / p.l * s(v_x);
  const double w = theta_dot + s(psi_dot);
  return 0.5 * p.m * s(v_x) * s(v_x) + 0.5 * p.J * theta_dot * theta_dot + 0.5 * p.Jb * w * w;
}

}  // namespace skateproof::sim
