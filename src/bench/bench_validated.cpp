/// Benchmark: the validated closed loop (validated/closed_loop.hpp) on the Sec. V scenario with
/// model (10) (data/scenarios/paper-section5-nominal.toml, plant.model = "nominal"): CPU time,
/// steps, the horizon reached (and why it stops, if it does) and the pose width (the widest of
/// x, y, θ enclosures) at t = 0.1, 0.5, 1, 5, 16, 26 when reached and at the end.
/// Usage: bench_validated [--campaign CAMPAIGN.toml RUN] [--from T0] [T_END [ORDER
/// [taylor|first [JACOBIAN_ORDER [TOL]]]]] (defaults 1, 8, first; JACOBIAN_ORDER −1: ORDER − 1;
/// TOL 1e-14). With --campaign, the scenario is run RUN of the campaign (its draw, as montecarlo
/// makes it). With --from, the validated run starts at T0 from the float run's state there
/// (tolerances 10⁻⁶ × the scenario's), as a point: an experiment that separates the width a run
/// carries into a window from what the window itself does to a set (docs/validated.md). It
/// proves nothing about the scenario's own initial state.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>

#include "skateproof/campaign/draw.hpp"
#include "skateproof/campaign/spec.hpp"
#include "skateproof/io/files.hpp"
#include "skateproof/validated/band.hpp"
#include "guard.hpp"

int main(int argc, char** argv) {
  using namespace skateproof;
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // the marks as they come, even if interrupted
  return bench::guarded(argv[0], [&] {
    std::string campaign_path;
    long campaign_run = 0;
    if (argc > 3 && std::string(argv[1]) == "--campaign") {
      campaign_path = argv[2];
      campaign_run = std::stol(argv[3]);
      argc -= 3;
      argv += 3;
    }
    double t_from = -1;
    if (argc > 2 && std::string(argv[1]) == "--from") {
      t_from = std::stod(argv[2]);
      argc -= 2;
      argv += 2;
    }
    const double t_end = argc > 1 ? std::stod(argv[1]) : 1.0;
    validated::Options o;
    o.order = argc > 2 ? std::stoi(argv[2]) : 8;
    o.keep_steps = false;
    o.jacobian = argc > 3 && std::string(argv[3]) == "taylor" ? validated::Jacobian::kTaylor
                                                              : validated::Jacobian::kFirstOrder;
    o.jacobian_order = argc > 4 ? std::stoi(argv[4]) : -1;
    if (argc > 5) o.tol = std::stod(argv[5]);
    const std::string path =
        std::string(SKATEPROOF_SOURCE_DIR) + "/data/scenarios/paper-section5-nominal.toml";
    std::string text = io::read_file(path);
    const std::string from = "model = \"physical\"";
    text.replace(text.find(from), from.size(), "model = \"nominal\"");
    sim::Scenario sc = sim::parse_scenario(text, path);
    if (!campaign_path.empty()) {
      const campaign::Campaign c = campaign::load_campaign(campaign_path);
      sc = campaign::make_scenario(c, campaign::draw_run(c, campaign_run));
    }
    if (t_from > sc.t_start) {  // the float state at t_from, tightly integrated, as a point
      sim::SimOptions fo;
      fo.record = false;
      fo.tol_scale = 1e-6;
      fo.t_end = t_from;
      const sim::SimResult fr = sim::simulate(sc, fo);
      sc.t_start = t_from;
      sc.initial = fr.final_s;
      std::printf("from the float state at t = %g (a point)\n", t_from);
    }
    const double marks[] = {0.1, 0.5, 1.0, 5.0, 16.0, 26.0};
    std::size_t next = 0;
    const std::clock_t c0 = std::clock();
    const validated::LoopRun run = validated::validate_closed_loop(
        sc, t_end, o, [&](const validated::StepEnclosure<validated::kLoopDim>& e) {
          while (next < std::size(marks) && marks[next] <= e.t1) {
            if (marks[next] >= e.t0)
              std::printf("  t = %g: pose width %.3g (CPU %.1f s)\n", marks[next],
                          validated::pose_width(e.at(marks[next])),
                          double(std::clock() - c0) / CLOCKS_PER_SEC);
            ++next;
          }
        });
    const double cpu = double(std::clock() - c0) / CLOCKS_PER_SEC;
    for (int i = 0; i < validated::kLoopDim; ++i)  // the state widths at the end, by index
      std::printf("  state %d: width %.3g\n", i, width(run.final.hull[std::size_t(i)]));
    std::printf(
        "validated %s, order %d, %s Jacobian (order %d): %ld steps, horizon %g of "
        "%g s%s%s; "
        "pose width at the end %.3g, widest state %.3g; %.1f s CPU (tape %zu nodes)\n",
        campaign_path.empty()
            ? "Sec. V (model (10))"
            : ("run " + std::to_string(campaign_run) + " of " + campaign_path).c_str(),
        o.order, o.jacobian == validated::Jacobian::kTaylor ? "Taylor" : "first-order",
        o.jacobian == validated::Jacobian::kTaylor ? o.jacobian_order : 0, run.n_steps,
        run.t_reached, t_end, run.complete ? "" : ", stopped: ", run.stop_reason.c_str(),
        validated::pose_width(run.final.hull), run.final.max_width(), cpu, run.tape_nodes);
    return 0;
  });
}
