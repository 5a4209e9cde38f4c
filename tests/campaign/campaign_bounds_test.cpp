// Monte-Carlo against the rigorous bounds (runs `certify`, hence label slow): the Sec. V
// controller respects the claimed (49) bounds, and the same campaign with a wrong sign in
// one gain of step 2 is caught as a violation, with its seed.
#include <catch2/catch.hpp>

#include <bit>
#include <filesystem>
#include <fstream>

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
