// Monte-Carlo campaigns (src/skateproof/campaign/campaign.hpp): portable seeds, results
// independent of the thread count and of the shard split, resume after an interruption, the mapping
// from the rigorous bounds to the predicted limsups, and one-line input errors.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>

#include "skateproof/campaign/campaign.hpp"

namespace fs = std::filesystem;
using namespace skateproof;
using namespace skateproof::campaign;

namespace {

const std::string kSrc = SKATEPROOF_SOURCE_DIR;

// A small campaign on the Sec. V parameters: 6 s runs (0.05 s each), no bounds file (no
// certify), every reference kind.
std::string small_campaign(const std::string& extra_top = "", long runs = 6) {
  return extra_top + "description = \"test\"\nparams = \"" + kSrc +
         "/data/params/paper-section5.toml\"\nseed = 7\nruns = " + std::to_string(runs) +
         "\nt_end = 6.0\ntail = 2.0\n"
         "[plant]\nfriction_k = 0.0\n"
         "[control]\nstep1 = 24\nstep2 = 33\nK_g = [1.0, 1.0, 1.0]\nW_g = [1.0, 0.01, 0.01]\n"
         "eps_g = 0.01\nK_xi = [5.0, 5.0, 5.0]\nW_xi = [1.0, 1.0, 0.01]\neps_xi = 0.01\nk7 = 10.0\n"
         "[switching]\nthreshold = 0.1\nmu_low = 0\nmu_high = 1\nsign = true\n"
         "[filters]\neta_star_reg = 0.01\neta_damping = 2.0\neta_stiffness = 1.0\n"
         "theta_gain = 3.0\ntheta_rate = 2.0\n"
         "[integrator]\nabs_tol = 1e-8\nrel_tol = 1e-8\ndt0 = 1e-4\nmax_steps = 1000000\n"
         "sample = 0.01\n"
         "[initial]\nx = [-1.0, 1.0]\ny = [-1.0, 1.0]\ntheta = [-1.0, 1.0]\nphi = [-0.2, 0.2]\n"
         "v_x = 0.0\npsi = 0.0\npsi_dot = 0.0\nalpha1 = [-3.0, 3.0]\nalpha2 = [-3.0, 3.0]\n"
         "beta = [-3.0, 3.0]\n"
         "[reference]\npieces = 1\npiece_duration = [0.5, 1.5]\nu_r_max = 1.6\nu_r3_max = 1.0\n"
         "eta_star_max = 0.89\nkinds = { fixed = 1.0, rotation = 1.0, feasible = 1.0, "
         "infeasible = 1.0 }\n";
}

struct TempDir {
  fs::path p;
  explicit TempDir(const std::string& name)
      : p(fs::temp_directory_path() / ("skateproof_" + name)) {
    fs::remove_all(p);
    fs::create_directories(p);
  }
  ~TempDir() { fs::remove_all(p); }
  std::string file(const std::string& n, const std::string& text) const {
    const std::string f = (p / n).string();
    std::ofstream(f) << text;
    return f;
  }
  std::string dir(const std::string& n) const { return (p / n).string(); }
};

Predicted no_bounds() {
  Predicted p;
  p.upper.fill(INFINITY);
  return p;
}

std::string summary_of(const Campaign& c, const std::vector<RunRecord>& r) {
  return summarize(campaign_meta(c, no_bounds()), r).dump();
}

}  // namespace

TEST_CASE("seeds: SplitMix64 and mt19937_64 give their published values", "[campaign]") {
  // SplitMix64 reference (Vigna, splitmix64.c): state 0 → first output 0xe220a8397b1dcdaf.
  CHECK(splitmix64(0) == 0xe220a8397b1dcdafULL);
  // The standard fixes mt19937_64's 10000th output from the default seed ([rand.predef]).
  std::mt19937_64 g;
  g.discard(9999);
  CHECK(g() == 9981545732273789042ULL);
  CHECK(unit_uniform(0) == 0.0);
  CHECK(unit_uniform(~0ULL) == 1.0 - 0x1.0p-53);  // the largest value is below 1
  CHECK(unit_uniform(1ULL << 63) == 0.5);
  CHECK(run_seed(7, 0) != run_seed(7, 1));
  CHECK(run_seed(7, 1) != run_seed(8, 1));
}

