#include "skateproof/reference/reference.hpp"

#include <cmath>
#include <filesystem>
#include <numbers>
#include <sstream>

#include "skateproof/io/toml_check.hpp"

namespace skateproof {

std::array<double, 2> RefTerm::value_and_derivative(double t) const {
  const double s = t - shift;
  const double p = power == 0 ? 1.0 : std::pow(s, power);
  const double dp = power == 0 ? 0.0 : power * (power == 1 ? 1.0 : std::pow(s, power - 1));
  double g = 1.0, dg = 0.0;
  if (trig != Trig::kNone) {
    const double a = freq * s + phase, sn = std::sin(a), cs = std::cos(a);
    g = trig == Trig::kCos ? cs : sn;
    dg = trig == Trig::kCos ? -freq * sn : freq * cs;
  }
  return {coef * p * g, coef * (dp * g + p * dg)};
}

double RefTerm::value(double t) const { return value_and_derivative(t)[0]; }

double RefTerm::derivative(double t) const { return value_and_derivative(t)[1]; }

int Reference::piece_index(double t) const {
  const int n = static_cast<int>(pieces.size());
  for (int i = 0; i < n; ++i)
    if (t < pieces[i].t1) return i;
  return n - 1;
}

Vec3<double> Reference::u_r_piece(int i, double t) const {
  Vec3<double> u = Vec3<double>::Zero();
  for (int c = 0; c < 3; ++c)
    for (const RefTerm& term : pieces[i].u[c]) u(c) += term.value(t);
  return u;
}

Vec3<double> Reference::u_r_dot_piece(int i, double t) const {
  Vec3<double> u = Vec3<double>::Zero();
  for (int c = 0; c < 3; ++c)
    for (const RefTerm& term : pieces[i].u[c]) u(c) += term.derivative(t);
  return u;
}

std::array<Vec3<double>, 2> Reference::u_r_and_dot_piece(int i, double t) const {
  std::array<Vec3<double>, 2> u = {Vec3<double>::Zero(), Vec3<double>::Zero()};
  for (int c = 0; c < 3; ++c)
    for (const RefTerm& term : pieces[i].u[c]) {
      const std::array<double, 2> v = term.value_and_derivative(t);
      u[0](c) += v[0];
      u[1](c) += v[1];
    }
  return u;
}

std::vector<double> Reference::breakpoints() const {
  std::vector<double> b;
  for (std::size_t i = 0; i + 1 < pieces.size(); ++i) b.push_back(pieces[i].t1);
  return b;
}

std::vector<VelocityJump> Reference::velocity_jumps(double tol) const {
  std::vector<VelocityJump> out;
  for (int i = 0; i + 1 < static_cast<int>(pieces.size()); ++i) {
    const double t = pieces[i].t1;
    VelocityJump j{t, u_r_piece(i, t), u_r_piece(i + 1, t)};
    if ((j.left - j.right).cwiseAbs().maxCoeff() > tol) out.push_back(j);
  }
  return out;
}

std::vector<double> Reference::threshold_crossings(double threshold) const {
  std::vector<double> out;
  constexpr int kSamples = 2000;
  for (int i = 0; i < static_cast<int>(pieces.size()); ++i) {
    const RefPiece& p = pieces[i];
    auto e = [&](double t) { return std::fabs(u_r_piece(i, t)(0)) - threshold; };
    double ta = p.t0, ea = e(ta);
    for (int k = 1; k <= kSamples; ++k) {
      const double tb = p.t0 + (p.t1 - p.t0) * k / kSamples;
      const double eb = e(tb);
      // A crossing: the sign of |u_r1| − threshold (with 0 counted as ≥) changes.
      if ((ea < 0) != (eb < 0)) {
        double lo = ta, hi = tb;
        const bool lo_neg = ea < 0;
        while (hi - lo > 1e-14 * std::max(1.0, std::fabs(hi))) {
          const double mid = 0.5 * (lo + hi);
          if ((e(mid) < 0) == lo_neg)
            lo = mid;
          else
            hi = mid;
        }
        const double tc = 0.5 * (lo + hi);
        if (tc > p.t0 + 1e-12 && tc < p.t1 - 1e-12) out.push_back(tc);
      }
      ta = tb;
      ea = eb;
    }
  }
  return out;
}

namespace {

using tomlcheck::fail;

RefTerm parse_term(const std::string& file, const std::string& key, const toml::node& n) {
  const toml::table* t = n.as_table();
  if (!t) fail(file, key, "expected a term table {coef = ..., ...}");
  tomlcheck::reject_unknown(
      file, *t, key, {"coef", "coef_pi", "power", "shift", "trig", "freq", "freq_pi", "phase"});
  RefTerm r;
  r.coef = tomlcheck::require_number(file, *t, key, "coef");
  auto pi_power = [&](const char* name) {
    const toml::node* p = t->get(name);
    if (!p) return 0LL;
    const long long v = tomlcheck::integer(file, key + "." + name, *p);
    if (v < -4 || v > 4) fail(file, key + "." + name, "expected an integer in [-4, 4]");
    return v;
  };
  r.coef *= std::pow(std::numbers::pi, static_cast<double>(pi_power("coef_pi")));
  if (const toml::node* p = t->get("power")) {
    const long long v = tomlcheck::integer(file, key + ".power", *p);
    if (v < 0 || v > 12) fail(file, key + ".power", "expected an integer in [0, 12]");
    r.power = static_cast<int>(v);
  }
  r.shift = tomlcheck::optional_number(file, *t, key, "shift", 0.0);
  if (const toml::node* tr = t->get("trig")) {
    const auto* s = tr->as_string();
    if (!s) fail(file, key + ".trig", "expected \"cos\" or \"sin\"");
    if (s->get() == "cos") {
      r.trig = RefTerm::Trig::kCos;
    } else if (s->get() == "sin") {
      r.trig = RefTerm::Trig::kSin;
    } else {
      fail(file, key + ".trig", "expected \"cos\" or \"sin\"");
    }
    r.freq = tomlcheck::require_number(file, *t, key, "freq");
    r.freq *= std::pow(std::numbers::pi, static_cast<double>(pi_power("freq_pi")));
    r.phase = tomlcheck::optional_number(file, *t, key, "phase", 0.0);
  } else {
    for (const char* name : {"freq", "freq_pi", "phase"})
      if (t->get(name)) fail(file, key + "." + name, "only allowed with trig = \"cos\" or \"sin\"");
  }
  return r;
}

}  // namespace

Reference load_reference(const std::string& path) {
  const toml::table root = tomlcheck::parse(path);
  tomlcheck::reject_unknown(path, root, "", {"description", "piece"});
  if (const toml::node* d = root.get("description"))
    if (!d->as_string()) fail(path, "description", "expected a string");
  const toml::node* pn = root.get("piece");
  if (!pn) fail(path, "piece", "missing key (expected [[piece]] tables)");
  const toml::array* arr = pn->as_array();
  if (!arr || arr->empty()) fail(path, "piece", "expected a non-empty array of tables [[piece]]");
  Reference ref;
  ref.source = path;
  for (std::size_t i = 0; i < arr->size(); ++i) {
    std::string key =
        "piece[";  // appended, not "lit" + string: avoids GCC 12's -Wrestrict false positive
    key += std::to_string(i);
    key += ']';
    const toml::table* t = arr->get(i)->as_table();
    if (!t) fail(path, key, "expected a table");
    tomlcheck::reject_unknown(path, *t, key, {"t0", "t1", "u1", "u2", "u3"});
    RefPiece p;
    p.t0 = tomlcheck::require_number(path, *t, key, "t0");
    p.t1 = tomlcheck::require_number(path, *t, key, "t1");
    if (!(p.t0 < p.t1)) fail(path, key + ".t1", "must be greater than t0");
    if (i > 0 && p.t0 != ref.pieces.back().t1)
      fail(path, key + ".t0", "must equal the previous piece's t1 (pieces are contiguous)");
    for (int c = 0; c < 3; ++c) {
      std::string name = "u";
      name += static_cast<char>('1' + c);
      const toml::node& un = tomlcheck::require(path, *t, key, name);
      const toml::array* ua = un.as_array();
      if (!ua) fail(path, key + "." + name, "expected an array of terms ([] for zero)");
      for (std::size_t k = 0; k < ua->size(); ++k)
        p.u[c].push_back(
            parse_term(path, key + "." + name + "[" + std::to_string(k) + "]", *ua->get(k)));
    }
    ref.pieces.push_back(std::move(p));
  }
  return ref;
}

}  // namespace skateproof
