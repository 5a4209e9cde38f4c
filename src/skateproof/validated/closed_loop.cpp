#include "skateproof/validated/closed_loop.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

namespace skateproof::validated {

namespace {

// The closed loop of one regime as the functor lohner.hpp evaluates on every scalar.
struct LoopField {
  const sim::Scenario* sc = nullptr;
  sim::Regime regime;
  template <class T>
  void operator()(const T& t, const std::array<T, kLoopDim>& x, std::array<T, kLoopDim>& dx) const {
    ClState<T> s;
    for (int i = 0; i < kLoopDim; ++i) s(i) = x[std::size_t(i)];
    const ClState<T> d = sim::nominal_closed_loop(*sc, regime, s, t);
    for (int i = 0; i < kLoopDim; ++i) dx[std::size_t(i)] = d(i);
  }
};

// Whether the mode of `r` is the one in force on all of [t0, t1] (mode_for on u_r1 there):
// low iff |u_r1| < threshold, by interval evaluation of u_r1 over the step.
bool mode_holds(const sim::Scenario& sc, const sim::Regime& r, double t0, double t1) {
  const Interval u1 = sim::u_r_piece_at<Interval>(sc.reference, r.piece, Interval(t0, t1))(0);
  const double th = sc.control.threshold;
  const Mode low = mode_for(sc.control, 0.0);
  const bool is_low = r.mode.mu == low.mu && r.mode.eps1 == low.eps1 && r.mode.eps3 == low.eps3;
  const bool certainly_low = u1.lower() > -th && u1.upper() < th;
  const bool certainly_high = u1.lower() >= th || u1.upper() <= -th;
  return is_low ? certainly_low : certainly_high;
}

}  // namespace

Tape loop_tape(const sim::Scenario& sc, const sim::Regime& r) {
  LoopField f;
  f.sc = &sc;
  f.regime = r;
  return record_field<kLoopDim>(f);
}

std::vector<double> loop_breakpoints(const sim::Scenario& sc) {
  std::vector<double> breaks = sc.reference.breakpoints();
  const auto sw = sc.reference.threshold_crossings(sc.control.threshold);
  breaks.insert(breaks.end(), sw.begin(), sw.end());
  return breaks;
}

std::string describe(const Options& o) {
  const int p = o.jacobian == Jacobian::kFirstOrder ? 0
                : o.jacobian_order < 0              ? o.order - 1
                                                    : std::clamp(o.jacobian_order, 0, o.order - 1);
  return "order " + std::to_string(o.order) + ", Jacobian order " + std::to_string(p);
}

std::string unsupported(const sim::Scenario& sc) {
  if (sc.plant != sim::PlantKind::kNominal)
    return "the plant is physical: the validated integrator runs model (10) (plant.model = "
           "\"nominal\")";
  if (sc.friction_k != 0) return "friction: the validated integrator runs model (10) without it";
  if (std::isfinite(sc.control.tau_max))
    return "saturation (tau_max finite): a state-dependent switch the validated integrator does "
           "not enclose";
  return "";
}

LoopRun validate_closed_loop(const sim::Scenario& sc, double t_end, const Options& o,
                             const std::function<void(const StepEnclosure<kLoopDim>&)>& on_step) {
  if (const std::string why = unsupported(sc); !why.empty()) throw std::invalid_argument(why);
  const auto clock0 = std::chrono::steady_clock::now();
  // Steps restart at the chart's breakpoints and at the mode-switching instants.
  const std::vector<double> breaks = loop_breakpoints(sc);
  IVec<kLoopDim> box;
  for (int i = 0; i < kLoopDim; ++i) box[std::size_t(i)] = Interval(sc.initial(i));
  LoopField field;
  field.sc = &sc;
  const auto field_at = [&](double t_mid) -> const LoopField& {
    field.regime = sim::regime_between(sc, t_mid, t_mid, Saturation::kOff);
    return field;
  };
  LoopRun lr;
  const Run<kLoopDim> run =
      integrate<kLoopDim>(field_at, sc.t_start, t_end, LohnerSet<kLoopDim>::from_box(box), o,
                          breaks, [&](const StepEnclosure<kLoopDim>& e) -> std::string {
                            if (!mode_holds(sc, field.regime, e.t0, e.t1))
                              return "the (eps1, eps3, mu) mode cannot be decided on the step [" +
                                     std::to_string(e.t0) + ", " + std::to_string(e.t1) +
                                     "]: |u_r1| crosses the threshold at a time not enclosed";
                            if (on_step) on_step(e);
                            return "";
                          });
  lr.steps = run.steps;
  lr.n_steps = run.n_steps;
  lr.t_reached = run.t_reached;
  lr.complete = run.complete;
  lr.stop_reason = run.stop_reason;
  lr.final = run.final;
  lr.tape_nodes = run.tape_nodes;
  lr.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - clock0).count();
  return lr;
}

}  // namespace skateproof::validated
