#pragma once
/// Rows of `skateproof table` and their CSV / Markdown forms.
#include <atomic>
#include <functional>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "skateproof/certify/certify.hpp"
#include "skateproof/model/params.hpp"

namespace skateproof::certify {

struct TableRow {
  model::Params params;  // one μ value (grid axis)
  bool condition_38 = false;
  std::string verdict;  // "certified", "violated", "undecided"; "interrupted": not certified
  std::optional<double> min_abs_lower;  // proven min |det H̄_g| ≥ this (certified only)
  std::optional<double> min_abs_upper;  // smallest |det H̄_g| proven at a point
  std::optional<double> max_abs_upper;  // proven max |det H̄_g| ≤ this (with max_det)
  unsigned long long boxes = 0;
  double seconds = 0;
  bool operator==(const TableRow&) const = default;
};

/// One row: certify p with co; L, U and max |det| over its cases.
TableRow table_row(const model::Params& p, const CertifyOptions& co);

/// A row as a result message between MPI ranks (io/wire.hpp): every field but the parameters,
/// which both ends know (the unit is the set's index). from_wire(to_wire(r), r.params) == r.
std::string to_wire(const TableRow& r);
TableRow table_row_from_wire(const std::string& s, const model::Params& p);

/// What a caller of build_table can watch and stop.
struct TableHooks {
  std::function<void(std::size_t done, std::size_t total)> progress;  // after each row (any thread)
  const std::atomic<bool>* cancel = nullptr;  // once set, the rows not yet started are skipped
};

/// The rows of every set, certified in parallel (oneTBB) into a vector indexed by set: with a
/// box budget (no seconds budget) the table does not depend on the thread count. Rows skipped
/// after a cancel keep their parameters with verdict "interrupted" and nothing else.
std::vector<TableRow> build_table(const std::vector<model::Params>& sets, const CertifyOptions& co,
                                  const TableHooks& hooks = {});

/// CSV: one `# ` line per header line, the column names, then one line per row.
/// Columns: eps1..eps6, mu, sign_switch, eta_lo, eta_hi, condition_38, verdict, L, U,
/// max_abs_det, boxes: no wall time, so the committed tables are reproducible byte for byte.
/// Numbers %.9g.
void write_csv(std::ostream& os, const std::vector<TableRow>& rows,
               const std::vector<std::string>& header);

/// Markdown: the header lines as a paragraph, then a pipe table of the same columns.
void write_markdown(std::ostream& os, const std::vector<TableRow>& rows,
                    const std::vector<std::string>& header);

}  // namespace skateproof::certify
