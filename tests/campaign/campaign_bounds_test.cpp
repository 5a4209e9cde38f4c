// Monte-Carlo against the rigorous bounds (runs `certify`, hence label slow): the Sec. V
// controller respects the claimed (49) bounds, and the same campaign with a wrong sign in
// one gain of step 2 is caught as a violation, with its seed.
#include <catch2/catch.hpp>

#include <bit>
#include <filesystem>
#include <fstream>
#include <map>

#include "skateproof/campaign/campaign.hpp"

namespace fs = std::filesystem;
using namespace skateproof;
using namespace skateproof::campaign;

TEST_CASE("a wrong sign in K_xi is caught as a violation of (49)", "[campaign][slow]") {
  const std::string src = SKATEPROOF_SOURCE_DIR;
  // The shipped Sec. V campaign, shortened to 4 runs of 8 s (tail 3 s).
  std::ifstream in(src + "/data/campaigns/paper-section5.toml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto set = [&](const std::string& key, const std::string& value) {
    const std::size_t k = text.find("\n" + key + " = ");
    REQUIRE(k != std::string::npos);
    const std::size_t e = text.find('\n', k + 1);
    text.replace(k + 1, e - k - 1, key + " = " + value);
  };
  set("runs", "4");
  set("t_end", "8.0");
  set("tail", "3.0");
  set("pieces", "0");
  const fs::path dir = fs::temp_directory_path() / "skateproof_mc_broken";
  fs::remove_all(dir);
  fs::create_directories(dir);
  // The shipped file's paths are relative to data/campaigns/.
  for (std::size_t k; (k = text.find("\"../")) != std::string::npos;)
    text.replace(k, 4, "\"" + src + "/data/");
  const std::string f = (dir / "broken.toml").string();
  std::ofstream(f) << text;
  const Campaign c = load_campaign(f);
  const Predicted p = predict(c);
  REQUIRE(p.regime == bounds::Regime::kOutside);
  REQUIRE(p.claimed == std::array<bool, 4>{true, true, false, false});

  ExecOptions o;
  o.out = (dir / "good").string();
  const ExecResult good = execute(c, p, o);
  nlohmann::ordered_json s = summarize(campaign_meta(c, p), good.records);
  CHECK(s.at("violations") == 0);
  CHECK(s.at("ok") == 4);
  // (49) is nearly tight for x̃4: x̃4 → h1(β) and |h1| reaches ε5 = 0.6 ≤ ε_h.
  CHECK(s.at("quantities").at("x4_tilde").at("observed").at("max").get<double>() > 0.5);

  RunHooks broken;
  broken.mutate_control = [](ControlConfig& cc) { cc.K_xi(0, 0) = -cc.K_xi(0, 0); };
  o.out = (dir / "broken").string();
  o.hooks = broken;
  const ExecResult bad = execute(c, p, o);
  s = summarize(campaign_meta(c, p), bad.records);
  CHECK(s.at("violations") == 4);
  for (const auto& v : s.at("violating_runs")) {
    const long i = v.at("run").get<long>();
    char seed[24];
    std::snprintf(seed, sizeof seed, "%016llx",
                  (unsigned long long)run_seed(c.seed, std::uint64_t(i)));
    CHECK(v.at("seed").get<std::string>() == seed);
  }
  std::ostringstream os;
  CHECK(print_summary(s, os) == 1);
  CHECK(os.str().find("VIOLATION: run 0 seed ") != std::string::npos);
  fs::remove_all(dir);
}

// What rank 0 sends the workers of an MPI job instead of their own predict(): the same bounds,
// bit for bit, in every use a worker makes of them (window_bound) and in the meta line.
TEST_CASE("the predicted bounds survive their MPI wire format", "[campaign][slow]") {
  const std::string src = SKATEPROOF_SOURCE_DIR;
  const Campaign c = load_campaign(src + "/checks/campaigns/short-proven.toml");
  const Predicted p = predict(c);
  REQUIRE(p.sharp);
  REQUIRE(p.regime == bounds::Regime::kProven);
  const Predicted q = predicted_from_wire(predicted_to_wire(p));
  CHECK(campaign_meta(c, q) == campaign_meta(c, p));
  REQUIRE(q.sharp);
  const auto bits = [](double x) { return std::bit_cast<std::uint64_t>(x); };
  for (double delta : {0.0, 1e-6, 0.01, 0.3, 2.0})
    for (double z : {0.0, 0.5, 40.0}) {
      const WindowBound a = window_bound(p, delta, z), b = window_bound(q, delta, z);
      CHECK(a.any == b.any);
      CHECK(a.z_claim == b.z_claim);
      for (auto [x, y] : {std::pair{a.x4, b.x4},
                          {a.x5, b.x5},
                          {a.c5, b.c5},
                          {a.f_g, b.f_g},
                          {a.a, b.a},
                          {a.B, b.B},
                          {a.lambda_xi, b.lambda_xi}})
        CHECK(bits(x) == bits(y));
      for (double tau : {0.0, 1.0, 5.0}) CHECK(a.at(tau) == b.at(tau));
    }
  // Without a bounds file nothing is predicted, and nothing else travels.
  const Predicted none = predict(load_campaign(src + "/data/examples/merge-demo.toml"));
  REQUIRE_FALSE(none.sharp);
  const Predicted back = predicted_from_wire(predicted_to_wire(none));
  CHECK_FALSE(back.sharp);
  CHECK_FALSE(back.regime);
  CHECK(back.reason == none.reason);
  CHECK_THROWS_AS(predicted_from_wire(predicted_to_wire(p) + " extra"), std::logic_error);
}

