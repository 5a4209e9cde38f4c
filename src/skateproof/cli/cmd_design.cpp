// `skateproof design SPEC.toml --out DIR`: the certified search for ε (docs/design.md). Every
// candidate is decided by Theorem transverse_iff_region before any branch and bound; those that
// pass get L, κ and the limsups rigorously; the front's points are certified again from scratch
// with their certificate records. Writes DIR/front.{csv,md,gp,png}, DIR/points.csv and, per
// front point, DIR/points/pNN.toml and DIR/points/pNN.cert with the `check` command that
// re-verifies it. Exit 0 when written (a front may be empty: it says so), 2 bad input, 3
// interrupted (Ctrl-C, SIGTERM: nothing is written). Under mpirun each round of the search is
// dispatched to the workers like the depths of `map` (docs/mpi.md).
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "skateproof/appendix/bounds.hpp"
#include "skateproof/certify/certificate.hpp"
#include "skateproof/certify/certify.hpp"
#include "skateproof/cli/command.hpp"
#include "skateproof/cli/distributed.hpp"
#include "skateproof/cli/progress.hpp"
#include "skateproof/design/outputs.hpp"
#include "skateproof/design/search.hpp"
#include "skateproof/io/decimal.hpp"
#include "skateproof/io/files.hpp"
#include "skateproof/io/process.hpp"

namespace {

using namespace skateproof;
namespace fs = std::filesystem;

// A compared set under the spec's class and gains.
design::Compared compare_one(const design::Spec& s, const std::string& file) {
  design::Compared c;
  c.name = fs::path(file).stem().string();
  const model::Params p = model::load_params(file);
  certify::CertifyOptions co;
  co.max_boxes = s.search.certify_max_boxes;
  co.max_seconds = 1e9;
  bounds::Options bo;
  bo.max_boxes = s.search.max_boxes;
  const bounds::CertifiedBounds cb = bounds::certify_then_compute(p, s.bounds, co, bo);
  c.margin = 0;
  for (std::size_t i = 0; i < cb.certified.cases.size(); ++i)
    c.margin = i == 0 ? cb.certified.cases[i].min_abs_lower
                      : std::min(c.margin, cb.certified.cases[i].min_abs_lower);
  if (!cb.bounds) {
    c.regime = std::string("hypothesis 1 ") + certify::to_string(cb.certified.verdict);
    return c;
  }
  c.regime = bounds::to_string(cb.bounds->regime);
  if (cb.bounds->regime == bounds::Regime::kProven) c.limsup_g = cb.bounds->limsup_g;
  return c;
}

std::string two_digits(std::size_t i) { return (i < 10 ? "0" : "") + std::to_string(i); }

}  // namespace