TEST_CASE("draws respect the reference class and the initial ranges", "[campaign]") {
  TempDir t("mc_draws");
  const Campaign c = load_campaign(t.file("c.toml", small_campaign("", 400)));
  std::array<int, 4> kinds{};
  for (long i = 0; i < c.runs; ++i) {
    const RunSpec r = draw_run(c, i);
    REQUIRE(r.pieces.size() == 2);
    CHECK(r.pieces.back().t1 == c.t_end);
    CHECK(r.pieces.back().t0 <= c.t_end - 2 * c.tail);
    for (std::size_t k = 0; k < r.initial.size(); ++k) {
      CHECK(r.initial[k] >= c.initial[k].lo);
      CHECK(r.initial[k] <= c.initial[k].hi);
    }
    for (std::size_t k = 0; k < r.pieces.size(); ++k) {
      Reference ref;
      ref.pieces = r.pieces;
      const Vec3<double> u = ref.u_r_piece(int(k), r.pieces[k].t0);
      CHECK(u.norm() <= c.reference.u_r_max * (1 + 1e-15));
      CHECK(std::fabs(u(2)) <= c.reference.u_r3_max);
      CHECK(std::fabs(u(2) * u(0) / (u(0) * u(0) + c.control.eta_reg)) <=
            c.reference.eta_star_max * (1 + 1e-15));
      const char kind = r.kinds[k];
      if (kind == 'Z') CHECK(u.norm() == 0);
      if (kind == 'R') CHECK((u(0) == 0 && u(1) == 0));
      if (kind == 'F') CHECK(u(1) == 0);
      if (kind == 'I') CHECK(u(1) != 0);
      for (std::size_t j = 0; j < 4; ++j) kinds[j] += kind == kRefKindLetters[j];
    }
  }
  for (int n : kinds) CHECK(n > 100);  // 800 pieces, weights 1:1:1:1
}

TEST_CASE("identical results for 1 and 2 threads and for any shard split", "[campaign][slow]") {
  TempDir t("mc_threads");
  const Campaign c = load_campaign(t.file("c.toml", small_campaign()));
  const Predicted p = no_bounds();
  ExecOptions o1;
  o1.out = t.dir("t1");
  o1.threads = 1;
  ExecOptions o2 = o1;
  o2.out = t.dir("t2");
  o2.threads = 2;
  const ExecResult r1 = execute(c, p, o1), r2 = execute(c, p, o2);
  REQUIRE(r1.records.size() == 6);
  CHECK(r1.records == r2.records);
  const std::string s1 = summary_of(c, r1.records);
  CHECK(s1 == summary_of(c, r2.records));
  for (const RunRecord& r : r1.records) CHECK(r.status == RunStatus::kOk);

  // Shards 1/3, 2/3, 3/3 (different thread counts), merged from their files.
  std::vector<std::string> files;
  for (int i = 1; i <= 3; ++i) {
    ExecOptions o = o1;
    o.out = t.dir("s" + std::to_string(i));
    o.shard_i = i;
    o.shard_n = 3;
    o.threads = 1 + i % 2;
    const ExecResult r = execute(c, p, o);
    CHECK(r.slice_runs == 2);
    files.push_back(o.out + "/runs.rec");
  }
  const Merged m = merge_record_files({files[2], files[0], files[1]});
  CHECK(m.records == r1.records);
  CHECK(summarize(m.meta, m.records).dump() == s1);

  // The files written by write_outputs are byte-identical too.
  write_outputs(o1.out, campaign_meta(c, p), r1.records,
                summarize(campaign_meta(c, p), r1.records));
  const std::string mo = t.dir("merged");
  fs::create_directories(mo);
  write_merged_records(mo, m);
  write_outputs(mo, m.meta, m.records, summarize(m.meta, m.records));
  auto slurp = [](const std::string& f) {
    std::ifstream in(f);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  };
  CHECK(slurp(o1.out + "/summary.json") == slurp(mo + "/summary.json"));
  CHECK(slurp(o1.out + "/runs.csv") == slurp(mo + "/runs.csv"));

  SECTION("merge refuses overlapping, missing and mismatched shards") {
    CHECK_THROWS_WITH(merge_record_files({files[0], files[1]}),
                      files[0] +
                          ": shard: 2 of 6 runs missing (first: run 4): a shard is "
                          "absent or unfinished");
    CHECK_THROWS_WITH(merge_record_files({files[0], files[1], files[2], files[1]}),
                      files[1] + ": shard: run 2 is also in " + files[1] + " (overlapping shards)");
    const Campaign other = load_campaign(t.file("d.toml", small_campaign("# changed\n")));
    ExecOptions o = o1;
    o.out = t.dir("other");
    o.shard_i = 3;
    o.shard_n = 3;
    execute(other, p, o);
    CHECK_THROWS_WITH(
        merge_record_files({files[0], files[1], o.out + "/runs.rec"}),
        Catch::StartsWith(o.out + "/runs.rec: hash: another campaign than " + files[0]));
  }
}

