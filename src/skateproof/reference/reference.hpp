#pragma once
/// Piecewise reference velocity charts u_r(t) (Sec. V) and the reference pose (12).
///
/// TOML form (data/references/*.toml):
///   description = "..."                      # optional
///   [[piece]]                                # contiguous, t0 < t1, in time order
///   t0 = 5.0
///   t1 = 9.0
///   u1 = [ {coef = 1.2} ]                    # each component: a sum of terms, [] = 0
///   u2 = []
///   u3 = [ {coef = 0.2, power = 1, shift = 5.0} ]
/// A term is coef·π^coef_pi·(t − shift)^power·trig(freq·π^freq_pi·(t − shift) + phase), with
/// trig = "cos" | "sin" optional (absent: factor 1). Defaults: coef_pi = 0, power = 0,
/// shift = 0, freq_pi = 0, phase = 0; freq is required with trig and forbidden without.
#include <array>
#include <string>
#include <vector>

#include "skateproof/lie/se2.hpp"

namespace skateproof {

struct RefTerm {
  enum class Trig { kNone, kCos, kSin };
  double coef = 0;  // π^coef_pi already folded in
  int power = 0;
  double shift = 0;
  Trig trig = Trig::kNone;
  double freq = 0;  // π^freq_pi already folded in
  double phase = 0;

  double value(double t) const;
  double derivative(double t) const;
  /// value(t) and derivative(t) together, bitwise, with one sin/cos of the phase.
  std::array<double, 2> value_and_derivative(double t) const;
};

struct RefPiece {
  double t0 = 0, t1 = 0;
  std::array<std::vector<RefTerm>, 3> u;  // u_r1, u_r2, u_r3
};

/// A velocity discontinuity of u_r at a breakpoint: left and right limits.
struct VelocityJump {
  double t = 0;
  Vec3<double> left, right;
};

class Reference {
 public:
  std::string source;
  std::vector<RefPiece> pieces;

  double t_begin() const { return pieces.front().t0; }
  double t_end() const { return pieces.back().t1; }
  /// The piece with t0 ≤ t < t1 (the right limit at a breakpoint); the last piece also owns t_end.
  int piece_index(double t) const;
  /// u_r(t), right-continuous.
  Vec3<double> u_r(double t) const { return u_r_piece(piece_index(t), t); }
  /// Piece i's expression at any t: the smooth extension used inside one integration segment.
  Vec3<double> u_r_piece(int i, double t) const;
  Vec3<double> u_r_dot_piece(int i, double t) const;
  /// u_r_piece(i, t) and u_r_dot_piece(i, t), bitwise, each term evaluated once.
  std::array<Vec3<double>, 2> u_r_and_dot_piece(int i, double t) const;
  /// Interior breakpoints (t1 of every piece but the last).
  std::vector<double> breakpoints() const;
  /// Breakpoints where some component of u_r jumps by more than tol.
  std::vector<VelocityJump> velocity_jumps(double tol = 1e-12) const;
  /// Instants in (t_begin, t_end) where |u_r1| crosses `threshold` inside a piece (roots of
  /// |u_r1(t)| − threshold, located by sampling and bisection to 1e-14 s).
  std::vector<double> threshold_crossings(double threshold) const;
};

/// Loads and validates a chart; throws InputError (`FILE: KEY: problem`).
Reference load_reference(const std::string& path);

/// Eq. (12): ġ_r = R̄(θ_r) u_r.
template <typename T>
Vec3<T> g_r_dot(const Vec3<T>& g_r, const Vec3<T>& u_r) {
  return lie::rot_bar(g_r(2)) * u_r;
}

}  // namespace skateproof