void register_design(CLI::App& app) {
  struct Opts {
    std::string spec, out = "design-out";
    int threads = 0;
    dist::Timing timing;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* sub = app.add_subcommand(
      "design", "Certified search for eps: the Pareto front of proven sets (docs/design.md)");
  sub->add_option("SPEC", o->spec, "design spec (TOML, docs/design.md)")->required();
  sub->add_option("--out", o->out, "output directory");
  sub->add_option("--threads", o->threads, "worker threads (0: all cores)")
      ->check(skateproof::cli::thread_count());
  cli::add_timing_options(sub, o->timing);
  cli::on_run(sub, [o]() -> int {
    const dist::Session mpi;  // several ranks under mpirun/srun (docs/mpi.md)
    // Ctrl-C, or SIGTERM from mpirun or Slurm, on any rank: stop after the work in hand.
    std::optional<cli::InterruptGuard> ctrl_c;
    if (mpi.distributed() && mpi.rank() != 0) {  // a worker: rank 0 checked the inputs
      if (!cli::worker_start(mpi)) return 0;     // rank 0 failed and says why, with its exit code
      std::optional<design::Spec> ws;
      try {
        ws = design::load_spec(o->spec);
      } catch (const InputError& e) {
        cli::worker_input_error(mpi, e);
      }
      ctrl_c.emplace();
      // A unit is the lattice point "k1 k2 k3 k4"; the result its evaluation.
      dist::serve(
          mpi, cli::worker_threads(o->threads),
          [&](const std::string& u, const std::atomic<bool>&) {
            std::istringstream is(u);
            design::Lattice k{};
            for (auto& x : k)
              if (!(is >> x)) throw std::logic_error("distribute: malformed design unit");
            return design::to_wire(design::evaluate(*ws, k));
          },
          &cli::InterruptGuard::flag());
      return 0;
    }
    return mpi.leave([&]() -> int {
      std::optional<dist::StartGate> start;  // tells the workers to leave if this fails
      if (mpi.distributed()) start.emplace(mpi);
      const design::Spec s = design::load_spec(o->spec);
      for (const auto& f : s.compare) (void)model::load_params(f);  // bad input before any work
      io::prepare_output_dir(o->out);
      if (start) start->open("");
      const fs::path out(o->out), pts_dir = out / "points";
      fs::create_directories(pts_dir);
      std::optional<tbb::global_control> gc;
      if (o->threads > 0 && !mpi.distributed())
        gc.emplace(tbb::global_control::max_allowed_parallelism, o->threads);
      const auto t0 = std::chrono::steady_clock::now();
      const auto secs = [&] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      };

      // One round of the search at a time: here, or its points dispatched to the workers (the
      // refinement and the result do not depend on the number of ranks, as for `map`).
      std::optional<dist::Dispatcher> d;
      if (mpi.distributed()) d.emplace(mpi, o->timing);
      ctrl_c.emplace();
      bool complete = true;
      const auto batch = [&](const std::vector<design::Lattice>& ks) {
        if (!d) return design::evaluate_parallel(s, ks, &cli::InterruptGuard::flag());
        std::vector<std::string> units;
        for (const auto& k : ks)
          units.push_back(std::to_string(k[0]) + ' ' + std::to_string(k[1]) + ' ' +
                          std::to_string(k[2]) + ' ' + std::to_string(k[3]));
        std::vector<design::Point> got(ks.size());
        std::vector<bool> back(ks.size(), false);
        if (!d->round(
                units,
                [&](std::size_t i, std::string&& r) {
                  got[i] = design::point_from_wire(r);
                  back[i] = true;
                },
                &cli::InterruptGuard::flag()))
          complete = false;
        for (std::size_t i = 0; i < ks.size(); ++i)
          if (!back[i]) {  // not back after a signal: not a proven point
            got[i].k = ks[i];
            got[i].status = design::Status::kInterrupted;
            got[i].reason = "interrupted";
          }
        return got;
      };
      const design::SearchResult res = design::search(s, batch, [&](int round, std::size_t n) {
        std::cerr << "design: round " << round << ": " << n << " points evaluated, "
                  << io::nearest(secs(), 3) << " s\n";
      });
      d.reset();  // the workers go home; the front is certified again here
      ctrl_c.reset();
      const double search_secs = secs();
      if (!complete || cli::InterruptGuard::interrupted()) {
        std::cerr << "skateproof design: interrupted; nothing written\n";
        return 3;
      }

      // The front, certified again from scratch, with the certificate records.
      std::vector<design::Recertified> re(res.front.size());
      tbb::parallel_for(std::size_t(0), res.front.size(), [&](std::size_t i) {
        re[i] = design::recertify(s, res.points[res.front[i]]);
      });
      std::vector<design::Compared> cmp(s.compare.size());
      tbb::parallel_for(std::size_t(0), s.compare.size(),
                        [&](std::size_t i) { cmp[i] = compare_one(s, s.compare[i]); });

      std::error_code ec;
      fs::path ref = fs::relative(fs::absolute(s.bounds_path), fs::absolute(pts_dir), ec);
      if (ec || ref.empty()) ref = fs::absolute(s.bounds_path);
      std::vector<design::FrontRow> rows;
      std::size_t rejected = 0;
      for (std::size_t i = 0; i < re.size(); ++i) {
        design::Point p = re[i].point;
        if (p.status != design::Status::kFeasible) {
          std::cerr << "design: front point " << i + 1 << " dropped: " << p.reason << "\n";
          ++rejected;
          continue;
        }
        p.reason = res.points[res.front[i]].reason;  // the binding constraints of the choice
        const std::string stem = "p" + two_digits(rows.size() + 1);
        const std::string toml_rel = "points/" + stem + ".toml",
                          cert_rel = "points/" + stem + ".cert";
        const std::string text = design::params_text(
            s, p, ref.string(),
            "Front point " + std::to_string(rows.size() + 1) + " of `skateproof design " + o->spec +
                "`.\nRe-verify: skateproof check " + (out / toml_rel).string() +
                " --certificates " + pts_dir.string());
        const std::string toml_path = (out / toml_rel).string();
        io::write_file_atomic(toml_path, text);
        const model::Params written = model::load_params(toml_path);
        const bounds::BoundsResult& r = *re[i].bounds.bounds;
        const bounds::AppendixRecords ks = bounds::certificate_records(r, s.bounds, 1e-3);
        bounds::write_certificate((out / cert_rel).string(), written, text, re[i].bounds.certified,
                                  1e-9, &ks);
        rows.push_back(design::FrontRow{
            p, toml_rel, cert_rel,
            "skateproof check " + toml_path + " --certificates " + pts_dir.string()});
      }
      const double total = secs();
      std::size_t feasible = 0, transverse_rejected = 0;
      for (const auto& p : res.points) {
        feasible += p.status == design::Status::kFeasible;
        transverse_rejected += p.status == design::Status::kNotTransverse;
      }
      const std::vector<std::string> header{
          "skateproof design " + o->spec + " --out " + o->out,
          std::to_string(res.points.size()) + " points evaluated in " +
              std::to_string(s.search.rounds + 1) + " rounds (" +
              std::to_string(transverse_rejected) +
              " outside the transversality region, decided by the theorem; " +
              std::to_string(feasible) + " feasible); front: " + std::to_string(rows.size()) +
              " points" + (rejected ? " (" + std::to_string(rejected) + " dropped)" : ""),
          "class and gains: " + s.bounds_path};
      io::write_file_atomic((out / "front.csv").string(), design::front_csv(rows, header));
      io::write_file_atomic((out / "front.md").string(), design::front_markdown(rows, cmp, header));
      io::write_file_atomic((out / "points.csv").string(), design::points_csv(res, header));
      bool plotted = false;
      if (io::gnuplot_available()) {
        io::write_file_atomic((out / "front.gp").string(),
                              design::front_gnuplot(cmp, io::gnuplot_png_terminal()));
        plotted = io::run_gnuplot(out.string(), "front.gp");
      }
      std::cout << out.string() << "/front.{csv,md}: " << rows.size() << " proven points of "
                << res.points.size() << " evaluated (" << feasible << " feasible) in "
                << io::nearest(total, 4) << " s (search " << io::nearest(search_secs, 4) << " s)"
                << (plotted ? "; plot front.png" : "; no plot (gnuplot not available)") << "\n";
      std::size_t best = 0;
      for (std::size_t i = 1; i < rows.size(); ++i)
        if (rows[i].point.limsup_g < rows[best].point.limsup_g) best = i;
      if (!rows.empty())
        std::cout << "best precision: point " << best + 1
                  << ", limsup |g~| <= " << io::upper(rows[best].point.limsup_g)
                  << ", L >= " << io::lower(rows[best].point.margin) << "; " << rows[best].check
                  << "\n";
      for (const auto& c : cmp)
        std::cout << "compared: " << c.name << ": L >= " << io::lower(c.margin) << ", limsup |g~| "
                  << (c.limsup_g ? "<= " + io::upper(*c.limsup_g) : "none (" + c.regime + ")")
                  << "\n";
      return 0;
    }());
  });
}