TEST_CASE("resume after an interruption gives the uninterrupted result", "[campaign][slow]") {
  TempDir t("mc_resume");
  const Campaign c = load_campaign(t.file("c.toml", small_campaign()));
  const Predicted p = no_bounds();
  ExecOptions full;
  full.out = t.dir("full");
  full.threads = 2;
  const ExecResult ref = execute(c, p, full);

  std::atomic<bool> cancel{false};
  ExecOptions o;
  o.out = t.dir("part");
  o.threads = 1;
  o.cancel = &cancel;
  o.progress = [&](long done, long, double) {
    if (done == 2) cancel = true;  // "Ctrl-C" after the second run
  };
  const ExecResult part = execute(c, p, o);
  CHECK(part.interrupted);
  CHECK(part.records.size() == 2);
  const std::string rec = o.out + "/runs.rec";
  CHECK(read_record_file(rec).records.size() == 2);
  // A kill in the middle of a write leaves a torn last line: detected, dropped on resume.
  { std::ofstream(rec, std::ios::app) << "R 5 0123 ok 0x1p-1"; }
  CHECK(read_record_file(rec).torn_tail);
  CHECK_THROWS_WITH(merge_record_files({rec}),
                    Catch::StartsWith(rec + ": (file): last record torn"));

  ExecOptions again = o;
  again.cancel = nullptr;
  again.progress = nullptr;
  CHECK_THROWS_WITH(execute(c, p, again),
                    rec + ": (file): exists; use --resume to continue it, or another --out");
  again.resume = true;
  const ExecResult done = execute(c, p, again);
  CHECK(done.resumed == 2);
  CHECK_FALSE(done.interrupted);
  CHECK(done.records == ref.records);
  CHECK(summary_of(c, done.records) == summary_of(c, ref.records));
  const RecordFile rf = read_record_file(rec);
  CHECK_FALSE(rf.torn_tail);
  CHECK(rf.records.size() == 6);

  SECTION("resume refuses another campaign's or another shard's file") {
    const Campaign other = load_campaign(t.file("d.toml", small_campaign("# changed\n")));
    CHECK_THROWS_WITH(execute(other, p, again),
                      Catch::StartsWith(rec + ": hash: written for another campaign"));
    ExecOptions sh = again;
    sh.shard_n = 2;
    CHECK_THROWS_WITH(execute(c, p, sh), rec + ": shard: written for shard 1/1");
  }
  SECTION("a damaged record in the middle is an error, not dropped") {
    std::ifstream in(rec);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    in.close();
    const std::size_t k = text.find("\nR ") + 3;
    text[k] = text[k] == '1' ? '2' : '1';  // change a run index: the checksum no longer matches
    std::ofstream(rec) << text;
    CHECK_THROWS_WITH(read_record_file(rec),
                      rec + ": line 3: damaged record (checksum); only the last line may be torn");
  }
}

