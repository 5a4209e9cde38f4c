#include "skateproof/checker/verify.hpp"

#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <vector>

#include "skateproof/checker/coverage.hpp"
#include "skateproof/checker/det_closed.hpp"
#include "skateproof/checker/kappa.hpp"
#include "skateproof/checker/param_values.hpp"
#include "skateproof/checker/reader.hpp"
#include "skateproof/checker/reference_values.hpp"

namespace skateproof::checker {
namespace {

std::string hash_hex(std::uint64_t h) {
  std::ostringstream os;
  os << std::hex;
  os.width(16);
  os.fill('0');
  os << h;
  return os.str();
}

std::string case_name(const CaseRecord& r, std::size_t i) {
  return "case " + std::to_string(i) + " (line " + std::to_string(r.line) +
         ", mu=" + std::to_string(r.mu) + ", eps_sign=" + std::to_string(r.eps_sign) + ")";
}

std::optional<std::string> read_file(const std::string& path, std::string& out) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))  // a directory would throw in the read
    return path + ": (file): cannot read file (" +
           (std::filesystem::exists(path, ec) ? "not a regular file" : "not found") + ")";
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec && size > kMaxCertificateBytes)
    return path + ": (file): too large (" + std::to_string(size) + " bytes; the limit is " +
           std::to_string(kMaxCertificateBytes) + ")";
  std::ifstream in(path, std::ios::binary);
  if (!in) return path + ": (file): cannot read file";
  out.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  if (in.bad()) return path + ": (file): cannot read file";
  return std::nullopt;
}

