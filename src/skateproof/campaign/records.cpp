#include "skateproof/campaign/records.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include "skateproof/io/files.hpp"
#include "skateproof/io/hash.hpp"
#include "skateproof/io/hexfloat.hpp"
#include "skateproof/io/json.hpp"
#include "skateproof/io/wire.hpp"

namespace skateproof::campaign {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

namespace {

std::string with_checksum(const std::string& body) {
  return body + " #" + io::hex64(io::fnv1a64(body)) + "\n";
}

// The body of a line whose checksum is right, or nullopt.
std::optional<std::string> checked_body(const std::string& line) {
  const std::size_t k = line.rfind(" #");
  if (k == std::string::npos || line.size() != k + 2 + 16) return std::nullopt;
  const std::string body = line.substr(0, k);
  if (io::hex64(io::fnv1a64(body)) != line.substr(k + 2)) return std::nullopt;
  return body;
}

// A recorded value: exact hex, or nan for a quantity a failed run did not measure.
std::string value_text(double x) { return std::isnan(x) ? "nan" : io::to_hex(x); }
std::optional<double> parse_value(const std::string& s) {
  if (s == "nan") return std::numeric_limits<double>::quiet_NaN();
  return io::from_hex(s);
}

[[noreturn]] void bad_line(const std::string& file, std::size_t line, const std::string& what) {
  throw InputError(file + ": line " + std::to_string(line) + ": " + what);
}

std::optional<RunStatus> parse_status(const std::string& s) {
  for (RunStatus x : {RunStatus::kOk, RunStatus::kBudget, RunStatus::kNonFinite})
    if (s == to_string(x)) return x;
  return std::nullopt;
}

// The fields of a record line's body (its checksum already checked).
RunRecord parse_body(const std::string& body, const std::string& path, std::size_t line) {
  std::istringstream is(body);
  std::string tag, seed, status, x[kQuantities], treached, w[kQuantities], zg1, zxi1, verdicts,
      rstatus, rr[kQuantities], re[kQuantities];
  RunRecord r;
  is >> tag >> r.index >> seed >> status;
  for (auto& s : x) is >> s;
  is >> r.steps >> treached >> r.kinds;
  for (auto& s : w) is >> s;
  is >> r.window_violations >> zg1 >> zxi1 >> r.referee_levels >> r.referee_steps >> rstatus >>
      verdicts;
  for (auto& s : rr) is >> s;
  for (auto& s : re) is >> s;
  if (!is || tag != "R") bad_line(path, line, "malformed record");
  if (verdicts.size() != kQuantities) bad_line(path, line, "malformed verdicts '" + verdicts + "'");
  for (std::size_t q = 0; q < kQuantities; ++q) {
    const char v = verdicts[q];
    if (std::string("-HRAVUS").find(v) == std::string::npos)
      bad_line(path, line, "malformed verdicts '" + verdicts + "'");
    r.verdict[q] = Verdict(v);
    const auto a = parse_value(rr[q]), b = parse_value(re[q]);
    if (!a || !b) bad_line(path, line, "malformed referee value");
    r.referee_ratio[q] = *a;
    r.referee_error[q] = *b;
    if (bool(r.window_violations >> q & 1u) != (r.verdict[q] == Verdict::kViolated))
      bad_line(path, line, "window_violations disagrees with the verdicts '" + verdicts + "'");
  }
  const auto rs = parse_status(rstatus);
  if (!rs) bad_line(path, line, "unknown referee status '" + rstatus + "'");
  r.referee_status = *rs;
  const auto sd = io::parse_hex64(seed);
  if (!sd) bad_line(path, line, "malformed seed '" + seed + "'");
  r.seed = *sd;
  const auto st = parse_status(status);
  if (!st) bad_line(path, line, "unknown run status '" + status + "'");
  r.status = *st;
  for (std::size_t q = 0; q < kQuantities; ++q) {
    const auto v = parse_value(x[q]);
    if (!v) bad_line(path, line, "malformed value '" + x[q] + "'");
    r.observed[q] = *v;
  }
  for (std::size_t q = 0; q < kQuantities; ++q) {
    const auto v = parse_value(w[q]);
    if (!v) bad_line(path, line, "malformed ratio '" + w[q] + "'");
    r.window_ratio[q] = *v;
  }
  const auto zg = parse_value(zg1), zx = parse_value(zxi1);
  if (!zg || !zx) bad_line(path, line, "malformed window start");
  r.z_g_t1 = *zg;
  r.z_xi_t1 = *zx;
  const auto tr = parse_value(treached);
  if (!tr) bad_line(path, line, "malformed time '" + treached + "'");
  r.t_reached = *tr;
  return r;
}

}  // namespace

nlohmann::ordered_json campaign_meta(const Campaign& c, const Predicted& p) {
  nlohmann::ordered_json m;
  m["campaign"] = c.source;
  m["description"] = c.description;
  m["hash"] = io::hex64(c.hash);
  m["params"] = c.params_path;
  m["bounds"] = c.bounds_path.empty() ? nlohmann::ordered_json(nullptr)
                                      : nlohmann::ordered_json(c.bounds_path);
  m["seed"] = c.seed;
  m["runs"] = c.runs;
  m["t_end"] = c.t_end;
  m["tail"] = c.tail;
  m["nominal"] = c.nominal();
  m["friction_k"] = c.friction_k;
  m["tau_max"] = io::number_or_null(c.control.tau_max);
  m["regime"] = p.regime ? bounds::to_string(*p.regime) : "none";
  m["reason"] = p.reason;
  m["kappa_upper"] = io::number_or_null(p.kappa_upper);
  m["kappa_attained"] = io::number_or_null(p.kappa_attained);
  m["kappa_eps5_upper"] = io::number_or_null(p.kappa_eps5_upper);
  m["lambda_xi_lower"] = io::number_or_null(p.lambda_xi);
  nlohmann::ordered_json pr;
  for (std::size_t q = 0; q < kQuantities; ++q)
    pr[kQuantityNames[q]] = {{"upper", io::number_or_null(p.upper[q])}, {"claimed", p.claimed[q]}};
  m["predicted"] = pr;
  return m;
}

namespace {

// A number written by number_or_null: null stands for a value that is not finite.
double number(const nlohmann::ordered_json& j, double if_null) {
  return j.is_null() ? if_null : j.get<double>();
}

}  // namespace

std::optional<std::string> meta_problem(const nlohmann::ordered_json& meta) {
  if (!meta.is_object()) return "the meta line is not a JSON object";
  using T = nlohmann::ordered_json::value_t;
  const auto has = [&](const char* k, std::initializer_list<T> types) {
    if (!meta.contains(k)) return false;
    const T t = meta.at(k).type();
    for (T u : types)
      if (t == u || (u == T::number_float && (t == T::number_integer || t == T::number_unsigned)))
        return true;
    return false;
  };
  for (const char* k : {"campaign", "description", "hash", "params", "regime", "reason"})
    if (!has(k, {T::string})) return std::string("meta: '") + k + "' missing or not a string";
  if (const std::string r = meta.at("regime").get<std::string>();
      r != "none" && !bounds::regime_from_string(r))
    return "meta: 'regime' is not proven, outside, undecided or none";
  if (!has("bounds", {T::string, T::null})) return "meta: 'bounds' missing or not a string/null";
  if (!has("nominal", {T::boolean})) return "meta: 'nominal' missing or not a boolean";
  if (!has("runs", {T::number_unsigned, T::number_integer}))
    return "meta: 'runs' missing or not an integer";
  for (const char* k : {"kappa_upper", "kappa_attained", "kappa_eps5_upper", "lambda_xi_lower"})
    if (!has(k, {T::number_float, T::null}))
      return std::string("meta: '") + k + "' missing or not a number/null";
  if (!has("predicted", {T::object})) return "meta: 'predicted' missing or not an object";
  for (std::size_t q = 0; q < kQuantities; ++q) {
    const auto& pr = meta.at("predicted");
    if (!pr.contains(kQuantityNames[q]) || !pr.at(kQuantityNames[q]).is_object())
      return std::string("meta: predicted.") + kQuantityNames[q] + " missing";
    const auto& e = pr.at(kQuantityNames[q]);
    if (!e.contains("upper") || !(e.at("upper").is_number() || e.at("upper").is_null()) ||
        !e.contains("claimed") || !e.at("claimed").is_boolean())
      return std::string("meta: predicted.") + kQuantityNames[q] + " needs upper and claimed";
  }
  return std::nullopt;
}

Predicted predicted_from_meta(const nlohmann::ordered_json& meta) {
  Predicted p;
  const std::string regime = meta.at("regime").get<std::string>();
  if (regime != "none") p.regime = bounds::regime_from_string(regime);  // meta_problem checked it
  p.reason = meta.at("reason").get<std::string>();
  p.kappa_upper = number(meta.at("kappa_upper"), kInf);
  p.kappa_attained = number(meta.at("kappa_attained"), std::nan(""));
  p.kappa_eps5_upper = number(meta.at("kappa_eps5_upper"), kInf);
  p.lambda_xi = number(meta.at("lambda_xi_lower"), std::nan(""));
  for (std::size_t q = 0; q < kQuantities; ++q) {
    const auto& e = meta.at("predicted").at(kQuantityNames[q]);
    p.upper[q] = e.at("upper").is_null() ? kInf : e.at("upper").get<double>();
    p.claimed[q] = e.at("claimed").get<bool>();
  }
  return p;
}

namespace {

// A string as one wire word: its bytes in hex ("-" when empty).
std::string wire_text(const std::string& t) {
  if (t.empty()) return "-";
  static const char* const kHex = "0123456789abcdef";
  std::string w;
  for (unsigned char ch : t) {
    w += kHex[ch >> 4];
    w += kHex[ch & 15];
  }
  return w;
}
std::string text_from_wire(const std::string& w) {
  if (w == "-") return "";
  if (w.size() % 2) throw std::logic_error("distribute: malformed text in a message");
  std::string t;
  for (std::size_t i = 0; i < w.size(); i += 2) t += char(std::stoi(w.substr(i, 2), nullptr, 16));
  return t;
}

// The fields of a BoundsResult that are not search leaves, in one order for both directions.
template <class R, class Sup, class Iv, class Dbl, class Int>
void each_bounds_field(R& r, Sup&& sup, Iv&& iv, Dbl&& dbl, Int&& whole) {
  whole(r.step1);
  dbl(r.eta_max);
  for (auto* s : {&r.kappa, &r.inv_Hg, &r.sigma1, &r.f12, &r.dfg_deta, &r.x4_star, &r.f_g, &r.beta1,
                  &r.beta0, &r.q0, &r.rho22, &r.x5})
    sup(*s);
  dbl(r.kappa_used);
  for (auto* i : {&r.lambda_min, &r.K_norm, &r.eps5, &r.eps6, &r.eps_h}) iv(*i);
  for (auto* d :
       {&r.kappa_eps5_upper, &r.kappa_eps5_attained, &r.eps5_bar_lower, &r.sqrt_eps_g_half,
        &r.limsup_x4, &r.limsup_x5, &r.limsup_z_g, &r.limsup_g, &r.relaxation_rate_lower})
    dbl(*d);
  whole(r.boxes);
}

}  // namespace

std::string predicted_to_wire(const Predicted& p) {
  std::string w;
  const auto word = [&w](const std::string& x) { w += (w.empty() ? "" : " ") + x; };
  const auto dbl = [&](double x) { word(io::wire_bits(x)); };
  const auto whole = [&](auto x) { word(std::to_string(x)); };
  for (double u : p.upper) dbl(u);
  for (bool c : p.claimed) whole(int(c));
  word(p.regime ? bounds::to_string(*p.regime) : "-");
  word(wire_text(p.reason));
  for (double x : {p.kappa_upper, p.kappa_attained, p.kappa_eps5_upper, p.lambda_xi}) dbl(x);
  whole(int(bool(p.sharp)));
  if (p.sharp) {
    bounds::BoundsResult r = *p.sharp;
    word(bounds::to_string(r.regime));
    word(wire_text(r.reason));
    each_bounds_field(
        r,
        [&](appendix::Supremum& s) {
          dbl(s.upper);
          dbl(s.attained);
          for (double a : s.at) dbl(a);
          whole(s.mu);
          whole(s.eps_sign);
          whole(s.boxes);
          whole(int(s.converged));
        },
        [&](Interval& i) {
          dbl(i.lower());
          dbl(i.upper());
        },
        dbl, whole);
  }
  return w;
}

Predicted predicted_from_wire(const std::string& s) {
  io::WireReader in(s);
  const auto regime = [&in] {
    const auto r = bounds::regime_from_string(in.word());
    if (!r) throw std::logic_error("distribute: malformed regime in a message");
    return *r;
  };
  Predicted p;
  for (double& u : p.upper) u = in.real();
  for (bool& c : p.claimed) c = in.whole() != 0;
  if (const std::string r = in.word(); r != "-") {
    const auto g = bounds::regime_from_string(r);
    if (!g) throw std::logic_error("distribute: malformed regime in a message");
    p.regime = *g;
  }
  p.reason = text_from_wire(in.word());
  for (double* x : {&p.kappa_upper, &p.kappa_attained, &p.kappa_eps5_upper, &p.lambda_xi})
    *x = in.real();
  if (in.whole() != 0) {
    bounds::BoundsResult r;
    r.regime = regime();
    r.reason = text_from_wire(in.word());
    const auto dbl = [&](double& x) { x = in.real(); };
    each_bounds_field(
        r,
        [&](appendix::Supremum& sp) {
          dbl(sp.upper);
          dbl(sp.attained);
          for (double& a : sp.at) dbl(a);
          sp.mu = int(in.whole());
          sp.eps_sign = int(std::stoll(in.word()));
          sp.boxes = in.whole();
          sp.converged = in.whole() != 0;
        },
        [&](Interval& i) {
          const double lo = in.real(), hi = in.real();
          i = Interval(lo, hi);
        },
        dbl,
        [&](auto& x) {
          x = static_cast<std::remove_reference_t<decltype(x)>>(std::stoll(in.word()));
        });
    p.sharp = std::move(r);
  }
  if (!in.done()) throw std::logic_error("distribute: words left over in the bounds message");
  return p;
}

std::string header_lines(std::uint64_t hash, long runs, const nlohmann::ordered_json& meta,
                         int shard_i, int shard_n) {
  const std::string h = std::string(kRecordFormat) + " hash=" + io::hex64(hash) +
                        " runs=" + std::to_string(runs) + " shard=" + std::to_string(shard_i) +
                        "/" + std::to_string(shard_n);
  return with_checksum(h) + with_checksum("M " + meta.dump());
}

std::string format_record(const RunRecord& r) {
  std::ostringstream b;
  b << "R " << r.index << ' ' << io::hex64(r.seed) << ' ' << to_string(r.status);
  for (double x : r.observed) b << ' ' << value_text(x);
  b << ' ' << r.steps << ' ' << value_text(r.t_reached) << ' ' << r.kinds;
  for (double x : r.window_ratio) b << ' ' << value_text(x);
  b << ' ' << r.window_violations << ' ' << value_text(r.z_g_t1) << ' ' << value_text(r.z_xi_t1);
  b << ' ' << r.referee_levels << ' ' << r.referee_steps << ' ' << to_string(r.referee_status)
    << ' ';
  for (Verdict v : r.verdict) b << char(v);
  for (double x : r.referee_ratio) b << ' ' << value_text(x);
  for (double x : r.referee_error) b << ' ' << value_text(x);
  return with_checksum(b.str());
}

RecordFile read_record_file(const std::string& path) {
  const std::string text = io::read_file(path);
  std::vector<std::string> lines;
  std::size_t pos = 0;
  bool unterminated = false;
  while (pos < text.size()) {
    const std::size_t e = text.find('\n', pos);
    if (e == std::string::npos) {
      lines.push_back(text.substr(pos));
      unterminated = true;
      break;
    }
    lines.push_back(text.substr(pos, e - pos));
    pos = e + 1;
  }
  RecordFile rf;
  if (lines.size() < 2) bad_line(path, lines.size() + 1, "missing header (not a result file)");
  const auto h = checked_body(lines[0]);
  unsigned long long hash = 0;
  long runs = 0;
  int si = 0, sn = 0;
  char fmt[64];
  if (!h ||
      std::sscanf(h->c_str(), "%63s hash=%llx runs=%ld shard=%d/%d", fmt, &hash, &runs, &si, &sn) !=
          5 ||
      std::string(fmt) != kRecordFormat)
    bad_line(path, 1, "not a skateproof montecarlo result file (or a damaged header)");
  if (runs < 1 || runs > kMaxRuns || sn < 1 || si < 1 || si > sn)
    bad_line(path, 1,
             "runs must be in 1.." + std::to_string(kMaxRuns) + " and shard I/N have 1 <= I <= N");
  rf.hash = hash;
  rf.runs = runs;
  rf.shard_i = si;
  rf.shard_n = sn;
  const auto m = checked_body(lines[1]);
  if (!m || m->rfind("M ", 0) != 0) bad_line(path, 2, "damaged meta line");
  try {
    rf.meta = nlohmann::ordered_json::parse(m->substr(2));
  } catch (const nlohmann::json::exception& e) {
    bad_line(path, 2, std::string("damaged meta line (") + e.what() + ")");
  }
  if (const auto problem = meta_problem(rf.meta)) bad_line(path, 2, *problem);
  const auto [lo, hi] = shard_range(runs, si, sn);
  std::vector<bool> seen(static_cast<std::size_t>(std::max(0L, hi - lo)), false);
  for (std::size_t i = 2; i < lines.size(); ++i) {
    const bool last = i + 1 == lines.size();
    const auto body = checked_body(lines[i]);
    if (!body || (last && unterminated)) {
      if (last) {  // a kill during the last write
        rf.torn_tail = true;
        break;
      }
      bad_line(path, i + 1, "damaged record (checksum); only the last line may be torn");
    }
    const RunRecord r = parse_body(*body, path, i + 1);
    if (r.index < lo || r.index >= hi)
      bad_line(path, i + 1,
               "run " + std::to_string(r.index) + " is outside shard " + std::to_string(si) + "/" +
                   std::to_string(sn));
    if (seen[std::size_t(r.index - lo)])
      bad_line(path, i + 1, "run " + std::to_string(r.index) + " recorded twice");
    seen[std::size_t(r.index - lo)] = true;
    rf.records.push_back(r);
  }
  return rf;
}

RunRecord parse_record(const std::string& line) {
  const std::string l =
      !line.empty() && line.back() == '\n' ? line.substr(0, line.size() - 1) : line;
  const auto body = checked_body(l);
  if (!body) bad_line("(record)", 1, "damaged record (checksum)");
  return parse_body(*body, "(record)", 1);
}

Merged merge_record_files(const std::vector<std::string>& paths) {
  Merged m;
  std::vector<std::string> owner;  // file of each run, for the overlap message
  std::string first_path;
  for (const std::string& path : paths) {
    RecordFile rf = read_record_file(path);
    if (rf.torn_tail)
      throw InputError(path +
                       ": (file): last record torn (interrupted run): finish it with "
                       "`montecarlo --resume` first");
    if (first_path.empty()) {
      first_path = path;
      m.hash = rf.hash;
      m.runs = rf.runs;
      m.meta = rf.meta;
      owner.assign(std::size_t(rf.runs), "");
    } else if (rf.hash != m.hash || rf.runs != m.runs || rf.meta != m.meta) {
      throw InputError(path + ": hash: another campaign than " + first_path + " (" +
                       io::hex64(rf.hash) + " vs " + io::hex64(m.hash) + ")");
    }
    for (const RunRecord& r : rf.records) {
      std::string& w = owner[std::size_t(r.index)];
      if (!w.empty())
        throw InputError(path + ": shard: run " + std::to_string(r.index) + " is also in " + w +
                         " (overlapping shards)");
      w = path;
      m.records.push_back(r);
    }
  }
  if (paths.empty()) throw InputError("merge: SHARD: no shard given");
  long missing = 0, first_missing = -1;
  for (std::size_t i = 0; i < owner.size(); ++i)
    if (owner[i].empty()) {
      if (first_missing < 0) first_missing = long(i);
      ++missing;
    }
  if (missing > 0)
    throw InputError(first_path + ": shard: " + std::to_string(missing) + " of " +
                     std::to_string(m.runs) + " runs missing (first: run " +
                     std::to_string(first_missing) + "): a shard is absent or unfinished");
  std::sort(m.records.begin(), m.records.end(),
            [](const RunRecord& a, const RunRecord& b) { return a.index < b.index; });
  return m;
}

void write_merged_records(const std::string& out, const Merged& m) {
  const std::string rec = out + "/runs.rec";
  if (std::filesystem::exists(rec))
    throw InputError(rec + ": (file): exists; merge into an empty folder");
  std::string text = header_lines(m.hash, m.runs, m.meta, 1, 1);
  for (const RunRecord& r : m.records) text += format_record(r);
  io::write_file_atomic(rec, text);
}

}  // namespace skateproof::campaign
