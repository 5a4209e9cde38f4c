// The controller file (docs/controller.md): one file named by the scenarios, campaigns and
// bounds references, paths resolved against the naming file, every problem one clear error.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <unistd.h>

#include "skateproof/appendix/bounds.hpp"
#include "skateproof/control/controller_file.hpp"
#include "skateproof/io/error.hpp"
#include "skateproof/io/files.hpp"
#include "skateproof/campaign/spec.hpp"
#include "skateproof/sim/scenario.hpp"

namespace {

using namespace skateproof;
namespace fs = std::filesystem;
const std::string kData = SKATEPROOF_SOURCE_DIR "/data";
const std::string kController = kData + "/controllers/paper-section5.toml";

// A scratch tree laid out like data/ (links to the repository's params and references), so
// that a file written into it names the others by the same relative paths.
struct Tree {
  fs::path root;
  Tree() {
    root = fs::temp_directory_path() /
           ("skateproof-controller-test-" + std::to_string(static_cast<long>(::getpid())));
    fs::remove_all(root);
    for (const char* d : {"scenarios", "campaigns", "bounds", "controllers"})
      fs::create_directories(root / d);
    for (const char* d : {"params", "references"})
      fs::create_directory_symlink(fs::path(kData) / d, root / d);
  }
  ~Tree() {
    std::error_code ec;
    fs::remove_all(root, ec);
  }
  std::string put(const std::string& rel, const std::string& text) const {
    const fs::path p = root / rel;
    std::ofstream(p) << text;
    return p.string();
  }
};

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// The shipped scenario with its `controller` line replaced by `replacement` (text after it).
std::string scenario_text(const std::string& replacement) {
  std::string s = io::read_file(kData + "/scenarios/paper-section5.toml");
  const std::string line = "controller = \"../controllers/paper-section5.toml\"\n";
  const auto at = s.find(line);
  REQUIRE(at != std::string::npos);
  return s.replace(at, line.size(), replacement);
}

std::string controller_text() { return io::read_file(kController); }

}  // namespace

TEST_CASE("the shipped scenarios, campaigns and bounds references name one controller file",
          "[control]") {
  // Each shipped file takes its gains from data/controllers/paper-section5.toml: a changed
  // gain there reaches all of them, so they cannot drift apart.
  ControlConfig c;
  load_controller_file(kController, c);
  for (const char* f : {"/scenarios/paper-section5.toml", "/scenarios/paper-section5-nominal.toml",
                        "/scenarios/paper-section5-saturated.toml"}) {
    const sim::Scenario sc = sim::load_scenario(kData + f);
    INFO(f);
    CHECK(fs::equivalent(sc.controller_path, kController));
    CHECK(sc.control.K_g == c.K_g);
    CHECK(sc.control.W_xi == c.W_xi);
    CHECK(sc.control.k7 == c.k7);
  }
  for (const auto& e : fs::directory_iterator(kData + "/campaigns")) {
    if (e.path().extension() != ".toml") continue;
    INFO(e.path());
    CHECK(fs::equivalent(campaign::load_campaign(e.path().string()).controller_path, kController));
  }
  const bounds::BoundsInput paper =
      bounds::load_bounds_input(kData + "/bounds/paper-section5.toml");
  for (const auto& e : fs::directory_iterator(kData + "/bounds")) {
    const bounds::BoundsInput b = bounds::load_bounds_input(e.path().string());
    INFO(e.path());
    if (b.gains.step1 == 22) {
      // A reference for controller (22) (no W_g, eps_g; K_g = diag(k, k, k3) of its own) states
      // the Sec. V class, the paper reference's class, number for number.
      CHECK(b.reference.u_r_max == paper.reference.u_r_max);
      CHECK(b.reference.u_r3_max == paper.reference.u_r3_max);
      CHECK(b.reference.eta_bar_max == paper.reference.eta_bar_max);
      CHECK(b.reference.eta_bar_dot_max == paper.reference.eta_bar_dot_max);
      continue;
    }
    CHECK(b.gains.step1 == c.step1);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        CHECK(b.gains.K_g[i][j] == c.K_g(i, j));
        CHECK(b.gains.W_g[i][j] == c.W_g(i, j));
      }
    // eps_g is read as the double one ulp above the decimal, as for an inline [control].
    CHECK(b.gains.eps_g == std::nextafter(c.eps_g, 1.0));
  }
}

