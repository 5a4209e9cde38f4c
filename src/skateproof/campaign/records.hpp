#pragma once
/// The runs.rec format (append-only, one checksummed line per run), and merging the
/// record files of shards.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>
#include <nlohmann/json.hpp>

#include "skateproof/campaign/predict.hpp"
#include "skateproof/campaign/run.hpp"
#include "skateproof/campaign/spec.hpp"

namespace skateproof::campaign {

/// Campaign facts stored in every result file, so `merge` needs only the shards.
nlohmann::ordered_json campaign_meta(const Campaign& c, const Predicted& p);
Predicted predicted_from_meta(const nlohmann::ordered_json& meta);

/// The predicted bounds as one message from rank 0 to the workers of an MPI job, which then need
/// not compute them (io/wire.hpp: doubles bit for bit, with the rigorous result window_bound
/// uses, its record leaves left out); predicted_from_wire throws std::logic_error on a
/// malformed message (a bug, not bad input).
std::string predicted_to_wire(const Predicted& p);
Predicted predicted_from_wire(const std::string& s);

/// What is wrong with a meta line read from a file (a key missing or of the wrong type), or
/// nullopt: read_record_file rejects such a file with exit 2, so no reader meets it later.
std::optional<std::string> meta_problem(const nlohmann::ordered_json& meta);

/// An append-only result file (DIR/runs.rec): a header line, a meta line (JSON), then one
/// line per finished run, each line ending in its own FNV-1a checksum. A torn last line (a
/// kill during a write) is detected and dropped; any other damage is an error.
struct RecordFile {
  std::uint64_t hash = 0;
  long runs = 0;
  int shard_i = 1, shard_n = 1;
  nlohmann::ordered_json meta;
  std::vector<RunRecord> records;  // file order
  bool torn_tail = false;
};

std::string header_lines(std::uint64_t hash, long runs, const nlohmann::ordered_json& meta,
                         int shard_i, int shard_n);
std::string format_record(const RunRecord& r);
/// One line of format_record back (checksum checked); throws InputError otherwise.
RunRecord parse_record(const std::string& line);
/// Reads and validates; throws InputError (`FILE: line N: problem`).
RecordFile read_record_file(const std::string& path);
/// The runs of several shard files of one campaign, checked: same hash, runs and meta; no
/// run twice; none missing; no torn last line. Throws InputError (one line) otherwise.
struct Merged {
  std::uint64_t hash = 0;
  long runs = 0;
  nlohmann::ordered_json meta;
  std::vector<RunRecord> records;  // sorted by index
};
Merged merge_record_files(const std::vector<std::string>& paths);

/// Writes OUT/runs.rec of a merged campaign (tmp + rename; refuses to overwrite).
void write_merged_records(const std::string& out, const Merged& m);

}  // namespace skateproof::campaign
