#pragma once
/// What a campaign reads off a validated run of the closed loop (campaign/validated.hpp): the
/// claimed quantities on a step's enclosure (StepEnclosure::over) by the controller's own
/// templated formulas on Interval, and a rigorous e^{−x} for the finite-window bounds' decay.
#include <array>

#include "skateproof/validated/closed_loop.hpp"

namespace skateproof::validated {

/// The campaign's quantities on a box of closed-loop states x (model (10) and the controller's
/// states) at times t in regime r: |x̃4| = |x4 − x4*|, |x̃5| = |x5 − x5*|, |z_g|, |g̃| (step 1,
/// control/controller.hpp, on Interval, with u_r = sim::u_r_piece_at<Interval>), and |z_ξ| of
/// step 2 (z_xi_of_state). As the float run (campaign/run.cpp) computes them from step1_at and
/// control_at, with the same templated formulas.
struct LoopQuantities {
  std::array<Interval, 4> q;  // x4_tilde, x5_tilde, z_g, g_tilde (campaign::kQuantityNames)
  Interval z_xi;
};
LoopQuantities loop_quantities(const sim::Scenario& sc, const sim::Regime& r,
                               const IVec<kLoopDim>& x, const Interval& t);

/// An enclosure of e^{−x} for x ≥ 0 (a certainly negative x throws std::domain_error): by
/// e^{−x} = (e^{−y})^{2^m}, y = x/2^m ≤ 1/4, and the alternating series of e^{−y} cut after
/// 12 terms (its error is at most the first omitted term, y^12/12!), all in Interval.
Interval exp_neg(const Interval& x);

}  // namespace skateproof::validated