TEST_CASE("a controller path resolves against the file that names it, not the working folder",
          "[control]") {
  const Tree t;
  t.put("controllers/mine.toml", controller_text());
  const std::string sc =
      t.put("scenarios/mine.toml", scenario_text("controller = \"../controllers/mine.toml\"\n"));
  const fs::path cwd = fs::current_path();
  fs::current_path(fs::temp_directory_path());  // the path must not depend on the cwd
  const sim::Scenario s = sim::load_scenario(sc);
  fs::current_path(cwd);
  CHECK(fs::equivalent(s.controller_path, t.root / "controllers/mine.toml"));

  // A gain changed in the controller file reaches the scenario.
  std::string text = controller_text();
  const auto at = text.find("k7 = 10.0");
  REQUIRE(at != std::string::npos);
  t.put("controllers/mine.toml", text.replace(at, 9, "k7 = 7.5"));
  CHECK(sim::load_scenario(sc).control.k7 == 7.5);
}

TEST_CASE("controller file errors are one line naming the file and the key", "[control]") {
  const Tree t;
  const std::string sc =
      t.put("scenarios/mine.toml", scenario_text("controller = \"../controllers/mine.toml\"\n"));
  const std::string ctl = (t.root / "controllers/mine.toml").string();
  // Missing file: the controller file's own path, as the reader reports any unreadable file.
  CHECK_THAT(error_of([&] { sim::load_scenario(sc); }), Catch::StartsWith(ctl + ": (file)"));

  auto with = [&](const std::string& from, const std::string& to) {
    std::string text = controller_text();
    const auto at = text.find(from);
    REQUIRE(at != std::string::npos);
    t.put("controllers/mine.toml", text.replace(at, from.size(), to));
    return error_of([&] { sim::load_scenario(sc); });
  };
  CHECK(with("k7 = 10.0", "k7 = 10.0\nk8 = 1.0") == ctl + ": control.k8: unknown key");
  CHECK(with("K_g = [1.0, 1.0, 1.0]", "K_g = [1.0, -1.0, 1.0]") ==
        ctl + ": control.K_g: must be positive definite");
  CHECK(with("step1 = 24", "step1 = 23") == ctl + ": control.step1: must be 22 or 24");
  CHECK(with("threshold = 0.1", "threshold = nan") ==
        ctl + ": switching.threshold: must be finite (got NaN or infinity)");
  CHECK(with("description = ", "params = \"x\"\ndescription = ") == ctl + ": params: unknown key");

  // Both a controller file and inline tables: which one holds would be a guess.
  t.put("controllers/mine.toml", controller_text());
  const std::string both =
      t.put("scenarios/both.toml", scenario_text("controller = \"../controllers/mine.toml\"\n") +
                                       "\n" + controller_text());
  CHECK_THAT(error_of([&] { sim::load_scenario(both); }),
             Catch::StartsWith(both + ": control: not allowed with controller = FILE"));
  CHECK(error_of([&] {
          sim::load_scenario(t.put("scenarios/num.toml", scenario_text("controller = 3\n")));
        }) == (t.root / "scenarios/num.toml").string() + ": controller: expected a string");
}

TEST_CASE("inline controller tables still give the same controller", "[control]") {
  // A self-contained scenario (the three tables in the file itself) reads as the shipped one.
  const Tree t;
  std::string ctl = controller_text();
  ctl = ctl.substr(ctl.find("[control]"));
  const std::string sc = t.put("scenarios/inline.toml", scenario_text("") + "\n" + ctl);
  const sim::Scenario a = sim::load_scenario(sc),
                      b = sim::load_scenario(kData + "/scenarios/paper-section5.toml");
  CHECK(a.controller_path.empty());
  CHECK(a.control.K_xi == b.control.K_xi);
  CHECK(a.control.eps_g == b.control.eps_g);
  CHECK(a.control.theta_A == b.control.theta_A);
  CHECK(a.control.sign_switch == b.control.sign_switch);
}

TEST_CASE("a campaign's record hash covers its controller file", "[control]") {
  // Records written with other gains must not be resumed: the hash changes with the file.
  const Tree t;
  t.put("controllers/mine.toml", controller_text());
  std::string text = io::read_file(kData + "/campaigns/friction.toml");
  const std::string line = "controller = \"../controllers/paper-section5.toml\"";
  const auto at = text.find(line);
  REQUIRE(at != std::string::npos);
  text.replace(at, line.size(), "controller = \"../controllers/mine.toml\"");
  const auto bline = text.find("bounds = ");
  REQUIRE(bline != std::string::npos);
  text.erase(bline, text.find('\n', bline) - bline + 1);  // no bounds file in the scratch tree
  const std::string c = t.put("campaigns/mine.toml", text);
  const auto h0 = campaign::load_campaign(c).hash;
  std::string ctl = controller_text();
  ctl.replace(ctl.find("k7 = 10.0"), 9, "k7 = 10.5");
  t.put("controllers/mine.toml", ctl);
  CHECK(campaign::load_campaign(c).hash != h0);
}
