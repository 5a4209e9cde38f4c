#pragma once
/// The closed-loop state in DESIGN.md order: the model-(10) coordinates x1..x7
/// (x, y, θ, η, v_x, ψ̄̇, ψ̄), the reference pose g_r (12), the controller's α (T²), β (T),
/// the η̄_r filter (η̄, η̄̇) and the filtered θ̄.
#include <Eigen/Core>
#include <array>
#include <string_view>

namespace skateproof {

inline constexpr int kStateDim = 16;
template <typename T>
using ClState = Eigen::Matrix<T, kStateDim, 1>;

namespace idx {
inline constexpr int x1 = 0, x2 = 1, x3 = 2, x4 = 3, x5 = 4, x6 = 5, x7 = 6;
inline constexpr int xr = 7, yr = 8, thr = 9, a1 = 10, a2 = 11, beta = 12;
inline constexpr int eta = 13, eta_dot = 14, theta_bar = 15;
}  // namespace idx

/// Names of the state components, in order (the `state_dot` order of `skateproof control`).
inline constexpr std::array<std::string_view, kStateDim> kStateNames = {
    "x1",  "x2",      "x3",     "x4",     "x5",   "x6",      "x7",          "x_r",
    "y_r", "theta_r", "alpha1", "alpha2", "beta", "eta_bar", "eta_bar_dot", "theta_bar"};

}  // namespace skateproof
