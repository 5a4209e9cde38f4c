// `skateproof table GRID.toml [--out DIR]`: certify every set of a parameter grid
// (format data/grids/README.md) in parallel and write DIR/<stem>.csv and DIR/<stem>.md.
// Sets are certified in parallel (oneTBB) into a pre-sized vector indexed by set, with a box
// budget only (no seconds budget by default), so the table does not depend on the thread count.
// Progress goes to stderr (cli/progress.hpp). Ctrl-C stops after the sets in hand: the table is
// written with the remaining rows marked "interrupted", and the exit is 3.
// Exit 0 when written (whatever the verdicts: the table reports them), 2 bad input, 3 interrupted.
#include <tbb/global_control.h>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "skateproof/certify/certify.hpp"
#include "skateproof/cli/command.hpp"
#include "skateproof/cli/file_kind.hpp"
#include "skateproof/cli/distributed.hpp"
#include "skateproof/cli/progress.hpp"
#include "skateproof/model/grid.hpp"
#include "skateproof/certify/table.hpp"
#include "skateproof/io/decimal.hpp"
#include "skateproof/io/files.hpp"

using namespace skateproof;

void register_table(CLI::App& app) {
  struct Opts {
    std::string grid, out = "out/tables";
    int threads = 0;
    bool max_det = false;  // --constants
    double tolerance = 0.01;
    std::uint64_t max_boxes = 200'000;
    dist::Timing timing;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* sub = app.add_subcommand(
      "table", "Table of certified bounds of |det H_g_bar| over a parameter grid (CSV + Markdown)");
  sub->add_option("GRID", o->grid, "grid file (TOML, docs/formats.md)")->required();
  sub->add_option("--out", o->out, "output directory (default out/tables)");
  sub->add_option("--threads", o->threads, "worker threads (0: all cores)")
      ->check(skateproof::cli::thread_count());
  sub->add_option("--tolerance", o->tolerance, "wanted relative gap (U - L)/U per case")
      ->check(skateproof::cli::real_in(1e-9, 1.0));
  sub->add_option("--max-boxes", o->max_boxes, "box budget per case (default 200000)")
      ->check(skateproof::cli::box_budget());
  sub->add_flag("--constants", o->max_det,
                "also prove max |det H_g_bar| (about 2 s per set instead of ~0.1 s)");
  cli::add_timing_options(sub, o->timing);
  cli::on_run(sub, [o]() -> int {
    const dist::Session mpi;  // several ranks under mpirun/srun (docs/mpi.md)
    const auto options = [&] {
      certify::CertifyOptions co;
      co.max_det = o->max_det;
      co.tolerance = o->tolerance;
      co.max_boxes = o->max_boxes;
      co.max_seconds = 1e9;  // box budget only: the result is independent of timing
      co.threads = 0;        // nested inside our parallel_for; parallelism set below
      return co;
    };
    // Ctrl-C, or SIGTERM from mpirun or Slurm, on any rank: stop after the work in hand.
    std::optional<cli::InterruptGuard> ctrl_c;
    if (mpi.distributed() && mpi.rank() != 0) {  // a worker: rank 0 checked the inputs
      if (!cli::worker_start(mpi)) return 0;     // rank 0 failed and says why, with its exit code
      std::vector<model::Params> sets;
      try {
        cli::expect_kind(o->grid, cli::FileKind::kGrid);
        sets = model::load_grid(o->grid);
      } catch (const InputError& e) {
        cli::worker_input_error(mpi, e);
      }
      ctrl_c.emplace();
      certify::TableHooks hooks;
      hooks.cancel = &cli::InterruptGuard::flag();
      cli::run_table(mpi, sets, options(), o->threads, hooks, o->timing);
      return 0;
    }
    return mpi.leave([&]() -> int {
      std::optional<dist::StartGate> gate;  // tells the workers to leave if this fails
      if (mpi.distributed()) gate.emplace(mpi);
      cli::expect_kind(o->grid, cli::FileKind::kGrid);
      const std::vector<model::Params> sets = model::load_grid(o->grid);
      io::prepare_output_dir(o->out);  // before any work
      if (gate) gate->open("");
      const certify::CertifyOptions co = options();
      std::optional<tbb::global_control> gc;
      if (o->threads > 0 && !mpi.distributed())
        gc.emplace(tbb::global_control::max_allowed_parallelism, std::size_t(o->threads));

      const auto t0 = std::chrono::steady_clock::now();
      ctrl_c.emplace();
      cli::Progress bar(long(sets.size()), "sets");
      certify::TableHooks hooks;
      hooks.progress = [&](std::size_t done, std::size_t) {
        bar.update(long(done));
        cli::test_interrupt_point(long(done));
      };
      hooks.cancel = &cli::InterruptGuard::flag();
      const auto dist_rows = cli::run_table(mpi, sets, co, o->threads, hooks, o->timing);
      ctrl_c.reset();
      bar.finish();
      const std::vector<certify::TableRow>& rows = *dist_rows;
      std::size_t skipped = 0;
      for (const auto& r : rows) skipped += r.verdict == "interrupted";
      const double secs =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

      const std::string stem = std::filesystem::path(o->grid).stem().string();
      std::ostringstream cmd;
      cmd << "skateproof table " << o->grid << " --out " << o->out;
      if (o->max_det) cmd << " --constants";
      if (o->tolerance != 0.01) cmd << " --tolerance " << o->tolerance;
      if (o->max_boxes != 200'000) cmd << " --max-boxes " << o->max_boxes;
      std::vector<std::string> header{"Certified bounds of |det H_g_bar| (19) over the grid " +
                                          o->grid + " (" + std::to_string(sets.size()) + " sets)",
                                      "generated by: " + cmd.str()};
      if (skipped > 0)
        header.push_back("INTERRUPTED: " + std::to_string(skipped) + " of " +
                         std::to_string(sets.size()) +
                         " sets were not certified (verdict interrupted); run the command again");
      std::ostringstream csv, md;
      certify::write_csv(csv, rows, header);
      certify::write_markdown(md, rows, header);
      const auto base = std::filesystem::path(o->out) / stem;
      io::write_file_atomic(base.string() + ".csv", csv.str());
      io::write_file_atomic(base.string() + ".md", md.str());
      std::size_t cert = 0, viol = 0;
      for (const auto& r : rows) {
        cert += r.verdict == "certified";
        viol += r.verdict == "violated";
      }
      const std::size_t done = sets.size() - skipped;
      std::cout << base.string() << ".{csv,md}: " << sets.size() << " sets (" << cert
                << " certified, " << viol << " violated, " << done - cert - viol << " undecided";
      if (skipped > 0) std::cout << ", " << skipped << " interrupted";
      std::cout << ") in " << io::nearest(secs, 4)
                << " s: " << io::nearest(secs > 0 ? double(done) / secs : 0.0, 4) << " sets/s\n";
      if (skipped > 0) {
        std::cerr << "skateproof table: interrupted after " << done << " of " << sets.size()
                  << " sets; the table marks the rest \"interrupted\"\n";
        return 3;
      }
      return 0;
    }());
  });
}
