#include "skateproof/campaign/summary.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>

#include "skateproof/io/decimal.hpp"
#include "skateproof/io/hash.hpp"
#include "skateproof/io/json.hpp"
#include "skateproof/campaign/records.hpp"
#include "skateproof/campaign/predict.hpp"

namespace skateproof::campaign {

namespace {

// Nearest-rank quantile of sorted values.
double quantile(const std::vector<double>& v, double p) {
  return v[static_cast<std::size_t>(std::floor(p * double(v.size() - 1)))];
}

constexpr int kBins = 20;

// The table's "claimed" column: yes (checked on every ok run), no, or "unchk" (claimed by
// the bounds, not checked on some run: see the NOT CHECKED lines).
const char* claimed_text(const nlohmann::ordered_json& e) {
  if (e.at("claimed").get<bool>()) return "yes";
  return e.contains("claimed_by_bounds") && e.at("claimed_by_bounds").get<bool>() ? "unchk" : "no";
}

// Histogram range: [0, max(1, largest)] for ratios, [0, largest] for raw values.
nlohmann::ordered_json histogram(const std::vector<double>& v, bool ratio) {
  double top = v.empty() ? 1.0 : v.back();
  if (ratio) top = std::max(1.0, top);
  if (!(top > 0)) top = 1.0;
  std::vector<long> counts(kBins, 0);
  for (double x : v) ++counts[std::size_t(std::min(kBins - 1, int(x / top * kBins)))];
  return {{"lo", 0.0}, {"hi", top}, {"counts", counts}};
}

// The refereeing of run r: its levels and, per claimed quantity with verdict `which`, the
// window ratio judged and its estimated error.
nlohmann::ordered_json referee_json(const RunRecord& r, const Predicted& p, Verdict which) {
  nlohmann::ordered_json q = nlohmann::ordered_json::object();
  for (std::size_t k = 0; k < kQuantities; ++k)
    if (p.claimed[k] && r.verdict[k] == which)
      q[kQuantityNames[k]] = {{"ratio", io::number_or_null(r.referee_ratio[k])},
                              {"error", io::number_or_null(r.referee_error[k])}};
  return {{"levels", r.referee_levels}, {"status", to_string(r.referee_status)}, {"quantities", q}};
}

}  // namespace

nlohmann::ordered_json summarize(const nlohmann::ordered_json& meta,
                                 std::vector<RunRecord> records) {
  std::sort(records.begin(), records.end(),
            [](const RunRecord& a, const RunRecord& b) { return a.index < b.index; });
  const Predicted p = predicted_from_meta(meta);
  nlohmann::ordered_json s;
  s["campaign"] = meta.at("campaign");
  s["description"] = meta.at("description");
  s["hash"] = meta.at("hash");
  s["params"] = meta.at("params");
  s["bounds"] = meta.at("bounds");
  s["regime"] = meta.at("regime");
  s["reason"] = meta.at("reason");
  s["kappa_upper"] = meta.at("kappa_upper");
  s["kappa_attained"] = meta.at("kappa_attained");
  s["nominal"] = meta.at("nominal");
  s["runs"] = meta.at("runs");
  const long total = meta.at("runs").get<long>();
  long ok = 0, budget = 0, nonfinite = 0;
  for (const RunRecord& r : records) {
    ok += r.status == RunStatus::kOk;
    budget += r.status == RunStatus::kBudget;
    nonfinite += r.status == RunStatus::kNonFinite;
  }
  s["finished"] = static_cast<long>(records.size());
  s["complete"] = static_cast<long>(records.size()) == total;
  s["ok"] = ok;
  s["budget_exhausted"] = budget;
  s["nonfinite"] = nonfinite;
  nlohmann::ordered_json viol = nlohmann::ordered_json::array();
  for (const RunRecord& r : records)
    if (violates(r, p)) {
      nlohmann::ordered_json v;
      v["run"] = r.index;
      v["seed"] = io::hex64(r.seed);
      v["status"] = to_string(r.status);
      v["kinds"] = r.kinds;
      for (std::size_t q = 0; q < kQuantities; ++q)
        if (p.claimed[q]) v[kQuantityNames[q]] = io::number_or_null(r.observed[q]);
      nlohmann::ordered_json w;
      for (std::size_t q = 0; q < kQuantities; ++q)
        if (p.claimed[q] && (r.window_violations >> q & 1u))
          w[kQuantityNames[q]] = io::number_or_null(r.window_ratio[q]);
      v["window_ratio"] = w;
      v["z_g_t1"] = r.z_g_t1;
      v["z_xi_t1"] = r.z_xi_t1;
      v["referee"] = referee_json(r, p, Verdict::kViolated);
      viol.push_back(v);
    }
  s["violations"] = static_cast<long>(viol.size());
  s["violating_runs"] = viol;
  // No silent drop: an ok run on which a claimed bound was not checked (its precondition
  // failed at the window start, e.g. kappa (|eps5| + delta) >= 1 for z_g and g~, so no
  // finite-window bound exists: window_ratio is NaN) is named with the quantities it leaves
  // unchecked and delta = |z_xi(t1)|.
  nlohmann::ordered_json unchecked = nlohmann::ordered_json::array();
  std::array<long, kQuantities> not_checked{};
  for (const RunRecord& r : records) {
    if (r.status != RunStatus::kOk) continue;
    nlohmann::ordered_json qn = nlohmann::ordered_json::array();
    for (std::size_t q = 0; q < kQuantities; ++q)
      if (!checked_on(r, p, q)) {
        qn.push_back(kQuantityNames[q]);
        ++not_checked[q];
      }
    if (!qn.empty())
      unchecked.push_back({{"run", r.index},
                           {"seed", io::hex64(r.seed)},
                           {"kinds", r.kinds},
                           {"quantities", qn},
                           {"z_xi_t1", r.z_xi_t1}});
  }
  s["unchecked"] = static_cast<long>(unchecked.size());
  s["unchecked_runs"] = unchecked;
  // Refereeing (run.hpp's Verdict): how the runs above a claimed bound at the campaign
  // tolerance came out, each run counted once, by its worst verdict.
  nlohmann::ordered_json unresolved = nlohmann::ordered_json::array();
  long refereed = 0, held = 0, attained = 0, violated = 0, unres = 0, steps = 0;
  int levels = 0;
  for (const RunRecord& r : records) {
    if (r.status != RunStatus::kOk || r.referee_levels == 0) continue;
    ++refereed;
    steps += r.referee_steps;
    levels = std::max(levels, r.referee_levels);
    bool a = false, u = false, v = false;
    for (std::size_t q = 0; q < kQuantities; ++q) {
      if (!p.claimed[q]) continue;
      a = a || r.verdict[q] == Verdict::kAttained;
      u = u || r.verdict[q] == Verdict::kUnresolved;
      v = v || r.verdict[q] == Verdict::kViolated;
    }
    (v ? violated : u ? unres : a ? attained : held) += 1;
    if (u && !v)
      unresolved.push_back({{"run", r.index},
                            {"seed", io::hex64(r.seed)},
                            {"kinds", r.kinds},
                            {"referee", referee_json(r, p, Verdict::kUnresolved)}});
  }
  s["refereed"] = {{"runs", refereed},       {"held", held},
                   {"attained", attained},   {"violated", violated},
                   {"unresolved", unres},    {"max_levels", levels},
                   {"steps", steps},         {"factor", kRefereeFactor},
                   {"floor", kRefereeFloor}, {"budget_factor", kRefereeBudget}};
  s["unresolved"] = static_cast<long>(unresolved.size());
  s["unresolved_runs"] = unresolved;
  nlohmann::ordered_json qs;
  for (std::size_t q = 0; q < kQuantities; ++q) {
    std::vector<double> v;
    for (const RunRecord& r : records)
      if (r.status == RunStatus::kOk) v.push_back(r.observed[q]);
    std::sort(v.begin(), v.end());
    nlohmann::ordered_json e;
    const bool has = std::isfinite(p.upper[q]);
    e["predicted_upper"] = io::number_or_null(p.upper[q]);
    // "claimed": the bound was claimed and checked on every ok run; "claimed_by_bounds": the
    // bounds claim it (predict.hpp), "not_checked": the ok runs on which it was not checked.
    e["claimed"] = p.claimed[q] && not_checked[q] == 0;
    e["claimed_by_bounds"] = p.claimed[q];
    e["not_checked"] = not_checked[q];
    long exc = 0;
    for (double x : v) exc += has && x > p.upper[q];
    e["exceedances"] = exc;
    // Conservatism of the claimed finite-window bound: max over each run's window of
    // observed(t)/bound(t), quantiles over the runs.
    std::vector<double> wr;
    for (const RunRecord& r : records)
      if (r.status == RunStatus::kOk && std::isfinite(r.window_ratio[q]))
        wr.push_back(r.window_ratio[q]);
    std::sort(wr.begin(), wr.end());
    if (!wr.empty())
      e["window_ratio"] = {
          {"p50", quantile(wr, 0.5)}, {"p90", quantile(wr, 0.9)}, {"max", wr.back()}};
    else
      e["window_ratio"] = nullptr;
    // The refereed runs of this quantity (above its claimed bound at the campaign tolerance)
    // by verdict; for those attained within the estimated error, the largest excess
    // (judged ratio - 1) and the largest estimated error e.
    std::array<long, 5> by{};  // held, attained, violated, unresolved, skipped
    double max_excess = -1, max_error = -1;
    for (const RunRecord& r : records) {
      if (r.status != RunStatus::kOk || !p.claimed[q]) continue;
      switch (r.verdict[q]) {
        case Verdict::kHeld:
          ++by[0];
          break;
        case Verdict::kAttained:
          ++by[1];
          max_excess = std::max(max_excess, r.referee_ratio[q] - 1);
          max_error = std::max(max_error, r.referee_error[q]);
          break;
        case Verdict::kViolated:
          ++by[2];
          break;
        case Verdict::kUnresolved:
          ++by[3];
          break;
        case Verdict::kSkipped:
          ++by[4];
          break;
        default:
          break;
      }
    }
    const auto or_null = [](double x) {
      return x >= 0 ? nlohmann::ordered_json(x) : nlohmann::ordered_json();
    };
    e["refereed"] = {{"runs", by[0] + by[1] + by[2] + by[3] + by[4]},
                     {"held", by[0]},
                     {"attained", by[1]},
                     {"violated", by[2]},
                     {"unresolved", by[3]},
                     {"skipped", by[4]},
                     {"attained_max_excess", or_null(max_excess)},
                     {"attained_max_error", or_null(max_error)}};
    if (!v.empty()) {
      double sum = 0;
      for (double x : v) sum += x;  // ascending order: deterministic
      e["observed"] = {{"min", v.front()},        {"p50", quantile(v, 0.5)},
                       {"p90", quantile(v, 0.9)}, {"p99", quantile(v, 0.99)},
                       {"max", v.back()},         {"mean", sum / double(v.size())}};
      if (has) {
        std::vector<double> rt;
        for (double x : v) rt.push_back(x / p.upper[q]);
        e["ratio_observed_over_predicted"] = {
            {"p50", quantile(rt, 0.5)}, {"p90", quantile(rt, 0.9)}, {"max", rt.back()}};
        e["histogram_ratio"] = wr.empty() ? histogram(rt, true) : histogram(wr, true);
      } else {
        e["ratio_observed_over_predicted"] = nullptr;
        e["histogram_observed"] = histogram(v, false);
      }
    } else {
      e["observed"] = nullptr;
      e["ratio_observed_over_predicted"] = nullptr;
    }
    qs[kQuantityNames[q]] = e;
  }
  s["quantities"] = qs;
  return s;
}

int print_summary(const nlohmann::ordered_json& s, std::ostream& os) {
  char line[256];
  os << "campaign " << s.at("campaign").get<std::string>() << " (hash "
     << s.at("hash").get<std::string>() << "): " << s.at("description").get<std::string>() << "\n";
  const std::string regime = s.at("regime").get<std::string>();
  os << "  bounds: "
     << (regime == "none" ? std::string("none predicted (no bounds file)")
                          : s.at("reason").get<std::string>())
     << (s.at("nominal").get<bool>() ? "" : "; friction or saturation: no bound claimed") << "\n";
  os << "  runs: " << s.at("finished").get<long>() << " of " << s.at("runs").get<long>()
     << " finished, " << s.at("ok").get<long>() << " ok, " << s.at("budget_exhausted").get<long>()
     << " stopped by the step budget, " << s.at("nonfinite").get<long>() << " non-finite\n";
  os << "  quantity    limsup <=  claimed  observed p50 / max    window observed/bound "
        "p50 / p90 / max  viol\n";
  for (const char* q : kQuantityNames) {
    const auto& e = s.at("quantities").at(q);
    // Observations and their ratios are estimates (nearest); the predicted limsup is an upper
    // bound (rounded up).
    const auto num = [](const nlohmann::ordered_json& j) {
      return j.is_null() ? std::string("-") : io::nearest(j.get<double>(), 4);
    };
    const auto up = [](const nlohmann::ordered_json& j) {
      return j.is_null() ? std::string("-") : io::upper(j.get<double>(), 4);
    };
    const auto& ob = e.at("observed");
    const auto& wr = e.at("window_ratio");
    long nv = 0;
    for (const auto& r : s.at("violating_runs"))
      if (r.at("window_ratio").contains(q)) ++nv;
    std::snprintf(line, sizeof line, "  %-9s  %10s  %-7s  %8s / %-8s  %8s / %-8s / %-8s  %ld\n", q,
                  up(e.at("predicted_upper")).c_str(), claimed_text(e),
                  ob.is_null() ? "-" : num(ob.at("p50")).c_str(),
                  ob.is_null() ? "-" : num(ob.at("max")).c_str(),
                  wr.is_null() ? "-" : num(wr.at("p50")).c_str(),
                  wr.is_null() ? "-" : num(wr.at("p90")).c_str(),
                  wr.is_null() ? "-" : num(wr.at("max")).c_str(), nv);
    os << line;
  }
  // Refereeing (run.hpp's Verdict): the runs above a claimed bound at the campaign tolerance.
  if (s.contains("refereed") && s.at("refereed").at("runs").get<long>() > 0) {
    const auto& rf = s.at("refereed");
    os << "  refereed: " << rf.at("runs").get<long>()
       << " run(s) above a claimed bound at the campaign tolerance, re-run with both tolerances "
       << io::shortest(rf.at("factor").get<double>()) << "x tighter per level down to "
       << io::shortest(rf.at("floor").get<double>()) << " (at most "
       << rf.at("max_levels").get<int>() << " level(s), " << rf.at("steps").get<long>()
       << " steps in all): " << rf.at("held").get<long>() << " held there, "
       << rf.at("attained").get<long>() << " attained within the estimated error, "
       << rf.at("violated").get<long>() << " violated, " << rf.at("unresolved").get<long>()
       << " unresolved\n";
  }
  for (const char* q : kQuantityNames) {
    const auto& e = s.at("quantities").at(q);
    if (!e.contains("refereed")) continue;
    const auto& rf = e.at("refereed");
    const long n = rf.at("attained").get<long>();
    if (n > 0)
      os << "  " << q << ": " << n << " run" << (n == 1 ? "" : "s")
         << " attained within the estimated error e = |ratio - ratio one level looser|: "
            "observed/bound - 1 on the refereed run <= "
         << io::upper(rf.at("attained_max_excess").get<double>(), 2)
         << ", e <= " << io::upper(rf.at("attained_max_error").get<double>(), 2)
         << " (an estimate from two float runs, not a proof)\n";
  }
  // Claimed bounds left unchecked on some runs: never a silent success.
  for (const char* q : kQuantityNames) {
    const auto& e = s.at("quantities").at(q);
    const long n = e.contains("not_checked") ? e.at("not_checked").get<long>() : 0;
    if (n > 0)
      os << "  " << q << ": claimed by the bounds but NOT CHECKED on " << n << " of "
         << s.at("ok").get<long>() << " ok runs (no finite-window bound at the window start"
         << (std::string(q) == "z_g" || std::string(q) == "g_tilde"
                 ? ": kappa (|eps5| + |z_xi(t1)|) < 1 is not proven there)"
                 : ")")
         << "\n";
  }
  const nlohmann::ordered_json none = nlohmann::ordered_json::array();
  const auto& unchecked = s.contains("unchecked_runs") ? s.at("unchecked_runs") : none;
  std::string unchecked_list;
  for (const auto& r : unchecked) {
    os << "NOT CHECKED: run " << r.at("run").get<long>() << " seed "
       << r.at("seed").get<std::string>() << " (reference " << r.at("kinds").get<std::string>()
       << "):";
    for (const auto& q : r.at("quantities")) os << " " << q.get<std::string>();
    os << "; |z_xi(t1)| = " << io::nearest(r.at("z_xi_t1").get<double>(), 4) << "\n";
    unchecked_list += (unchecked_list.empty() ? "" : ",") + std::to_string(r.at("run").get<long>());
  }
  const long v = s.at("violations").get<long>();
  for (const auto& r : s.at("violating_runs")) {
    os << "VIOLATION: run " << r.at("run").get<long>() << " seed "
       << r.at("seed").get<std::string>() << " (" << r.at("status").get<std::string>()
       << ", reference " << r.at("kinds").get<std::string>() << "):";
    for (const char* q : kQuantityNames)
      if (r.at("window_ratio").contains(q)) {
        const auto& x = r.at("window_ratio").at(q);
        os << " " << q << " observed/bound = "
           << (x.is_null() ? std::string("nan") : std::to_string(x.get<double>()));
        if (r.contains("referee") && r.at("referee").at("quantities").contains(q)) {
          const auto& rq = r.at("referee").at("quantities").at(q);
          const auto num = [](const nlohmann::ordered_json& j) {
            return j.is_null() ? std::string("nan") : io::nearest(j.get<double>(), 7);
          };
          os << " (refereed " << r.at("referee").at("levels").get<int>()
             << " level(s): " << num(rq.at("ratio")) << ", estimated error " << num(rq.at("error"))
             << ")";
        }
      }
    if (r.at("status").get<std::string>() != "ok") os << " (every claimed bound)";
    os << "\n";
  }
  if (v > 0) {
    os << v << " run(s) violate a proven bound: a bug in the code or in the paper\n";
    return 1;
  }
  const auto& unresolved = s.contains("unresolved_runs") ? s.at("unresolved_runs") : none;
  std::string unresolved_list;
  for (const auto& r : unresolved) {
    const auto& rf = r.at("referee");
    const std::string st = rf.at("status").get<std::string>();
    os << "UNRESOLVED: run " << r.at("run").get<long>() << " seed "
       << r.at("seed").get<std::string>() << " (reference " << r.at("kinds").get<std::string>()
       << "):";
    for (const auto& [q, x] : rf.at("quantities").items()) os << " " << q;
    os << "; above the bound at the campaign tolerance, and the refereed run at level "
       << rf.at("levels").get<int>() << " "
       << (st == "budget"      ? "was stopped by the step budget"
           : st == "nonfinite" ? "went non-finite"
                               : "has no finite-window bound (or its looser run has none)")
       << "\n";
    unresolved_list +=
        (unresolved_list.empty() ? "" : ",") + std::to_string(r.at("run").get<long>());
  }
  if (!unchecked.empty() || !unresolved.empty()) {
    if (!unchecked.empty())
      os << unchecked.size() << " run(s) leave a claimed bound unchecked (runs " << unchecked_list
         << "): the campaign proves nothing about them\n";
    if (!unresolved.empty())
      os << unresolved.size() << " run(s) above a claimed bound could not be refereed (runs "
         << unresolved_list << "): unresolved\n";
    return 3;
  }
  const long expected =
      s.contains("shard_runs") ? s.at("shard_runs").get<long>() : s.at("runs").get<long>();
  if (s.at("finished").get<long>() < expected || s.at("budget_exhausted").get<long>() > 0 ||
      s.at("nonfinite").get<long>() > 0)
    return 3;
  return 0;
}

}  // namespace skateproof::campaign