// Bit for bit: 0.0 and -0.0 differ (the sign of ε enters (35)-(37)).
bool same(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

std::string mu_list(const std::vector<int>& mu) {
  std::string s = "[";
  for (std::size_t i = 0; i < mu.size(); ++i) {
    if (i > 0) s += ' ';
    s += std::to_string(mu[i]);
  }
  s += ']';
  return s;
}

// The first value the certificate states differently from the parameter file, or none.
std::optional<std::string> values_differ(const Certificate& c, const ParamValues& v,
                                         const std::string& file) {
  auto real = [&](const char* key, double in_file, double in_cert) -> std::optional<std::string> {
    if (same(in_file, in_cert)) return std::nullopt;
    return std::string("params: ") + key + ": the certificate is about " + hex_double(in_cert) +
           " but " + file + " has " + hex_double(in_file) + " (a certificate for other values)";
  };
  const std::pair<const char*, std::pair<double, double>> reals[] = {
      {"plant.m", {v.m, c.m}},
      {"plant.l", {v.l, c.l}},
      {"plant.J", {v.J, c.J}},
      {"plant.Jb", {v.Jb, c.Jb}},
      {"transverse.eps1", {v.eps[0], c.eps[0]}},
      {"transverse.eps2", {v.eps[1], c.eps[1]}},
      {"transverse.eps3", {v.eps[2], c.eps[2]}},
      {"transverse.eps4", {v.eps[3], c.eps[3]}},
      {"transverse.eps5", {v.eps[4], c.eps[4]}},
      {"transverse.eps6", {v.eps[5], c.eps[5]}},
      {"domain.eta_bar (lo)", {v.eta_lo, c.eta_lo}},
      {"domain.eta_bar (hi)", {v.eta_hi, c.eta_hi}},
      {"gate.min_margin", {v.min_margin, c.min_margin}}};
  for (const auto& [key, ab] : reals)
    if (auto e = real(key, ab.first, ab.second)) return e;
  if (v.mu != c.mu)
    return "params: transverse.mu: the certificate is about " + mu_list(c.mu) + " but " + file +
           " has " + mu_list(v.mu) + " (a certificate for other values)";
  if (v.sign_switch != c.sign_switch)
    return "params: transverse.sign_switch: the certificate is about " +
           std::to_string(c.sign_switch) + " but " + file + " has " +
           std::to_string(v.sign_switch) + " (a certificate for other values)";
  return std::nullopt;
}

// Parameters, hashes and the list of cases they call for. `v` holds the values the claim must
// be about: the parameter file's when one is given (so the cases and the η̄ domain come from
// the file, not from what the certificate says of itself), else the certificate's own.
std::optional<std::string> params_failure(const Certificate& c, const VerifyOptions& o,
                                          ParamValues& v, VerifyReport& rep) {
  if (c.values_hash_computed != c.params_values_hash)
    return "params: values hash mismatch (recorded " + hash_hex(c.params_values_hash) +
           ", the param lines hash to " + hash_hex(c.values_hash_computed) + ")";
  v = ParamValues{c.m,  c.l,           c.J,      c.Jb,     c.eps,
                  c.mu, c.sign_switch, c.eta_lo, c.eta_hi, c.min_margin};
  if (!o.params_file.empty()) {
    try {
      v = read_param_values(o.params_file);
    } catch (const ParamsFileError& e) {
      rep.exit_code = 2;
      return e.what();
    }
    if (auto e = values_differ(c, v, o.params_file)) return e;
    // The values decide; the file hash only tells that the text changed since (comments,
    // spelling of the same doubles).
    std::string text;
    if (!read_file(o.params_file, text)) {
      const std::uint64_t h = fnv1a64(text);
      if (h != c.params_file_hash)
        rep.note = "stale file hash: " + o.params_file + " hashes to " + hash_hex(h) +
                   ", the certificate was made from a file hashing to " +
                   hash_hex(c.params_file_hash) + "; its values are the same";
    }
  }
  if (c.domain_eta_lo != v.eta_lo || c.domain_eta_hi != v.eta_hi)
    return "domain: eta_bar range differs from param domain.eta_bar";
  if (!(v.eta_lo <= v.eta_hi)) return "params: domain.eta_bar is reversed";
  for (int i = 0; i < 4; ++i)
    if (v.eps[static_cast<std::size_t>(i)] == 0)
      return "params: transverse.eps" + std::to_string(i + 1) + " is zero";
  if (v.mu.empty()) return "params: transverse.mu is empty";
  for (std::size_t i = 0; i < v.mu.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (v.mu[i] == v.mu[j]) return "params: transverse.mu has a duplicate value";
  // The claim is about every (μ, sign) the parameter values ask for, in this order: exactly
  // those, so a certificate with a case left out cannot pass for the whole set.
  std::vector<std::pair<int, int>> want;
  for (int m : v.mu) {
    want.emplace_back(m, 1);
    if (v.sign_switch) want.emplace_back(m, -1);
  }
  if (c.cases.size() != want.size())
    return "cases: the parameters call for " + std::to_string(want.size()) +
           " cases (mu x eps_sign), the certificate has " + std::to_string(c.cases.size());
  for (std::size_t i = 0; i < want.size(); ++i)
    if (c.cases[i].mu != want[i].first || c.cases[i].eps_sign != want[i].second)
      return case_name(c.cases[i], i) + ": cases: expected mu=" + std::to_string(want[i].first) +
             ", eps_sign=" + std::to_string(want[i].second);
  return std::nullopt;
}

std::optional<std::string> structure_failure(const Certificate& c) {
  double result = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < c.cases.size(); ++i) {
    const CaseRecord& r = c.cases[i];
    const std::string name = case_name(r, i) + ": ";
    if (auto e = coverage_failure(r.cells)) return name + *e;
    if (auto e = order_failure(r.cells)) return name + *e;
    double min_bound = std::numeric_limits<double>::infinity();
    for (std::size_t b = 0; b < r.cells.size(); ++b) {
      if (!(r.cells[b].bound > 0))
        return name + describe(r.cells[b], b) + ": bound: " + hex_double(r.cells[b].bound) +
               " is not positive";
      min_bound = std::min(min_bound, r.cells[b].bound);
    }
    if (r.L != min_bound)
      return name + "L: claimed " + hex_double(r.L) + " but the smallest box bound is " +
             hex_double(min_bound);
    if (!(r.U >= r.L))
      return name + "U: " + hex_double(r.U) + " is below L = " + hex_double(r.L) +
             " (a point value cannot be below a proven lower bound)";
    result = std::min(result, r.L);
  }
  if (c.result_L != result)
    return "result: claimed L " + hex_double(c.result_L) + " but the smallest case L is " +
           hex_double(result);
  return std::nullopt;
}

UnitBox unit_box(const Cell& cell) {
  UnitBox b;
  for (int d = 0; d < 3; ++d) {
    const double w = std::ldexp(1.0, -static_cast<int>(cell.level[d]));  // exact
    b.lo[d] = static_cast<double>(cell.index[d]) * w;
    b.hi[d] = static_cast<double>(cell.index[d] + 1) * w;
  }
  return b;
}

NormKind norm_kind(ConstantKind k) {
  switch (k) {
    case ConstantKind::kFg:
      return NormKind::kFg;
    case ConstantKind::kX4:
      return NormKind::kX4;
    case ConstantKind::kDfDeta:
      return NormKind::kDfDeta;
    case ConstantKind::kF12:
      return NormKind::kF12;
    case ConstantKind::kSigma1:
      return NormKind::kSigma1;
    case ConstantKind::kQ0:
      return NormKind::kQ0;
    case ConstantKind::kBeta1:
      return NormKind::kBeta1;
    case ConstantKind::kBeta0:
      return NormKind::kBeta0;
    case ConstantKind::kRho22:
      return NormKind::kRho22;
    default:
      return NormKind::kInvHg;
  }
}

// The refuted quantity of a 3-D record, as a refutation names it.
const char* norm_label(ConstantKind k) {
  switch (k) {
    case ConstantKind::kFg:
      return "|f_g|";
    case ConstantKind::kX4:
      return "|x4*|";
    case ConstantKind::kDfDeta:
      return "|d f_g/d eta_bar|";
    case ConstantKind::kF12:
      return "|f_12|";
    case ConstantKind::kSigma1:
      return "|A_g H_g_bar e1|";
    case ConstantKind::kQ0:
      return "q0";
    case ConstantKind::kBeta1:
      return "beta1";
    case ConstantKind::kBeta0:
      return "beta0";
    case ConstantKind::kRho22:
      return "rho22";
    case ConstantKind::kKappa22:
      return "kappa22";
    default:
      return "||H_g_bar^-1||_F";
  }
}

std::string constant_name(const ConstantRecord& k, std::size_t i) {
  return "constant " + std::to_string(i) + " (line " + std::to_string(k.line) + ", " +
         constant_kind_name(k.kind) + ")";
}

// The kinds of record a question's controller calls for (docs/certificate.md): the suprema its
// limsups use and D, ||H_g_bar^-1||; every case needs one record of each, and no other kind.
bool kind_of_controller(ConstantKind k, int step1) {
  switch (k) {
    case ConstantKind::kKappa24:
    case ConstantKind::kQ0:
    case ConstantKind::kBeta1:
    case ConstantKind::kBeta0:
      return step1 == 24;
    case ConstantKind::kKappa22:
    case ConstantKind::kRho22:
      return step1 == 22;
    default:
      return true;
  }
}

// The gains of the question, by its controller: (24) W_g positive definite is the kappa24
// claim's to check; (22) is bounded for K_g = diag(k, k, k3), k, k3 > 0 (§7: K_g commutes with
// R̄), and uses neither W_g nor eps_g, which the question then holds as I and 0.
std::optional<std::string> gains_failure(const Question& q, const std::string& qname) {
  if (q.step1 == 24) return std::nullopt;
  const std::array<double, 9>& K = q.K;
  for (std::size_t j : {1, 2, 3, 5, 6, 7})
    if (K[j] != 0)
      return qname + "K_g: controller (22) is bounded for K_g = diag(k, k, k3) only, and K_g[" +
             std::to_string(j / 3) + "][" + std::to_string(j % 3) + "] = " + hex_double(K[j]);
  if (!same(K[0], K[4]))
    return qname + "K_g: controller (22) is bounded for K_g = diag(k, k, k3) only, and K_g[0][0] " +
           "= " + hex_double(K[0]) + " differs from K_g[1][1] = " + hex_double(K[4]);
  if (!(K[0] > 0 && K[8] > 0 && std::isfinite(K[0]) && std::isfinite(K[8])))
    return qname + "K_g: the diagonal (k, k, k3) must be positive";
  const std::array<double, 6> I{1, 0, 0, 1, 0, 1};
  for (std::size_t j = 0; j < 6; ++j)
    if (!same(q.W[j], I[j])) return qname + "W_g: controller (22) has none (the question holds I)";
  if (!same(q.eps_g, 0.0)) return qname + "eps_g: controller (22) has none (the question holds 0)";
  return std::nullopt;
}

// The structure of the Appendix constant records: a known case, an η̄ range inside the
// domain, cells over the whole η̄ range covering T² exactly, in order, finite bounds ≥ 0,
// `upper` their maximum.
std::optional<std::string> constants_structure_failure(const Certificate& c, const ParamValues& v) {
  if (c.constants.empty()) return std::nullopt;
  // The question: one class |η̄| ≤ E inside the domain, controller (24) or (22), every record
  // about exactly it, and of each kind its controller calls for exactly one record per case,
  // so that every supremum of the limsups is bounded over every case.
  const Question& q = c.question;
  const std::string qname = "question (line " + std::to_string(q.line) + "): ";
  if (q.step1 != 24 && q.step1 != 22) return qname + "step1: must be 22 or 24";
  if (auto e = gains_failure(q, qname)) return e;
  if (!(q.eta_hi >= 0) || q.eta_lo != -q.eta_hi || q.eta_lo < v.eta_lo || q.eta_hi > v.eta_hi)
    return qname + "eta_bar: [" + hex_double(q.eta_lo) + ", " + hex_double(q.eta_hi) +
           "] is not a range |eta_bar| <= E inside domain.eta_bar";
  const std::pair<const char*, double> nonneg[] = {{"u_r_max", q.u_r_max},
                                                   {"u_r3_max", q.u_r3_max},
                                                   {"eta_bar_dot_max", q.eta_bar_dot_max},
                                                   {"eps_g", q.eps_g}};
  for (const auto& [key, x] : nonneg)
    if (!(x >= 0)) return qname + key + ": " + hex_double(x) + " is negative";
  if (q.u_r3_max > q.u_r_max) return qname + "u_r3_max: exceeds u_r_max";
  std::vector<std::array<std::size_t, kConstantKinds>> seen(
      c.cases.size(), std::array<std::size_t, kConstantKinds>{});
  for (std::size_t i = 0; i < c.constants.size(); ++i) {
    const ConstantRecord& k = c.constants[i];
    const std::string name = constant_name(k, i) + ": ";
    if (k.case_index >= c.cases.size())
      return name + "case: " + std::to_string(k.case_index) + " is not a case of the certificate";
    if (k.eta_lo != q.eta_lo || k.eta_hi != q.eta_hi)
      return name + "eta_bar: [" + hex_double(k.eta_lo) + ", " + hex_double(k.eta_hi) +
             "] is not the question's range [" + hex_double(q.eta_lo) + ", " +
             hex_double(q.eta_hi) + "]";
    if (!kind_of_controller(k.kind, q.step1))
      return name + "kind: not a record of controller (" + std::to_string(q.step1) +
             "), the question's";
    if (k.kind == ConstantKind::kKappa24 && k.W != q.W)
      return name + "W_g: differs from the question's W_g";
    std::size_t& n = seen[k.case_index][static_cast<std::size_t>(k.kind)];
    if (n++ > 0)
      return name + "case: a second " + constant_kind_name(k.kind) + " record for case " +
             std::to_string(k.case_index);
    for (std::size_t b = 0; k.kind == ConstantKind::kKappa24 && b < k.cells.size(); ++b)
      if (k.cells[b].level[2] != 0 || k.cells[b].index[2] != 0)
        return name + describe(k.cells[b], b) +
               ": cell: must span the whole eta_bar range (level 0, index 0)";
    if (auto e = coverage_failure(k.cells)) return name + *e;
    if (auto e = order_failure(k.cells)) return name + *e;
    double max_bound = 0;
    for (std::size_t b = 0; b < k.cells.size(); ++b) {
      if (!(k.cells[b].bound >= 0))
        return name + describe(k.cells[b], b) + ": bound: " + hex_double(k.cells[b].bound) +
               " is negative";
      max_bound = std::max(max_bound, k.cells[b].bound);
    }
    if (k.upper != max_bound)
      return name + "upper: claimed " + hex_double(k.upper) + " but the largest box bound is " +
             hex_double(max_bound);
  }
  for (std::size_t i = 0; i < c.cases.size(); ++i)
    for (std::size_t kind = 0; kind < kConstantKinds; ++kind)
      if (kind_of_controller(static_cast<ConstantKind>(kind), q.step1) && seen[i][kind] == 0)
        return "constants: case " + std::to_string(i) + " has no " +
               constant_kind_name(static_cast<ConstantKind>(kind)) +
               " record (every case needs one of each kind)";
  return std::nullopt;
}

// The first value of the question that differs from the bounds reference's, or none.
std::optional<std::string> question_differs_in(const Question& q, const Question& f,
                                               const std::string& file) {
  auto differ = [&](const std::string& key, double in_cert,
                    double in_file) -> std::optional<std::string> {
    if (same(in_cert, in_file)) return std::nullopt;
    return "question (line " + std::to_string(q.line) + "): " + key + ": the records are about " +
           hex_double(in_cert) + " but " + file + " gives " + hex_double(in_file) +
           " (records for another question)";
  };
  if (q.step1 != f.step1)
    return "question (line " + std::to_string(q.line) +
           "): control.step1: the records are about (" + std::to_string(q.step1) + ") but " + file +
           " gives (" + std::to_string(f.step1) + ")";
  std::vector<std::pair<std::string, std::pair<double, double>>> vals = {
      {"reference_class.eta_bar_max (-lo)", {q.eta_lo, f.eta_lo}},
      {"reference_class.eta_bar_max", {q.eta_hi, f.eta_hi}},
      {"reference_class.u_r_max", {q.u_r_max, f.u_r_max}},
      {"reference_class.u_r3_max", {q.u_r3_max, f.u_r3_max}},
      {"reference_class.eta_bar_dot_max", {q.eta_bar_dot_max, f.eta_bar_dot_max}},
      {"control.eps_g", {q.eps_g, f.eps_g}}};
  for (std::size_t j = 0; j < 9; ++j)
    vals.push_back({"control.K_g[" + std::to_string(j / 3) + "][" + std::to_string(j % 3) + "]",
                    {q.K[j], f.K[j]}});
  const char* wn[6] = {"[0][0]", "[0][1]", "[0][2]", "[1][1]", "[1][2]", "[2][2]"};
  for (std::size_t j = 0; j < 6; ++j)
    vals.push_back({std::string("control.W_g") + wn[j], {q.W[j], f.W[j]}});
  for (const auto& [key, ab] : vals)
    if (auto e = differ(key, ab.first, ab.second)) return e;
  return std::nullopt;
}

// Runs check(w) for w in [0, n), serially or in parallel; check returns why item w fails, or
// nothing. The reported failure is the first in file order whatever the threads (later items
// are skipped once an earlier one failed).
template <class Check>
std::optional<std::string> first_failure(std::size_t n, unsigned threads, const Check& check) {
  std::atomic<std::size_t> first{n};
  std::vector<std::string> reasons(n);
  auto run = [&](std::size_t w) {
    if (w > first.load(std::memory_order_relaxed)) return;  // an earlier item already failed
    std::optional<std::string> why = check(w);
    if (!why) return;
    reasons[w] = std::move(*why);
    std::size_t cur = first.load();
    while (w < cur && !first.compare_exchange_weak(cur, w)) {
    }
  };
  if (threads == 1) {
    for (std::size_t w = 0; w < n; ++w) run(w);
  } else {
    std::optional<tbb::global_control> limit;
    if (threads > 1) limit.emplace(tbb::global_control::max_allowed_parallelism, threads);
    tbb::parallel_for(std::size_t{0}, n, run);
  }
  if (first < n) return reasons[first];
  return std::nullopt;
}

}  // namespace

