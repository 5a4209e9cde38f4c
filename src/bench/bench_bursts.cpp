/// Benchmark: what the first N runs of a campaign ask of a validated integrator (docs/validated.md,
/// "Why a 30 s validated run is out of reach"). For each run, on the float integrator at the
/// campaign's tolerances: the steps to t_end and their CPU time; on samples 1 ms apart, the
/// largest |β̇|, |u1|, |u2| of (33) (before any saturation) and the time spent with |β̇| > 500
/// rad/s; and over the run, the
/// smallest singular value of B_ξ (31) and the smallest |z_ξ|. Near z_ξ = 0 the denominator of (33)
/// is ε_ξ and (33) applies B_ξ⁻¹ ε_ξ / ε_ξ = B_ξ⁻¹, of norm 1 / σ_min(B_ξ), to K_ξ z_ξ + q_ξ: that
/// is where β̇ reaches 10⁴–10⁵ rad/s.
/// With --series, also the fewest steps the validated integrator could take on each run: a point
/// Taylor integration (no enclosures) whose every step is the one its point series asks for
/// (validated::series_step at loop_options()' order and tol), as if the tests over the a-priori
/// box never shortened a step; and that integration's CPU time (one Interval replay of the tape
/// a step, the least a validated step does).
/// Usage: bench_bursts CAMPAIGN.toml [N [--series]] (default N = 20, the runs `montecarlo
/// --validated 20` takes).
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "skateproof/campaign/draw.hpp"
#include "skateproof/campaign/spec.hpp"
#include "skateproof/sim/closed_loop.hpp"
#include "skateproof/validated/closed_loop.hpp"
#include "guard.hpp"

namespace {

using namespace skateproof;

// The steps of validated::series_step alone from the scenario's initial state to t_end, the
// state advanced by the point Taylor polynomial (its midpoints: no enclosure); breakpoints and
// regimes as validate_closed_loop takes them. −1 if a step size is not positive.
long series_steps(const sim::Scenario& sc, double t_end) {
  const validated::Options vo = validated::loop_options();
  const int K = vo.order;
  std::vector<double> breaks = validated::loop_breakpoints(sc);
  breaks.push_back(t_end);
  std::sort(breaks.begin(), breaks.end());
  std::array<double, validated::kLoopDim> x{};
  for (int i = 0; i < validated::kLoopDim; ++i) x[std::size_t(i)] = sc.initial(i);
  double t = sc.t_start;
  long steps = 0;
  for (double b : breaks) {
    if (b <= t) continue;
    if (b > t_end) break;
    const double tm = 0.5 * (t + b);
    const Tape tape = validated::loop_tape(sc, sim::regime_between(sc, tm, tm, Saturation::kOff));
    TaylorReplay<Interval> rep(tape);
    while (t < b) {
      std::array<Interval, validated::kLoopDim> xc;
      for (int i = 0; i < validated::kLoopDim; ++i)
        xc[std::size_t(i)] = Interval(x[std::size_t(i)]);
      rep.run(Interval(t), xc, K, 0);
      const auto& cp = rep.coefficients();
      const double h = validated::series_step(cp, K, vo.tol, std::min(vo.h_max, b - t));
      if (!(h > 0)) return -1;
      for (int i = 0; i < validated::kLoopDim; ++i) {
        double p = 0;
        for (int k = K - 1; k >= 0; --k)
          p = p * h + validated::mid(cp[std::size_t(i)][std::size_t(k)]);
        x[std::size_t(i)] = p;
      }
      t = t + h >= b ? b : t + h;
      ++steps;
    }
  }
  return steps;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace skateproof;
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s CAMPAIGN.toml [N [--series]]\n", argv[0]);
    return 2;
  }
  return bench::guarded(argv[0], [&] {
    const campaign::Campaign c = campaign::load_campaign(argv[1]);
    const long n = std::min(argc > 2 ? std::stol(argv[2]) : 20L, c.runs);
    const bool series = argc > 3 && std::string(argv[3]) == "--series";
    if (argc > 3 && !series) throw std::invalid_argument(std::string("unknown option ") + argv[3]);
    long total_steps = 0, total_series = 0;
    double total_cpu = 0, total_fast = 0, total_series_cpu = 0;
    for (long k = 0; k < n; ++k) {
      sim::Scenario sc = campaign::make_scenario(c, campaign::draw_run(c, k));
      sc.sample = 1e-3;
      double beta_max = 0, t_beta = 0, u1_max = 0, u2_max = 0, fast = 0;
      double sigma_min = std::numeric_limits<double>::infinity(), z_min = sigma_min;
      sim::SimOptions o;
      o.max_steps = c.max_steps;
      o.observe = [&](const sim::Regime& reg, const sim::SimVector& y, double t, int) {
        const ControlEval ce = sim::control_at(sc, reg, y, t);
        const Eigen::Vector3d v = ce.s2.v_xi;
        const Eigen::Vector3d sv = Eigen::JacobiSVD<Eigen::Matrix3d>(ce.s2.B_xi).singularValues();
        sigma_min = std::min(sigma_min, sv.minCoeff());
        z_min = std::min(z_min, ce.s2.z_xi.norm());
        if (std::fabs(v(2)) > beta_max) beta_max = std::fabs(v(2)), t_beta = t;
        if (std::fabs(v(2)) > 500) fast += 1e-3;
        u1_max = std::max(u1_max, std::fabs(v(0)));
        u2_max = std::max(u2_max, std::fabs(v(1)));
      };
      const std::clock_t c0 = std::clock();
      const sim::SimResult r = sim::simulate(sc, o);
      const double cpu = double(std::clock() - c0) / CLOCKS_PER_SEC;
      total_steps += r.stats.steps;
      total_cpu += cpu;
      total_fast += fast;
      std::printf(
          "run %2ld: %7ld float steps (%.2f s CPU, with the samples); max |beta_dot| %.3g rad/s at "
          "t = %.3f s; %.2f s with |beta_dot| > 500; max |u1| %.3g, |u2| %.3g; min sigma(B_xi) "
          "%.4g; min |z_xi| %.3g\n",
          k, r.stats.steps, cpu, beta_max, t_beta, fast, u1_max, u2_max, sigma_min, z_min);
      if (r.stats.stopped)
        std::printf("        the float run stopped at t = %g s (step budget): figures to there\n",
                    r.t_final);
      if (series) {
        const std::clock_t s0 = std::clock();
        const long ns = series_steps(sc, c.t_end);
        const double scpu = double(std::clock() - s0) / CLOCKS_PER_SEC;
        if (ns < 0) {
          std::printf("        the point series gave no step size (a coefficient not finite)\n");
          continue;
        }
        total_series += ns;
        total_series_cpu += scpu;
        std::printf("        %ld point-series steps to %g s (%.1f s CPU, %.2f ms a step)\n", ns,
                    c.t_end, scpu, 1e3 * scpu / double(ns));
      }
    }
    std::printf("%ld runs: %ld float steps in all, %.1f s CPU; %.1f s with |beta_dot| > 500\n", n,
                total_steps, total_cpu, total_fast);
    if (series)
      std::printf("point-series steps in all: %ld, %.1f s CPU\n", total_series, total_series_cpu);
    return 0;
  });
}
