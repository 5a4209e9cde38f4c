#include "skateproof/design/spec.hpp"

#include <sstream>
#include <toml++/toml.h>

#include "skateproof/io/toml_check.hpp"

namespace skateproof::design {
namespace {

using tomlcheck::fail;

const char* const kEps[6] = {"eps1", "eps2", "eps3", "eps4", "eps5", "eps6"};

Range read_range(const std::string& file, const std::string& key, const toml::node& n) {
  if (const toml::array* a = n.as_array()) {
    if (a->size() != 2) fail(file, key, "expected a number or a range [lo, hi]");
    Range r{tomlcheck::number(file, key, *a->get(0)), tomlcheck::number(file, key, *a->get(1))};
    if (!(r.lo > 0)) fail(file, key, "a searched range must be positive: [lo, hi] with 0 < lo");
    if (!(r.hi > r.lo)) fail(file, key, "a searched range needs lo < hi (a fixed value: a number)");
    return r;
  }
  const double x = tomlcheck::number(file, key, n);
  if (x == 0) fail(file, key, "must be non-zero");
  return Range{x, x};
}

long long whole(const std::string& file, const toml::table& t, const std::string& name,
                long long dflt, long long lo, long long hi) {
  const toml::node* n = t.get(name);
  if (!n) return dflt;
  const std::string key = "search." + name;
  const long long v = tomlcheck::integer(file, key, *n);
  if (v < lo || v > hi)
    fail(file, key, "must be from " + std::to_string(lo) + " to " + std::to_string(hi));
  return v;
}

}  // namespace

Spec load_spec(const std::string& path) { return parse_spec(tomlcheck::read_text(path), path); }

Spec parse_spec(const std::string& text, const std::string& path) {
  const toml::table root = tomlcheck::parse_text(text, path);
  tomlcheck::reject_unknown(path, root, "",
                            {"description", "bounds", "compare", "objectives", "plant",
                             "transverse", "domain", "constraints", "search"});
  Spec s;
  s.source = path;
  if (const toml::node* d = root.get("description")) {
    if (!d->as_string()) fail(path, "description", "expected a string");
    s.description = d->as_string()->get();
  }
  // The eps: a number or a range each; the parameter-file reader then checks plant, mu,
  // sign_switch and domain on a copy whose eps are the ranges' lower ends (its messages name
  // the same keys as this file).
  const toml::table& tr = tomlcheck::require_table(path, root, "", "transverse");
  toml::table params;
  toml::table tr_copy = tr;
  for (int i = 0; i < 6; ++i) {
    const std::string key = std::string("transverse.") + kEps[i];
    s.eps[std::size_t(i)] =
        read_range(path, key, tomlcheck::require(path, tr, "transverse", kEps[i]));
    tr_copy.insert_or_assign(kEps[i], s.eps[std::size_t(i)].lo);
  }
  for (const char* t : {"plant", "domain"})
    if (const toml::node* n = root.get(t)) params.insert(t, *n);
  params.insert("transverse", tr_copy);
  std::ostringstream os;
  os << params;
  s.base = model::parse_params(os.str(), path);

  const std::string b = tomlcheck::require_string(path, root, "", "bounds");
  s.bounds_path = tomlcheck::resolve_path(path, b);
  s.bounds = bounds::load_bounds_input(s.bounds_path);
  if (s.bounds.gains.step1 != 24)
    fail(path, "bounds", "the design search needs controller (24) (its certificate records)");

  if (const toml::node* n = root.get("compare")) {
    const toml::array* a = n->as_array();
    if (!a) fail(path, "compare", "expected a list of parameter files");
    for (const auto& e : *a) {
      const auto* w = e.as_string();
      if (!w || w->get().empty()) fail(path, "compare", "expected a list of parameter files");
      s.compare.push_back(tomlcheck::resolve_path(path, w->get()));
    }
  }
  if (const toml::node* o = root.get("objectives")) {
    const toml::array* a = o->as_array();
    if (!a || a->empty()) fail(path, "objectives", "expected a list of \"limsup_g\", \"margin\"");
    s.objectives = Objectives{false, false};
    for (const auto& e : *a) {
      const auto* w = e.as_string();
      const std::string v = w ? w->get() : std::string();
      if (v == "limsup_g") {
        s.objectives.limsup_g = true;
      } else if (v == "margin") {
        s.objectives.margin = true;
      } else if (v == "effort") {
        fail(path, "objectives",
             "\"effort\": no proven bound on the control inputs is derived (docs/design.md)");
      } else {
        fail(path, "objectives",
             "expected \"limsup_g\" or \"margin\", got " + (w ? v : "a non-string"));
      }
    }
    if (!s.objectives.limsup_g) fail(path, "objectives", "must include \"limsup_g\"");
  }

  const toml::table& c = tomlcheck::require_table(path, root, "", "constraints");
  tomlcheck::reject_unknown(path, c, "constraints",
                            {"min_margin", "rho", "max_inv_Hg", "min_det_Hxi"});
  Constraints& k = s.constraints;
  k.min_margin = tomlcheck::optional_number(path, c, "constraints", "min_margin", 0);
  if (k.min_margin < 0) fail(path, "constraints.min_margin", "must be non-negative");
  k.rho = tomlcheck::require_number(path, c, "constraints", "rho");
  if (!(k.rho > 0 && k.rho < 1)) fail(path, "constraints.rho", "must be > 0 and < 1");
  if (c.get("max_inv_Hg")) {
    k.max_inv_Hg = tomlcheck::require_number(path, c, "constraints", "max_inv_Hg");
    if (!(*k.max_inv_Hg > 0)) fail(path, "constraints.max_inv_Hg", "must be positive");
  }
  k.min_det_Hxi = tomlcheck::optional_number(path, c, "constraints", "min_det_Hxi", 0);
  if (k.min_det_Hxi < 0) fail(path, "constraints.min_det_Hxi", "must be non-negative");

  if (const toml::node* n = root.get("search")) {
    const toml::table* t = n->as_table();
    if (!t) fail(path, "search", "expected a table");
    tomlcheck::reject_unknown(path, *t, "search",
                              {"grid", "rounds", "eps5_steps", "max_boxes", "certify_max_boxes"});
    SearchSettings& g = s.search;
    g.grid = int(whole(path, *t, "grid", g.grid, 2, 17));
    g.rounds = int(whole(path, *t, "rounds", g.rounds, 0, 8));
    g.eps5_steps = int(whole(path, *t, "eps5_steps", g.eps5_steps, 1, 10'000));
    g.max_boxes =
        std::uint64_t(whole(path, *t, "max_boxes", (long long)g.max_boxes, 1, 1'000'000'000));
    g.certify_max_boxes = std::uint64_t(
        whole(path, *t, "certify_max_boxes", (long long)g.certify_max_boxes, 1, 1'000'000'000));
  }
  return s;
}

}  // namespace skateproof::design