TEST_CASE("predicted bounds and their finite-window form, by hand", "[campaign]") {
  // A result of bounds::compute with round numbers (proofs/appendix-bounds.md §6–§8), step (24):
  // κ = 10, λ = 1, |ε5| = 0.05, X5 = 1, σ1 = 4, sup|f_12| = 0.75 (σ3 = 1.25), Q0 = 2,
  // β1 = 100, β0 = 50, √ε_g/2 = 0.05, sup|f_g| = 0.5, sup|x4*| = 2, |ε6| = 0.5.
  bounds::BoundsResult r;
  r.regime = bounds::Regime::kProven;
  r.reason = "proven: hand";
  r.step1 = 24;
  r.kappa.upper = r.kappa_used = 10;
  r.kappa.attained = 9.9;
  r.lambda_min = Interval(1.0);
  r.sigma1.upper = 4;
  r.f12.upper = 0.75;
  r.q0.upper = 2;
  r.beta1.upper = 100;
  r.beta0.upper = 50;
  r.sqrt_eps_g_half = 0.05;
  r.f_g.upper = 0.5;
  r.x4_star.upper = 2;
  r.eps6 = Interval(0.5);
  r.limsup_x4 = 0.05;
  r.limsup_x5 = 1.0;
  const bounds::Relaxation rl = r.relax(0.05, 1.0);  // a = 0.5, b1 = 5.3125, b0 = 0.125
  r.limsup_z_g = rl.B;
  r.limsup_g = rl.B + 0.5;
  const Predicted p = predicted_from(r, true, 5.0);
  CHECK(p.regime == bounds::Regime::kProven);
  CHECK(p.upper[0] == 0.05);
  CHECK(p.upper[2] == rl.B);
  for (bool b : p.claimed) CHECK(b);
  const Predicted rob = predicted_from(r, false, 5.0);  // friction or saturation
  for (bool b : rob.claimed) CHECK_FALSE(b);

  // Window with δ = |z_ξ(t1)| = 0.01, |z_g(t1)| = 100 (far above B): X4 = 0.06,
  // X5 = 1 + sqrt(1 + 0.25 + 4)·0.01, a = 1 − 0.6 = 0.4.
  const WindowBound w = window_bound(p, 0.01, 100.0);
  REQUIRE(w.z_claim);
  CHECK(w.a == Approx(0.4).epsilon(1e-12));
  const double c5 = std::sqrt(5.25);
  for (double tau : {0.0, 0.5, 3.0}) {
    const auto b = w.at(tau);
    CHECK(b[0] == Approx(0.05 + 0.01 * std::exp(-5 * tau)).epsilon(1e-12));
    CHECK(b[1] == Approx(1.0 + c5 * 0.01 * std::exp(-5 * tau)).epsilon(1e-12));
    CHECK(b[2] == Approx(w.B + (100 - w.B) * std::exp(-0.4 * tau)).epsilon(1e-12));
    CHECK(b[3] == Approx(b[2] + 0.5).epsilon(1e-12));
  }
  CHECK(w.B > rl.B);  // δ > 0 enlarges the bound
  // κ(|ε5| + δ) ≥ 1: no z_g claim in that run's window.
  const auto big = window_bound(p, 0.06, 1.0).at(0.0);
  CHECK(std::isinf(big[2]));
  CHECK(std::isfinite(big[0]));

  r.regime = bounds::Regime::kOutside;  // only (49')
  const Predicted out = predicted_from(r, true, 5.0);
  CHECK(std::isinf(out.upper[2]));
  CHECK((out.claimed == std::array<bool, 4>{true, true, false, false}));
  CHECK(std::isinf(window_bound(out, 0.01, 1.0).at(0.0)[2]));

  // Violations: claimed bounds only, from the run's window flags, and every non-finite run.
  RunRecord ok;
  CHECK_FALSE(violates(ok, p));
  RunRecord bad = ok;
  bad.window_violations = 1u << 2;
  CHECK(violates(bad, p));
  CHECK_FALSE(violates(bad, rob));
  CHECK_FALSE(violates(bad, out));
  RunRecord nf;
  nf.status = RunStatus::kNonFinite;
  CHECK(violates(nf, p));
  CHECK_FALSE(violates(nf, rob));
}

TEST_CASE("the regime survives the meta line, and an unknown word is refused", "[campaign]") {
  TempDir t("mc_regime");
  const Campaign c = load_campaign(t.file("c.toml", small_campaign()));
  for (const std::optional<bounds::Regime> r :
       {std::optional<bounds::Regime>{}, std::optional{bounds::Regime::kProven},
        std::optional{bounds::Regime::kOutside}, std::optional{bounds::Regime::kUndecided}}) {
    Predicted p = no_bounds();
    p.regime = r;
    const nlohmann::ordered_json m = campaign_meta(c, p);
    CHECK(m.at("regime") == (r ? bounds::to_string(*r) : "none"));
    REQUIRE_FALSE(meta_problem(m));
    CHECK(predicted_from_meta(m).regime == r);
  }
  nlohmann::ordered_json m = campaign_meta(c, no_bounds());
  m["regime"] = "likely";
  CHECK(meta_problem(m) == std::string("meta: 'regime' is not proven, outside, undecided or none"));
}

