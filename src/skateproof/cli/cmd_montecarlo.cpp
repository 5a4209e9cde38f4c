/// `skateproof montecarlo CAMPAIGN.toml [--threads N] [--shard I/N] [--resume] [--out DIR]
/// [--validated N]`: N closed-loop runs of model (10) against the Appendix bounds, computed
/// rigorously by `bounds` for the campaign's parameters and reference class. Writes
/// DIR/runs.rec (append-only, checksummed per line: what --resume and `merge` read),
/// DIR/runs.csv, DIR/summary.json and histograms. A run above a claimed bound is refereed at
/// tighter tolerances (docs/campaigns.md). Exit codes: 0 no violation; 1 a claimed bound is
/// violated after refereeing (the seed is printed); 2 bad input; 3 runs missing (interrupted),
/// stopped by the step budget, a claimed bound unchecked, or a refereed run unresolved.
/// `--validated N` also integrates the first N runs with the validated integrator and judges
/// each claimed bound on the enclosures (campaign/validated.hpp): a proven violation is exit 1,
/// an unresolved quantity exit 3 (1 beats 3 beats 0, with the float verdict). Not under MPI and
/// not with --shard (exit 2).
///
/// Test hooks (hidden; CTest's must-fail campaigns, checks/CMakeLists.txt): `--test-hook
/// kappa-scale=S` computes the bounds with κ·S (a deliberately wrong bound), `--test-hook
/// negate-K_g` runs the loop with −K_g in step 1 (a broken controller) against the bounds of
/// the stated K_g. Both must make a campaign exit 1. `--test-hook validated-max-steps=K` gives
/// the validated runs a budget of K steps (a run stopped early: unresolved, exit 3).
#include <charconv>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "skateproof/cli/command.hpp"
#include "skateproof/cli/file_kind.hpp"
#include "skateproof/cli/distributed.hpp"
#include "skateproof/cli/progress.hpp"
#include "skateproof/io/files.hpp"
#include "skateproof/campaign/campaign.hpp"

namespace {

// The runs of [lo, hi) without a record, as ranges: "3-5,9".
std::string missing_runs(long lo, long hi, const std::vector<skateproof::campaign::RunRecord>& rs) {
  std::vector<bool> have(std::size_t(hi - lo), false);
  for (const auto& r : rs) have[std::size_t(r.index - lo)] = true;
  std::string out;
  for (long i = lo; i < hi;) {
    if (have[std::size_t(i - lo)]) {
      ++i;
      continue;
    }
    long j = i;
    while (j + 1 < hi && !have[std::size_t(j + 1 - lo)]) ++j;
    out += (out.empty() ? "" : ",") + std::to_string(i) + (j > i ? "-" + std::to_string(j) : "");
    i = j + 1;
  }
  return out;
}

}  // namespace

