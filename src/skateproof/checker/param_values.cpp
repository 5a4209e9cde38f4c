#include "skateproof/checker/param_values.hpp"

#include <toml++/toml.h>

#include <cmath>
#include <initializer_list>

#include "skateproof/checker/toml_values.hpp"
#include "skateproof/io/error.hpp"
#include "skateproof/io/toml_check.hpp"

namespace skateproof::checker {
namespace {

using values::fail;
using values::real;

void only(const std::string& file, const toml::table& t, const std::string& prefix,
          std::initializer_list<const char*> keys) {
  for (const auto& [k, v] : t) {
    bool known = false;
    for (const char* name : keys) known = known || k.str() == name;
    if (!known)
      fail(file, prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str()),
           "unknown key");
  }
}

const toml::table& table(const std::string& file, const toml::table& root, const char* name) {
  const toml::node* n = root.get(name);
  if (!n) fail(file, name, "missing table");
  const toml::table* t = n->as_table();
  if (!t) fail(file, name, "expected a table");
  return *t;
}

}  // namespace

ParamValues read_param_values(const std::string& path) {
  // The library's one TOML parse path (io/ is the one layer the checker may use): its size
  // limit, key-depth guard and syntax message.
  toml::table root;
  try {
    root = tomlcheck::parse(path);
  } catch (const InputError& e) {
    throw ParamsFileError(e.what());
  }
  only(path, root, "", {"plant", "transverse", "domain", "gate"});
  ParamValues v;
  const toml::table& plant = table(path, root, "plant");
  only(path, plant, "plant", {"m", "l", "J", "Jb"});
  v.m = real(path, "plant.m", plant.get("m"));
  v.l = real(path, "plant.l", plant.get("l"));
  v.J = real(path, "plant.J", plant.get("J"));
  v.Jb = real(path, "plant.Jb", plant.get("Jb"));

  const toml::table& tr = table(path, root, "transverse");
  only(path, tr, "transverse",
       {"eps1", "eps2", "eps3", "eps4", "eps5", "eps6", "mu", "sign_switch"});
  for (int i = 0; i < 6; ++i) {
    const std::string name = "eps" + std::to_string(i + 1);
    v.eps[static_cast<std::size_t>(i)] = real(path, "transverse." + name, tr.get(name));
  }
  const toml::array* mu = tr.get("mu") ? tr.get("mu")->as_array() : nullptr;
  if (!mu) fail(path, "transverse.mu", "expected an array of 0 and/or 1");
  for (const auto& e : *mu) {
    const auto* i = e.as_integer();
    if (!i || (i->get() != 0 && i->get() != 1)) fail(path, "transverse.mu", "expected 0 or 1");
    v.mu.push_back(static_cast<int>(i->get()));
  }
  const toml::node* ss = tr.get("sign_switch");
  if (!ss || !ss->as_boolean()) fail(path, "transverse.sign_switch", "expected true or false");
  v.sign_switch = ss->as_boolean()->get();

  const toml::table& dom = table(path, root, "domain");
  only(path, dom, "domain", {"eta_bar"});
  const toml::array* eb = dom.get("eta_bar") ? dom.get("eta_bar")->as_array() : nullptr;
  if (!eb || eb->size() != 2) fail(path, "domain.eta_bar", "expected [lo, hi]");
  v.eta_lo = real(path, "domain.eta_bar", eb->get(0));
  v.eta_hi = real(path, "domain.eta_bar", eb->get(1));

  if (const toml::node* g = root.get("gate")) {
    const toml::table* gt = g->as_table();
    if (!gt) fail(path, "gate", "expected a table");
    // appendix and reference name what `check` also requires (the certificate's values do
    // not include them): allowed, not read.
    only(path, *gt, "gate", {"min_margin", "appendix", "reference"});
    if (gt->get("min_margin")) v.min_margin = real(path, "gate.min_margin", gt->get("min_margin"));
  }
  return v;
}

}  // namespace skateproof::checker
