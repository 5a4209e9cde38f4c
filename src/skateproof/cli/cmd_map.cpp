// `skateproof map SLICE.toml [--out PREFIX] [--threads N] [--no-plots]`: a certified paving of a
// 2-D slice of parameter space into transverse / not transverse / undecided cells
// (src/skateproof/certify/paving.hpp, format data/maps/README.md), written as PREFIX.csv,
// PREFIX.png and PREFIX.svg (gnuplot) with the boundary of condition (38) overlaid
// (cli/map_output.hpp: each output to a temporary file, renamed only when all of them exist, so a
// failure leaves nothing half-done). Progress goes to stderr (cli/progress.hpp); Ctrl-C stops the
// refinement after the cells in hand: the cells not classified stay undecided, the map is written,
// and the exit is 3. Exit 0 when written, 2 bad input or gnuplot missing, 3 interrupted.
#include <tbb/global_control.h>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "skateproof/cli/command.hpp"
#include "skateproof/cli/file_kind.hpp"
#include "skateproof/cli/distributed.hpp"
#include "skateproof/cli/map_output.hpp"
#include "skateproof/cli/progress.hpp"
#include "skateproof/cli/slice_file.hpp"
#include "skateproof/certify/paving.hpp"
#include "skateproof/certify/region.hpp"
#include "skateproof/certify/table.hpp"
#include "skateproof/io/decimal.hpp"
#include "skateproof/io/files.hpp"
#include "skateproof/io/process.hpp"

using namespace skateproof;