TEST_CASE("bad campaign input: one line FILE: KEY: problem", "[campaign]") {
  TempDir t("mc_bad");
  auto err = [&](const std::string& text) -> std::string {
    const std::string f = t.file("bad.toml", text);
    try {
      load_campaign(f);
    } catch (const InputError& e) {
      const std::string m = e.what();
      return m.substr(0, f.size() + 2) == f + ": " ? m.substr(f.size() + 2) : "wrong file: " + m;
    }
    return "no error";
  };
  const std::string good = small_campaign();
  auto replace = [&](const std::string& from, const std::string& to) {
    std::string s = good;
    const std::size_t k = s.find(from);
    REQUIRE(k != std::string::npos);
    return s.replace(k, from.size(), to);
  };
  CHECK(err(good) == "no error");
  CHECK(err(small_campaign("colour = 1\n")) == "colour: unknown key");
  CHECK(err(replace("runs = 6", "runs = \"six\"")) == "runs: expected an integer");
  CHECK(err(replace("runs = 6", "runs = 0")) == "runs: must be at least 1");
  CHECK(err(replace("tail = 2.0", "tail = 7.0")) == "tail: must be shorter than t_end");
  CHECK(err(replace("x = [-1.0, 1.0]", "x = [1.0, -1.0]")) == "initial.x: needs lo <= hi");
  CHECK(err(replace("x = [-1.0, 1.0]", "x = [-1.0, 1.0, 2.0]")) ==
        "initial.x: expected a number or [lo, hi]");
  CHECK(err(replace("phi = [-0.2, 0.2]", "phi = [-0.2, 1.6]")) ==
        "initial.phi: must lie in (-1.5, 1.5) rad (|phi| < pi/2)");
  CHECK(err(replace("v_x = 0.0\n", "")) == "initial.v_x: missing key");
  CHECK(err(replace("v_x = 0.0", "v_x = 0.0\nomega = 1.0")) == "initial.omega: unknown key");
  CHECK(err(replace("piece_duration = [0.5, 1.5]", "piece_duration = [0.5, 2.5]")) ==
        "reference.piece_duration: pieces * piece_duration[1] must not exceed t_end - 2 tail "
        "(the final piece must cover a settling tail and the measured tail)");
  CHECK(err(replace("u_r3_max = 1.0", "u_r3_max = 2.0")) == "reference.u_r3_max: exceeds u_r_max");
  CHECK(err(replace("fixed = 1.0", "fixd = 1.0")) == "reference.kinds.fixd: unknown key");
  CHECK(err(replace("eps_g = 0.01", "eps_g = -0.01")) == "control.eps_g: must be positive");
  CHECK(err(replace("max_steps = 1000000", "max_steps = 1.5")) ==
        "integrator.max_steps: expected an integer");
  const std::string bounds = kSrc + "/data/bounds/paper-section5.toml";
  const std::string with_bounds = "bounds = \"" + bounds + "\"\n";
  CHECK(err(small_campaign(with_bounds)) == "no error");
  {
    std::string s = small_campaign(with_bounds);
    s.replace(s.find("u_r_max = 1.6"), 13, "u_r_max = 1.7");
    CHECK(err(s) == "reference.u_r_max: exceeds u_r_max of " + bounds);
    s = small_campaign(with_bounds);
    s.replace(s.find("K_g = [1.0, 1.0, 1.0]"), 21, "K_g = [2.0, 1.0, 1.0]");
    CHECK(err(s) == "control.K_g: differs from " + bounds);
    s = small_campaign(with_bounds);
    s.replace(s.find("eta_star_max = 0.89"), 19, "eta_star_max = 0.9");
    CHECK(err(s) == "reference.eta_star_max: exceeds eta_bar_max of " + bounds);
  }
}

// Bounds on all four quantities, all claimed (proven regime), for the summary tests.
static Predicted all_claimed() {
  Predicted p = no_bounds();
  p.upper = {0.04, 2.0, 30.0, 31.0};
  p.claimed = {true, true, true, true};
  p.regime = bounds::Regime::kProven;
  p.reason = "proven: test";
  return p;
}

