#include "skateproof/cli/slice_file.hpp"

#include <toml++/toml.h>

#include <array>
#include <set>
#include <string>
#include <vector>

#include "skateproof/io/toml_check.hpp"

namespace skateproof::cli {
namespace {

// The shared `FILE: KEY: problem` helpers (io/toml_check.hpp).
using tomlcheck::fail;
using tomlcheck::integer;
using tomlcheck::number;

std::array<double, 2> pair(const std::string& file, const std::string& key, const toml::node& n,
                           const char* what) {
  const auto* a = n.as_array();
  if (!a || a->size() != 2) fail(file, key, std::string("expected ") + what);
  return {number(file, key + "[0]", *a->get(0)), number(file, key + "[1]", *a->get(1))};
}

// "epsI" or "epsI/epsJ", I, J ∈ 1..4.
certify::SliceAxis parse_axis(const std::string& file, const std::string& key,
                              const toml::node& n) {
  const auto* s = n.as_string();
  const char* kWant = "expected \"epsI\" or \"epsI/epsJ\" with I, J in 1..4";
  if (!s) fail(file, key, kWant);
  const std::string t = s->get();
  auto eps = [&](const std::string& u) {
    if (u.size() != 4 || u.compare(0, 3, "eps") != 0 || u[3] < '1' || u[3] > '4')
      fail(file, key, kWant + (" (got \"" + t + "\")"));
    return u[3] - '0';
  };
  certify::SliceAxis a;
  a.name = t;
  const auto slash = t.find('/');
  a.num = eps(t.substr(0, slash));
  if (slash != std::string::npos) {
    a.den = eps(t.substr(slash + 1));
    if (a.den == a.num) fail(file, key, "a ratio of an eps to itself");
  }
  return a;
}

}  // namespace

certify::Slice parse_slice(const std::string& text, const std::string& name) {
  const toml::table root = tomlcheck::parse_text(text, name);
  for (const auto& [k, v] : root) {
    const std::string s(k.str());
    if (s != "slice" && s != "refine") fail(name, s, "unknown key");
  }
  const auto* sl = root.get("slice") ? root.get("slice")->as_table() : nullptr;
  if (!sl) fail(name, "slice", "missing table");
  const std::set<std::string> keys{"x",       "x_range", "y",         "y_range", "eps1",
                                   "eps2",    "eps3",    "eps4",      "mu",      "sign_switch",
                                   "eta_bar", "mark",    "mark_label"};
  for (const auto& [k, v] : *sl)
    if (!keys.count(std::string(k.str())))
      fail(name, "slice." + std::string(k.str()), "unknown key");
  auto need = [&](const char* k) -> const toml::node& {
    if (!sl->get(k)) fail(name, std::string("slice.") + k, "missing key");
    return *sl->get(k);
  };

  certify::Slice s;
  s.source = name;
  s.x = parse_axis(name, "slice.x", need("x"));
  s.y = parse_axis(name, "slice.y", need("y"));
  if (s.y.num == s.x.num)
    fail(name, "slice.y", "sets eps" + std::to_string(s.y.num) + " like slice.x");
  for (const auto* a : {&s.x, &s.y}) {
    const std::string key = a == &s.x ? "slice.x" : "slice.y";
    if (a->den && (a->den == s.x.num || a->den == s.y.num))
      fail(name, key,
           "denominator eps" + std::to_string(a->den) + " must be a fixed parameter, not an axis");
  }
  for (auto* a : {&s.x, &s.y}) {
    const std::string key = a == &s.x ? "slice.x_range" : "slice.y_range";
    const auto r = pair(name, key, need(a == &s.x ? "x_range" : "y_range"), "[lo, hi]");
    if (!(r[0] < r[1])) fail(name, key, "needs lo < hi");
    a->lo = r[0], a->hi = r[1];
  }
  for (int i = 1; i <= 4; ++i) {
    const std::string k = "eps" + std::to_string(i), key = "slice." + k;
    const bool axis = i == s.x.num || i == s.y.num;
    if (axis) {
      if (sl->get(k)) fail(name, key, "set by an axis; remove it");
      continue;
    }
    s.eps[i - 1] = number(name, key, need(k.c_str()));
    if (s.eps[i - 1] == 0) fail(name, key, "must be non-zero");
  }
  const toml::node& mu = need("mu");
  std::vector<const toml::node*> mus;
  if (const auto* a = mu.as_array()) {
    for (std::size_t i = 0; i < a->size(); ++i) mus.push_back(a->get(i));
  } else {
    mus.push_back(&mu);
  }
  if (mus.empty()) fail(name, "slice.mu", "empty list");
  for (const auto* m : mus) {
    const auto* i = m->as_integer();
    if (!i || (i->get() != 0 && i->get() != 1)) fail(name, "slice.mu", "each value must be 0 or 1");
    s.mu.push_back(int(i->get()));
  }
  if (const auto* ss = sl->get("sign_switch")) {
    if (!ss->as_boolean()) fail(name, "slice.sign_switch", "expected true or false");
    s.sign_switch = ss->as_boolean()->get();
  }
  const auto eb = pair(name, "slice.eta_bar", need("eta_bar"), "[lo, hi]");
  if (!(eb[0] <= eb[1])) fail(name, "slice.eta_bar", "needs lo <= hi");
  s.domain = model::Domain{eb[0], eb[1]};
  if (const auto* m = sl->get("mark")) s.mark = pair(name, "slice.mark", *m, "[x, y]");
  if (const auto* ml = sl->get("mark_label")) {
    if (!ml->as_string()) fail(name, "slice.mark_label", "expected a string");
    if (!s.mark) fail(name, "slice.mark_label", "needs slice.mark");
    s.mark_label = ml->as_string()->get();
  }

  if (const auto* rn = root.get("refine")) {
    const auto* rt = rn->as_table();
    if (!rt) fail(name, "refine", "expected a table");
    for (const auto& [k, v] : *rt) {
      const std::string kk(k.str());
      if (kk != "initial_depth" && kk != "max_depth" && kk != "max_boxes")
        fail(name, "refine." + kk, "unknown key");
    }
    if (const auto* n = rt->get("max_depth")) {
      const long long d = integer(name, "refine.max_depth", *n);
      if (d < 1 || d > 20) fail(name, "refine.max_depth", "expected an integer in [1, 20]");
      s.max_depth = int(d);
    }
    if (const auto* n = rt->get("initial_depth")) {
      const long long d = integer(name, "refine.initial_depth", *n);
      if (d < 0 || d > 10) fail(name, "refine.initial_depth", "expected an integer in [0, 10]");
      s.initial_depth = int(d);
    }
    if (const auto* n = rt->get("max_boxes")) {
      const long long b = integer(name, "refine.max_boxes", *n);
      if (b < 1) fail(name, "refine.max_boxes", "must be positive");
      s.max_boxes = std::uint64_t(b);
    }
  }
  if (s.initial_depth > s.max_depth) fail(name, "refine.initial_depth", "exceeds refine.max_depth");
  return s;
}

certify::Slice load_slice(const std::string& path) {
  return parse_slice(tomlcheck::read_text(path), path);
}

}  // namespace skateproof::cli