VerifyReport verify_certificate_text(const std::string& text, const VerifyOptions& o) {
  VerifyReport rep;
  rep.bytes = text.size();
  Certificate c;
  try {
    c = parse_certificate(text);
  } catch (const NotACertificate& e) {
    rep.exit_code = 2;
    rep.reason = e.what();
    return rep;
  } catch (const TooLarge& e) {
    rep.exit_code = 2;
    rep.reason = e.what();
    return rep;
  } catch (const FormatError& e) {
    rep.exit_code = 1;
    rep.reason = e.what();
    return rep;
  }
  rep.cases = c.cases.size();
  for (const auto& r : c.cases) rep.boxes += r.cells.size();
  rep.exit_code = 1;
  ParamValues values;  // what the claim must be about (params_failure)
  if (auto e = params_failure(c, o, values, rep)) {
    rep.reason = *e;
    return rep;
  }
  rep.min_margin = values.min_margin;
  if (auto e = structure_failure(c)) {
    rep.reason = *e;
    return rep;
  }

  // The Appendix records' structure and question, before any costly box (cheap), and the
  // question bound to the bounds reference when one is given.
  if (auto e = constants_structure_failure(c, values)) {
    rep.reason = *e;
    return rep;
  }
  if (!o.reference_file.empty()) {
    Question f;
    try {
      f = read_reference_values(o.reference_file);
    } catch (const ParamsFileError& e) {
      rep.exit_code = 2;
      rep.reason = e.what();
      return rep;
    }
    if (c.constants.empty()) {
      rep.reason =
          "constants: the certificate has no Appendix records, so nothing in it is about " +
          o.reference_file;
      return rep;
    }
    if (auto e = question_differs_in(c.question, f, o.reference_file)) {
      rep.reason = *e;
      return rep;
    }
    rep.reference_bound = true;
  }
  std::atomic<std::size_t> total{0};  // evaluations in all, against max_total_evaluations
  std::atomic<bool> over_budget{false};
  auto budget_left = [&] {
    if (total.load(std::memory_order_relaxed) < o.max_total_evaluations) return true;
    over_budget = true;
    return false;
  };
  auto budget_report = [&] {
    rep.exit_code = 3;
    rep.reason = "budget: more than " + std::to_string(o.max_total_evaluations) +
                 " evaluations in all (raise it with --max-evaluations); nothing is decided";
    return rep;
  };

  // Every box's bound, from the checker's own transcription of the closed form of det H̄_g
  // (Coq det_Hg_bar_Nd, Nd_Nc) in Arb (det_closed.hpp).
  std::vector<std::unique_ptr<DetClosed>> dets;
  std::vector<std::pair<std::size_t, std::size_t>> work;  // (case, box) in file order
  for (std::size_t i = 0; i < c.cases.size(); ++i) {
    const CaseRecord& r = c.cases[i];
    dets.push_back(std::make_unique<DetClosed>(
        CaseParams{values.eps[0], values.eps[1], values.eps[2], values.eps[3], r.mu, r.eps_sign,
                   values.eta_lo, values.eta_hi}));
    for (std::size_t b = 0; b < r.cells.size(); ++b) work.emplace_back(i, b);
  }
  std::atomic<std::size_t> evaluations{0}, bisected{0};
  auto check = [&](std::size_t w) -> std::optional<std::string> {
    const auto [i, b] = work[w];
    const CaseRecord& r = c.cases[i];
    const Cell& cell = r.cells[b];
    const UnitBox box = unit_box(cell);
    if (!budget_left()) return std::nullopt;
    const Confirmation k =
        dets[i]->confirm(box, r.det_sign, cell.bound, o.max_depth, o.max_evaluations);
    evaluations += k.evaluations;
    total += k.evaluations;
    if (k.splits > 0) ++bisected;
    if (k.confirmed) return std::nullopt;
    std::string why =
        case_name(r, i) + ": " + describe(cell, b) + ": bound: claimed " + hex_double(cell.bound);
    std::array<double, 3> centre;
    for (int d = 0; d < 3; ++d) centre[d] = 0.5 * (box.lo[d] + box.hi[d]);
    const auto v = dets[i]->at_unit_point(centre);
    const double at_centre = r.det_sign > 0 ? v[1] : -v[0];  // upper bound of sign·det there
    if (at_centre < cell.bound)
      why += " is false: sign*det(H_g_bar) <= " + hex_double(at_centre) + " at the box centre";
    else if (k.refuted)
      why += " is false: sign*det(H_g_bar) <= " + hex_double(k.value) + " at unit point (" +
             hex_double(k.point[0]) + ", " + hex_double(k.point[1]) + ", " +
             hex_double(k.point[2]) + ")";
    else
      why += " not confirmed (weakest lower bound " + hex_double(k.best) + " after " +
             std::to_string(k.evaluations) + " evaluations)";
    return why;
  };
  const std::optional<std::string> det_failure = first_failure(work.size(), o.threads, check);
  rep.evaluations = evaluations;
  rep.bisected_boxes = bisected;
  if (over_budget) return budget_report();
  if (det_failure) {
    rep.reason = *det_failure;
    return rep;
  }

  // The Appendix constants, once every case's det bound is proven (κ's transcription floors
  // sign·N(α) at the case's L: |N| = |det H̄_g|(1 + w²)^{3/2} ≥ L).
  const Question& q = c.question;
  ClassConsts cls;
  cls.W = q.W;
  cls.u_r_max = q.u_r_max;
  cls.u_r3_max = q.u_r3_max;
  cls.eta_bar_dot_max = q.eta_bar_dot_max;
  cls.K_norm = k_norm_upper(q.K);
  cls.K_diag = {q.K[0], q.K[4], q.K[8]};
  std::vector<std::unique_ptr<ConstantClaim>> claims;
  std::vector<std::pair<std::size_t, std::size_t>> kwork;  // (record, box) in file order
  for (std::size_t i = 0; i < c.constants.size(); ++i) {
    const ConstantRecord& k = c.constants[i];
    const CaseRecord& r = c.cases[k.case_index];
    const CaseParams cp{values.eps[0], values.eps[1], values.eps[2], values.eps[3],
                        r.mu,          r.eps_sign,    k.eta_lo,      k.eta_hi};
    if (k.kind == ConstantKind::kKappa22) {
      claims.push_back(std::make_unique<Kappa22>(cp, r.det_sign, r.L, cls));
    } else if (k.kind != ConstantKind::kKappa24) {
      claims.push_back(std::make_unique<NormClaim>(norm_kind(k.kind), cp, r.det_sign, r.L, cls));
    } else {
      auto kappa = std::make_unique<Kappa>(cp, k.W, r.det_sign, r.L);
      if (!kappa->end_reduction_valid()) {
        rep.reason = constant_name(k, i) +
                     ": W_g: not proven positive definite with W11 (W^-1)11 <= 25 (the "
                     "eta_bar-end reduction of kappa needs both)";
        return rep;
      }
      claims.push_back(std::move(kappa));
    }
    for (std::size_t b = 0; b < k.cells.size(); ++b) kwork.emplace_back(i, b);
  }
  // A beta1 box and the same cell of the beta0 record of its case (the same case parameters,
  // eta_bar range and class): both claims confirmed together, sharing their common factor
  // (NormClaim::confirm_with_beta0), once, by whichever of their two work items runs first;
  // each item then reports its own claim's confirmation, as if confirmed alone.
  struct BetaPair {
    std::size_t beta1 = 0, box1 = 0, beta0 = 0, box0 = 0;
    std::once_flag once;
    std::array<Confirmation, 2> result;
  };
  std::vector<std::unique_ptr<BetaPair>> pairs;
  std::vector<std::pair<BetaPair*, std::size_t>> paired(kwork.size(), {nullptr, 0});
  {
    std::vector<std::size_t> first_item(c.constants.size() + 1, 0);
    for (std::size_t i = 0; i < c.constants.size(); ++i)
      first_item[i + 1] = first_item[i] + c.constants[i].cells.size();
    using CellKey = std::pair<std::array<unsigned, 3>, std::array<std::uint64_t, 3>>;
    for (std::size_t i = 0; i < c.constants.size(); ++i) {
      const ConstantRecord& k1 = c.constants[i];
      if (k1.kind != ConstantKind::kBeta1) continue;
      for (std::size_t j = 0; j < c.constants.size(); ++j) {
        const ConstantRecord& k0 = c.constants[j];
        if (k0.kind != ConstantKind::kBeta0 || k0.case_index != k1.case_index ||
            k0.eta_lo != k1.eta_lo || k0.eta_hi != k1.eta_hi)
          continue;
        std::map<CellKey, std::size_t> at;
        for (std::size_t b = 0; b < k0.cells.size(); ++b)
          at.emplace(CellKey{k0.cells[b].level, k0.cells[b].index}, b);
        for (std::size_t b = 0; b < k1.cells.size(); ++b) {
          const auto it = at.find(CellKey{k1.cells[b].level, k1.cells[b].index});
          if (it == at.end() || paired[first_item[j] + it->second].first != nullptr) continue;
          pairs.push_back(std::make_unique<BetaPair>());
          BetaPair& p = *pairs.back();
          p.beta1 = i, p.box1 = b, p.beta0 = j, p.box0 = it->second;
          paired[first_item[i] + b] = {&p, 0};
          paired[first_item[j] + it->second] = {&p, 1};
        }
        break;  // the first beta0 record of the case; any other is confirmed alone
      }
    }
  }
  auto confirm_item = [&](std::size_t w) {
    const auto [i, b] = kwork[w];
    const Cell& cell = c.constants[i].cells[b];
    const auto [p, side] = paired[w];
    if (p == nullptr)
      return claims[i]->confirm(unit_box(cell), cell.bound, o.max_depth, o.max_evaluations);
    std::call_once(p->once, [&, p = p] {
      const Cell& c1 = c.constants[p->beta1].cells[p->box1];
      const Cell& c0 = c.constants[p->beta0].cells[p->box0];
      p->result =
          static_cast<const NormClaim&>(*claims[p->beta1])
              .confirm_with_beta0(unit_box(c1), c1.bound, c0.bound, o.max_depth, o.max_evaluations);
    });
    return p->result[side];
  };
  std::atomic<std::size_t> kevaluations{0}, kbisected{0};
  auto kcheck = [&](std::size_t w) -> std::optional<std::string> {
    const auto [i, b] = kwork[w];
    const ConstantRecord& k = c.constants[i];
    const Cell& cell = k.cells[b];
    if (!budget_left()) return std::nullopt;
    const Confirmation r = confirm_item(w);
    kevaluations += r.evaluations;
    total += r.evaluations;
    if (r.splits > 0) ++kbisected;
    if (r.confirmed) return std::nullopt;
    std::string why = constant_name(k, i) + ": " + describe(cell, b) + ": bound: claimed " +
                      hex_double(cell.bound);
    if (r.refuted && k.kind == ConstantKind::kKappa24)
      why += " is false: kappa >= " + hex_double(r.value) + " at unit point (" +
             hex_double(r.point[0]) + ", " + hex_double(r.point[1]) + ") at the eta_bar " +
             (r.point[2] == 0 ? "lower" : "upper") + " end";
    else if (r.refuted)
      why += std::string(" is false: ") + norm_label(k.kind) + " >= " + hex_double(r.value) +
             " at unit point (" + hex_double(r.point[0]) + ", " + hex_double(r.point[1]) + ", " +
             hex_double(r.point[2]) + ")";
    else
      why += " not confirmed (weakest upper bound " + hex_double(r.best) + " after " +
             std::to_string(r.evaluations) + " evaluations)";
    return why;
  };
  const std::optional<std::string> kappa_failure = first_failure(kwork.size(), o.threads, kcheck);
  rep.constant_boxes = kwork.size();
  rep.constant_evaluations = kevaluations;
  rep.constant_bisected = kbisected;
  if (over_budget) return budget_report();
  if (kappa_failure) {
    rep.reason = *kappa_failure;
    return rep;
  }
  rep.constants = c.constants.size();
  for (const ConstantRecord& k : c.constants) {
    VerifyReport::KindSummary& s = rep.kinds[static_cast<std::size_t>(k.kind)];
    s.upper = std::max(s.upper, k.upper);
    ++s.records;
  }
  if (!c.constants.empty()) {
    rep.question = q;
    auto up = [&](ConstantKind k) { return rep.of(k).upper; };
    SupremaUpper su;
    su.kappa = up(q.step1 == 24 ? ConstantKind::kKappa24 : ConstantKind::kKappa22);
    su.sigma1 = up(ConstantKind::kSigma1);
    su.f12 = up(ConstantKind::kF12);
    su.x4_star = up(ConstantKind::kX4);
    su.f_g = up(ConstantKind::kFg);
    su.q0 = up(ConstantKind::kQ0);
    su.beta1 = up(ConstantKind::kBeta1);
    su.beta0 = up(ConstantKind::kBeta0);
    su.rho22 = up(ConstantKind::kRho22);
    rep.limsups = appendix_limsups(q.step1, su, values.eps[4], values.eps[5], q.eps_g, q.K);
  }
  rep.exit_code = 0;
  rep.L = c.result_L;
  return rep;
}

std::optional<std::string> question_differs(const Question& q, const Question& f,
                                            const std::string& file) {
  return question_differs_in(q, f, file);
}

VerifyReport verify_certificate_file(const std::string& path, const VerifyOptions& o) {
  std::string text;
  if (auto e = read_file(path, text)) {
    VerifyReport rep;
    rep.exit_code = 2;
    rep.reason = e->substr(path.size() + 2);  // "(file): ...", without the path
    return rep;
  }
  return verify_certificate_text(text, o);
}

}  // namespace skateproof::checker
