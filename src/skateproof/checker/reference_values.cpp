#include "skateproof/checker/reference_values.hpp"

#include <toml++/toml.h>

#include <cmath>
#include <limits>

#include "skateproof/checker/param_values.hpp"
#include "skateproof/checker/toml_values.hpp"
#include "skateproof/io/error.hpp"
#include "skateproof/io/toml_check.hpp"

namespace skateproof::checker {
namespace {

using values::fail;
using values::real;

double up(double x) { return std::nextafter(x, std::numeric_limits<double>::infinity()); }

const toml::table& table_of(const std::string& file, const toml::table& root, const char* name) {
  const toml::node* n = root.get(name);
  if (!n) fail(file, name, "missing table");
  if (!n->as_table()) fail(file, name, "expected a table");
  return *n->as_table();
}

// 3 numbers (the diagonal) or 3 rows of 3, row-major.
std::array<double, 9> matrix(const std::string& file, const toml::table& ct, const char* name) {
  const std::string key = std::string("control.") + name;
  const toml::array* a = ct.get(name) ? ct.get(name)->as_array() : nullptr;
  if (!a || a->size() != 3) fail(file, key, "expected 3 numbers (diagonal) or 3 rows of 3");
  std::array<double, 9> m{};
  for (std::size_t i = 0; i < 3; ++i) {
    if (const toml::array* row = a->get(i)->as_array()) {
      if (row->size() != 3) fail(file, key, "each row needs 3 numbers");
      for (std::size_t j = 0; j < 3; ++j) m[3 * i + j] = real(file, key, row->get(j));
    } else {
      m[4 * i] = real(file, key, a->get(i));
    }
  }
  return m;
}

}  // namespace

Question read_reference_values(const std::string& path) {
  toml::table root;
  try {
    root = tomlcheck::parse(path);
  } catch (const InputError& e) {
    throw ParamsFileError(e.what());
  }
  Question q;
  const toml::table& rc = table_of(path, root, "reference_class");
  const double ur = real(path, "reference_class.u_r_max", rc.get("u_r_max"));
  const double ur3 =
      rc.get("u_r3_max") ? real(path, "reference_class.u_r3_max", rc.get("u_r3_max")) : ur;
  const double eta = real(path, "reference_class.eta_bar_max", rc.get("eta_bar_max"));
  const double eta_dot = real(path, "reference_class.eta_bar_dot_max", rc.get("eta_bar_dot_max"));
  q.u_r_max = up(ur);
  q.u_r3_max = up(ur3);
  q.eta_bar_dot_max = up(eta_dot);
  q.eta_lo = -eta;
  q.eta_hi = eta;

  std::string file = path;
  toml::table croot;
  const toml::table* ct = nullptr;
  if (const toml::node* c = root.get("controller")) {
    if (!c->as_string()) fail(path, "controller", "expected a file name");
    file = tomlcheck::resolve_path(path, c->as_string()->get());
    try {
      croot = tomlcheck::parse(file);
    } catch (const InputError& e) {
      throw ParamsFileError(e.what());
    }
    ct = &table_of(file, croot, "control");
  } else {
    ct = &table_of(path, root, "control");
  }
  const toml::node* s = ct->get("step1");
  if (!s || !s->as_integer() || (s->as_integer()->get() != 22 && s->as_integer()->get() != 24))
    fail(file, "control.step1", "expected 22 or 24");
  q.step1 = static_cast<int>(s->as_integer()->get());
  q.K = matrix(file, *ct, "K_g");
  if (q.step1 == 24) {
    const std::array<double, 9> W = matrix(file, *ct, "W_g");
    if (W[1] != W[3] || W[2] != W[6] || W[5] != W[7])
      fail(file, "control.W_g", "must be symmetric");
    q.W = {W[0], W[1], W[2], W[4], W[5], W[8]};
    q.eps_g = up(real(file, "control.eps_g", ct->get("eps_g")));
  } else {
    q.W = {1, 0, 0, 1, 0, 1};
    q.eps_g = 0;
  }
  return q;
}

}  // namespace skateproof::checker
