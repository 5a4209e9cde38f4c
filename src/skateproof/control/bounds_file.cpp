#include "skateproof/control/bounds_file.hpp"

#include <cmath>
#include <cstddef>
#include <limits>

#include "skateproof/control/controller_file.hpp"
#include "skateproof/io/toml_check.hpp"

namespace skateproof::bounds {

namespace {

using tomlcheck::fail;
/// A class bound read from decimal text: the double one ulp above, so that the value meant
/// by the text is certainly below it.
double up_one_ulp(double x) { return std::nextafter(x, std::numeric_limits<double>::infinity()); }

Mat3 gain_matrix(const std::string& file, const toml::table& t, const std::string& name) {
  const std::string key = "control." + name;
  const toml::node& n = tomlcheck::require(file, t, "control", name);
  const auto* a = n.as_array();
  if (!a || a->size() != 3) fail(file, key, "expected 3 numbers (diagonal) or 3 rows of 3");
  Mat3 m{};
  for (std::size_t i = 0; i < 3; ++i) {
    if (const auto* row = (*a)[i].as_array()) {
      if (row->size() != 3) fail(file, key, "each row needs 3 numbers");
      for (std::size_t j = 0; j < 3; ++j) m[i][j] = tomlcheck::number(file, key, (*row)[j]);
    } else {
      m[i][i] = tomlcheck::number(file, key, (*a)[i]);
    }
  }
  return m;
}

double nonneg(const std::string& file, const toml::table& t, const std::string& name) {
  const double x = tomlcheck::require_number(file, t, "reference_class", name);
  if (x < 0) fail(file, "reference_class." + name, "must be non-negative");
  return x;
}

}  // namespace

BoundsInput load_bounds_input(const std::string& path) {
  return parse_bounds_input(tomlcheck::read_text(path), path);
}

BoundsInput parse_bounds_input(const std::string& text, const std::string& path) {
  const toml::table root = tomlcheck::parse_text(text, path);
  tomlcheck::reject_unknown(path, root, "",
                            {"description", "reference_class", "controller", "control"});
  BoundsInput in;
  in.source = path;
  if (const toml::node* d = root.get("description")) {
    if (!d->as_string()) fail(path, "description", "expected a string");
    in.description = d->as_string()->get();
  }
  const toml::table& rc = tomlcheck::require_table(path, root, "", "reference_class");
  tomlcheck::reject_unknown(path, rc, "reference_class",
                            {"u_r_max", "u_r3_max", "eta_bar_max", "eta_bar_dot_max"});
  ReferenceClass& r = in.reference;
  r.u_r_max = nonneg(path, rc, "u_r_max");
  r.u_r3_max = rc.get("u_r3_max") ? nonneg(path, rc, "u_r3_max") : r.u_r_max;
  if (r.u_r3_max > r.u_r_max) fail(path, "reference_class.u_r3_max", "exceeds u_r_max");
  r.eta_bar_max = nonneg(path, rc, "eta_bar_max");
  r.eta_bar_dot_max = nonneg(path, rc, "eta_bar_dot_max");
  r.u_r_max = up_one_ulp(r.u_r_max);
  r.u_r3_max = up_one_ulp(r.u_r3_max);
  r.eta_bar_dot_max = up_one_ulp(r.eta_bar_dot_max);

  if (root.get("controller")) {
    // The step-1 gains of the controller file the scenarios and campaigns use (one source).
    ControlConfig c;
    controller_of(path, root, c);
    in.gains.step1 = c.step1;
    for (std::size_t i = 0; i < 3; ++i)
      for (std::size_t j = 0; j < 3; ++j) {
        in.gains.K_g[i][j] = c.K_g(i, j);
        in.gains.W_g[i][j] = c.step1 == 24 ? c.W_g(i, j) : double(i == j);
      }
    if (c.step1 == 24) in.gains.eps_g = up_one_ulp(c.eps_g);
    return in;
  }
  const toml::table& ct = tomlcheck::require_table(path, root, "", "control");
  tomlcheck::reject_unknown(path, ct, "control", {"step1", "K_g", "W_g", "eps_g"});
  const long long s =
      tomlcheck::integer(path, "control.step1", tomlcheck::require(path, ct, "control", "step1"));
  if (s != 22 && s != 24) fail(path, "control.step1", "expected 22 or 24");
  in.gains.step1 = static_cast<int>(s);
  in.gains.K_g = gain_matrix(path, ct, "K_g");
  if (in.gains.step1 == 24) {
    in.gains.W_g = gain_matrix(path, ct, "W_g");
    in.gains.eps_g = tomlcheck::require_number(path, ct, "control", "eps_g");
    if (!(in.gains.eps_g > 0)) fail(path, "control.eps_g", "must be positive");
    in.gains.eps_g = up_one_ulp(in.gains.eps_g);
  } else {
    if (ct.get("W_g")) fail(path, "control.W_g", "only used by step1 = 24");
    if (ct.get("eps_g")) fail(path, "control.eps_g", "only used by step1 = 24");
    for (std::size_t i = 0; i < 3; ++i) in.gains.W_g[i][i] = 1.0;
  }
  return in;
}

}  // namespace skateproof::bounds
