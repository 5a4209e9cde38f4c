/// `skateproof._core`: the pybind11 bindings under the `skateproof` package (docs/python.md).
/// Every function calls the library as the program does (src/skateproof/cli/cmd_*.cpp): the same
/// loaders, options, drivers and JSON producers; the package's __init__.py gives them their
/// Python shape (result objects, numpy structured arrays, docstrings). A TOML input arrives as
/// (text, name): text None means "read the file `name`", else `name` is what messages call it.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "skateproof/appendix/bounds.hpp"
#include "skateproof/appendix/domain.hpp"
#include "skateproof/campaign/campaign.hpp"
#include "skateproof/certify/certify.hpp"
#include "skateproof/certify/paving.hpp"
#include "skateproof/certify/table.hpp"
#include "skateproof/checker/verify.hpp"
#include "skateproof/cli/bounds_json.hpp"
#include "skateproof/cli/certify_json.hpp"
#include "skateproof/cli/file_kind.hpp"
#include "skateproof/cli/slice_file.hpp"
#include "skateproof/control/bounds_file.hpp"
#include "skateproof/gate/gate.hpp"
#include "skateproof/io/decimal.hpp"
#include "skateproof/io/error.hpp"
#include "skateproof/io/files.hpp"
#include "skateproof/io/toml_check.hpp"
#include "skateproof/model/grid.hpp"
#include "skateproof/model/params.hpp"
#include "skateproof/python/runner.hpp"
#include "skateproof/sim/closed_loop.hpp"
#include "skateproof/sim/output.hpp"
#include "skateproof/sim/report.hpp"
#include "skateproof/sim/scenario.hpp"

namespace py = pybind11;
using namespace skateproof;
using skateproof::python::Control;
using skateproof::python::run_long;
using Text = std::optional<std::string>;

