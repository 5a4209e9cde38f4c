/// `skateproof merge SHARD... [--out DIR]`: combines the result files of
/// `montecarlo --shard I/N` runs (folders holding runs.rec, or the files) into the outputs of
/// one unsharded run, byte-identical to them. Shards of another campaign (hash or meta),
/// overlapping shards, missing runs and torn files are refused with one line (exit 2).
/// Otherwise the exit code is montecarlo's: 1 a claimed bound is violated, 3 runs stopped by
/// the step budget.
#include <filesystem>
#include <iostream>

#include "skateproof/cli/command.hpp"
#include "skateproof/io/files.hpp"
#include "skateproof/campaign/campaign.hpp"

void register_merge(CLI::App& app) {
  struct Opts {
    std::vector<std::string> shards;
    std::string out = "out/merged";
  };
  auto o = std::make_shared<Opts>();
  CLI::App* sub = app.add_subcommand("merge", "Combine montecarlo --shard outputs into one result");
  sub->add_option("SHARD", o->shards, "shard output folders (or their runs.rec files)")->required();
  sub->add_option("--out", o->out, "output folder (default out/merged)");
  skateproof::cli::on_run(sub, [o]() -> int {
    using namespace skateproof::campaign;
    namespace fs = std::filesystem;
    std::vector<std::string> paths;
    for (const std::string& s : o->shards)
      paths.push_back(fs::is_directory(s) ? s + "/runs.rec" : s);
    skateproof::io::prepare_output_dir(o->out);  // before any work
    const Merged m = merge_record_files(paths);
    write_merged_records(o->out, m);
    const nlohmann::ordered_json s = summarize(m.meta, m.records);
    if (!write_outputs(o->out, m.meta, m.records, s))
      std::cerr << "skateproof merge: gnuplot failed; the script is " << o->out
                << "/histograms.gp\n";
    const int code = print_summary(s, std::cout);
    skateproof::cli::say_wrote(o->out, "runs.rec, runs.csv, summary.json, histograms");
    return code;
  });
}
