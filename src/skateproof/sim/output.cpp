#include "skateproof/sim/output.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "skateproof/io/files.hpp"
#include "skateproof/io/process.hpp"
#include "skateproof/sim/gnuplot.hpp"

namespace skateproof::sim {
namespace {

// One CSV column: its header (name and unit) and its value in a sample. The order is the
// file's (docs/simulate-csv.md): the plots below find their columns here by name.
struct Column {
  const char* name;
  const char* unit;  // "" for a pure number
  double (*value)(const Sample&);
};

#define SP_STATE(NAME, UNIT, I)                        \
  {                                                    \
    NAME, UNIT, [](const Sample& m) { return m.s(I); } \
  }
const Column kColumns[] = {
    {"t", "s", [](const Sample& m) { return m.t; }},
    {"side", "", [](const Sample& m) { return double(m.side); }},
    // Model-(10) coordinates (x1..x7 of (10), (8)-(9)); x, y in the inertial frame.
    SP_STATE("x", "m", idx::x1),
    SP_STATE("y", "m", idx::x2),
    SP_STATE("theta", "rad", idx::x3),
    SP_STATE("eta", "1/m", idx::x4),
    SP_STATE("v_x", "m/s", idx::x5),
    SP_STATE("psibar_dot", "m^2/s", idx::x6),
    SP_STATE("psibar", "m^2", idx::x7),
    // Controller states: reference frame (inertial), α, β, the two filters of Sec. V.
    SP_STATE("x_r", "m", idx::xr),
    SP_STATE("y_r", "m", idx::yr),
    SP_STATE("theta_r", "rad", idx::thr),
    SP_STATE("alpha1", "rad", idx::a1),
    SP_STATE("alpha2", "rad", idx::a2),
    SP_STATE("beta", "rad", idx::beta),
    SP_STATE("eta_bar", "1/m", idx::eta),
    SP_STATE("eta_bar_dot", "1/(m s)", idx::eta_dot),
    SP_STATE("theta_bar", "rad", idx::theta_bar),
    // Physical angles of the skateboard (Sec. II).
    {"phi", "rad", [](const Sample& m) { return m.phi; }},
    {"psi", "rad", [](const Sample& m) { return m.psi; }},
    {"psi_dot", "rad/s", [](const Sample& m) { return m.psi_dot; }},
    // Errors: g~ in the reference frame (12), z_g (15), z_xi (30).
    {"gt1", "m", [](const Sample& m) { return m.g_tilde(0); }},
    {"gt2", "m", [](const Sample& m) { return m.g_tilde(1); }},
    {"gt3", "rad", [](const Sample& m) { return m.g_tilde(2); }},
    {"zg1", "m", [](const Sample& m) { return m.z_g(0); }},
    {"zg2", "m", [](const Sample& m) { return m.z_g(1); }},
    {"zg3", "rad", [](const Sample& m) { return m.z_g(2); }},
    {"zxi1", "", [](const Sample& m) { return m.z_xi(0); }},
    {"zxi2", "", [](const Sample& m) { return m.z_xi(1); }},
    {"zxi3", "", [](const Sample& m) { return m.z_xi(2); }},
    // Step 1: x* of (35)/(24)/(26) (model-(10) coordinates x4, x5, x6) and α̇ of (24).
    {"x4_star", "1/m", [](const Sample& m) { return m.x_star(0); }},
    {"x5_star", "m/s", [](const Sample& m) { return m.x_star(1); }},
    {"x6_star", "m^2/s", [](const Sample& m) { return m.x_star(2); }},
    {"alpha1_dot", "rad/s", [](const Sample& m) { return m.alpha_dot1; }},
    {"alpha2_dot", "rad/s", [](const Sample& m) { return m.alpha_dot2; }},
    // Step 2 (33) after saturation, and the physical inputs (7)-(8).
    {"u1", "1/(m s)", [](const Sample& m) { return m.u1; }},
    {"u2", "m^2/s^2", [](const Sample& m) { return m.u2; }},
    {"beta_dot", "rad/s", [](const Sample& m) { return m.beta_dot; }},
    {"tau_psi", "N m", [](const Sample& m) { return m.tau_psi; }},
    {"phi_dot", "rad/s", [](const Sample& m) { return m.phi_dot; }},
    {"sat_gain", "", [](const Sample& m) { return m.sat_gain; }},
    {"eps1", "", [](const Sample& m) { return m.eps1; }},
    {"mu", "", [](const Sample& m) { return m.mu; }},
};
#undef SP_STATE

// gnuplot's 1-based column of a CSV column.
int col(const std::string& name) {
  int i = 1;
  for (const Column& c : kColumns) {
    if (name == c.name) return i;
    ++i;
  }
  throw std::logic_error("simulate CSV: no column " + name);
}

std::string using_cols(const char* a, const char* b) {
  return "using " + std::to_string(col(a)) + ":" + std::to_string(col(b));
}

// The phase [p.t0, p.t1) of a sample: a left-limit row at t1 belongs to it, a right-limit row
// at t0 too, the other rows at the ends to the neighbours.
bool in_phase(const Sample& s, double t0, double t1) {
  if (s.t > t0 && s.t < t1) return true;
  if (s.t == t0) return s.side >= 0;
  if (s.t == t1) return s.side < 0;
  return false;
}

// The scale of the readable panel of a spiky signal: the 99th percentile of |v| times 1.3,
// at least `floor`. Returns 0 when the largest |v| is within it (one panel is enough).
double clip_scale(const std::vector<Sample>& ss, double (*v)(const Sample&), double floor) {
  std::vector<double> a;
  a.reserve(ss.size());
  for (const Sample& s : ss) a.push_back(std::fabs(v(s)));
  if (a.empty()) return 0;
  const double top = *std::max_element(a.begin(), a.end());
  const std::size_t k = (a.size() - 1) * 99 / 100;
  std::nth_element(a.begin(), a.begin() + k, a.end());
  const double y = std::max(1.3 * a[k], floor);
  return top > 1.5 * y ? y : 0;
}

}  // namespace

std::string csv_header() {
  std::string h;
  for (const Column& c : kColumns) {
    if (!h.empty()) h += ',';
    h += c.name;
    if (c.unit[0]) h += std::string(" [") + c.unit + "]";
  }
  return h;
}

void write_csv(std::ostream& os, const SimResult& r) {
  os << csv_header() << '\n' << std::setprecision(12);
  for (const Sample& m : r.samples) {
    bool first = true;
    for (const Column& c : kColumns) {
      if (!first) os << ',';
      first = false;
      os << c.value(m);  // side prints as -1, 0, 1
    }
    os << '\n';
  }
}

std::vector<PhaseSummary> phase_summary(const Scenario& sc, const SimResult& r) {
  std::vector<PhaseSummary> out;
  for (const RefPiece& p : sc.reference.pieces) {
    if (!(p.t0 < r.t_final)) continue;  // a piece the run did not reach
    PhaseSummary ph{p.t0, std::min(p.t1, r.t_final)};
    bool any = false;
    for (const Sample& s : r.samples) {
      if (!in_phase(s, p.t0, p.t1)) continue;
      any = true;
      ph.end_g12 = std::hypot(s.g_tilde(0), s.g_tilde(1));
      ph.end_g3 = std::fabs(s.g_tilde(2));
      ph.max_g12 = std::max(ph.max_g12, ph.end_g12);
      ph.max_g3 = std::max(ph.max_g3, ph.end_g3);
    }
    if (any) out.push_back(ph);
  }
  return out;
}

int breakpoints_crossed(const Scenario& sc, const SimResult& r) {
  int n = 0;
  for (double b : sc.reference.breakpoints()) n += b > sc.t_start && b < r.t_final;
  return n;
}

int mode_switches_crossed(const Scenario& sc, const SimResult& r) {
  int n = 0;
  for (double b : sc.reference.threshold_crossings(sc.control.threshold))
    n += b > sc.t_start && b < r.t_final;
  return n;
}

namespace {

// The largest |psi|, |phi|, |tau_psi|, |phi_dot| over the samples.
std::array<double, 4> extremes(const SimResult& r) {
  std::array<double, 4> m{};
  for (const Sample& s : r.samples) {
    const double v[4] = {s.psi, s.phi, s.tau_psi, s.phi_dot};
    for (int i = 0; i < 4; ++i) m[i] = std::max(m[i], std::fabs(v[i]));
  }
  return m;
}

// The closing bracket of a phase: ")" for a whole piece, "]" where the run ended inside it.
char phase_end(const Scenario& sc, const PhaseSummary& p) {
  for (const RefPiece& q : sc.reference.pieces)
    if (q.t0 == p.t0) return q.t1 == p.t1 ? ')' : ']';
  return ')';
}

}  // namespace

void write_summary(std::ostream& os, const Scenario& sc, const SimResult& r) {
  os << "scenario " << sc.source << ": t in [" << sc.t_start << ", " << r.t_final << "], "
     << (sc.plant == PlantKind::kPhysical ? "physical" : "nominal")
     << " plant, friction k = " << sc.friction_k << ", tau_max = " << sc.control.tau_max << "\n";
  os << "steps " << r.stats.steps << ", rhs evaluations " << r.stats.rhs_evals << ", segments "
     << r.stats.segments << " (chart breakpoints " << breakpoints_crossed(sc, r)
     << ", mode switches " << mode_switches_crossed(sc, r) << ", saturation on/off "
     << r.stats.sat_on << "/" << r.stats.sat_off << "), " << std::setprecision(3) << r.stats.seconds
     << " s\n";
  os << "phase            max|g~12|  max|g~3|   end|g~12|  end|g~3|\n";
  for (const PhaseSummary& p : phase_summary(sc, r)) {
    char line[160];
    std::snprintf(line, sizeof line, "[%5.1f, %5.1f%c  %9.4f  %9.4f  %9.4f  %9.4f\n", p.t0, p.t1,
                  phase_end(sc, p), p.max_g12, p.max_g3, p.end_g12, p.end_g3);
    os << line;
  }
  const std::array<double, 4> m = extremes(r);
  os << std::setprecision(4) << "max|psi| " << m[0] << " rad, max|phi| " << m[1]
     << " rad, max|tau_psi| " << m[2] << " N m, max|phi_dot| " << m[3]
     << " rad/s (over the samples, period " << sc.sample
     << " s, and both one-sided values at each jump)\n";
}

nlohmann::ordered_json summary_json(const Scenario& sc, const SimResult& r) {
  // nlohmann writes a non-finite double as null.
  nlohmann::ordered_json j;
  j["scenario"] = sc.source;
  j["description"] = sc.description;
  j["plant"] = sc.plant == PlantKind::kPhysical ? "physical" : "nominal";
  j["friction_k"] = sc.friction_k;
  j["tau_max"] = sc.control.tau_max;  // null: no saturation (infinite)
  j["t_start"] = sc.t_start;
  j["t_end"] = sc.t_end;
  j["t_reached"] = r.t_final;
  j["stopped"] = r.stats.stopped;
  j["steps"] = r.stats.steps;
  j["rhs_evaluations"] = r.stats.rhs_evals;
  j["segments"] = r.stats.segments;
  j["chart_breakpoints"] = breakpoints_crossed(sc, r);
  j["mode_switches"] = mode_switches_crossed(sc, r);
  j["saturation_on"] = r.stats.sat_on;
  j["saturation_off"] = r.stats.sat_off;
  j["seconds"] = r.stats.seconds;
  j["phases"] = nlohmann::ordered_json::array();
  for (const PhaseSummary& p : phase_summary(sc, r))
    j["phases"].push_back({{"t0", p.t0},
                           {"t1", p.t1},
                           {"whole_piece", phase_end(sc, p) == ')'},
                           {"max_g12", p.max_g12},
                           {"max_g3", p.max_g3},
                           {"end_g12", p.end_g12},
                           {"end_g3", p.end_g3}});
  const std::array<double, 4> m = extremes(r);
  j["max_abs"] = {{"psi", m[0]}, {"phi", m[1]}, {"tau_psi", m[2]}, {"phi_dot", m[3]}};
  j["sample_period"] = sc.sample;
  return j;
}

std::string plot_script(const Scenario& sc, const SimResult& r) {
  using gnuplot::num;
  using gnuplot::quote;
  const std::string what = gnuplot::what(sc, r.t_final);
  const bool saturating = std::isfinite(sc.control.tau_max);
  const std::string fig = saturating ? "Fig. 4" : "Fig. 3";
  // The file names name the paper's figure: fig2_reference, fig3a_trajectory ... (fig4* under
  // saturation).
  const std::string stem = saturating ? "fig4" : "fig3";
  std::ostringstream gp;
  gp << "# gnuplot script written by skateproof simulate; run from this folder: gnuplot plots.gp\n"
     << "# Columns of timeseries.csv: docs/simulate-csv.md. At each jump of the reference chart\n"
     << "# or of the (eps1, eps3, mu) mode there are two rows at the same t (side -1, +1), so\n"
     << "# the lines draw the jump of the controls as a vertical segment.\n"
     << gnuplot::preamble();
  const gnuplot::EventMarks marks = gnuplot::event_marks(sc, r.t_final);
  const std::string csv = "'timeseries.csv' ";
  auto plot = [&](const std::string& name, const std::string& title, bool time_axis,
                  const std::string& body) {
    gp << gnuplot::figure(name, title, what, time_axis ? marks.arrows : "",
                          time_axis ? gnuplot::with_key_on_last_plot(body, marks.key) : body);
  };
  plot("fig2_reference", "Fig. 2: reference frame trajectory (x_r, y_r)", false,
       "set size ratio -1\nset xlabel 'x_r (m)'\nset ylabel 'y_r (m)'\nplot " + csv +
           using_cols("x_r", "y_r") +
           " with lines lw 2 lc rgb 'black' title 'reference frame position'\n");
  plot(stem + "a_trajectory", fig + "(a): skateboard position (x, y) and reference position", false,
       "set size ratio -1\nset xlabel 'x (m)'\nset ylabel 'y (m)'\nplot " + csv +
           using_cols("x", "y") + " with lines lw 2 lc rgb 'blue' title 'skateboard (x, y)', " +
           csv + using_cols("x_r", "y_r") +
           " with lines dt 3 lw 2 lc rgb 'black' title 'reference frame (x_r, y_r)'\n");
  plot(stem + "b_pose_errors", fig + "(b): pose error g̃ = (g̃1, g̃2, g̃3), in the reference frame",
       true,
       "set xlabel 't (s)'\nset ylabel 'g̃1, g̃2 (m);  g̃3 (rad)'\nplot " + csv +
           using_cols("t", "gt1") + " with lines lw 1.5 lc rgb 'blue' title 'g̃1 (m)', " + csv +
           using_cols("t", "gt2") + " with lines lw 1.5 lc rgb 'red' title 'g̃2 (m)', " + csv +
           using_cols("t", "gt3") + " with lines lw 1.5 lc rgb 'dark-green' title 'g̃3 (rad)'\n");
  plot(stem + "c_angles", fig + "(c): momentum bar angle ψ and driving wheels angle φ", true,
       "set xlabel 't (s)'\nset ylabel 'angle (rad)'\nplot " + csv + using_cols("t", "psi") +
           " with lines lw 1.5 lc rgb 'blue' title 'ψ (rad)', " + csv + using_cols("t", "phi") +
           " with lines lw 1.5 lc rgb 'red' title 'φ (rad)'\n");

  // Spiky signals: the full range on top, a readable scale below (clipped, said in the key).
  auto spiky = [&](const std::string& name, const std::string& title, const char* column,
                   const char* label, const char* unit, double (*v)(const Sample&), double floor,
                   const std::string& extra) {
    double top = 0, t_top = 0;
    for (const Sample& s : r.samples)
      if (std::fabs(v(s)) > top) {
        top = std::fabs(v(s));
        t_top = s.t;
      }
    const double y = clip_scale(r.samples, v, floor);
    const std::string yl = std::string("set ylabel '") + label + " (" + unit + ")'\n";
    const std::string line =
        std::string(" with lines lw 1.2 lc rgb 'blue' title '") + label + " (" + unit + ")";
    std::string body = "set xlabel 't (s)'\n" + yl;
    if (y == 0) {
      body += "plot " + csv + using_cols("t", column) + line + "'" + extra + "\n";
    } else {
      body +=
          "set multiplot layout 2,1\nset size 1,0.4\nset origin 0,0.6\n"
          "set key below horizontal box  # the top panel has no x label\nset title " +
          quote(title) + " . \"\\n\" . " + quote(what) + "\nunset xlabel\nplot " + csv +
          using_cols("t", column) + line + ", full range: largest |" + label + "| " + num(top) +
          " " + unit + " at t = " + num(t_top) + " s'" + extra +
          "\nset size 1,0.6\nset origin 0,0\nunset title\nset xlabel 't (s)'\n"
          "set key tmargin horizontal box\n"
          "set yrange [" +
          num(-y) + ":" + num(y) + "]\nplot " + csv + using_cols("t", column) + line +
          ", clipped to ±" + num(y) + " " + unit + " (impulsive values leave the frame)'" + extra +
          "\nset autoscale y\n";
    }
    plot(name, title, true, body);
  };
  std::string tau_extra;
  if (saturating)
    tau_extra = ", " + num(sc.control.tau_max) + " with lines dt 2 lw 1.5 lc rgb 'red' title " +
                quote("±τ_max = " + num(sc.control.tau_max) + " N m") + ", " +
                num(-sc.control.tau_max) + " with lines dt 2 lw 1.5 lc rgb 'red' notitle";
  spiky(
      stem + "d_torque", fig + "(d): torque τ_ψ applied to the momentum bar", "tau_psi", "τ_ψ",
      "N m", [](const Sample& s) { return s.tau_psi; },
      saturating ? 1.15 * sc.control.tau_max : 1.0, tau_extra);
  spiky(
      stem + "e_phi_dot", fig + "(e): driving wheels angle velocity φ̇", "phi_dot", "φ̇", "rad/s",
      [](const Sample& s) { return s.phi_dot; }, 0.1, "");
  return gp.str();
}

namespace gnuplot {

std::string quote(const std::string& s) {
  std::string o = "'";
  for (char c : s) {
    if (c == '\'')
      o += "''";
    else if (static_cast<unsigned char>(c) < 0x20)
      o += ' ';
    else
      o += c;
  }
  return o + "'";
}

std::string num(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", x);
  return b;
}

std::string preamble() {
  return "# Text is UTF-8 (Greek letters as in the paper), printed as written (noenhanced).\n"
         "set encoding utf8\nset datafile separator ','\n"
         "set grid lt 1 lw 0.5 lc rgb '#d0d0d0'  # faint and solid: apart from the event lines\n"
         "set key tmargin horizontal box  # above the data, under the title: it hides no curve\n"
         "set offsets 0, 0, graph 0.06, graph 0.06  # no curve on the frame (e.g. ±τ_max)\n"
         "set lmargin 12  # the same left edge for both panels of a two-panel figure\n";
}

std::string what(const Scenario& sc, double t_reached) {
  const std::string file = sc.source.substr(sc.source.find_last_of('/') + 1);
  std::string w = sc.description.empty() ? file : sc.description + " (" + file + ")";
  if (t_reached < sc.t_end) w += ", t in [" + num(sc.t_start) + ", " + num(t_reached) + "] s";
  return w;
}

namespace {
// The event lines of the time plots: the chart's breakpoints dashed orange, the mode switches
// solid purple, both apart from the faint solid grid.
constexpr const char* kBreakStyle = "dt (10,6) lw 1.5 lc rgb '#d95f02'";
constexpr const char* kSwitchStyle = "lw 2 lc rgb '#7570b3'";
}  // namespace

EventMarks event_marks(const Scenario& sc, double t_reached) {
  EventMarks m;
  for (double b : sc.reference.breakpoints())
    if (b > sc.t_start && b <= t_reached)
      m.arrows += "set arrow from " + num(b) + ", graph 0 to " + num(b) + ", graph 1 nohead " +
                  kBreakStyle + " back\n";
  bool switches = false;
  for (double b : sc.reference.threshold_crossings(sc.control.threshold))
    if (b > sc.t_start && b <= t_reached) {
      switches = true;
      m.arrows += "set arrow from " + num(b) + ", graph 0 to " + num(b) + ", graph 1 nohead " +
                  kSwitchStyle + " back\n";
    }
  // Their key entries (gnuplot >= 5.2.6 keyentry).
  if (!m.arrows.empty())
    m.key = std::string(", keyentry with lines ") + kBreakStyle +
            " title 'breakpoint of the reference chart'";
  if (switches)
    m.key += std::string(", keyentry with lines ") + kSwitchStyle +
             " title 'switch of the (ε1, ε3, μ) mode'";
  return m;
}

std::string with_key_on_last_plot(std::string body, const std::string& key) {
  const std::size_t at = body.rfind("\nplot ");
  const std::size_t eol = body.find('\n', at + 1);
  if (at != std::string::npos && eol != std::string::npos) body.insert(eol, key);
  return body;
}

std::string figure(const std::string& name, const std::string& title, const std::string& what,
                   const std::string& arrows, const std::string& body,
                   const std::string& subtitle) {
  const std::string lines = quote(title) + " . \"\\n\" . " +
                            (subtitle.empty() ? "" : quote(subtitle) + " . \"\\n\" . ") +
                            quote(what);
  std::string gp;
  for (const char* term : {"pngcairo size 1000,650 font ',12'", "svg size 1000,650 font ',12'"}) {
    const bool png = term[0] == 'p';
    // noenhanced after `set terminal`, which resets it: names with _ and ~ print as written.
    gp += std::string("\nset terminal ") + term + "\nset termoption noenhanced\nset output '" +
          name + (png ? ".png" : ".svg") + "'\nset title " + lines + "\nunset arrow\n" +
          "set size noratio 1,1\nset origin 0,0\n" + arrows + body +
          "unset multiplot\nunset output\n";
  }
  return gp;
}

}  // namespace gnuplot

bool write_plots(const std::string& dir, const Scenario& sc, const SimResult& r) {
  io::write_file_atomic(dir + "/plots.gp", plot_script(sc, r));
  return io::run_gnuplot(dir, "plots.gp");
}

}  // namespace skateproof::sim
