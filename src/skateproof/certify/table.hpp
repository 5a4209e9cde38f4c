#pragma once
/// Rows of `skateproof table` (issue 8) and their CSV / Markdown forms.
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "skateproof/model/params.hpp"

namespace skateproof::io {

struct TableRow {
  Params params;          // one μ value (grid axis)
  bool condition_38 = false;
  std::string verdict;    // "certified", "violated", "undecided"
  std::optional<double> L;              // proven min |det H̄_g| ≥ L (certified only)
  std::optional<double> U;              // smallest |det H̄_g| proven at a point
  std::optional<double> max_abs_upper;  // proven max |det H̄_g| ≤ this (with constants)
  unsigned long long boxes = 0;
  double seconds = 0;
};

/// CSV: one `# ` line per header line, the column names, then one line per row.
/// Columns: eps1..eps6, mu, sign_switch, eta_lo, eta_hi, condition_38, verdict, L, U,
/// max_abs_det, boxes, seconds (seconds last, so comparisons can drop it). Numbers %.9g.
void write_csv(std::ostream& os, const std::vector<TableRow>& rows,
               const std::vector<std::string>& header);

/// Markdown: the header lines as a paragraph, then a pipe table of the same columns.
void write_markdown(std::ostream& os, const std::vector<TableRow>& rows,
                    const std::vector<std::string>& header);

/// Writes `text` to `path` atomically (temp file + rename); throws InputError on failure.
void write_file_atomic(const std::string& path, const std::string& text);

}  // namespace skateproof::io
