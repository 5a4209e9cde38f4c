#include "cert_model.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>

namespace skateproof::fuzz {
namespace {

std::string hex(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%a", x);
  return buf;
}

std::string hash_text(std::uint64_t h) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::vector<std::string> tokens(std::string_view line) {
  std::vector<std::string> t;
  std::istringstream is{std::string(line)};
  for (std::string w; is >> w;) t.push_back(w);
  return t;
}

bool real(const std::string& s, double& x) {
  char* end = nullptr;
  x = std::strtod(s.c_str(), &end);
  return !s.empty() && end == s.c_str() + s.size() && std::isfinite(x);
}

bool integer(const std::string& s, long long& v) {
  char* end = nullptr;
  v = std::strtoll(s.c_str(), &end, 10);
  return !s.empty() && end == s.c_str() + s.size();
}

template <class T>
T pick(std::mt19937_64& rng, T n) {  // uniform in [0, n)
  return n == 0 ? T(0) : T(rng() % static_cast<std::uint64_t>(n));
}

double ulps(double x, long n) {
  for (long i = 0; i < std::labs(n); ++i) x = std::nextafter(x, n > 0 ? HUGE_VAL : -HUGE_VAL);
  return x;
}

// A value near x: a few ulps, a relative step of 2^-k, or a coarse change.
double nudge(double x, std::mt19937_64& rng) {
  switch (pick(rng, 6)) {
    case 0:
      return ulps(x, 1 + pick(rng, 4L));
    case 1:
      return ulps(x, -1 - pick(rng, 4L));
    case 2:
      return x * (1 + std::ldexp(1.0, -1 - static_cast<int>(pick(rng, 52))));
    case 3:
      return x * (1 - std::ldexp(1.0, -1 - static_cast<int>(pick(rng, 52))));
    case 4:
      return x * (pick(rng, 2) ? 2.0 : 0.5);
    default:
      return -x;
  }
}

// One box split in two along one axis (the same bound holds on each half).
void split_box(std::vector<CertBox>& bx, std::mt19937_64& rng) {
  if (bx.empty()) return;
  const std::size_t i = pick(rng, bx.size());
  const int d = static_cast<int>(pick(rng, 3));
  if (bx[i].level[d] >= 32) return;
  CertBox lo = bx[i];
  ++lo.level[d];
  lo.index[d] *= 2;
  CertBox hi = lo;
  ++hi.index[d];
  bx[i] = lo;
  bx.push_back(hi);
}

// A constant record: one bound, every bound scaled, W_g, the η̄ range, a cell dropped, split
// or moved out of the η̄-spanning form, the case it names.
void mutate_constant(CertConstant& k, std::mt19937_64& rng) {
  auto& bx = k.boxes;
  switch (pick(rng, 7)) {
    case 0:
      if (!bx.empty()) {
        CertBox& b = bx[pick(rng, bx.size())];
        b.bound = nudge(b.bound, rng);
      }
      break;
    case 1: {  // every bound a little lower: the claim gets tight at the supremum
      const double f = 1 - std::ldexp(1.0, -1 - static_cast<int>(pick(rng, 40)));
      for (auto& b : bx) b.bound *= f;
      break;
    }
    case 2: {
      double& w = k.W[pick(rng, std::size_t{6})];
      w = nudge(w, rng);
      break;
    }
    case 3:
      if (pick(rng, 2))
        k.eta_lo = nudge(k.eta_lo, rng);
      else
        k.eta_hi = nudge(k.eta_hi, rng);
      break;
    case 4:
      if (!bx.empty()) bx.erase(bx.begin() + static_cast<long>(pick(rng, bx.size())));
      break;
    case 5:  // split in α (a valid refinement), or in η̄ (not allowed)
      split_box(bx, rng);
      break;
    default:
      k.case_index = pick(rng, std::size_t{5});
      break;
  }
}

// The question: its range, a class constant, a gain.
void mutate_question(CertQuestion& q, std::mt19937_64& rng) {
  switch (pick(rng, 5)) {
    case 0:
      q.eta_hi = nudge(q.eta_hi, rng);
      break;
    case 1:
      q.u_r_max = nudge(q.u_r_max, rng);
      break;
    case 2:
      q.eta_bar_dot_max = nudge(q.eta_bar_dot_max, rng);
      break;
    case 3: {
      double& w = q.W[pick(rng, std::size_t{6})];
      w = nudge(w, rng);
      break;
    }
    default: {
      double& k = q.K[pick(rng, std::size_t{9})];
      k = nudge(k, rng);
    }
  }
}

void mutate_once(CertModel& c, std::mt19937_64& rng) {
  if (c.cases.empty()) return;
  if (!c.constants.empty() && pick(rng, 12) == 0) {
    mutate_question(c.question, rng);
    return;
  }
  if (!c.constants.empty() && pick(rng, 3) == 0) {
    mutate_constant(c.constants[pick(rng, c.constants.size())], rng);
    return;
  }
  CertCase& cs = c.cases[pick(rng, c.cases.size())];
  auto& bx = cs.boxes;
  switch (pick(rng, 14)) {
    case 0:  // one bound
    case 1:
      if (!bx.empty()) {
        CertBox& b = bx[pick(rng, bx.size())];
        b.bound = nudge(b.bound, rng);
      }
      break;
    case 2: {  // every bound of a case raised a little: the claim gets tight everywhere
      const double f = 1 + std::ldexp(1.0, -1 - static_cast<int>(pick(rng, 40)));
      for (auto& b : bx) b.bound *= f;
      break;
    }
    case 3:  // split a box in two along one axis (the same bound holds on each half)
      split_box(bx, rng);
      break;
    case 4:
    case 5:  // merge a box with its sibling, if present, into their parent (a claim to check)
      if (!bx.empty()) {
        const std::size_t i = pick(rng, bx.size());
        const int d = static_cast<int>(pick(rng, 3));
        const CertBox a = bx[i];
        if (a.level[d] == 0) break;
        CertBox s = a;
        s.index[d] ^= 1;
        for (std::size_t j = 0; j < bx.size(); ++j) {
          if (bx[j].level != s.level || bx[j].index != s.index) continue;
          CertBox parent = a;
          --parent.level[d];
          parent.index[d] /= 2;
          parent.bound = std::min(a.bound, bx[j].bound);
          bx[i] = parent;
          bx.erase(bx.begin() + static_cast<std::ptrdiff_t>(j));
          break;
        }
      }
      break;
    case 6:  // a cell moved, resized, dropped or doubled: the tiling breaks
      if (!bx.empty()) {
        const std::size_t i = pick(rng, bx.size());
        const int d = static_cast<int>(pick(rng, 3));
        switch (pick(rng, 4)) {
          case 0:
            if (pick(rng, 2))
              ++bx[i].index[d];
            else if (bx[i].index[d] > 0)
              --bx[i].index[d];
            break;
          case 1:
            if (pick(rng, 2) && bx[i].level[d] < 40)
              ++bx[i].level[d];
            else if (bx[i].level[d] > 0)
              --bx[i].level[d];
            break;
          case 2:
            bx.erase(bx.begin() + static_cast<std::ptrdiff_t>(i));
            break;
          default:
            bx.push_back(bx[i]);
            break;
        }
      }
      break;
    case 7:  // the case's labels
      switch (pick(rng, 3)) {
        case 0:
          cs.det_sign = -cs.det_sign;
          break;
        case 1:
          cs.eps_sign = -cs.eps_sign;
          break;
        default:
          cs.mu = 1 - cs.mu;
          break;
      }
      break;
    case 8: {  // one of ε1..ε4 (the checker's formula uses these)
      const std::size_t k = pick(rng, std::size_t{4});
      c.eps[k] = nudge(c.eps[k], rng);
      break;
    }
    case 9:  // the η̄ range
      if (pick(rng, 2))
        c.eta_lo = nudge(c.eta_lo, rng);
      else
        c.eta_hi = nudge(c.eta_hi, rng);
      break;
    case 10: {  // keep one case only, with the parameters that call for just it: a faster input
      const CertCase keep = cs;
      c.cases = {keep};
      c.mu = {keep.mu};
      c.sign_switch = false;
      if (keep.eps_sign < 0) {  // the sign switch then asks for (μ, 1) too; flip ε1, ε3 instead
        c.cases[0].eps_sign = 1;
        c.eps[0] = -c.eps[0];
        c.eps[2] = -c.eps[2];
      }
      break;
    }
    case 11:  // which cases the parameters ask for
      switch (pick(rng, 3)) {
        case 0:
          c.sign_switch = !c.sign_switch;
          break;
        case 1:
          std::reverse(c.mu.begin(), c.mu.end());
          break;
        default:
          c.mu.push_back(static_cast<int>(pick(rng, 2)));
          break;
      }
      break;
    case 12:
      cs.U = nudge(cs.U, rng);
      break;
    default:  // a value the checker does not use in the bound (plant, ε5, ε6, margin)
      switch (pick(rng, 4)) {
        case 0:
          c.m = nudge(c.m, rng);
          break;
        case 1:
          c.eps[4 + pick(rng, std::size_t{2})] = nudge(c.eps[4], rng);
          break;
        case 2:
          c.min_margin = nudge(c.min_margin, rng);
          break;
        default:
          c.domain_lo = nudge(c.domain_lo, rng);
          break;
      }
      break;
  }
}

}  // namespace

std::uint64_t fnv1a64(std::string_view bytes) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char ch : bytes) h = (h ^ ch) * 0x100000001b3ULL;
  return h;
}

