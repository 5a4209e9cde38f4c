#pragma once
/// The checker's fast path: det H̄_g (19) through its closed form, kernel-checked in Coq
/// (proofs/coq/paper-section5/Skateproof.v, lemmas det_Hg_bar_Nd, Nd_Nc, for symbolic
/// ε1..ε4, μ):
///   det H̄_g(α, η̄) = N(α) / (1 + w²)^{3/2},   w = f_c3 + η̄ f_c1  (35)–(37),
///   N(α) = ε1ε2ε3ε4/4 + (ε1²ε2ε4/3) s1 s2 − (ε1²ε2²ε3/12) c1 s1 c2.
/// Transcribed here from the Coq text (not from src/transverse or src/certify), bounded in
/// Arb. The raw 3×3 determinant (det_hg.hpp) is the cross-check in tests/checker.
#include <array>
#include <cstddef>

#include "skateproof/checker/det_hg.hpp"

namespace skateproof::checker {

/// Outcome of confirming one box's claim.
struct Confirmation {
  bool confirmed = false;
  bool refuted = false;           // a point of the box has sign·det < claim: the claim is false
  std::array<double, 3> point{};  // that point (unit coordinates) when refuted
  double value = 0;               // upper bound of sign·det there when refuted
  double best = 0;                // weakest lower bound met (when neither)
  std::size_t evaluations = 0;    // face evaluations (one α box, one η̄ end)
  std::size_t splits = 0;         // bisections
};

class DetClosed {
 public:
  explicit DetClosed(const CaseParams& p);
  ~DetClosed();
  DetClosed(const DetClosed&) = delete;
  DetClosed& operator=(const DetClosed&) = delete;

  /// Enclosure of det H̄_g at the exact point of unit coordinates u (α_i = 2π u_i,
  /// η̄ = lo + (hi − lo) u_3): [lo, hi].
  std::array<double, 2> at_unit_point(const std::array<double, 3>& u) const;

  /// Enclosure of N(α) (the numerator; independent of η̄ and μ) at α = 2π u.
  std::array<double, 2> numerator_at_unit_point(double u1, double u2) const;

  /// A rigorous lower bound of sign·det H̄_g on the box. When positive: the smaller of the
  /// bounds on its two η̄ end faces (Coq reduce_pos / reduce_neg, which need it positive: |w|
  /// is largest at an end of the η̄ range, and |det| decreases in |w|), each
  /// the best of the natural extension, the mean-value form at Baumann's centre and a
  /// second-order Taylor form in α, refined on an α face where a partial derivative has a
  /// proven sign. Otherwise at most the natural extension over the box. `widest`: the α
  /// dimension to split (0 or 1). Forms beyond the cheapest are only tried while the bound is
  /// below `target`.
  BoxBound lower_bound(const UnitBox& box, int sign, double target) const;

  /// Confirms sign·det ≥ bound on the box, bisecting in α up to max_depth times where the
  /// first enclosure is too weak (every accepted piece is itself a proof) and up to
  /// max_evaluations face evaluations; stops at once when a point refutes the claim.
  Confirmation confirm(const UnitBox& box, int sign, double bound, int max_depth,
                       std::size_t max_evaluations) const;

  struct Impl;

 private:
  Impl* impl_;
};

}  // namespace skateproof::checker
