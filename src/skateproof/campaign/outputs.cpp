#include "skateproof/campaign/outputs.hpp"

#include <algorithm>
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
  csv << ",z_g_t1,z_xi_t1,violation\n";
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
    csv << ',' << (violates(r, p) ? 1 : 0) << '\n';
  }
  // The summary first: interrupted under mpirun, rank 0 has about a second before SIGKILL.
  io::write_file_atomic(dir + "/summary.json", summary.dump(2) + "\n");
  io::write_file_atomic(dir + "/runs.csv", csv.str());

  // Histograms from the summary's bins (ratio observed/predicted where a bound exists).
  std::ostringstream dat, gp;
  gp << "# gnuplot script written by skateproof montecarlo; run from this folder.\n"
     << "set style fill solid 0.6 border -1\nset grid\nset key top right box opaque\n";
  int block = 0;
  for (std::size_t q = 0; q < kQuantities; ++q) {
    const auto& e = summary.at("quantities").at(kQuantityNames[q]);
    const bool ratio = e.contains("histogram_ratio");
    if (!ratio && !e.contains("histogram_observed")) continue;
    const auto& h = ratio ? e.at("histogram_ratio") : e.at("histogram_observed");
    const double hi = h.at("hi").get<double>();
    const auto counts = h.at("counts").get<std::vector<long>>();
    dat << "# " << kQuantityNames[q] << "\n";
    for (std::size_t b = 0; b < counts.size(); ++b)
      dat << (double(b) + 0.5) * hi / double(counts.size()) << ' ' << counts[b] << '\n';
    dat << "\n\n";
    long top = 1;
    for (long n : counts) top = std::max(top, n);
    const bool claimed = e.contains("claimed") && e.at("claimed").get<bool>();
    // The bound is ratio 1 (the tail max equals the predicted limsup bound), drawn as a line
    // with its own key entry so that a reader can tell the bound from the bins.
    const std::string bound =
        ratio ? ", $bound_" + std::to_string(block) +
                    " using 1:2 with lines lw 2.5 lc rgb 'red' title 'bound (ratio 1): " +
                    (claimed ? "the claimed limsup bound" : "predicted limsup, evidence only") +
                    (e.contains("predicted_upper") && e.at("predicted_upper").is_number()
                         ? " " + io::upper(e.at("predicted_upper").get<double>(), 4)
                         : std::string()) +
                    "'"
              : "";
    if (ratio) gp << "$bound_" << block << " << EOD\n1 0\n1 " << top * 1.1 << "\nEOD\n";
    for (const char* term : {"pngcairo size 800,500", "svg size 800,500"}) {
      const bool png = term[0] == 'p';
      // noenhanced after `set terminal`, which resets it: x4_tilde prints as written.
      gp << "set terminal " << term << "\nset termoption noenhanced\nset output 'hist_"
         << kQuantityNames[q] << (png ? ".png" : ".svg") << "'\nset title '" << kQuantityNames[q]
         << ": tail maxima of " << summary.at("ok").get<long>() << " runs, "
         << meta.at("regime").get<std::string>()
         << " regime'\nset xrange [0:*]\nset yrange [0:*]\nset xlabel '"
         << (ratio ? std::string("tail max / predicted limsup bound (ratio)")
                   : std::string("tail max (no bound predicted)"))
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
