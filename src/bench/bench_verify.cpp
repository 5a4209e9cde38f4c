// bench_verify CERTIFICATE [REPEATS] [THREADS]: wall time of the independent checker on a
// certificate (goal: the paper's certificate in under 0.5 s on one core). Prints one line per run
// and the median, with the det and the Appendix records' box and evaluation counts.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "skateproof/checker/verify.hpp"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_verify CERTIFICATE [REPEATS=5] [THREADS=0]\n");
    return 2;
  }
  const int repeats = argc > 2 ? std::max(1, std::atoi(argv[2])) : 5;
  skateproof::checker::VerifyOptions opt;
  opt.threads = argc > 3 ? static_cast<unsigned>(std::atoi(argv[3])) : 0;
  std::ifstream in(argv[1], std::ios::binary);
  if (!in) {
    std::fprintf(stderr, "%s: (file): cannot read file\n", argv[1]);
    return 2;
  }
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<double> secs;
  skateproof::checker::VerifyReport rep;
  for (int i = 0; i < repeats; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    rep = skateproof::checker::verify_certificate_text(text, opt);
    const auto t1 = std::chrono::steady_clock::now();
    secs.push_back(std::chrono::duration<double>(t1 - t0).count());
    std::printf("run %d: %.4f s\n", i + 1, secs.back());
  }
  std::sort(secs.begin(), secs.end());
  std::printf(
      "bench_verify %s: exit %d, %zu bytes, %zu cases, %zu boxes, %zu evaluations, %zu boxes "
      "bisected, L = %a; %zu Appendix records, %zu boxes, %zu evaluations, %zu boxes bisected; "
      "threads %u; median %.4f s, min %.4f s over %d runs\n",
      argv[1], rep.exit_code, rep.bytes, rep.cases, rep.boxes, rep.evaluations, rep.bisected_boxes,
      rep.L, rep.constants, rep.constant_boxes, rep.constant_evaluations, rep.constant_bisected,
      opt.threads, secs[secs.size() / 2], secs.front(), repeats);
  if (rep.exit_code != 0) std::printf("reason: %s\n", rep.reason.c_str());
  return rep.exit_code;
}
