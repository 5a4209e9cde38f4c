#pragma once
/// The closed loop of the Appendix (model (10), controllers (24)/(33), the reference, the η̄ and
/// θ̄ filters, the oscillator α) through the validated integrator: sim::nominal_closed_loop, the
/// one formula, evaluated on Interval, Series<Interval> and Series<AD<16, Interval>>.
///
/// Breakpoints at known times (the chart's pieces, the mode-switching instants) restart a
/// step. The mode of each step is checked on the step's whole time interval (|u_r1| certainly
/// below or certainly not below the threshold, by interval evaluation of u_r1): when it cannot
/// be decided (a switch inside the step, known only to bisection accuracy) the run ends with
/// that reason. Friction and saturation are refused (the loop is then not the Appendix's).
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "skateproof/sim/closed_loop.hpp"
#include "skateproof/validated/lohner.hpp"

namespace skateproof::validated {

inline constexpr int kLoopDim = kStateDim;  // 16: model (10) and the controller's states

struct LoopRun {
  std::vector<StepEnclosure<kLoopDim>> steps;  // empty unless Options::keep_steps
  long n_steps = 0;
  double t_reached = 0;
  bool complete = false;
  std::string stop_reason;  // empty when complete
  LohnerSet<kLoopDim> final;
  double seconds = 0;
  std::size_t tape_nodes = 0;  // the largest segment tape's node count
};

/// The integrator's settings for the closed loop (simulate --validated, montecarlo --validated,
/// bench_validated's defaults): order 14, Jacobian of order 9 (docs/validated.md has the
/// measurements behind the choice), steps not kept (a long run streams them to on_step).
inline Options loop_options() {
  Options o;
  o.order = 14;
  o.jacobian = Jacobian::kTaylor;
  o.jacobian_order = 9;
  o.keep_steps = false;
  return o;
}
/// "order 14, Jacobian order 9" of the options, for printed and JSON settings.
std::string describe(const Options& o);

/// Why the scenario cannot be integrated validated ("" when it can): a physical plant,
/// friction, saturation.
std::string unsupported(const sim::Scenario& sc);

/// The closed loop of regime r recorded on the tape (the vector field validate_closed_loop
/// integrates on a segment where r is in force).
Tape loop_tape(const sim::Scenario& sc, const sim::Regime& r);
/// The instants where the loop's field may change, so that a step restarts there: the chart's
/// breakpoints and the mode-switching instants (unsorted).
std::vector<double> loop_breakpoints(const sim::Scenario& sc);

/// Validated run of the scenario's closed loop from its (point) initial state over
/// [t_start, t_end]; `on_step` sees every step. Throws std::invalid_argument when
/// unsupported(sc) is not empty.
LoopRun validate_closed_loop(
    const sim::Scenario& sc, double t_end, const Options& o = {},
    const std::function<void(const StepEnclosure<kLoopDim>&)>& on_step = {});

}  // namespace skateproof::validated