TEST_CASE("referee_step: held, attained within e, violated, or referee again", "[campaign]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK(referee_step(0.999, 1.01, false) == Verdict::kHeld);
  CHECK(referee_step(1.0, 1.01, true) == Verdict::kHeld);
  // The x4 bound attained: 1e-6 over it, the looser run 1e-2 over: e = 0.0099.
  CHECK(referee_step(1 + 1e-6, 1.01, false) == Verdict::kAttained);
  CHECK(referee_step(1.01, 1.0, false) == Verdict::kAttained);  // over by e exactly
  // A broken bound: 1.5 at both tolerances, e = 1e-4: a violation at once (> 100 e).
  CHECK(referee_step(1.5, 1.5001, false) == Verdict::kViolated);
  // Over by 5 e: not decided above the floor, a violation at it.
  CHECK(referee_step(1.005, 1.006, false) == Verdict::kNone);
  CHECK(referee_step(1.005, 1.006, true) == Verdict::kViolated);
  // No finite-window bound on one of the two runs: unresolved.
  CHECK(referee_step(nan, 1.01, false) == Verdict::kUnresolved);
  CHECK(referee_step(1.001, nan, true) == Verdict::kUnresolved);
}

TEST_CASE("summary: refereed runs are counted by verdict, a violation exits 1, unresolved 3",
          "[campaign]") {
  TempDir d("refereed");
  const Campaign c = load_campaign(d.file("c.toml", small_campaign()));
  const Predicted p = all_claimed();
  // Four ok runs: x4 held at the campaign tolerance; refereed and attained (1 + 2^-15 with
  // e = 2^-10); refereed and held; refereed and violated (1.5, e = 1e-4).
  std::vector<RunRecord> recs(4);
  const double above = 1 + std::ldexp(1.0, -15);
  for (std::size_t i = 0; i < recs.size(); ++i) {
    recs[i].index = long(i);
    recs[i].kinds = "ZF";
    recs[i].status = RunStatus::kOk;
    recs[i].observed = {0.04, 0.5, 0.1, 0.2};
    recs[i].window_ratio = {i == 0 ? 0.9 : 1.01, 0.25, 0.01, 0.02};
    recs[i].verdict = {Verdict::kHolds, Verdict::kHolds, Verdict::kHolds, Verdict::kHolds};
    if (i > 0) recs[i].referee_levels = 1, recs[i].referee_steps = 100;
  }
  recs[1].verdict[0] = Verdict::kAttained;
  recs[1].referee_ratio[0] = above;
  recs[1].referee_error[0] = std::ldexp(1.0, -10);
  recs[2].verdict[0] = Verdict::kHeld;
  recs[2].referee_ratio[0] = 0.999;
  recs[2].referee_error[0] = 0.011;
  recs[3].verdict[0] = Verdict::kViolated;
  recs[3].window_violations = 1u;
  recs[3].referee_ratio[0] = 1.5;
  recs[3].referee_error[0] = 1e-4;
  // The record line keeps all of it.
  for (const RunRecord& r : recs) CHECK(parse_record(format_record(r)) == r);
  nlohmann::ordered_json s = summarize(campaign_meta(c, p), recs);
  CHECK(s.at("violations").get<long>() == 1);
  const auto& rf = s.at("refereed");
  CHECK(rf.at("runs").get<long>() == 3);
  CHECK(rf.at("held").get<long>() == 1);
  CHECK(rf.at("attained").get<long>() == 1);
  CHECK(rf.at("violated").get<long>() == 1);
  CHECK(rf.at("unresolved").get<long>() == 0);
  CHECK(rf.at("steps").get<long>() == 300);
  const auto& q4 = s.at("quantities").at("x4_tilde").at("refereed");
  CHECK(q4.at("attained").get<long>() == 1);
  CHECK(q4.at("attained_max_excess").get<double>() == above - 1);
  CHECK(q4.at("attained_max_error").get<double>() == std::ldexp(1.0, -10));
  CHECK(s.at("quantities").at("x5_tilde").at("refereed").at("runs").get<long>() == 0);
  const auto& v = s.at("violating_runs").at(0);
  CHECK(v.at("run").get<long>() == 3);
  CHECK(v.at("referee").at("quantities").at("x4_tilde").at("error").get<double>() == 1e-4);
  std::ostringstream os;
  CHECK(print_summary(s, os) == 1);
  std::string out = os.str();
  CHECK(out.find("refereed: 3 run(s) above a claimed bound") != std::string::npos);
  CHECK(out.find("1 held there, 1 attained within the estimated error, 1 violated") !=
        std::string::npos);
  // The excess 2^-15 = 3.05e-5 and e = 2^-10 = 9.77e-4, rounded up to 2 digits.
  CHECK(out.find("x4_tilde: 1 run attained within the estimated error") != std::string::npos);
  CHECK(out.find("<= 3.1e-05, e <= 0.00098") != std::string::npos);
  CHECK(out.find("VIOLATION: run 3 ") != std::string::npos);
  CHECK(out.find("(refereed 1 level(s): 1.5, estimated error 0.0001)") != std::string::npos);
  // Without the violation, a referee run stopped by its step budget is unresolved: exit 3.
  recs[3].verdict[0] = Verdict::kUnresolved;
  recs[3].window_violations = 0;
  recs[3].referee_status = RunStatus::kBudget;
  recs[3].referee_ratio[0] = std::numeric_limits<double>::quiet_NaN();
  CHECK(parse_record(format_record(recs[3])) == recs[3]);
  s = summarize(campaign_meta(c, p), recs);
  CHECK(s.at("unresolved").get<long>() == 1);
  os.str("");
  CHECK(print_summary(s, os) == 3);
  out = os.str();
  CHECK(out.find("UNRESOLVED: run 3 seed ") != std::string::npos);
  CHECK(out.find("was stopped by the step budget") != std::string::npos);
  CHECK(out.find("1 run(s) above a claimed bound could not be refereed (runs 3): unresolved") !=
        std::string::npos);
}

