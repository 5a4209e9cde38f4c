/// `skateproof simulate SCENARIO.toml [--out DIR] [--convergence]`: runs the closed
/// loop of Sec. V, writes DIR/timeseries.csv, DIR/summary.txt and the figures (Fig. 2, Figs.
/// 3/4 (a)–(e)) as PNG and SVG, and prints the summary.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "skateproof/cli/command.hpp"
#include "skateproof/sim/closed_loop.hpp"
#include "skateproof/sim/output.hpp"
#include "skateproof/sim/scenario.hpp"

void register_simulate(CLI::App& app) {
  CLI::App* sub =
      app.add_subcommand("simulate", "Run the closed loop of Sec. V and write CSV and plots");
  auto scenario = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>("sim-out");
  auto convergence = std::make_shared<bool>(false);
  sub->add_option("scenario", *scenario, "scenario TOML file")->required();
  sub->add_option("--out", *out, "output folder (default sim-out)");
  sub->add_flag("--convergence", *convergence,
                "rerun at 100x tighter tolerances and report the largest state difference");
  skateproof::cli::on_run(sub, [scenario, out, convergence]() -> int {
    using namespace skateproof;
    const Scenario sc = load_scenario(*scenario);  // validates everything before any output
    const SimResult r = simulate(sc);
    std::filesystem::create_directories(*out);
    {
      std::ofstream csv(*out + "/timeseries.csv");
      write_csv(csv, r);
    }
    std::ostringstream summary;
    write_summary(summary, sc, r);
    if (*convergence) {
      SimOptions o;
      o.tol_scale = 0.01;
      const SimResult t = simulate(sc, o);
      double dmax = 0, tmax = 0;
      const std::size_t n = std::min(r.samples.size(), t.samples.size());
      for (std::size_t i = 0; i < n; ++i) {
        const double d = (r.samples[i].s - t.samples[i].s).cwiseAbs().maxCoeff();
        if (d > dmax) {
          dmax = d;
          tmax = r.samples[i].t;
        }
      }
      const double dpos = std::hypot(r.final_s(idx::x1) - t.final_s(idx::x1),
                                     r.final_s(idx::x2) - t.final_s(idx::x2));
      summary << "convergence (100x tighter tolerances, " << t.stats.seconds
              << " s): largest sampled state difference " << dmax << " at t = " << tmax
              << ", final position difference " << dpos << " m, final heading difference "
              << std::fabs(r.final_s(idx::x3) - t.final_s(idx::x3)) << " rad\n";
    }
    {
      std::ofstream s(*out + "/summary.txt");
      s << summary.str();
    }
    std::cout << summary.str();
    if (!write_plots(*out, std::filesystem::path(sc.source).filename().string()))
      std::cerr << "skateproof simulate: gnuplot failed; the script is " << *out << "/plots.gp\n";
    return 0;
  });
}
