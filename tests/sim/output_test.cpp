// What `simulate` writes: both one-sided rows at each jump, the CSV columns, the plot script.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "skateproof/sim/closed_loop.hpp"
#include "skateproof/sim/output.hpp"
#include "skateproof/sim/report.hpp"
#include "skateproof/sim/scenario.hpp"

namespace {

using namespace skateproof;
const std::string kScenario = SKATEPROOF_SOURCE_DIR "/data/scenarios/paper-section5.toml";

// The state is continuous at a jump, so the left and right rows carry the same state; the
// left row's state is the integrator's at the end of the segment (within 1e-12 s of the
// breakpoint), so agreement to 1e-9 relative to the state's size (floor 1e-9) is ample and
// still fails for a row taken at another time (the state moves ~1e-2 per sample).
constexpr double kSameState = 1e-9;

sim::SimResult run(const sim::Scenario& sc, double t_end, bool rows) {
  sim::SimOptions o;
  o.t_end = t_end;
  o.breakpoint_rows = rows;
  return sim::simulate(sc, o);
}

}  // namespace

TEST_CASE("simulate: both one-sided rows at each jump, the right one as `control` reports",
          "[sim]") {
  const sim::Scenario sc = sim::load_scenario(kScenario);
  const double t_end = 17.0;  // the jumps at 5, 9, 13, 16 (breakpoints of the Sec. V chart)
  const sim::SimResult r = run(sc, t_end, true);
  std::vector<double> jumps;
  for (double b : sc.reference.breakpoints())
    if (b > sc.t_start && b < t_end) jumps.push_back(b);
  for (double b : sc.reference.threshold_crossings(sc.control.threshold))
    if (b > sc.t_start && b < t_end) jumps.push_back(b);
  REQUIRE(jumps.size() >= 4);
  for (double b : jumps) {
    INFO("jump at t = " << b);
    std::vector<const sim::Sample*> at;
    for (const sim::Sample& s : r.samples)
      if (s.t == b) at.push_back(&s);
    REQUIRE(at.size() == 2);  // the grid sample at b is replaced, not repeated
    const sim::Sample &left = *at[0], &right = *at[1];
    CHECK(left.side == -1);
    CHECK(right.side == 1);
    CHECK((left.s - right.s).cwiseAbs().maxCoeff() <= kSameState * (1 + left.s.norm()));
    // The right row is what `skateproof control` reports at (t, state): same formulas, same
    // inputs, so equal to rounding (a wrong piece or mode differs at O(1)).
    const sim::ControlQuery q{b, right.s};
    const auto j = sim::control_report(sc, q);
    CHECK(j["tau_psi"].get<double>() == Approx(right.tau_psi).epsilon(1e-12).margin(1e-9));
    CHECK(j["u"][0].get<double>() == Approx(right.u1).epsilon(1e-12).margin(1e-9));
    CHECK(j["u"][1].get<double>() == Approx(right.u2).epsilon(1e-12).margin(1e-9));
    CHECK(j["mode"]["mu"].get<double>() == right.mu);
  }
  // At t = 5 the reference starts moving (u_r1: 0 -> 1.2 m/s, mu: 0 -> 1): the controls jump.
  const sim::Sample* l5 = nullptr;
  const sim::Sample* r5 = nullptr;
  for (const sim::Sample& s : r.samples)
    if (s.t == 5.0) (s.side < 0 ? l5 : r5) = &s;
  REQUIRE(l5);
  REQUIRE(r5);
  CHECK(l5->mu == 0);
  CHECK(r5->mu == 1);
  CHECK(std::fabs(l5->tau_psi - r5->tau_psi) > 1.0);

  // Without the rows the run is the plain sample grid, one row per instant.
  const sim::SimResult plain = run(sc, t_end, false);
  for (const sim::Sample& s : plain.samples) CHECK(s.side == 0);
  CHECK(r.samples.size() == plain.samples.size() + jumps.size());
  CHECK(r.final_y == plain.final_y);  // the rows change what is written, not the integration
}

TEST_CASE("simulate CSV: one named column with its unit per value, rows as wide as the header",
          "[sim]") {
  const sim::Scenario sc = sim::load_scenario(kScenario);
  const sim::SimResult r = run(sc, 5.5, true);
  std::ostringstream os;
  sim::write_csv(os, r);
  std::istringstream in(os.str());
  std::string header, line;
  std::getline(in, header);
  for (const char* c : {"t [s]", "side", "x [m]", "x4_star [1/m]", "x5_star [m/s]",
                        "x6_star [m^2/s]", "alpha1_dot [rad/s]", "alpha2_dot [rad/s]",
                        "psi_dot [rad/s]", "tau_psi [N m]", "phi_dot [rad/s]"})
    CHECK(("," + header + ",").find("," + std::string(c) + ",") != std::string::npos);
  const auto commas = std::count(header.begin(), header.end(), ',');
  std::size_t rows = 0, sides = 0;
  while (std::getline(in, line)) {
    ++rows;
    CHECK(std::count(line.begin(), line.end(), ',') == commas);
    const auto c1 = line.find(',');
    const std::string side = line.substr(c1 + 1, line.find(',', c1 + 1) - c1 - 1);
    CHECK((side == "-1" || side == "0" || side == "1"));
    sides += side != "0";
  }
  CHECK(rows == r.samples.size());
  CHECK(sides == 2);  // the jump at t = 5
}

TEST_CASE("simulate plots: gnuplot told noenhanced after the terminal, titles say what is shown",
          "[sim]") {
  const sim::Scenario sat =
      sim::load_scenario(SKATEPROOF_SOURCE_DIR "/data/scenarios/paper-section5-saturated.toml");
  const std::string gp = sim::plot_script(sat, run(sat, 6.0, true));
  // `set terminal` resets the text mode, so noenhanced must follow every terminal line.
  std::size_t pos = 0, terminals = 0;
  while ((pos = gp.find("set terminal", pos)) != std::string::npos) {
    ++terminals;
    const auto eol = gp.find('\n', pos);
    CHECK(gp.compare(eol + 1, 22, "set termoption noenhan") == 0);
    pos = eol;
  }
  CHECK(terminals == 12);  // 6 figures, PNG and SVG
  CHECK(gp.find("Fig. 4(d): torque τ_ψ applied to the momentum bar") != std::string::npos);
  CHECK(gp.find("±τ_max = 300 N m") != std::string::npos);
  // The files name the paper's figures; breakpoints and mode switches are drawn apart.
  CHECK(gp.find("set output 'fig4d_torque.png'") != std::string::npos);
  CHECK(gp.find("nohead dt (10,6) lw 1.5 lc rgb '#d95f02'") != std::string::npos);
  CHECK(gp.find("paper-section5-saturated.toml") != std::string::npos);
}
