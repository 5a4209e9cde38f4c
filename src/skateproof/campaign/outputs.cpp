#include "skateproof/campaign/outputs.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "skateproof/io/decimal.hpp"
#include "skateproof/io/files.hpp"
#include "skateproof/io/hash.hpp"
#include "skateproof/io/process.hpp"
#include "skateproof/campaign/records.hpp"

namespace skateproof::campaign {

bool write_outputs(const std::string& dir, const nlohmann::ordered_json& meta,
                   const std::vector<RunRecord>& records, const nlohmann::ordered_json& summary) {
  const Predicted p = predicted_from_meta(meta);
  std::vector<RunRecord> rs = records;
  std::sort(rs.begin(), rs.end(),
            [](const RunRecord& a, const RunRecord& b) { return a.index < b.index; });
  std::ostringstream csv;
  csv << "run,seed,status,kinds,steps,t_reached";
  for (const char* n : kQuantityNames) csv << ',' << n;
  for (const char* n : kQuantityNames) csv << ",ratio_" << n;
  for (const char* n : kQuantityNames) csv << ",window_ratio_" << n;
  csv << ",z_g_t1,z_xi_t1,violation,referee_levels,referee_steps";
  for (const char* n : kQuantityNames) csv << ",verdict_" << n;
  for (const char* n : kQuantityNames) csv << ",referee_ratio_" << n;
  for (const char* n : kQuantityNames) csv << ",referee_error_" << n;
  csv << '\n';
  csv.precision(17);
  for (const RunRecord& r : rs) {
    csv << r.index << ',' << io::hex64(r.seed) << ',' << to_string(r.status) << ',' << r.kinds
        << ',' << r.steps << ',' << r.t_reached;
    for (double x : r.observed) csv << ',' << x;
    for (std::size_t q = 0; q < kQuantities; ++q) {
      csv << ',';
      if (std::isfinite(p.upper[q]) && r.status == RunStatus::kOk)
        csv << r.observed[q] / p.upper[q];
    }
    for (double x : r.window_ratio) {
      csv << ',';
      if (std::isfinite(x)) csv << x;
    }
    csv << ',' << r.z_g_t1 << ',' << r.z_xi_t1;
    csv << ',' << (violates(r, p) ? 1 : 0) << ',' << r.referee_levels << ',' << r.referee_steps;
    for (Verdict v : r.verdict) csv << ',' << char(v);
    for (const auto* a : {&r.referee_ratio, &r.referee_error})
      for (double x : *a) {
        csv << ',';
        if (std::isfinite(x)) csv << x;
      }
    csv << '\n';
  }
  // The summary first: interrupted under mpirun, rank 0 has about a second before SIGKILL.
  io::write_file_atomic(dir + "/summary.json", summary.dump(2) + "\n");
  io::write_file_atomic(dir + "/runs.csv", csv.str());

  // Histograms of what is judged: per run, the largest observed/bound ratio over the samples of
  // the tail window (the finite-window form the verdict and the table use), where a bound is
  // predicted; else the tail maxima of the summary's bins (nothing is judged).
  constexpr const char* kShown[kQuantities][2] = {
      {"|x̃4|", "1/m"}, {"|x̃5|", "m/s"}, {"|z_g|", "m and rad"}, {"|g̃|", "m and rad"}};
  const double t_end = meta.value("t_end", 0.0), tail = meta.value("tail", 0.0);
  const std::string window =
      "tail window t in [" + io::nearest(t_end - tail, 4) + ", " + io::nearest(t_end, 4) + "] s";
  std::ostringstream dat, gp;
  gp << "# gnuplot script written by skateproof montecarlo; run from this folder.\n"
     << "set encoding utf8\nset style fill solid 0.6 border -1\n"
     << "set grid ytics lt 1 lw 0.5 lc rgb '#d0d0d0'\n"
     << "set key tmargin horizontal box  # above the bars: it hides neither a bar nor the bound\n";
  const std::string regime = meta.at("regime").get<std::string>() == "none"
                                 ? std::string("no bounds file")
                                 : meta.at("regime").get<std::string>() + " regime";
  int block = 0;
  for (std::size_t q = 0; q < kQuantities; ++q) {
    const auto& e = summary.at("quantities").at(kQuantityNames[q]);
    const bool ratio = std::isfinite(p.upper[q]);
    if (!ratio && !e.contains("histogram_observed")) continue;
    std::vector<long> counts;
    double hi = 0;
    if (ratio) {  // the window ratios of the finished runs, about 20 bins over [0, hi]
      std::vector<double> xs;
      for (const RunRecord& r : rs)
        if (r.status == RunStatus::kOk && std::isfinite(r.window_ratio[q]))
          xs.push_back(r.window_ratio[q]);
      double top_x = 1.05;
      for (double x : xs) top_x = std::max(top_x, 1.05 * x);
      // Bins of width 1/m (1 is a bin edge: a bar is below or above the bound, never across),
      // or of a whole width past ratio 20.
      const double width = top_x <= 20 ? 1.0 / std::floor(20 / top_x) : std::ceil(top_x / 20);
      counts.assign(std::size_t(std::ceil(top_x / width)), 0);
      hi = width * double(counts.size());
      for (double x : xs)
        ++counts[std::min<std::size_t>(counts.size() - 1, std::size_t(x / width))];
    } else {
      const auto& h = e.at("histogram_observed");
      hi = h.at("hi").get<double>();
      counts = h.at("counts").get<std::vector<long>>();
    }
    long runs = 0, top = 1;
    for (long n : counts) runs += n, top = std::max(top, n);
    dat << "# " << kQuantityNames[q] << "\n";
    for (std::size_t b = 0; b < counts.size(); ++b)
      dat << (double(b) + 0.5) * hi / double(counts.size()) << ' ' << counts[b] << '\n';
    dat << "\n\n";
    const bool claimed = e.contains("claimed") && e.at("claimed").get<bool>();
    const std::string bound =
        ratio ? ", $bound_" + std::to_string(block) +
                    " using 1:2 with lines lw 2.5 lc rgb 'red' title 'the bound (ratio 1): " +
                    (claimed ? "claimed" : "predicted, evidence only") + ", limsup " +
                    kShown[q][0] + " <= " + io::upper(p.upper[q], 4) + " " + kShown[q][1] + "'"
              : "";
    // Headroom above the tallest bar, whole-number ticks (a bin holds whole runs).
    const long ymax = top + std::max(1L, top / 8);
    const long ystep = std::max(1L, (ymax + 7) / 8);
    if (ratio) gp << "$bound_" << block << " << EOD\n1 0\n1 " << ymax << "\nEOD\n";
    for (const char* term : {"pngcairo size 800,500", "svg size 800,500"}) {
      const bool png = term[0] == 'p';
      // noenhanced after `set terminal`, which resets it: names with _ print as written.
      gp << "set terminal " << term << "\nset termoption noenhanced\nset output 'hist_"
         << kQuantityNames[q] << (png ? ".png" : ".svg") << "'\nset title '"
         << (ratio ? std::string("largest ") + kShown[q][0] + " / bound over the " + window
                   : std::string("largest ") + kShown[q][0] + " (" + kShown[q][1] + ") over the " +
                         window + ", no bound predicted")
         << "' . \"\\n\" . '" << runs << " runs, " << regime << "'\nset xrange [0:" << 1.04 * hi
         << "]\nset yrange [0:" << ymax << "]\nset ytics " << ystep
         << "\nset format y '%.0f'\nset xlabel '"
         << (ratio ? std::string("largest observed / bound over the window (judged against 1)")
                   : std::string("largest ") + kShown[q][0] + " over the window (" + kShown[q][1] +
                         ")")
         << "'\nset ylabel 'runs per bin'\nset boxwidth " << hi / double(counts.size()) * 0.9
         << "\nplot 'histograms.dat' index " << block << " using 1:2 with boxes title 'runs'"
         << bound << "\nunset output\n";
    }
    ++block;
  }
  io::write_file_atomic(dir + "/histograms.dat", dat.str());
  io::write_file_atomic(dir + "/histograms.gp", gp.str());
  if (block == 0) return true;
  return io::run_gnuplot(dir, "histograms.gp");
}

}  // namespace skateproof::campaign