std::array<std::uint64_t, 3> corner(const CertBox& b) {
  std::array<std::uint64_t, 3> k{};
  for (int d = 0; d < 3; ++d)
    k[d] = b.level[d] <= 32 ? b.index[d] << (32 - b.level[d]) : b.index[d];
  return k;
}

std::string param_lines(const CertModel& c) {
  std::string s;
  s += "param plant.m " + hex(c.m) + "\n";
  s += "param plant.l " + hex(c.l) + "\n";
  s += "param plant.J " + hex(c.J) + "\n";
  s += "param plant.Jb " + hex(c.Jb) + "\n";
  for (int i = 0; i < 6; ++i)
    s += "param transverse.eps" + std::to_string(i + 1) + " " + hex(c.eps[i]) + "\n";
  s += "param transverse.mu";
  for (int m : c.mu) s += " " + std::to_string(m);
  s += "\nparam transverse.sign_switch " + std::string(c.sign_switch ? "1" : "0") + "\n";
  s += "param domain.eta_bar " + hex(c.eta_lo) + " " + hex(c.eta_hi) + "\n";
  s += "param gate.min_margin " + hex(c.min_margin) + "\n";
  return s;
}

namespace {
// One box line `l1 l2 l3 k1 k2 k3 bound` (levels up to 40: the model accepts more than the
// checker).
bool box_line(const std::vector<std::string>* t, CertBox& box) {
  if (!t || t->size() != 7 || !real((*t)[6], box.bound)) return false;
  for (int d = 0; d < 3; ++d) {
    long long lv = 0, ix = 0;
    if (!integer((*t)[d], lv) || !integer((*t)[3 + d], ix) || lv < 0 || lv > 40 || ix < 0)
      return false;
    box.level[d] = static_cast<unsigned>(lv);
    box.index[d] = static_cast<std::uint64_t>(ix);
  }
  return true;
}
}  // namespace

