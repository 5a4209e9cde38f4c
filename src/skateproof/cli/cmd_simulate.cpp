/// `skateproof simulate SCENARIO.toml [--out DIR] [--t-end T] [--no-plots] [--convergence]
/// [--validated]`:
/// runs the closed loop of Sec. V, writes DIR/timeseries.csv (docs/simulate-csv.md),
/// DIR/summary.txt, DIR/summary.json (docs/formats-outputs.md#simulate) and the figures (Fig. 2,
/// Figs. 3/4 (a)–(e)) as PNG and SVG with their gnuplot script, and prints the summary; with
/// --validated, DIR/enclosure.csv and the band figures instead (docs/validated.md).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "skateproof/cli/command.hpp"
#include "skateproof/cli/file_kind.hpp"
#include "skateproof/io/error.hpp"
#include "skateproof/io/decimal.hpp"
#include "skateproof/io/files.hpp"
#include "skateproof/sim/closed_loop.hpp"
#include "skateproof/sim/output.hpp"
#include "skateproof/sim/scenario.hpp"
#include "skateproof/validated/band.hpp"

namespace {

// The integrated state's components, as named in the CSV (docs/simulate-csv.md).
constexpr const char* kComponent[skateproof::kStateDim][2] = {
    {"x", "m"},          {"y", "m"},         {"theta", "rad"},
    {"eta", "1/m"},      {"v_x", "m/s"},     {"psibar_dot", "m^2/s"},
    {"psibar", "m^2"},   {"x_r", "m"},       {"y_r", "m"},
    {"theta_r", "rad"},  {"alpha1", "rad"},  {"alpha2", "rad"},
    {"beta", "rad"},     {"eta_bar", "1/m"}, {"eta_bar_dot", "1/(m s)"},
    {"theta_bar", "rad"}};

// A component has converged when the run and the 100x tighter rerun differ by less than
// kPixel times its range over the run (floor: the scenario's abs_tol): one pixel of the
// 650-pixel-high figures. Returns false when some component has not.
bool check_convergence(std::ostream& os, const skateproof::sim::Scenario& sc,
                       const skateproof::sim::SimResult& r,
                       const skateproof::sim::SimOptions& base) {
  using namespace skateproof;
  constexpr double kPixel = 1e-3;
  sim::SimOptions o = base;
  o.tol_scale = 0.01;
  const sim::SimResult t = simulate(sc, o);
  if (t.samples.size() != r.samples.size())
    throw std::logic_error("--convergence: the reruns have different sample counts");
  double worst = -1, worst_d = 0, worst_t = 0, worst_thr = 0;
  int wi = 0;
  for (int i = 0; i < kStateDim; ++i) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo, d = 0, td = 0;
    for (std::size_t k = 0; k < r.samples.size(); ++k) {
      lo = std::min(lo, r.samples[k].s(i));
      hi = std::max(hi, r.samples[k].s(i));
      const double e = std::fabs(r.samples[k].s(i) - t.samples[k].s(i));
      if (!(e <= d)) {  // NaN counts as the worst
        d = e;
        td = r.samples[k].t;
      }
    }
    const double thr = std::max(kPixel * (hi - lo), sc.abs_tol);
    const double ratio = std::isfinite(d) ? d / thr : std::numeric_limits<double>::infinity();
    if (ratio > worst) {
      worst = ratio;
      worst_d = d;
      worst_t = td;
      worst_thr = thr;
      wi = i;
    }
  }
  const bool ok = worst <= 1;
  os << std::setprecision(3) << "convergence (rerun at 100x tighter tolerances, " << t.stats.seconds
     << " s): worst component " << kComponent[wi][0] << ", difference " << worst_d << " "
     << kComponent[wi][1] << " at t = " << worst_t << " s against its threshold " << worst_thr
     << " " << kComponent[wi][1]
     << " (0.1 % of its range over the run): " << (ok ? "converged" : "NOT converged") << "\n";
  return ok;
}

}  // namespace

