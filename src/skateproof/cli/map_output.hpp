#pragma once
/// The files of `skateproof map` (format: data/maps/README.md): the CSV of the paving, the
/// gnuplot script that draws it, and their writing. Here, not in certify/: the proof rooms
/// hold no output format.
#include <optional>
#include <string>
#include <vector>

#include "skateproof/certify/paving.hpp"

namespace skateproof::cli {

/// CSV: `# ` header lines, then x_lo,x_hi,y_lo,y_hi,status,depth,sign,margin_N,det_lower,
/// boxes,a1_pos,a2_pos,a1_neg,a2_neg (empty fields where they do not apply). Numbers %.17g
/// (corners) and %.9g, so the file is reproducible byte for byte.
std::string map_csv(const certify::MapResult& m, const std::vector<std::string>& header);

/// A self-contained gnuplot script (data inline) drawing the paving, the boundary of (38)
/// (certify::condition_38_boundary) and the mark, to `png` (terminal `png_terminal`:
/// "pngcairo" or "png") and `svg`.
std::string map_gnuplot(const certify::Slice& s, const certify::MapResult& m,
                        const std::string& png, const std::string& png_terminal,
                        const std::string& svg, const std::string& title);

/// How to draw the map: gnuplot's PNG terminal and the plot's title.
struct MapPlot {
  std::string terminal;
  std::string title;
};

/// Writes PREFIX.csv and, with a plot, PREFIX.png and PREFIX.svg: each to a temporary file,
/// renamed only when all of them exist, so a failure leaves nothing half-done. Throws
/// InputError when gnuplot fails (nothing written).
void write_map(const std::string& prefix, const certify::Slice& s, const certify::MapResult& m,
               const std::vector<std::string>& header, const std::optional<MapPlot>& plot);

}  // namespace skateproof::cli