std::optional<CertModel> parse_model(std::string_view text) {
  std::vector<std::vector<std::string>> lines;
  for (std::size_t pos = 0; pos < text.size();) {
    std::size_t nl = text.find('\n', pos);
    if (nl == std::string_view::npos) nl = text.size();
    lines.push_back(tokens(text.substr(pos, nl - pos)));
    pos = nl + 1;
  }
  CertModel c;
  std::size_t i = 0;
  auto line = [&]() -> const std::vector<std::string>* {
    return i < lines.size() ? &lines[i++] : nullptr;
  };
  auto keyed = [&](const char* key, std::size_t min_values) -> const std::vector<std::string>* {
    const auto* t = line();
    if (!t || t->size() < 2 + min_values || (*t)[0] != "param" || (*t)[1] != key) return nullptr;
    return t;
  };
  const auto* t = line();
  if (!t || t->size() != 2 || (*t)[0] != "skateproof-certificate") return std::nullopt;
  if (!line()) return std::nullopt;  // claim
  t = line();
  if (!t || t->size() != 2) return std::nullopt;
  c.file_hash = (*t)[1];
  t = line();
  if (!t || t->size() != 2) return std::nullopt;
  c.values_hash = std::strtoull((*t)[1].c_str(), nullptr, 16);
  double* one[] = {&c.m,      &c.l,      &c.J,      &c.Jb,     &c.eps[0],
                   &c.eps[1], &c.eps[2], &c.eps[3], &c.eps[4], &c.eps[5]};
  const char* keys[] = {"plant.m",         "plant.l",         "plant.J",         "plant.Jb",
                        "transverse.eps1", "transverse.eps2", "transverse.eps3", "transverse.eps4",
                        "transverse.eps5", "transverse.eps6"};
  for (int k = 0; k < 10; ++k) {
    t = keyed(keys[k], 1);
    if (!t || !real((*t)[2], *one[k])) return std::nullopt;
  }
  if (!(t = keyed("transverse.mu", 0))) return std::nullopt;
  for (std::size_t k = 2; k < t->size(); ++k) {
    long long v = 0;
    if (!integer((*t)[k], v) || v < 0 || v > 1) return std::nullopt;
    c.mu.push_back(static_cast<int>(v));
  }
  if (!(t = keyed("transverse.sign_switch", 1))) return std::nullopt;
  c.sign_switch = (*t)[2] == "1";
  if (!(t = keyed("domain.eta_bar", 2)) || !real((*t)[2], c.eta_lo) || !real((*t)[3], c.eta_hi))
    return std::nullopt;
  if (!(t = keyed("gate.min_margin", 1)) || !real((*t)[2], c.min_margin)) return std::nullopt;
  t = line();
  if (!t || t->size() != 10 || !real((*t)[8], c.domain_lo) || !real((*t)[9], c.domain_hi))
    return std::nullopt;
  t = line();
  if (!t || t->size() != 3 || !real((*t)[2], c.result_L)) return std::nullopt;
  t = line();
  long long ncases = 0;
  if (!t || t->size() != 2 || !integer((*t)[1], ncases) || ncases < 0 || ncases > 64)
    return std::nullopt;
  for (long long k = 0; k < ncases; ++k) {
    t = line();
    long long mu = 0, es = 0, ds = 0, nb = 0;
    CertCase cs;
    if (!t || t->size() != 14 || !integer((*t)[3], mu) || !integer((*t)[5], es) ||
        !integer((*t)[7], ds) || !real((*t)[9], cs.L) || !real((*t)[11], cs.U) ||
        !integer((*t)[13], nb) || nb < 0 || static_cast<std::size_t>(nb) > lines.size())
      return std::nullopt;
    cs.mu = static_cast<int>(mu);
    cs.eps_sign = es < 0 ? -1 : 1;
    cs.det_sign = ds < 0 ? -1 : 1;
    for (long long b = 0; b < nb; ++b) {
      CertBox box;
      if (!box_line(line(), box)) return std::nullopt;
      cs.boxes.push_back(box);
    }
    c.cases.push_back(std::move(cs));
  }
  t = line();
  long long nk = 0;
  if (!t || t->size() != 2 || (*t)[0] != "constants" || !integer((*t)[1], nk) || nk < 0 || nk > 64)
    return c;  // no constants section (or one the oracle need not read: the checker rejects it)
  {
    // question step1 S eta_bar LO HI u_r_max X u_r3_max X eta_bar_dot_max X K_g 9× W_g 6× eps_g X
    t = line();
    CertQuestion& q = c.question;
    if (!t || t->size() != 31 || (*t)[0] != "question" || !integer((*t)[2], q.step1) ||
        !real((*t)[4], q.eta_lo) || !real((*t)[5], q.eta_hi) || !real((*t)[7], q.u_r_max) ||
        !real((*t)[9], q.u_r3_max) || !real((*t)[11], q.eta_bar_dot_max) ||
        !real((*t)[30], q.eps_g))
      return std::nullopt;
    for (std::size_t j = 0; j < 9; ++j)
      if (!real((*t)[13 + j], q.K[j])) return std::nullopt;
    for (std::size_t j = 0; j < 6; ++j)
      if (!real((*t)[23 + j], q.W[j])) return std::nullopt;
  }
  for (long long k = 0; k < nk; ++k) {
    t = line();
    CertConstant kc;
    long long ci = 0, nb = 0;
    if (!t || t->size() < 3) return std::nullopt;
    for (const char* kind :
         {"inv_hg", "f_g", "x4_star", "dfg_deta", "f12", "sigma1", "q0", "beta1", "beta0"})
      if ((*t)[2] == kind) kc.kind = kind;
    const bool kappa = kc.kind == "kappa24";
    const std::size_t at = kappa ? 15 : 8;  // the index of `upper`
    if (t->size() != at + 4 || !integer((*t)[4], ci) || ci < 0 || !real((*t)[6], kc.eta_lo) ||
        !real((*t)[7], kc.eta_hi) || !real((*t)[at + 1], kc.upper) || !integer((*t)[at + 3], nb) ||
        nb < 0 || static_cast<std::size_t>(nb) > lines.size())
      return std::nullopt;
    kc.case_index = static_cast<std::size_t>(ci);
    for (std::size_t j = 0; kappa && j < 6; ++j)
      if (!real((*t)[9 + j], kc.W[j])) return std::nullopt;
    for (long long b = 0; b < nb; ++b) {
      CertBox box;
      if (!box_line(line(), box)) return std::nullopt;
      kc.boxes.push_back(box);
    }
    c.constants.push_back(std::move(kc));
  }
  return c;
}

