#include "skateproof/model/params.hpp"

#include <cmath>
#include <set>
#include <toml++/toml.h>

#include "skateproof/io/toml_check.hpp"

namespace skateproof::model {
namespace {

using tomlcheck::fail;
using tomlcheck::reject_unknown;
using tomlcheck::require_number;

const toml::table& require_table(const std::string& file, const toml::table& root,
                                 const std::string& name) {
  return tomlcheck::require_table(file, root, "", name);
}

double finite_number(const std::string& file, const std::string& key, const toml::node& n) {
  return tomlcheck::number(file, key, n);
}

double positive(const std::string& file, const std::string& key, double x) {
  if (!(x > 0)) fail(file, key, "must be positive");
  return x;
}

double nonzero(const std::string& file, const std::string& key, double x) {
  if (x == 0) fail(file, key, "must be non-zero");
  return x;
}

}  // namespace

Params load_params(const std::string& path) {
  return parse_params(tomlcheck::read_text(path), path);
}

Params parse_params(const std::string& text, const std::string& path) {
  const toml::table root = tomlcheck::parse_text(text, path);
  reject_unknown(path, root, "", {"plant", "transverse", "domain", "gate"});
  Params p;
  p.source = path;

  const toml::table& plant = require_table(path, root, "plant");
  reject_unknown(path, plant, "plant", {"m", "l", "J", "Jb"});
  p.plant.m = positive(path, "plant.m", require_number(path, plant, "plant", "m"));
  p.plant.l = positive(path, "plant.l", require_number(path, plant, "plant", "l"));
  p.plant.J = positive(path, "plant.J", require_number(path, plant, "plant", "J"));
  p.plant.Jb = positive(path, "plant.Jb", require_number(path, plant, "plant", "Jb"));

  const toml::table& tr = require_table(path, root, "transverse");
  reject_unknown(path, tr, "transverse",
                 {"eps1", "eps2", "eps3", "eps4", "eps5", "eps6", "mu", "sign_switch"});
  auto eps = [&](const char* name) {
    const std::string key = std::string("transverse.") + name;
    return nonzero(path, key, require_number(path, tr, "transverse", name));
  };
  p.transverse.eps1 = eps("eps1");
  p.transverse.eps2 = eps("eps2");
  p.transverse.eps3 = eps("eps3");
  p.transverse.eps4 = eps("eps4");
  p.transverse.eps5 = eps("eps5");
  p.transverse.eps6 = eps("eps6");

  const toml::node* mu = tr.get("mu");
  if (!mu) fail(path, "transverse.mu", "missing key");
  const toml::array* mu_arr = mu->as_array();
  if (!mu_arr) fail(path, "transverse.mu", "expected an array of 0 and/or 1");
  if (mu_arr->empty()) fail(path, "transverse.mu", "must not be empty");
  for (const auto& e : *mu_arr) {
    const auto* i = e.as_integer();
    if (!i) fail(path, "transverse.mu", "expected integers 0 or 1");
    if (i->get() != 0 && i->get() != 1) fail(path, "transverse.mu", "values must be 0 or 1");
    const int v = static_cast<int>(i->get());
    for (int seen : p.transverse.mu)
      if (seen == v) fail(path, "transverse.mu", "duplicate value");
    p.transverse.mu.push_back(v);
  }
  const toml::node* ss = tr.get("sign_switch");
  if (!ss) fail(path, "transverse.sign_switch", "missing key");
  const auto* ssb = ss->as_boolean();
  if (!ssb) fail(path, "transverse.sign_switch", "expected true or false");
  p.transverse.sign_switch = ssb->get();

  const toml::table& dom = require_table(path, root, "domain");
  reject_unknown(path, dom, "domain", {"eta_bar"});
  const toml::node* eb = dom.get("eta_bar");
  if (!eb) fail(path, "domain.eta_bar", "missing key");
  const toml::array* eba = eb->as_array();
  if (!eba || eba->size() != 2) fail(path, "domain.eta_bar", "expected [lo, hi]");
  p.domain.eta_lo = finite_number(path, "domain.eta_bar", *eba->get(0));
  p.domain.eta_hi = finite_number(path, "domain.eta_bar", *eba->get(1));
  if (p.domain.eta_lo > p.domain.eta_hi) fail(path, "domain.eta_bar", "reversed range (lo > hi)");

  if (const toml::node* g = root.get("gate")) {
    const toml::table* gt = g->as_table();
    if (!gt) fail(path, "gate", "expected a table");
    reject_unknown(path, *gt, "gate", {"min_margin", "appendix", "reference"});
    if (const toml::node* mm = gt->get("min_margin")) {
      p.min_margin = finite_number(path, "gate.min_margin", *mm);
      if (p.min_margin < 0) fail(path, "gate.min_margin", "must be non-negative");
    }
    if (const toml::node* a = gt->get("appendix")) {
      if (!a->as_string() || a->as_string()->get() != "proven")
        fail(path, "gate.appendix", "expected \"proven\" (the only regime check can require)");
      p.gate_appendix_proven = true;
    }
    if (const toml::node* r = gt->get("reference")) {
      if (!p.gate_appendix_proven)
        fail(path, "gate.reference", "only used with appendix = \"proven\"");
      if (!r->as_string() || r->as_string()->get().empty())
        fail(path, "gate.reference", "expected a bounds reference file (data/bounds/*.toml)");
      p.gate_reference = tomlcheck::resolve_path(path, r->as_string()->get());
    }
  }
  return p;
}

bool condition_38(double eps1, double eps2, double eps3, double eps4) {
  const double a1 = std::fabs(eps1), a2 = std::fabs(eps2), a3 = std::fabs(eps3),
               a4 = std::fabs(eps4);
  if (a1 == 0 || a2 == 0 || a3 == 0 || a4 == 0) return false;
  if (!(a3 > 4.0 / 3.0 * a1)) return false;
  const double den = 2.0 * (3.0 / a1 - 4.0 / a3);
  if (!(den > 0)) return false;
  return a4 > a2 / den;
}

}  // namespace skateproof::model