namespace {

// `simulate --validated` (docs/validated.md): the scenario's closed loop through the validated
// integrator; prints the horizon reached (and why it stops), the pose width (widest of the x, y,
// θ enclosures) at t = 5, 16, 26 when reached and at the end, and writes OUT/enclosure.csv
// (docs/simulate-csv.md#validated) and the band figures. Exit 0 when the whole horizon is
// enclosed, 3 when the run stops early; a scenario the integrator does not cover is bad input.
int simulate_validated(const skateproof::sim::Scenario& sc, const std::string& out, bool no_plots) {
  using namespace skateproof;
  if (const std::string why = validated::unsupported(sc); !why.empty())
    throw InputError(sc.source + ": plant: --validated: " + why);
  io::prepare_output_dir(out);  // before any work
  const validated::Options o = validated::loop_options();
  std::size_t next = 0;
  const double marks[] = {5.0, 16.0, 26.0};
  validated::BandSampler band(sc.t_start, sc.sample);
  const validated::LoopRun run = validated::validate_closed_loop(
      sc, sc.t_end, o, [&](const validated::StepEnclosure<validated::kLoopDim>& e) {
        for (; next < std::size(marks) && marks[next] <= e.t1; ++next)
          if (marks[next] >= e.t0)
            std::cout << "validated: pose width at t = " << marks[next]
                      << " s: " << io::upper(validated::pose_width(e.at(marks[next])), 3) << " m\n";
        band.add(e);
      });
  band.finish(run.t_reached);
  std::cout << "validated: " << run.n_steps << " steps, horizon " << run.t_reached << " of "
            << sc.t_end << " s" << (run.complete ? "" : " (stopped: " + run.stop_reason + ")")
            << ", pose width at the end " << io::upper(validated::pose_width(run.final.hull), 3)
            << " m, " << run.seconds << " s\n";
  io::write_file_atomic(out + "/enclosure.csv", validated::band_csv(band.rows()));
  const bool plotted = !no_plots && validated::write_band_plots(out, sc, run);
  if (!no_plots && !plotted)
    std::cerr << "skateproof simulate: gnuplot failed; the script is " << out << "/plots.gp\n";
  cli::say_wrote(out, std::string("enclosure.csv") + (no_plots  ? ""
                                                      : plotted ? ", plots.gp and the band "
                                                                  "figures as PNG and SVG"
                                                                : ", plots.gp"));
  return run.complete ? 0 : 3;
}

// The --validated flag (a function-local static, so that the hunk leaves the lambda's capture
// list, and the lines other changes touch, as they are).
bool& validated_flag() {
  static bool v = false;
  return v;
}

}  // namespace

