#include "skateproof/control/controller_file.hpp"

#include <Eigen/Cholesky>
#include <vector>

#include "skateproof/io/toml_check.hpp"

namespace skateproof {
namespace {

using tomlcheck::fail;

// A 3×3 gain: either its diagonal [a, b, c] or three rows [[..], [..], [..]].
Eigen::Matrix3d gain_matrix(const std::string& file, const toml::table& t,
                            const std::string& prefix, const std::string& name, bool symmetric) {
  const std::string key = prefix + "." + name;
  const toml::node& n = tomlcheck::require(file, t, prefix, name);
  const toml::array* a = n.as_array();
  if (!a || a->size() != 3) fail(file, key, "expected a diagonal [a, b, c] or a 3×3 array of rows");
  Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
  if (a->get(0)->is_array()) {
    for (int i = 0; i < 3; ++i) {
      const auto row = number_array(file, key + "[" + std::to_string(i) + "]", *a->get(i), 3);
      for (int j = 0; j < 3; ++j) m(i, j) = row[j];
    }
  } else {
    const auto d = number_array(file, key, n, 3);
    for (int i = 0; i < 3; ++i) m(i, i) = d[i];
  }
  if (symmetric && !m.isApprox(m.transpose(), 0.0)) fail(file, key, "must be symmetric");
  const Eigen::Matrix3d sym = 0.5 * (m + m.transpose());
  Eigen::LLT<Eigen::Matrix3d> llt(sym);
  if (llt.info() != Eigen::Success) fail(file, key, "must be positive definite");
  return m;
}

double positive(const std::string& file, const std::string& key, double x) {
  if (!(x > 0)) fail(file, key, "must be positive");
  return x;
}

bool boolean(const std::string& file, const toml::table& t, const std::string& prefix,
             const std::string& name) {
  const toml::node& n = tomlcheck::require(file, t, prefix, name);
  const auto* b = n.as_boolean();
  if (!b) fail(file, prefix + "." + name, "expected true or false");
  return b->get();
}

int choice(const std::string& file, const toml::table& t, const std::string& prefix,
           const std::string& name, int a, int b) {
  const std::string key = prefix + "." + name;
  const long long v = tomlcheck::integer(file, key, tomlcheck::require(file, t, prefix, name));
  if (v != a && v != b)
    fail(file, key, "must be " + std::to_string(a) + " or " + std::to_string(b));
  return static_cast<int>(v);
}

}  // namespace

std::vector<double> number_array(const std::string& file, const std::string& key,
                                 const toml::node& n, std::size_t size) {
  const toml::array* a = n.as_array();
  if (!a || a->size() != size)
    fail(file, key, "expected an array of " + std::to_string(size) + " numbers");
  std::vector<double> v;
  for (std::size_t i = 0; i < size; ++i)
    v.push_back(tomlcheck::number(file, key + "[" + std::to_string(i) + "]", *a->get(i)));
  return v;
}

void parse_controller_tables(const std::string& path, const toml::table& root, ControlConfig& c) {
  // [control]
  const toml::table& ct = tomlcheck::require_table(path, root, "", "control");
  tomlcheck::reject_unknown(
      path, ct, "control",
      {"step1", "step2", "K_g", "W_g", "eps_g", "K_xi", "W_xi", "eps_xi", "k7"});
  c.step1 = choice(path, ct, "control", "step1", 22, 24);
  c.step2 = choice(path, ct, "control", "step2", 32, 33);
  c.K_g = gain_matrix(path, ct, "control", "K_g", false);
  c.K_xi = gain_matrix(path, ct, "control", "K_xi", false);
  c.W_g = gain_matrix(path, ct, "control", "W_g", true);
  c.W_xi = gain_matrix(path, ct, "control", "W_xi", true);
  c.eps_g =
      positive(path, "control.eps_g", tomlcheck::require_number(path, ct, "control", "eps_g"));
  c.eps_xi =
      positive(path, "control.eps_xi", tomlcheck::require_number(path, ct, "control", "eps_xi"));
  c.k7 = tomlcheck::require_number(path, ct, "control", "k7");
  if (c.k7 < 0) fail(path, "control.k7", "must be non-negative");

  // [switching]
  const toml::table& sw = tomlcheck::require_table(path, root, "", "switching");
  tomlcheck::reject_unknown(path, sw, "switching", {"threshold", "mu_low", "mu_high", "sign"});
  c.threshold = tomlcheck::require_number(path, sw, "switching", "threshold");
  if (c.threshold < 0) fail(path, "switching.threshold", "must be non-negative");
  c.mu_low = choice(path, sw, "switching", "mu_low", 0, 1);
  c.mu_high = choice(path, sw, "switching", "mu_high", 0, 1);
  c.sign_switch = boolean(path, sw, "switching", "sign");

  // [filters]
  const toml::table& fl = tomlcheck::require_table(path, root, "", "filters");
  tomlcheck::reject_unknown(
      path, fl, "filters",
      {"eta_star_reg", "eta_damping", "eta_stiffness", "theta_gain", "theta_rate"});
  auto pos = [&](const toml::table& t, const char* table, const char* name) {
    return positive(path, std::string(table) + "." + name,
                    tomlcheck::require_number(path, t, table, name));
  };
  c.eta_reg = pos(fl, "filters", "eta_star_reg");
  c.eta_a = pos(fl, "filters", "eta_damping");
  c.eta_b = pos(fl, "filters", "eta_stiffness");
  c.theta_A = pos(fl, "filters", "theta_gain");
  c.theta_B = pos(fl, "filters", "theta_rate");
}

void load_controller_file(const std::string& path, ControlConfig& c) {
  const toml::table root = tomlcheck::parse(path);
  tomlcheck::reject_unknown(path, root, "", {"description", "control", "switching", "filters"});
  if (const toml::node* d = root.get("description"))
    if (!d->as_string()) fail(path, "description", "expected a string");
  parse_controller_tables(path, root, c);
}

std::string controller_of(const std::string& path, const toml::table& root, ControlConfig& c) {
  if (!root.get("controller")) {
    parse_controller_tables(path, root, c);
    return "";
  }
  for (const char* t : {"control", "switching", "filters"})
    if (root.get(t))
      fail(path, t, "not allowed with controller = FILE (the controller file holds it)");
  const std::string file =
      tomlcheck::resolve_path(path, tomlcheck::require_string(path, root, "", "controller"));
  load_controller_file(file, c);
  return file;
}

}  // namespace skateproof
