#pragma once
/// The files of `skateproof design` (docs/design.md): the front as CSV and Markdown, every
/// evaluated point as CSV, and the gnuplot script of limsup |g~| against the margin L with the
/// compared sets marked. Bounds are spelled outward (io/decimal.hpp), ε exactly.
#include <optional>
#include <string>
#include <vector>

#include "skateproof/design/search.hpp"

namespace skateproof::design {

/// A front point as written: its numbers (from the re-certification) and its files.
struct FrontRow {
  Point point;
  std::string params, certificate, check;  // paths relative to the output folder; the command
};

/// A compared set: its margin, and its limsup when the regime is proven.
struct Compared {
  std::string name;  // the file's stem
  double margin = 0;
  std::optional<double> limsup_g;
  std::string regime;  // "proven", "outside", "undecided", or why no bounds
};

std::string front_csv(const std::vector<FrontRow>& rows, const std::vector<std::string>& header);
std::string front_markdown(const std::vector<FrontRow>& rows, const std::vector<Compared>& cmp,
                           const std::vector<std::string>& header);
std::string points_csv(const SearchResult& r, const std::vector<std::string>& header);
/// Reads front.csv and points.csv in its own folder, writes front.png there.
std::string front_gnuplot(const std::vector<Compared>& cmp, const std::string& png_terminal);

}  // namespace skateproof::design
