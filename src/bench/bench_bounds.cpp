// bench_bounds [PARAMS] [BOUNDS] [REPEATS]: CPU and wall time of
//   (1) certify PARAMS with its Appendix constants (appendix::certify_with_suprema: the
//       suprema over the certified domain, as `skateproof certify` prints them), one thread,
//   (2) `bounds` on PARAMS with BOUNDS (certify without constants, then every supremum of
//       appendix/suprema.hpp, its cases in parallel on oneTBB's default threads, as the
//       command runs), with the time and box count of each supremum.
// Defaults: data/params/paper-section5.toml, data/bounds/paper-section5.toml, 3 repeats.
// Goals: (1) < 0.1 s, (2) < 1 s. Prints one line per run and the medians.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

#include "guard.hpp"
#include "skateproof/appendix/bounds.hpp"
#include "skateproof/appendix/domain.hpp"
#include "skateproof/appendix/suprema.hpp"
#include "skateproof/model/params.hpp"

namespace {

using namespace skateproof;

double cpu_now() { return double(std::clock()) / CLOCKS_PER_SEC; }
double wall_now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

static int run(int argc, char** argv) {
  const std::string src = SKATEPROOF_SOURCE_DIR;
  const std::string params_file = argc > 1 ? argv[1] : src + "/data/params/paper-section5.toml";
  const std::string bounds_file = argc > 2 ? argv[2] : src + "/data/bounds/paper-section5.toml";
  const int repeats = argc > 3 ? std::max(1, std::atoi(argv[3])) : 3;
  const model::Params p = model::load_params(params_file);
  const bounds::BoundsInput in = bounds::load_bounds_input(bounds_file);

  certify::CertifyOptions without;
  without.threads = 1;
  without.max_seconds = 1e9;  // box budgets only, as the commands use
  certify::CertifyOptions with = without;
  with.max_det = true;  // as `skateproof certify`

  std::vector<double> c_cpu, c_wall, b_cpu, b_wall;
  bounds::BoundsResult last;
  for (int i = 0; i < repeats; ++i) {
    double t0 = cpu_now(), w0 = wall_now();
    const certify::CertifyResult cr = appendix::certify_with_suprema(p, with, true).certified;
    c_cpu.push_back(cpu_now() - t0);
    c_wall.push_back(wall_now() - w0);
    std::printf("run %d: certify with constants: %s, %.4f s CPU, %.4f s wall\n", i + 1,
                certify::to_string(cr.verdict), c_cpu.back(), c_wall.back());

    t0 = cpu_now(), w0 = wall_now();
    last = *bounds::certify_then_compute(p, in, without).bounds;
    b_cpu.push_back(cpu_now() - t0);
    b_wall.push_back(wall_now() - w0);
    std::printf("run %d: bounds: %s, kappa in [%.6g, %.6g], %llu boxes, %.4f s CPU, %.4f s wall\n",
                i + 1, last.reason.c_str(), last.kappa.attained, last.kappa.upper,
                static_cast<unsigned long long>(last.boxes), b_cpu.back(), b_wall.back());
  }

  // Each supremum on its own (one run), to see where the time goes.
  const std::vector<appendix::CaseSpec> cases =
      appendix::certified_cases(bounds::certify_then_compute(p, in, without).certified);
  appendix::SupOptions so;
  so.eta_lo = -in.reference.eta_bar_max;
  so.eta_hi = in.reference.eta_bar_max;
  const bounds::Options bo;
  so.max_boxes = bo.max_boxes;
  so.kappa_tolerance = bo.kappa_tolerance;
  so.tolerance = bo.tolerance;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) so.W_g(r, c) = in.gains.W_g[std::size_t(r)][std::size_t(c)];
  so.k = appendix::ClassConstants{Interval(in.reference.u_r_max), Interval(in.reference.u_r3_max),
                                  Interval(in.reference.eta_bar_dot_max),
                                  Interval(last.K_norm.upper())};
  if (in.gains.step1 == 22)
    so.K_diag = Vec3<double>(in.gains.K_g[0][0], in.gains.K_g[1][1], in.gains.K_g[2][2]);
  using Q = appendix::Quantity;
  const struct {
    Q q;
    const char* name;
  } qs[] = {{in.gains.step1 == 24 ? Q::kKappa24 : Q::kKappa22, "kappa"},
            {Q::kInvHg, "inv_Hg"},
            {Q::kSigma1, "sigma1"},
            {Q::kF12, "f_12"},
            {Q::kDfDeta, "dfg_deta"},
            {Q::kX4, "x4_star"},
            {Q::kFg, "f_g"},
            {Q::kQ0, "q0"},
            {Q::kBeta1, "beta1"},
            {Q::kBeta0, "beta0"},
            {Q::kRho22, "rho22"}};
  for (const auto& x : qs) {
    if ((x.q == Q::kQ0 || x.q == Q::kBeta1 || x.q == Q::kBeta0) && in.gains.step1 != 24) continue;
    if (x.q == Q::kRho22 && in.gains.step1 != 22) continue;
    const double t0 = cpu_now();
    const appendix::Supremum s = appendix::supremum(x.q, p, cases, so);
    std::printf("  %-9s [%.6g, %.6g] %8llu boxes %s %.4f s CPU\n", x.name, s.attained, s.upper,
                static_cast<unsigned long long>(s.boxes), s.converged ? "converged" : "budget",
                cpu_now() - t0);
  }
  std::printf(
      "bench_bounds %s: certify with constants (one thread) median %.4f s CPU (%.4f s wall); "
      "bounds median "
      "%.4f s CPU (%.4f s wall), cases in parallel; %d runs\n",
      params_file.c_str(), median(c_cpu), median(c_wall), median(b_cpu), median(b_wall), repeats);
  return 0;
}

int main(int argc, char** argv) {
  return skateproof::bench::guarded("bench_bounds", [&] { return run(argc, argv); });
}