namespace {

// --- JSON to Python, exactly: integers stay integers, doubles keep their bits; a non-finite
// double becomes None, as the program's JSON prints it (null).
template <typename Json>
py::object to_py(const Json& j) {
  switch (j.type()) {
    case nlohmann::json::value_t::object: {
      py::dict d;
      for (auto it = j.begin(); it != j.end(); ++it) d[py::str(it.key())] = to_py(it.value());
      return d;
    }
    case nlohmann::json::value_t::array: {
      py::list l;
      for (const auto& v : j) l.append(to_py(v));
      return l;
    }
    case nlohmann::json::value_t::string:
      return py::str(j.template get<std::string>());
    case nlohmann::json::value_t::boolean:
      return py::bool_(j.template get<bool>());
    case nlohmann::json::value_t::number_integer:
      return py::int_(j.template get<std::int64_t>());
    case nlohmann::json::value_t::number_unsigned:
      return py::int_(j.template get<std::uint64_t>());
    case nlohmann::json::value_t::number_float: {
      const double x = j.template get<double>();
      return std::isfinite(x) ? py::object(py::float_(x)) : py::object(py::none());
    }
    default:
      return py::none();
  }
}

// The loaders: the file's when text is None, else the same validator on the text.
model::Params params_of(const Text& text, const std::string& name) {
  if (!text) cli::expect_kind(name, cli::FileKind::kParams);  // as the program names a wrong file
  return text ? model::parse_params(*text, name) : model::load_params(name);
}
sim::Scenario scenario_of(const Text& text, const std::string& name) {
  if (!text) cli::expect_kind(name, cli::FileKind::kScenario);
  return text ? sim::parse_scenario(*text, name) : sim::load_scenario(name);
}

// The checks of the program's options (cli/command.hpp), worded for keyword arguments.
void check_real(const char* what, double x, double lo, double hi) {
  if (!std::isfinite(x) || !(x >= lo) || !(x <= hi))
    throw InputError(std::string(what) + ": must be a number >= " + io::shortest(lo) +
                     " and <= " + io::shortest(hi) + ", got " + io::shortest(x));
}
int thread_count(const std::optional<int>& threads) {
  const int n = threads.value_or(0);
  if (n < 0 || n > 4096)
    throw InputError("threads: must be a whole number from 0 to 4096, got " + std::to_string(n));
  return n;
}
std::optional<tbb::global_control> parallelism(int threads) {
  std::optional<tbb::global_control> gc;
  if (threads > 0) gc.emplace(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
  return gc;
}

bnb::Form form_of(const std::string& f) {
  if (f == "natural") return bnb::Form::kNatural;
  if (f == "mean-value") return bnb::Form::kMeanValue;
  if (f == "taylor2") return bnb::Form::kTaylor2;
  if (f == "best") return bnb::Form::kBest;
  throw InputError("form: must be one of natural, mean-value, best, taylor2, got '" + f + "'");
}

// --- certify: cmd_certify.cpp's route (certify, then the domain suprema) and JSON producer.
nlohmann::json certify_json(const model::Params& p, const certify::CertifyOptions& co,
                            bool constants, int* code = nullptr) {
  const appendix::CertifiedDomain cd = appendix::certify_with_suprema(p, co, constants);
  if (code) *code = certify::exit_code(cd.certified.verdict);
  return certify::to_json(cd.certified, cd.suprema ? &*cd.suprema : nullptr, p);
}

py::tuple certify_py(const Text& text, const std::string& name, double tolerance,
                     std::uint64_t max_boxes, double max_seconds, std::optional<int> threads,
                     bool constants, const std::string& form, const py::object& progress) {
  check_real("tolerance", tolerance, 1e-9, 1.0);
  if (!(max_seconds > 0)) throw InputError("max_seconds: must be > 0");
  certify::CertifyOptions co;
  co.tolerance = tolerance;
  co.max_boxes = max_boxes;
  co.max_seconds = max_seconds;
  co.threads = thread_count(threads);
  co.max_det = constants;
  co.form = form_of(form);
  const model::Params p = params_of(text, name);
  struct Out {
    nlohmann::json json;
    int code;
  };
  auto out = run_long<Out>(
      [p, co, constants](Control& ctl) mutable {
        co.progress = [&ctl](std::size_t done, std::size_t total) {
          ctl.report(long(done), long(total));
        };
        Out o;
        o.json = certify_json(p, co, constants, &o.code);
        return o;
      },
      progress, false);
  return py::make_tuple(to_py(out.value.json), out.value.code);
}

// The library call that certify_py wraps, timed in C++ (the benchmark of docs/python.md):
// the median of `repeats` runs of load_params, certify and to_json, in seconds.
double bench_certify_library(const std::string& path, int repeats) {
  std::vector<double> t;
  for (int i = 0; i < repeats; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    const model::Params p = model::load_params(path);
    certify::CertifyOptions co;
    co.max_det = true;
    const nlohmann::json j = certify_json(p, co, true);
    t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    if (j.is_null()) throw std::logic_error("certify JSON is empty");
  }
  std::sort(t.begin(), t.end());
  return t.empty() ? 0.0 : t[t.size() / 2];
}

// What certify_py adds to the library call, timed without the call itself (whose run time on a
// shared machine varies by more than the addition): the median of `repeats` hand-overs of a
// finished result through run_long (worker thread, GIL released and taken back) and its
// conversion to Python, in seconds.
double bench_certify_overhead(const std::string& path, int repeats) {
  const model::Params p = model::load_params(path);
  certify::CertifyOptions co;
  co.max_det = true;
  const nlohmann::json j = certify_json(p, co, true);
  std::vector<double> t;
  for (int i = 0; i < repeats; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    auto out = run_long<nlohmann::json>([&j](Control&) { return j; }, py::none(), false);
    const py::object d = to_py(out.value);
    t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(t.begin(), t.end());
  return t.empty() ? 0.0 : t[t.size() / 2];
}

// --- bounds: cmd_bounds.cpp's route (bounds::certify_then_compute) and JSON.
py::tuple bounds_py(const Text& ptext, const std::string& pname, const Text& rtext,
                    const std::string& rname, std::uint64_t max_boxes, std::optional<int> threads) {
  if (max_boxes == 0) throw InputError("max_boxes: must be > 0");
  const int n = thread_count(threads);
  const model::Params p = params_of(ptext, pname);
  if (!rtext) cli::expect_kind(rname, cli::FileKind::kBounds);
  const bounds::BoundsInput in =
      rtext ? bounds::parse_bounds_input(*rtext, rname) : bounds::load_bounds_input(rname);
  struct Out {
    std::string verdict;
    nlohmann::json json;
    int code = 0;
  };
  auto out = run_long<Out>(
      [p, in, n, max_boxes](Control&) {
        certify::CertifyOptions co;
        co.threads = n;
        const auto gc = parallelism(n);
        bounds::Options bo;
        bo.max_boxes = max_boxes;
        const bounds::CertifiedBounds cb = bounds::certify_then_compute(p, in, co, bo);
        const certify::Verdict v = cb.certified.verdict;
        Out o{certify::to_string(v), nullptr, certify::exit_code(v)};
        if (!cb.bounds) return o;
        o.json = bounds::to_json(*cb.bounds, in);
        o.json["params"] = p.source;
        return o;
      },
      py::none(), false);
  return py::make_tuple(out.value.verdict, to_py(out.value.json), out.value.code);
}

// --- verify_certificate: the independent checker's report.
py::dict verify_py(const std::string& path, const std::string& params, const std::string& reference,
                   std::optional<int> threads) {
  checker::VerifyOptions opt;
  opt.params_file = params;
  opt.reference_file = reference;
  opt.threads = unsigned(thread_count(threads));
  auto out = run_long<checker::VerifyReport>(
      [path, opt](Control&) { return checker::verify_certificate_file(path, opt); }, py::none(),
      false);
  const checker::VerifyReport& r = out.value;
  py::dict d;
  d["valid"] = r.exit_code == 0;
  d["exit_code"] = r.exit_code;
  d["reason"] = r.reason;
  d["note"] = r.note;
  d["cases"] = r.cases;
  d["boxes"] = r.boxes;
  d["evaluations"] = r.evaluations;
  d["bisected_boxes"] = r.bisected_boxes;
  d["L"] = r.L;
  d["min_margin"] = r.min_margin;
  py::dict kinds;
  for (std::size_t k = 0; k < checker::kConstantKinds; ++k) {
    const auto kind = static_cast<checker::ConstantKind>(k);
    const auto& s = r.of(kind);
    if (s.records == 0) continue;
    kinds[py::str(checker::constant_kind_name(kind))] =
        py::dict(py::arg("records") = s.records, py::arg("upper") = s.upper);
  }
  d["constants"] = kinds;
  d["constant_boxes"] = r.constant_boxes;
  if (r.constants > 0) {
    // The question the records answer, and what the checker recomputes from them.
    const checker::Question& q = r.question;
    d["question"] = py::dict(py::arg("step1") = q.step1,
                             py::arg("eta_bar") = py::make_tuple(q.eta_lo, q.eta_hi),
                             py::arg("u_r_max") = q.u_r_max, py::arg("u_r3_max") = q.u_r3_max,
                             py::arg("eta_bar_dot_max") = q.eta_bar_dot_max, py::arg("K_g") = q.K,
                             py::arg("W_g") = q.W, py::arg("eps_g") = q.eps_g);
    d["reference_bound"] = r.reference_bound;
    const checker::Limsups& l = r.limsups;
    d["limsups"] = py::dict(
        py::arg("proven") = l.proven, py::arg("kappa_eps5_upper") = l.kappa_eps5_upper,
        py::arg("eps5_bar_lower") = l.eps5_bar_lower, py::arg("x4_tilde") = l.x4,
        py::arg("x5_tilde") = l.x5,
        py::arg("z_g") = l.proven ? py::object(py::float_(l.z_g)) : py::object(py::none()),
        py::arg("g_tilde") = l.proven ? py::object(py::float_(l.g)) : py::object(py::none()));
  }
  return d;
}

// --- check: the gate on one file.
py::dict check_py(const std::string& path, const std::string& cert_dir, bool certify_only,
                  const std::string& reference) {
  auto out = run_long<gate::Outcome>(
      [path, cert_dir, certify_only, reference](Control&) {
        return gate::check_one(path, cert_dir, certify_only, reference);
      },
      py::none(), false);
  const gate::Outcome& o = out.value;
  return py::dict(py::arg("file") = o.file, py::arg("code") = o.code,
                  py::arg("message") = o.message, py::arg("seconds") = o.seconds,
                  py::arg("kappa_eps5_upper") = o.kappa_eps5_upper);
}

// --- table: cmd_table.cpp's options on certify::build_table (one process).
py::tuple table_py(const Text& text, const std::string& name, double tolerance,
                   std::uint64_t max_boxes, bool constants, std::optional<int> threads,
                   const py::object& progress) {
  check_real("tolerance", tolerance, 1e-9, 1.0);
  const int n = thread_count(threads);
  if (!text) cli::expect_kind(name, cli::FileKind::kGrid);
  const std::vector<model::Params> sets =
      text ? model::parse_grid(*text, name) : model::load_grid(name);
  certify::CertifyOptions co;
  co.max_det = constants;
  co.tolerance = tolerance;
  co.max_boxes = max_boxes;
  co.max_seconds = 1e9;  // box budget only, as the program: independent of timing
  co.threads = 0;
  auto out = run_long<std::vector<certify::TableRow>>(
      [sets, co, n](Control& ctl) {
        const auto gc = parallelism(n);
        certify::TableHooks hooks;
        hooks.progress = [&ctl](std::size_t done, std::size_t total) {
          ctl.report(long(done), long(total));
        };
        hooks.cancel = &ctl.cancel;
        return certify::build_table(sets, co, hooks);
      },
      progress, true);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  py::list rows;
  for (const certify::TableRow& r : out.value) {
    const auto& t = r.params.transverse;
    rows.append(py::make_tuple(
        t.eps1, t.eps2, t.eps3, t.eps4, t.eps5, t.eps6, t.mu.empty() ? 0 : t.mu.front(),
        t.sign_switch, r.params.domain.eta_lo, r.params.domain.eta_hi, r.condition_38, r.verdict,
        r.min_abs_lower.value_or(nan), r.min_abs_upper.value_or(nan), r.max_abs_upper.value_or(nan),
        r.boxes, r.params.source));
  }
  return py::make_tuple(rows, out.interrupted);
}

// --- map: cmd_map.cpp's slice on certify::build_map (one process).
py::tuple map_py(const Text& text, const std::string& name, std::optional<int> threads,
                 const py::object& progress) {
  const int n = thread_count(threads);
  if (!text) cli::expect_kind(name, cli::FileKind::kSlice);
  const certify::Slice s = text ? cli::parse_slice(*text, name) : cli::load_slice(name);
  auto out = run_long<certify::MapResult>(
      [s, n](Control& ctl) {
        const auto gc = parallelism(n);
        certify::MapHooks hooks;
        hooks.progress = [&ctl](int, std::size_t done, std::size_t total) {
          ctl.report(long(done), long(total));
        };
        hooks.cancel = &ctl.cancel;
        return certify::build_map(s, {}, hooks);
      },
      progress, true);
  const certify::MapResult& m = out.value;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  py::list cells;
  for (const certify::MapCell& c : m.leaves) {
    const bool tr = c.status == certify::CellStatus::kTransverse;
    const bool nt = c.status == certify::CellStatus::kNotTransverse;
    cells.append(py::make_tuple(
        c.x_lo, c.x_hi, c.y_lo, c.y_hi, certify::to_string(c.status), c.depth, tr ? c.sign : 0,
        tr && c.bnb_decided ? c.margin : nan, tr && c.bnb_decided ? c.det_lower : nan, c.boxes,
        nt && c.bnb_decided ? c.alpha_pos[0] : nan, nt && c.bnb_decided ? c.alpha_pos[1] : nan,
        nt && c.bnb_decided ? c.alpha_neg[0] : nan, nt && c.bnb_decided ? c.alpha_neg[1] : nan,
        c.by_theorem, c.bnb_decided));
  }
  py::dict info;
  info["source"] = s.source;
  info["x"] = s.x.name;
  info["y"] = s.y.name;
  info["x_range"] = py::make_tuple(s.x.lo, s.x.hi);
  info["y_range"] = py::make_tuple(s.y.lo, s.y.hi);
  info["eps"] = s.eps;
  info["mu"] = s.mu;
  info["sign_switch"] = s.sign_switch;
  info["eta_bar"] = py::make_tuple(s.domain.eta_lo, s.domain.eta_hi);
  info["initial_depth"] = s.initial_depth;
  info["max_depth"] = s.max_depth;
  info["max_boxes"] = s.max_boxes;
  info["cells_classified"] = m.cells_classified;
  info["boxes"] = m.boxes;
  info["cells_skipped"] = m.cells_skipped;
  if (s.mark) info["mark"] = *s.mark;
  info["mark_label"] = s.mark_label;
  return py::make_tuple(cells, info, out.interrupted || m.interrupted);
}

// --- simulate: a run of the closed loop, owned by Python; its samples are viewed, not copied.
struct Trajectory {
  sim::Scenario scenario;
  sim::SimResult result;
};

// The numpy dtype of sim::Sample: one field per column of timeseries.csv
// (docs/simulate-csv.md), at its offset in the struct, so an array views the samples in place.
py::dtype sample_dtype() {
  static const std::vector<std::pair<std::string, int>> kState = {{"x", idx::x1},
                                                                  {"y", idx::x2},
                                                                  {"theta", idx::x3},
                                                                  {"eta", idx::x4},
                                                                  {"v_x", idx::x5},
                                                                  {"psibar_dot", idx::x6},
                                                                  {"psibar", idx::x7},
                                                                  {"x_r", idx::xr},
                                                                  {"y_r", idx::yr},
                                                                  {"theta_r", idx::thr},
                                                                  {"alpha1", idx::a1},
                                                                  {"alpha2", idx::a2},
                                                                  {"beta", idx::beta},
                                                                  {"eta_bar", idx::eta},
                                                                  {"eta_bar_dot", idx::eta_dot},
                                                                  {"theta_bar", idx::theta_bar}};
  const sim::Sample m;
  const char* base = reinterpret_cast<const char*>(&m);
  const auto at = [base](const void* p) { return py::int_(static_cast<const char*>(p) - base); };
  py::list names, formats, offsets;
  const auto add = [&](const std::string& n, const char* f, const void* p) {
    names.append(n);
    formats.append(f);
    offsets.append(at(p));
  };
  add("t", "f8", &m.t);
  add("side", "i4", &m.side);
  for (const auto& [n, i] : kState) add(n, "f8", &m.s(i));
  add("phi", "f8", &m.phi);
  add("psi", "f8", &m.psi);
  add("psi_dot", "f8", &m.psi_dot);
  for (int i = 0; i < 3; ++i) add("gt" + std::to_string(i + 1), "f8", &m.g_tilde(i));
  for (int i = 0; i < 3; ++i) add("zg" + std::to_string(i + 1), "f8", &m.z_g(i));
  for (int i = 0; i < 3; ++i) add("zxi" + std::to_string(i + 1), "f8", &m.z_xi(i));
  for (int i = 0; i < 3; ++i) add("x" + std::to_string(i + 4) + "_star", "f8", &m.x_star(i));
  add("alpha1_dot", "f8", &m.alpha_dot1);
  add("alpha2_dot", "f8", &m.alpha_dot2);
  add("u1", "f8", &m.u1);
  add("u2", "f8", &m.u2);
  add("beta_dot", "f8", &m.beta_dot);
  add("tau_psi", "f8", &m.tau_psi);
  add("phi_dot", "f8", &m.phi_dot);
  add("sat_gain", "f8", &m.sat_gain);
  add("eps1", "f8", &m.eps1);
  add("mu", "f8", &m.mu);
  py::dict spec;
  spec["names"] = names;
  spec["formats"] = formats;
  spec["offsets"] = offsets;
  spec["itemsize"] = sizeof(sim::Sample);
  return py::dtype::from_args(spec);
}

std::shared_ptr<Trajectory> simulate_py(const Text& text, const std::string& name,
                                        std::optional<double> t_end, bool& interrupted) {
  sim::Scenario sc = scenario_of(text, name);
  if (t_end) {
    // cmd_simulate.cpp's check of --t-end.
    if (!(*t_end > sc.t_start && *t_end <= sc.reference.t_end()))
      throw InputError("t_end: must be > " + std::to_string(sc.t_start) +
                       " and <= " + std::to_string(sc.reference.t_end()) + " s (the chart of " +
                       sc.reference_path + ")");
    sc.t_end = *t_end;
  }
  auto out = run_long<std::shared_ptr<Trajectory>>(
      [sc](Control& ctl) {
        auto tr = std::make_shared<Trajectory>();
        tr->scenario = sc;
        sim::SimOptions opt;
        opt.breakpoint_rows = true;  // both one-sided rows at each jump, as the CSV
        opt.cancel = &ctl.cancel;
        tr->result = sim::simulate(sc, opt);
        return tr;
      },
      py::none(), true);
  interrupted = out.interrupted;
  return out.value;
}

// --- control: the report of `skateproof control`.
py::object control_py(const Text& text, const std::string& name, const std::string& state_text,
                      const std::string& state_name) {
  const sim::Scenario sc = scenario_of(text, name);
  const sim::ControlQuery q = sim::parse_control_query(state_name, state_text);
  return to_py(sim::control_report(sc, q));
}

// --- montecarlo: cmd_montecarlo.cpp's sequence on one process (campaign::execute).
py::tuple montecarlo_py(const Text& text, const std::string& name, std::optional<long> runs,
                        const std::string& out_dir, bool write, std::optional<int> threads,
                        bool resume, const py::object& progress) {
  using namespace skateproof::campaign;
  const int n = thread_count(threads);
  if (!text) skateproof::cli::expect_kind(name, skateproof::cli::FileKind::kCampaign);
  Campaign c = text ? parse_campaign(*text, name) : load_campaign(name);
  if (runs) {
    if (*runs < 1 || *runs > kMaxRuns)
      throw InputError("runs: must be a whole number from 1 to " + std::to_string(kMaxRuns));
    c.runs = *runs;
  }
  io::prepare_output_dir(out_dir, "out");  // before any work
  // The prediction (certify and the Appendix bounds) has no cancel hook: Ctrl-C during it
  // raises at once. The runs stop within one step of each run in hand.
  const Predicted p =
      run_long<Predicted>([c, n](Control&) { return predict(c, n); }, py::none(), false).value;
  struct Out {
    ExecResult exec;
    nlohmann::ordered_json meta, summary;
  };
  auto res = run_long<Out>(
      [c, p, n, out_dir, resume](Control& ctl) {
        ExecOptions eo;
        eo.out = out_dir;
        eo.threads = n;
        eo.resume = resume;
        eo.cancel = &ctl.cancel;
        eo.progress = [&ctl](long done, long total, double) { ctl.report(done, total); };
        Out o{execute(c, p, eo), campaign_meta(c, p), {}};
        o.summary = summarize(o.meta, o.exec.records);
        return o;
      },
      progress, true);
  Out& o = res.value;
  const bool interrupted = res.interrupted || o.exec.interrupted;
  int code = 0;
  {
    std::ostringstream sink;  // the printout is the program's; the code is what is kept
    code = print_summary(o.summary, sink);
  }
  if (write) write_outputs(out_dir, o.meta, o.exec.records, o.summary);
  py::list records;
  for (const RunRecord& r : o.exec.records) {
    py::tuple verdict(kQuantities);  // the one-letter codes of runs.csv's verdict_ columns
    for (std::size_t q = 0; q < kQuantities; ++q)
      verdict[q] = py::str(std::string(1, char(r.verdict[q])));
    records.append(py::make_tuple(
        r.index, r.seed, to_string(r.status), r.observed, r.window_ratio, r.window_violations,
        r.z_g_t1, r.z_xi_t1, r.steps, r.t_reached, r.kinds, r.referee_levels, r.referee_steps,
        to_string(r.referee_status), verdict, r.referee_ratio, r.referee_error));
  }
  return py::make_tuple(to_py(o.summary), records, interrupted,
                        interrupted && code != 1 ? 3 : code);
}

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "skateproof's library, bound with pybind11 (use the package `skateproof`)";
  // Internal errors (a bug, the program's exit 4) are RuntimeError; Python's own exceptions
  // and pybind11's conversions pass through. Registered first, so tried last.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const py::error_already_set&) {
      throw;
    } catch (const py::builtin_exception&) {
      throw;
    } catch (const std::bad_alloc&) {
      throw;
    } catch (const InputError&) {
      throw;
    } catch (const std::exception& e) {
      PyErr_SetString(PyExc_RuntimeError,
                      (std::string("skateproof: internal error: ") + e.what()).c_str());
    }
  });
  // Bad input (the program's exit 2): the one line FILE: KEY: problem.
  py::register_exception<InputError>(m, "InputError", PyExc_ValueError);

  m.def("certify", &certify_py);
  m.def("bench_certify_library", &bench_certify_library);
  m.def("bench_certify_overhead", &bench_certify_overhead);
  m.def("bounds", &bounds_py);
  m.def("verify_certificate", &verify_py);
  m.def("check_one", &check_py);
  m.def("table", &table_py);
  m.def("map", &map_py);
  m.def("control", &control_py);
  m.def("montecarlo", &montecarlo_py);
  m.def("read_toml_text", &tomlcheck::read_text);
  m.def("lower", [](double x, int digits) { return io::lower(x, digits); });
  m.def("upper", [](double x, int digits) { return io::upper(x, digits); });
  m.def("shortest", [](double x) { return io::shortest(x); });

  py::class_<Trajectory, std::shared_ptr<Trajectory>>(m, "Trajectory")
      .def_property_readonly("data",
                             [](const std::shared_ptr<Trajectory>& tr) {
                               // A view of the samples; the capsule keeps the run alive.
                               auto* keep = new std::shared_ptr<Trajectory>(tr);
                               py::capsule owner(keep, [](void* q) {
                                 delete static_cast<std::shared_ptr<Trajectory>*>(q);
                               });
                               const auto& ss = tr->result.samples;
                               return py::array(sample_dtype(), {py::ssize_t(ss.size())},
                                                {py::ssize_t(sizeof(sim::Sample))},
                                                ss.empty() ? nullptr : ss.data(), owner);
                             })
      .def_property_readonly("summary",
                             [](const Trajectory& tr) {
                               std::ostringstream os;
                               sim::write_summary(os, tr.scenario, tr.result);
                               return os.str();
                             })
      .def_property_readonly(
          "phases",
          [](const Trajectory& tr) {
            py::list l;
            for (const sim::PhaseSummary& p : sim::phase_summary(tr.scenario, tr.result))
              l.append(py::make_tuple(p.t0, p.t1, p.max_g12, p.max_g3, p.end_g12, p.end_g3));
            return l;
          })
      .def_property_readonly("csv",
                             [](const Trajectory& tr) {
                               std::ostringstream os;
                               sim::write_csv(os, tr.result);
                               return os.str();
                             })
      .def_property_readonly("stats",
                             [](const Trajectory& tr) {
                               const sim::SimStats& s = tr.result.stats;
                               return py::dict(
                                   py::arg("steps") = s.steps, py::arg("rhs_evals") = s.rhs_evals,
                                   py::arg("segments") = s.segments,
                                   py::arg("chart_breaks") = s.chart_breaks,
                                   py::arg("mode_switches") = s.mode_switches,
                                   py::arg("sat_on") = s.sat_on, py::arg("sat_off") = s.sat_off,
                                   py::arg("seconds") = s.seconds, py::arg("stopped") = s.stopped);
                             })
      .def_property_readonly("t_final", [](const Trajectory& tr) { return tr.result.t_final; })
      .def_property_readonly("t_end", [](const Trajectory& tr) { return tr.scenario.t_end; })
      .def_property_readonly("source", [](const Trajectory& tr) { return tr.scenario.source; })
      .def("write_plots", [](const Trajectory& tr, const std::string& dir) {
        io::prepare_output_dir(dir);
        std::filesystem::create_directories(dir);
        std::ostringstream csv;
        sim::write_csv(csv, tr.result);
        io::write_file_atomic(dir + "/timeseries.csv", csv.str());
        return sim::write_plots(dir, tr.scenario, tr.result);
      });
  m.def("simulate", [](const Text& text, const std::string& name, std::optional<double> t_end) {
    bool interrupted = false;
    auto tr = simulate_py(text, name, t_end, interrupted);
    return py::make_tuple(tr, interrupted);
  });
  m.attr("sample_size") = sizeof(sim::Sample);
  // Test hook (tests/python/test_errors.py): a bug-shaped exception, thrown on the caller's
  // thread or on a long call's worker, must reach Python as RuntimeError.
  m.def("test_internal_error", [](const std::string& what, bool in_worker) {
    if (!in_worker) throw std::logic_error(what);
    run_long<int>([what](Control&) -> int { throw std::logic_error(what); }, py::none(), true);
  });
}
