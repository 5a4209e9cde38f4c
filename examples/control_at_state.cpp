// control_at_state SCENARIO.toml [T]: the controller of Secs. IV-V evaluated once, at the
// scenario's initial closed-loop state and time T (default: the scenario's start), as
// `skateproof control` does: reference velocity u_r (12) of the chart piece in force, the
// (eps1, eps3, mu) mode of Sec. V, step 1 (z_g (15), x* from (22)/(24), (26), (35)), step 2
// (z_xi (30), (u1, u2, beta_dot) from (32)/(33)), saturation, physical inputs (7)-(8).
// Every number is a floating-point evaluation (an estimate, not a bound).
#include <charconv>
#include <cstring>
#include <exception>
#include <iostream>
#include <string>

#include "skateproof/control/controller.hpp"
#include "skateproof/io/decimal.hpp"
#include "skateproof/sim/scenario.hpp"

namespace {

template <typename V>
std::string vec(const V& v) {
  std::string s = "(";
  for (Eigen::Index i = 0; i < v.size(); ++i)
    s += (i ? ", " : "") + skateproof::io::nearest(v(i), 9);
  return s + ")";
}

// T as a C++ literal, independent of the locale (unlike std::stod).
double parse_time(const char* text) {
  double t = 0;
  const char* end = text + std::strlen(text);
  const auto [ptr, ec] = std::from_chars(text, end, t);
  if (ec != std::errc() || ptr != end)
    throw skateproof::InputError(std::string("T: not a number: ") + text);
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2 && argc != 3) {
    std::cerr << "usage: control_at_state SCENARIO.toml [T]\n";
    return 2;
  }
  using namespace skateproof;
  using io::nearest;
  try {
    const sim::Scenario sc = sim::load_scenario(argv[1]);
    const double t = argc == 3 ? parse_time(argv[2]) : sc.t_start;
    if (t < sc.reference.t_begin() || t > sc.reference.t_end())
      throw InputError(std::string(argv[1]) + ": t: outside the chart's time range");
    const ClState<double>& s = sc.initial;
    const int piece = sc.reference.piece_index(t);
    const Vec3<double> u_r = sc.reference.u_r_piece(piece, t);
    const Mode mode = mode_for(sc.control, u_r(0));
    const ControlEval e =
        evaluate_controller(sc.control, mode, u_r, sc.reference.u_r_dot_piece(piece, t), s);

    std::cout << "scenario: " << sc.source << ", t = " << nearest(t, 9) << "\n"
              << "state: x = " << vec(s.head<7>()) << ", alpha = " << vec(s.segment<2>(idx::a1))
              << ", beta = " << nearest(s(idx::beta), 9) << "\n"
              << "mode: eps1 = " << nearest(mode.eps1, 9) << ", eps3 = " << nearest(mode.eps3, 9)
              << ", mu = " << nearest(mode.mu, 9) << "\n"
              << "u_r = " << vec(u_r) << "\n"
              << "z_g = " << vec(e.s1.z_g) << "\n"
              << "det H_g_bar = " << nearest(transverse::det3(transverse::H_g_bar(e.s1.tv)), 9)
              << "\n"
              << "x_star = " << vec(e.x_star) << "\n"
              << "z_xi = " << vec(e.s2.z_xi) << "\n"
              << "(u1, u2, beta_dot) = (" << nearest(e.u1, 9) << ", " << nearest(e.u2, 9) << ", "
              << nearest(e.beta_dot, 9) << "), saturation gain " << nearest(e.sat_gain, 9) << "\n"
              << "tau_psi = " << nearest(e.tau_psi, 9) << ", phi_dot = " << nearest(e.phi_dot, 9)
              << "\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "control_at_state: " << e.what() << "\n";
    return 2;
  }
}