void register_simulate(CLI::App& app) {
  CLI::App* sub =
      app.add_subcommand("simulate", "Run the closed loop of Sec. V and write CSV and plots");
  auto scenario = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto convergence = std::make_shared<bool>(false);
  auto no_plots = std::make_shared<bool>(false);
  auto t_end = std::make_shared<double>(0.0);
  sub->add_option("scenario", *scenario, "scenario TOML file")->required();
  sub->add_option("--out", *out,
                  "output folder (default out/sim/<stem of SCENARIO>, with --validated "
                  "out/sim/<stem>-validated)");
  // Whether --t-end was given is its count, not a sentinel value: `--t-end nan` is a value,
  // refused below with the range (the range depends on the scenario's chart).
  CLI::Option* t_end_opt =
      sub->add_option("--t-end", *t_end,
                      "end time in s (default: the scenario's t_end; at most the chart's last t1)");
  sub->add_flag("--no-plots", *no_plots, "write the CSV and the summary only (no gnuplot)");
  sub->add_flag("--validated", validated_flag(),
                "validated (interval) integration of model (10) instead: writes enclosure.csv and "
                "the band figures (docs/validated.md)");
  sub->add_flag("--convergence", *convergence,
                "rerun at 100x tighter tolerances; name the worst state component and its "
                "threshold (0.1 % of its range); exit 3 if it is not converged");
  skateproof::cli::on_run(sub, [scenario, out, convergence, no_plots, t_end, t_end_opt]() -> int {
    using namespace skateproof;
    cli::expect_kind(*scenario, cli::FileKind::kScenario);
    sim::Scenario sc = sim::load_scenario(*scenario);  // validates everything before any output
    if (t_end_opt->count() > 0) {
      if (!(*t_end > sc.t_start && *t_end <= sc.reference.t_end()))
        throw InputError("--t-end: must be > " + io::shortest(sc.t_start) +
                         " and <= " + io::shortest(sc.reference.t_end()) + " s (the chart of " +
                         sc.reference_path + ")");
      sc.t_end = *t_end;
    }
    if (out->empty())
      *out = "out/sim/" + std::filesystem::path(*scenario).stem().string() +
             (validated_flag() ? "-validated" : "");
    if (validated_flag()) return simulate_validated(sc, *out, *no_plots);
    io::prepare_output_dir(*out);  // and the output folder before any work
    sim::SimOptions opt;
    opt.breakpoint_rows = true;  // both one-sided rows at each jump (docs/simulate-csv.md)
    const sim::SimResult r = simulate(sc, opt);
    // A non-finite trajectory is no result (exit 3), however it came about (absurd tolerances,
    // an overflow): the first sample where a shown quantity is not finite is named.
    std::string nonfinite;
    for (const sim::Sample& q : r.samples) {
      const double shown[] = {q.phi,        q.psi,       q.psi_dot,   q.u1,         q.u2,
                              q.tau_psi,    q.phi_dot,   q.beta_dot,  q.g_tilde[0], q.g_tilde[1],
                              q.g_tilde[2], q.z_g[0],    q.z_g[1],    q.z_g[2],     q.z_xi[0],
                              q.z_xi[1],    q.z_xi[2],   q.x_star[0], q.x_star[1],  q.x_star[2],
                              q.alpha_dot1, q.alpha_dot2};
      bool finite = std::isfinite(q.t);
      for (double v : shown) finite = finite && std::isfinite(v);
      if (!finite) {
        nonfinite = "the trajectory is not finite from t = " + io::nearest(q.t, 6) + " s";
        break;
      }
    }
    for (double v : r.final_y)
      if (nonfinite.empty() && !std::isfinite(v)) nonfinite = "the final state is not finite";
    std::filesystem::create_directories(*out);
    {
      std::ostringstream csv;
      sim::write_csv(csv, r);
      io::write_file_atomic(*out + "/timeseries.csv", csv.str());
    }
    std::ostringstream summary;
    sim::write_summary(summary, sc, r);
    const bool converged = !*convergence || check_convergence(summary, sc, r, opt);
    io::write_file_atomic(*out + "/summary.txt", summary.str());
    nlohmann::ordered_json js = sim::summary_json(sc, r);
    if (*convergence) js["converged"] = converged;
    io::write_file_atomic(*out + "/summary.json", js.dump(2) + "\n");
    std::cout << summary.str();
    const bool plotted = !*no_plots && sim::write_plots(*out, sc, r);
    if (!*no_plots && !plotted)
      std::cerr << "skateproof simulate: gnuplot failed; the script is " << *out << "/plots.gp\n";
    cli::say_wrote(*out, std::string("timeseries.csv, summary.txt, summary.json") +
                             (*no_plots ? ""
                              : plotted ? ", plots.gp and the figures as PNG and SVG"
                                        : ", plots.gp"));
    if (!nonfinite.empty()) {
      std::cerr << *scenario << ": (result): " << nonfinite
                << "; no result (tighten abs_tol/rel_tol, or see " << *out << "/timeseries.csv)\n";
      return 3;
    }
    if (r.stats.stopped) {
      std::cerr << *scenario << ": (result): the run stopped at t = " << io::nearest(r.t_final, 6)
                << " s before t_end (step budget): incomplete\n";
      return 3;
    }
    return converged ? 0 : 3;
  });
}
