#include "skateproof/model/grid.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>
#include <toml++/toml.h>

#include "skateproof/io/decimal.hpp"
#include "skateproof/io/toml_check.hpp"

namespace skateproof::model {
namespace {

constexpr std::size_t kMaxSets = 1'000'000;

// The shared `FILE: KEY: problem` helpers (io/toml_check.hpp).
using tomlcheck::fail;
using tomlcheck::number;

// A number, a list of numbers, or {start, stop, count} (count ≥ 1 points, both ends included).
std::vector<double> axis(const std::string& file, const std::string& key, const toml::node& n) {
  std::vector<double> v;
  if (const auto* a = n.as_array()) {
    for (std::size_t i = 0; i < a->size(); ++i)
      v.push_back(number(file, key + "[" + std::to_string(i) + "]", *a->get(i)));
  } else if (const auto* t = n.as_table()) {
    for (const auto& [k, x] : *t) {
      const std::string s(k.str());
      if (s != "start" && s != "stop" && s != "count") fail(file, key + "." + s, "unknown key");
    }
    for (const char* k : {"start", "stop", "count"})
      if (!t->get(k)) fail(file, key + "." + k, "missing key");
    const double a0 = number(file, key + ".start", *t->get("start"));
    const double b0 = number(file, key + ".stop", *t->get("stop"));
    const auto* c = t->get("count")->as_integer();
    if (!c || c->get() < 1 || c->get() > 100000)
      fail(file, key + ".count", "expected an integer in [1, 100000]");
    const auto count = static_cast<std::size_t>(c->get());
    if (count == 1 && a0 != b0) fail(file, key + ".count", "count 1 needs start == stop");
    for (std::size_t i = 0; i < count; ++i)
      v.push_back(count == 1       ? a0
                  : i + 1 == count ? b0
                                   : a0 + (b0 - a0) * double(i) / double(count - 1));
  } else {
    v.push_back(number(file, key, n));
  }
  if (v.empty()) fail(file, key, "empty list");
  // A repeated value (mu = [0, 0], eps3 = [0.8, 0.8], or {start, stop, count} whose points
  // coincide) would certify and list the same sets twice.
  std::vector<double> sorted = v;
  std::sort(sorted.begin(), sorted.end());
  if (const auto d = std::adjacent_find(sorted.begin(), sorted.end()); d != sorted.end())
    fail(file, key, "duplicate value " + io::shortest(*d) + " (each value at most once)");
  return v;
}

}  // namespace

std::vector<Params> parse_grid(const std::string& text, const std::string& name) {
  const toml::table root = tomlcheck::parse_text(text, name);
  for (const auto& [k, v] : root) {
    const std::string s(k.str());
    if (s != "plant" && s != "grid") fail(name, s, "unknown key");
  }
  const auto* plant = root.get("plant") ? root.get("plant")->as_table() : nullptr;
  if (!plant) fail(name, "plant", "missing table");
  const auto* grid = root.get("grid") ? root.get("grid")->as_table() : nullptr;
  if (!grid) fail(name, "grid", "missing table");

  PlantParams pl;
  const std::set<std::string> plant_keys{"m", "l", "J", "Jb"};
  for (const auto& [k, v] : *plant)
    if (!plant_keys.count(std::string(k.str())))
      fail(name, "plant." + std::string(k.str()), "unknown key");
  double* slots[] = {&pl.m, &pl.l, &pl.J, &pl.Jb};
  int si = 0;
  for (const char* k : {"m", "l", "J", "Jb"}) {
    const std::string key = std::string("plant.") + k;
    if (!plant->get(k)) fail(name, key, "missing key");
    *slots[si] = number(name, key, *plant->get(k));
    if (!(*slots[si] > 0)) fail(name, key, "must be positive");
    ++si;
  }

  const std::set<std::string> grid_keys{"eps1", "eps2", "eps3",        "eps4",   "eps5",
                                        "eps6", "mu",   "sign_switch", "eta_bar"};
  for (const auto& [k, v] : *grid)
    if (!grid_keys.count(std::string(k.str())))
      fail(name, "grid." + std::string(k.str()), "unknown key");
  std::vector<std::vector<double>> eps(6);
  for (int i = 0; i < 6; ++i) {
    const std::string k = "eps" + std::to_string(i + 1), key = "grid." + k;
    if (!grid->get(k)) fail(name, key, "missing key");
    eps[i] = axis(name, key, *grid->get(k));
    for (double x : eps[i])
      if (x == 0) fail(name, key, "must be non-zero");
  }
  std::vector<int> mus;
  if (!grid->get("mu")) fail(name, "grid.mu", "missing key");
  for (double x : axis(name, "grid.mu", *grid->get("mu"))) {
    if (x != 0 && x != 1) fail(name, "grid.mu", "each value must be 0 or 1");
    mus.push_back(static_cast<int>(x));
  }
  bool sign_switch = false;
  if (const auto* s = grid->get("sign_switch")) {
    if (!s->as_boolean()) fail(name, "grid.sign_switch", "expected true or false");
    sign_switch = s->as_boolean()->get();
  }
  // eta_bar: [lo, hi] or a list of such ranges.
  std::vector<Domain> etas;
  const auto* eb = grid->get("eta_bar") ? grid->get("eta_bar")->as_array() : nullptr;
  if (!eb) fail(name, "grid.eta_bar", "expected [lo, hi] or a list of [lo, hi]");
  auto range = [&](const toml::array& a, const std::string& key) {
    if (a.size() != 2) fail(name, key, "expected [lo, hi]");
    Domain d{number(name, key + "[0]", *a.get(0)), number(name, key + "[1]", *a.get(1))};
    if (!(d.eta_lo <= d.eta_hi)) fail(name, key, "needs lo <= hi");
    return d;
  };
  if (!eb->empty() && eb->get(0)->as_array()) {
    for (std::size_t i = 0; i < eb->size(); ++i) {
      const std::string key = "grid.eta_bar[" + std::to_string(i) + "]";
      const auto* r = eb->get(i)->as_array();
      if (!r) fail(name, key, "expected [lo, hi]");
      etas.push_back(range(*r, key));
    }
    // A repeated range would repeat its sets, as a repeated value does (axis above).
    std::vector<std::size_t> order(etas.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    const auto key = [&](std::size_t i) { return std::pair(etas[i].eta_lo, etas[i].eta_hi); };
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return key(a) < key(b) || (key(a) == key(b) && a < b);
    });
    for (std::size_t i = 1; i < order.size(); ++i)
      if (key(order[i]) == key(order[i - 1]))
        fail(name, "grid.eta_bar[" + std::to_string(order[i]) + "]",
             "the same range as grid.eta_bar[" + std::to_string(order[i - 1]) +
                 "] (each range at most once)");
  } else {
    etas.push_back(range(*eb, "grid.eta_bar"));
  }

  std::size_t total = mus.size() * etas.size();
  for (const auto& e : eps) {
    if (total > kMaxSets / e.size()) fail(name, "grid", "more than 1000000 sets");
    total *= e.size();
  }
  std::vector<Params> out;
  out.reserve(total);
  for (double e1 : eps[0])
    for (double e2 : eps[1])
      for (double e3 : eps[2])
        for (double e4 : eps[3])
          for (double e5 : eps[4])
            for (double e6 : eps[5])
              for (int mu : mus)
                for (const Domain& d : etas) {
                  Params p;
                  p.source = name + "#" + std::to_string(out.size());
                  p.plant = pl;
                  p.transverse = TransverseConfig{e1, e2, e3, e4, e5, e6, {mu}, sign_switch};
                  p.domain = d;
                  out.push_back(std::move(p));
                }
  return out;
}

std::vector<Params> load_grid(const std::string& path) {
  return parse_grid(tomlcheck::read_text(path), path);
}

}  // namespace skateproof::model