TEST_CASE("summary: a claimed bound not checked on a run is counted, named and exit 3",
          "[campaign]") {
  TempDir d("unchecked");
  const Campaign c = load_campaign(d.file("c.toml", small_campaign("", 3)));
  const Predicted p = all_claimed();
  // Three ok runs; run 1 has no z_g / g~ bound at its window start (ratio NaN), the others do.
  std::vector<RunRecord> recs(3);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t i = 0; i < 3; ++i) {
    recs[i].index = long(i);
    recs[i].status = RunStatus::kOk;
    recs[i].observed = {0.03, 0.5, 0.1, 0.2};
    recs[i].window_ratio = {0.9, 0.25, i == 1 ? nan : 0.01, i == 1 ? nan : 0.02};
    recs[i].z_xi_t1 = i == 1 ? 2000.0 : 0.1;
  }
  nlohmann::ordered_json s = summarize(campaign_meta(c, p), recs);
  CHECK(s.at("unchecked").get<long>() == 1);
  CHECK(s.at("unchecked_runs").at(0).at("run").get<long>() == 1);
  CHECK(s.at("unchecked_runs").at(0).at("quantities") ==
        nlohmann::ordered_json::array({"z_g", "g_tilde"}));
  const auto& qz = s.at("quantities").at("z_g");
  CHECK(qz.at("not_checked").get<long>() == 1);
  CHECK(!qz.at("claimed").get<bool>());  // claimed means checked on every run
  CHECK(qz.at("claimed_by_bounds").get<bool>());
  CHECK(s.at("quantities").at("x4_tilde").at("claimed").get<bool>());
  CHECK(s.at("quantities").at("x4_tilde").at("not_checked").get<long>() == 0);
  std::ostringstream os;
  CHECK(print_summary(s, os) == 3);
  const std::string out = os.str();
  CHECK(out.find("NOT CHECKED: run 1 seed ") != std::string::npos);
  CHECK(out.find("z_g: claimed by the bounds but NOT CHECKED on 1 of 3 ok runs") !=
        std::string::npos);
  CHECK(out.find("1 run(s) leave a claimed bound unchecked (runs 1)") != std::string::npos);
  CHECK(out.find("unchk") != std::string::npos);
  // Checked everywhere: exit 0, no such line.
  recs[1].window_ratio = {0.9, 0.25, 0.01, 0.02};
  s = summarize(campaign_meta(c, p), recs);
  std::ostringstream os2;
  CHECK(print_summary(s, os2) == 0);
  CHECK(os2.str().find("NOT CHECKED") == std::string::npos);
  CHECK(s.at("unchecked").get<long>() == 0);
}