void register_map(CLI::App& app) {
  struct Opts {
    std::string slice, out;
    int threads = 0;
    bool no_plot = false;
    dist::Timing timing;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* sub = app.add_subcommand(
      "map", "Certified transversality map of a 2-D parameter slice (CSV + PNG + SVG)");
  sub->add_option("SLICE", o->slice, "slice file (TOML, docs/formats.md)")->required();
  sub->add_option("--out", o->out,
                  "output prefix: PREFIX.csv, .png, .svg (default out/maps/<stem of SLICE>)");
  sub->add_option("--threads", o->threads, "worker threads (0: all cores)")
      ->check(skateproof::cli::thread_count());
  sub->add_flag("--no-plots", o->no_plot, "write the CSV only (no gnuplot needed)");
  cli::add_timing_options(sub, o->timing);
  cli::on_run(sub, [o]() -> int {
    const dist::Session mpi;  // several ranks under mpirun/srun (docs/mpi.md)
    // Ctrl-C, or SIGTERM from mpirun or Slurm, on any rank: stop after the cells in hand.
    std::optional<cli::InterruptGuard> ctrl_c;
    if (mpi.distributed() && mpi.rank() != 0) {  // a worker: rank 0 checked the inputs
      if (!cli::worker_start(mpi)) return 0;     // rank 0 failed and says why, with its exit code
      std::optional<certify::Slice> s;
      try {
        cli::expect_kind(o->slice, cli::FileKind::kSlice);
        s = cli::load_slice(o->slice);
      } catch (const InputError& e) {
        cli::worker_input_error(mpi, e);
      }
      ctrl_c.emplace();
      certify::MapHooks hooks;
      hooks.cancel = &cli::InterruptGuard::flag();
      cli::run_map(mpi, *s, o->threads, hooks, o->timing);
      return 0;
    }
    return mpi.leave([&]() -> int {
      std::optional<dist::StartGate> gate;  // tells the workers to leave if this fails
      if (mpi.distributed()) gate.emplace(mpi);
      // gnuplot first: when it is missing, nothing is computed and nothing is written.
      std::string terminal;
      if (!o->no_plot) {
        if (!io::gnuplot_available())
          throw InputError(
              "gnuplot: not found (install gnuplot-nox, or pass --no-plots); nothing written");
        terminal = io::gnuplot_png_terminal();
      }
      cli::expect_kind(o->slice, cli::FileKind::kSlice);
      const certify::Slice s = cli::load_slice(o->slice);
      const std::string prefix =
          o->out.empty() ? "out/maps/" + std::filesystem::path(o->slice).stem().string() : o->out;
      io::prepare_output_prefix(prefix);  // before any work
      if (gate) gate->open("");
      std::optional<tbb::global_control> gc;
      if (o->threads > 0 && !mpi.distributed())
        gc.emplace(tbb::global_control::max_allowed_parallelism, std::size_t(o->threads));

      const auto t0 = std::chrono::steady_clock::now();
      ctrl_c.emplace();
      cli::Progress bar(0, "cells");
      certify::MapHooks hooks;
      hooks.progress = [&](int depth, std::size_t done, std::size_t total) {
        bar.retarget(long(total), "cells of depth " + std::to_string(depth));
        bar.update(long(done));
        cli::test_interrupt_point(long(done));
      };
      hooks.cancel = &cli::InterruptGuard::flag();
      const auto dist_map = cli::run_map(mpi, s, o->threads, hooks, o->timing);
      ctrl_c.reset();
      bar.finish();
      const certify::MapResult& m = *dist_map;
      const double secs =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::size_t n[3] = {0, 0, 0};
      for (const auto& c : m.leaves) ++n[int(c.status)];

      std::ostringstream cmd;
      cmd << "skateproof map " << o->slice << " --out " << prefix;
      if (o->no_plot) cmd << " --no-plots";
      const std::string counts =
          std::to_string(m.leaves.size()) + " cells: " + std::to_string(n[0]) + " transverse, " +
          std::to_string(n[1]) + " not_transverse, " + std::to_string(n[2]) + " undecided (depth " +
          std::to_string(s.initial_depth) + ".." + std::to_string(s.max_depth) + ", max_boxes " +
          std::to_string(s.max_boxes) + " per cell)";
      std::size_t both = 0, theorem_only = 0, bnb_only = 0;
      for (const auto& c : m.leaves) {
        both += c.by_theorem && c.bnb_decided;
        theorem_only += c.by_theorem && !c.bnb_decided;
        bnb_only += !c.by_theorem && c.bnb_decided;
      }
      const std::string route = "route of the decided statuses: " + std::to_string(both) + " by " +
                                certify::kRegionTheorem +
                                " over the cell and by the branch and bound, " +
                                std::to_string(theorem_only) +
                                " by the theorem alone (margin and witness fields empty), " +
                                std::to_string(bnb_only) + " by the branch and bound alone";
      std::vector<std::string> header{
          "Certified transversality map of " + s.x.name + " x " + s.y.name + " (slice " + o->slice +
              ")",
          "generated by: " + cmd.str(),
          counts,
          "status is proven for every parameter of the cell: transverse = N(alpha) of det H_g_bar "
          "has one sign on T^2 (so det != 0 for every eta_bar, mu, sign); not_transverse = "
          "N(a_pos) > 0 > N(a_neg) for every parameter",
          "margin_N: proven min |N| on the cell; det_lower: proven min |det H_g_bar| over T^2 x "
          "eta_bar x mu x signs x cell",
          route};
      if (m.interrupted)
        header.push_back("INTERRUPTED: the refinement stopped early; " +
                         std::to_string(m.cells_skipped) +
                         " cells were not classified (undecided, 0 boxes); run the command again");
      std::optional<cli::MapPlot> plot;
      if (!o->no_plot) {
        // The title names what is held fixed: the ε's no axis sets, μ, the sign switch, η̄.
        std::string fixed;
        for (int k = 1; k <= 4; ++k)
          if (s.x.num != k && s.y.num != k)
            fixed += "eps" + std::to_string(k) + " = " + io::nearest(s.eps[k - 1], 6) + ", ";
        std::string mus;
        for (int mu : s.mu) mus += (mus.empty() ? "" : ", ") + std::to_string(mu);
        // One line (the counts are on stdout and in the CSV header; the colours show them).
        const std::string title = "Transversality at " + fixed + "mu in {" + mus + "}" +
                                  (s.sign_switch ? " with sign switch" : "") + ", eta_bar in [" +
                                  io::nearest(s.domain.eta_lo, 6) + ", " +
                                  io::nearest(s.domain.eta_hi, 6) + "]";
        plot = cli::MapPlot{terminal, title};
      }
      cli::write_map(prefix, s, m, header, plot);
      std::cout << prefix << (o->no_plot ? ".csv: " : ".{csv,png,svg}: ") << counts << " in "
                << io::nearest(secs, 3) << " s: " << m.cells_classified << " cells classified ("
                << io::nearest(secs > 0 ? double(m.cells_classified) / secs : 0.0, 4)
                << " cells/s), " << m.boxes << " boxes\n";
      if (m.interrupted) {
        std::cerr << "skateproof map: interrupted; " << m.cells_skipped
                  << " cells were not classified and are marked undecided\n";
        return 3;
      }
      return 0;
    }());
  });
}