// Refereeing (docs/campaigns.md): a run above a claimed bound at the campaign tolerance is
// re-run 100x tighter, and e = |ratio - ratio one level looser| is the estimated error of the
// ratio judged. On seeded runs of the short sharp-regime campaign at loose tolerances, e must
// dominate the judged ratio's actual error, measured against a reference run at 1e-12.
TEST_CASE("the referee's error estimate dominates the error against a 1e-12 run",
          "[campaign][slow]") {
  const std::string src = SKATEPROOF_SOURCE_DIR;
  const auto read = [&](const std::string& name) {
    std::ifstream in(src + "/checks/campaigns/" + name);
    std::string t((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for (std::size_t k; (k = t.find("\"../../")) != std::string::npos;)
      t.replace(k, 7, "\"" + src + "/");
    return t;
  };
  const auto with = [](std::string text, const std::string& key, const std::string& value) {
    const std::size_t k = text.find("\n" + key + " = ");
    REQUIRE(k != std::string::npos);
    const std::size_t e = text.find('\n', k + 1);
    text.replace(k + 1, e - k - 1, key + " = " + value);
    return text;
  };
  const fs::path dir = fs::temp_directory_path() / "skateproof_mc_referee";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto campaign_at = [&](const std::string& text, const std::string& name,
                               const std::string& tol) {
    const std::string f = (dir / (name + tol + ".toml")).string();
    std::ofstream(f) << with(with(text, "abs_tol", tol), "rel_tol", tol);
    return load_campaign(f);
  };
  // The short sharp-regime campaign (5 runs of 6 s) and the tolerance test's cut of
  // proven-regime.toml (1 run of 30 s): the same parameters, bounds and controller.
  const std::string shortp = with(read("short-proven.toml"), "runs", "5");
  const std::string cut = read("tolerance-cut.toml");
  const Predicted p = predict(campaign_at(cut, "cut", "1e-8"));
  REQUIRE(p.regime == bounds::Regime::kProven);
  const auto window = [&p](double delta, double z_g_t1) { return window_bound(p, delta, z_g_t1); };
  long judged = 0, attained = 0;
  double worst = 0;  // largest |judged - reference| / e where attained
  for (const auto& [text, name] : {std::pair{shortp, "short"}, std::pair{cut, "cut"}}) {
    const Campaign ref = campaign_at(text, name, "1e-12");
    std::map<long, RunRecord> refs;  // the reference of run i, computed once
    for (const std::string tol : {"1e-5", "1e-6"}) {
      const Campaign c = campaign_at(text, name, tol);
      for (long i = 0; i < c.runs; ++i) {
        const RunRecord r = *run_one(c, i, {}, nullptr, window);
        REQUIRE(r.status == RunStatus::kOk);
        const RunRecord* rr = nullptr;
        for (std::size_t q = 0; q < kQuantities; ++q) {
          CHECK(r.verdict[q] != Verdict::kViolated);
          if (r.verdict[q] != Verdict::kHeld && r.verdict[q] != Verdict::kAttained) continue;
          if (!refs.count(i)) refs.emplace(i, *run_one(ref, i, {}, nullptr, window));
          rr = &refs.at(i);
          const double actual = std::fabs(r.referee_ratio[q] - rr->window_ratio[q]);
          INFO(name << " tol " << tol << " run " << i << " " << kQuantityNames[q] << ": judged "
                    << r.referee_ratio[q] << ", e " << r.referee_error[q] << ", reference "
                    << rr->window_ratio[q]);
          // Where the verdict uses e (attained: ratio - 1 <= e), e must dominate the judged
          // ratio's error both ways. Where the refereed run is below the bound (held), the
          // verdict does not use e; the reference may then differ from the judged ratio by
          // more than e (the sample phase of the fast beta moves the window maximum of a
          // quantity below its bound: short run 4 at 1e-5, x4, 1.4 e), but must not exceed
          // the bound by more than e.
          if (r.verdict[q] == Verdict::kAttained) {
            CHECK(actual <= r.referee_error[q]);
            worst = std::max(worst, actual / r.referee_error[q]);
            ++attained;
          }
          CHECK(rr->window_ratio[q] - 1 <= r.referee_error[q]);
          ++judged;
        }
      }
    }
  }
  WARN("refereed quantities: " << judged << ", attained " << attained
                               << ", largest actual error / e where attained " << worst);
  CHECK(attained >= 3);  // not vacuous: several runs attain the x4 bound at these tolerances
}
