// Benchmark of `certify` (): the paper's set, one core, hypothesis 1 only, for each
// enclosure; prints boxes, boxes per second, L, U and the gap per case.
// Usage: bench_certify [PARAMS.toml] [max_boxes_per_case]
#include <chrono>
#include <cstdio>
#include <string>

#include "guard.hpp"
#include "skateproof/certify/certify.hpp"

using namespace skateproof;
using namespace skateproof::certify;

static int run(int argc, char** argv) {
  const std::string file = argc > 1 && argv[1][0] ? std::string(argv[1])
                                                  : SKATEPROOF_SOURCE_DIR
                               "/data/params/paper-section5.toml";
  const std::uint64_t budget = argc > 2 ? std::stoull(argv[2]) : 200000;
  const model::Params p = model::load_params(file);
  const std::pair<const char*, bnb::Form> forms[] = {{"natural", bnb::Form::kNatural},
                                                     {"mean-value", bnb::Form::kMeanValue},
                                                     {"best", bnb::Form::kBest},
                                                     {"taylor2", bnb::Form::kTaylor2}};
  std::printf("%s, 1 thread, tolerance 1 %%, at most %llu boxes per case\n", file.c_str(),
              static_cast<unsigned long long>(budget));
  for (const auto& [name, form] : forms) {
    CertifyOptions o;
    o.threads = 1;
    o.form = form;
    o.max_boxes = budget;
    o.max_seconds = 1e9;
    const auto t0 = std::chrono::steady_clock::now();
    const CertifyResult r = certify::certify(p, o);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::uint64_t boxes = 0;
    double cs = 0;
    for (const auto& c : r.cases) boxes += c.boxes, cs += c.seconds;
    std::printf("%-10s %-9s total %.3f s (cases %.3f s), %llu boxes, %.0f boxes/s\n", name,
                to_string(r.verdict), s, cs, static_cast<unsigned long long>(boxes), boxes / cs);
    for (const auto& c : r.cases)
      std::printf(
          "    mu=%d sign=%+d %-9s L=%.6g U=%.6g gap=%.2f%% boxes=%llu %.3f s\n", c.mu, c.eps_sign,
          to_string(c.verdict), c.min_abs_lower, c.min_abs_upper,
          c.min_abs_lower > 0 ? 100 * (c.min_abs_upper - c.min_abs_lower) / c.min_abs_upper : 100.0,
          static_cast<unsigned long long>(c.boxes), c.seconds);
  }
  return 0;
}

int main(int argc, char** argv) {
  return skateproof::bench::guarded("bench_certify", [&] { return run(argc, argv); });
}