void register_montecarlo(CLI::App& app) {
  struct Opts {
    std::string campaign, out = "out/mc", shard = "1/1";
    int threads = 0;
    bool resume = false;
    std::vector<std::string> test_hooks;
    std::string validated;  // N, read below (a count: "nan", "2.5", "-1" are refused)
    skateproof::dist::Timing timing;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* sub = app.add_subcommand(
      "montecarlo", "Monte-Carlo campaign of closed-loop runs against the Appendix bounds");
  sub->add_option("CAMPAIGN", o->campaign, "campaign file (TOML, docs/formats.md)")->required();
  sub->add_option("--out", o->out, "output folder (default out/mc)");
  sub->add_option("--threads", o->threads, "worker threads (0: all cores)")
      ->check(skateproof::cli::thread_count());
  sub->add_option("--shard", o->shard, "run slice I of N (1 <= I <= N) of the runs; see `merge`");
  sub->add_flag("--resume", o->resume, "continue the runs recorded in OUT/runs.rec");
  CLI::Option* validated_opt = sub->add_option(
      "--validated", o->validated,
      "also integrate the first N runs validated and judge the claimed bounds on the "
      "enclosures: holds / attained within w / violated (exit 1) / unresolved (exit 3); "
      "docs/campaigns.md. Not under MPI or with --shard");
  sub->add_option("--test-hook", o->test_hooks, "")->group("");  // hidden: see above
  skateproof::cli::add_timing_options(sub, o->timing);
  skateproof::cli::on_run(sub, [o, validated_opt]() -> int {
    using namespace skateproof;
    const dist::Session mpi;  // several ranks under mpirun/srun (docs/mpi.md)
    using namespace skateproof::campaign;
    double kappa_scale = 1.0;
    RunHooks hooks;
    ValidatedOptions vopt;
    const auto parse_hooks = [&](bool say) {
      for (const std::string& h : o->test_hooks) {
        if (h.rfind("kappa-scale=", 0) == 0) {
          const std::string v = h.substr(12);
          const auto r = std::from_chars(v.data(), v.data() + v.size(), kappa_scale);
          if (r.ec != std::errc() || r.ptr != v.data() + v.size() || !std::isfinite(kappa_scale) ||
              kappa_scale == 0)
            throw InputError("--test-hook: " + h + ": S must be a finite non-zero number");
        } else if (h.rfind("validated-max-steps=", 0) == 0) {
          const std::string v = h.substr(20);
          const auto r = std::from_chars(v.data(), v.data() + v.size(), vopt.max_steps);
          if (r.ec != std::errc() || r.ptr != v.data() + v.size() || vopt.max_steps < 1)
            throw InputError("--test-hook: " + h + ": K must be a whole number >= 1");
        } else if (h == "negate-K_g") {
          hooks.mutate_control = [](ControlConfig& cc) { cc.K_g = -cc.K_g; };
        } else {
          throw InputError("--test-hook: " + h +
                           ": expected kappa-scale=S, negate-K_g or validated-max-steps=K");
        }
        if (say) std::cerr << "skateproof montecarlo: TEST HOOK " << h << "\n";
      }
    };
    // Ctrl-C, or SIGTERM from mpirun or Slurm, on any rank: stop, keep what is recorded.
    std::optional<cli::InterruptGuard> ctrl_c;
    ExecOptions eo;
    eo.threads = o->threads;
    if (mpi.distributed() && mpi.rank() != 0) {  // a worker: rank 0 checked the inputs
      const std::optional<std::string> start = cli::worker_start(mpi);
      if (!start) return 0;  // rank 0 failed and says why, with its exit code
      const Predicted p = predicted_from_wire(*start);  // rank 0's bounds: not computed again
      std::optional<Campaign> c;
      try {
        cli::expect_kind(o->campaign, cli::FileKind::kCampaign);
        c = load_campaign(o->campaign);
        parse_hooks(false);
      } catch (const InputError& e) {
        cli::worker_input_error(mpi, e);
      }
      eo.hooks = hooks;
      ctrl_c.emplace();
      eo.cancel = &cli::InterruptGuard::flag();
      cli::run_campaign(mpi, *c, p, eo, o->timing);
      return 0;
    }
    return mpi.leave([&]() -> int {
      std::optional<dist::StartGate> gate;  // tells the workers to leave if this fails
      if (mpi.distributed()) gate.emplace(mpi);
      // I/N read digit by digit (std::from_chars): "4294967297/4294967298" is out of range, not
      // read modulo 2^32 as 1/2.
      int si = 0, sn = 0;
      {
        const char* b = o->shard.data();
        const char* e = b + o->shard.size();
        const auto r1 = std::from_chars(b, e, si);
        const bool slash = r1.ec == std::errc() && r1.ptr != e && *r1.ptr == '/';
        const auto r2 = slash ? std::from_chars(r1.ptr + 1, e, sn) : r1;
        if (!slash || r2.ec != std::errc() || r2.ptr != e || sn < 1 || si < 1 || si > sn)
          throw InputError("--shard: " + o->shard + ": expected I/N with 1 <= I <= N <= " +
                           std::to_string(std::numeric_limits<int>::max()));
      }
      cli::expect_kind(o->campaign, cli::FileKind::kCampaign);
      const Campaign c = load_campaign(o->campaign);
      std::vector<long> chosen;  // the runs --validated integrates
      if (validated_opt->count() > 0) {
        long n = -1;
        const char* b = o->validated.data();
        const char* e = b + o->validated.size();
        const auto r = std::from_chars(b, e, n);
        if (r.ec != std::errc() || r.ptr != e)
          throw InputError("--validated: " + o->validated +
                           ": expected a whole number of runs in [0, " + std::to_string(c.runs) +
                           "]");
        if (mpi.distributed())
          throw InputError("--validated: not under MPI (run it in one process, with --threads)");
        if (sn > 1)
          throw InputError(
              "--validated: not with --shard (the validated runs are chosen from the "
              "whole campaign; run it unsharded)");
        chosen = validated_choice(c, n);
      }
      io::prepare_output_dir(o->out);  // before any work
      parse_hooks(true);
      const Predicted p = predict(c, o->threads, kappa_scale);
      if (gate) gate->open(predicted_to_wire(p));
      eo.hooks = hooks;
      eo.out = o->out;
      eo.shard_i = si;
      eo.shard_n = sn;
      eo.resume = o->resume;
      ctrl_c.emplace();
      eo.cancel = &cli::InterruptGuard::flag();
      const auto [lo, hi] = shard_range(c.runs, si, sn);
      cli::Progress bar(hi - lo, "runs");
      long already = -1;
      eo.progress = [&](long done, long, double) {
        if (already < 0) already = done - 1;  // the runs resumed from runs.rec
        bar.update(done, already);
        cli::test_interrupt_point(done);
      };
      const std::optional<ExecResult> run = cli::run_campaign(mpi, c, p, eo, o->timing);
      ctrl_c.reset();
      const ExecResult& r = *run;
      bar.finish();
      const nlohmann::ordered_json meta = campaign_meta(c, p);
      nlohmann::ordered_json s = summarize(meta, r.records);
      if (sn > 1) {  // a slice: `merge` gives the campaign's summary
        s["shard"] = o->shard;
        s["shard_runs"] = r.slice_runs;
      }
      const std::string missing = missing_runs(lo, hi, r.records);
      if (!missing.empty()) s["missing_runs"] = missing;
      if (validated_opt->count() > 0 && !r.interrupted) {
        vopt.threads = o->threads;
        vopt.cancel = &cli::InterruptGuard::flag();
        ctrl_c.emplace();
        s["validated"] = validated_summary(validate_runs(c, chosen, p, hooks, vopt), p);
        ctrl_c.reset();
      }
      if (!write_outputs(o->out, meta, r.records, s))
        std::cerr << "skateproof montecarlo: gnuplot failed; the script is " << o->out
                  << "/histograms.gp\n";
      int code = print_summary(s, std::cout);
      if (s.contains("validated")) {
        const int vc = print_validated(s.at("validated"), std::cout);
        code = code == 1 || vc == 1 ? 1 : code == 3 || vc == 3 ? 3 : 0;
      }
      cli::say_wrote(o->out, "runs.rec, runs.csv, summary.json, histograms");
      if (r.resumed > 0) std::cout << "resumed: " << r.resumed << " runs were already recorded\n";
      if (r.interrupted) {
        std::cout << "interrupted: " << r.records.size() << " of " << r.slice_runs
                  << " runs recorded in " << o->out << "/runs.rec (missing: " << missing
                  << "); run the same command with --resume to continue\n";
        return code == 1 ? 1 : 3;
      }
      return code;
    }());
  });
}