std::string serialise(CertModel c, bool repair) {
  const std::string params = param_lines(c);
  if (repair) {
    c.values_hash = fnv1a64(params);
    c.domain_lo = c.eta_lo;
    c.domain_hi = c.eta_hi;
    double result = HUGE_VAL;
    for (auto& cs : c.cases) {
      std::stable_sort(cs.boxes.begin(), cs.boxes.end(),
                       [](const CertBox& a, const CertBox& b) { return corner(a) < corner(b); });
      double lo = HUGE_VAL;
      for (const auto& b : cs.boxes) lo = std::min(lo, b.bound);
      if (!cs.boxes.empty()) cs.L = lo;
      cs.U = std::max(cs.U, cs.L);
      result = std::min(result, cs.L);
    }
    if (!c.cases.empty()) c.result_L = result;
    for (auto& k : c.constants) {
      std::stable_sort(k.boxes.begin(), k.boxes.end(),
                       [](const CertBox& a, const CertBox& b) { return corner(a) < corner(b); });
      double hi = 0;
      for (const auto& b : k.boxes) hi = std::max(hi, b.bound);
      k.upper = hi;
    }
  }
  std::string s = "skateproof-certificate 1\nclaim det_Hg_bar_bounded_away_from_zero\n";
  s += "params_file_fnv1a64 " + c.file_hash + "\n";
  s += "params_values_fnv1a64 " + hash_text(c.values_hash) + "\n";
  s += params;
  s += "domain alpha1 0 2pi alpha2 0 2pi eta_bar " + hex(c.domain_lo) + " " + hex(c.domain_hi) +
       "\n";
  s += "result L " + hex(c.result_L) + "\n";
  s += "cases " + std::to_string(c.cases.size()) + "\n";
  for (std::size_t i = 0; i < c.cases.size(); ++i) {
    const CertCase& cs = c.cases[i];
    s += "case " + std::to_string(i) + " mu " + std::to_string(cs.mu) + " eps_sign " +
         std::to_string(cs.eps_sign) + " det_sign " + std::to_string(cs.det_sign) + " L " +
         hex(cs.L) + " U " + hex(cs.U) + " boxes " + std::to_string(cs.boxes.size()) + "\n";
    for (const auto& b : cs.boxes) {
      for (int d = 0; d < 3; ++d) s += std::to_string(b.level[d]) + " ";
      for (int d = 0; d < 3; ++d) s += std::to_string(b.index[d]) + " ";
      s += hex(b.bound) + "\n";
    }
  }
  if (!c.constants.empty()) {
    const CertQuestion& q = c.question;
    s += "constants " + std::to_string(c.constants.size()) + "\n";
    s += "question step1 " + std::to_string(q.step1) + " eta_bar " + hex(q.eta_lo) + " " +
         hex(q.eta_hi) + " u_r_max " + hex(q.u_r_max) + " u_r3_max " + hex(q.u_r3_max) +
         " eta_bar_dot_max " + hex(q.eta_bar_dot_max) + " K_g";
    for (double x : q.K) s += " " + hex(x);
    s += " W_g";
    for (double x : q.W) s += " " + hex(x);
    s += " eps_g " + hex(q.eps_g) + "\n";
  }
  for (std::size_t i = 0; i < c.constants.size(); ++i) {
    const CertConstant& k = c.constants[i];
    s += "constant " + std::to_string(i) + " " + k.kind + " case " + std::to_string(k.case_index) +
         " eta_bar " + hex(k.eta_lo) + " " + hex(k.eta_hi);
    if (k.kind == "kappa24") {
      s += " W_g";
      for (double w : k.W) s += " " + hex(w);
    }
    s += " upper " + hex(k.upper) + " boxes " + std::to_string(k.boxes.size()) + "\n";
    for (const auto& b : k.boxes) {
      for (int d = 0; d < 3; ++d) s += std::to_string(b.level[d]) + " ";
      for (int d = 0; d < 3; ++d) s += std::to_string(b.index[d]) + " ";
      s += hex(b.bound) + "\n";
    }
  }
  s += "end\n";
  return s;
}

void mutate(CertModel& c, std::mt19937_64& rng) {
  const int n = 1 + static_cast<int>(rng() % 3);
  for (int i = 0; i < n; ++i) mutate_once(c, rng);
}

}  // namespace skateproof::fuzz
