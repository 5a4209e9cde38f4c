#include "skateproof/cli/map_output.hpp"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <sstream>

#include "skateproof/io/decimal.hpp"
#include "skateproof/io/error.hpp"
#include "skateproof/io/files.hpp"
#include "skateproof/io/process.hpp"

namespace skateproof::cli {
namespace {

std::string label(const std::string& axis) {  // "eps3/eps1" → "ε_3/ε_1" (gnuplot enhanced)
  std::string out;
  for (std::size_t i = 0; i < axis.size(); ++i) {
    if (axis.compare(i, 3, "eps") == 0) {
      out += "ε_";
      i += 2;
    } else {
      out += axis[i];
    }
  }
  return out;
}

std::string quote(const std::string& s) {  // a gnuplot single-quoted string
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

std::string num(double x, const char* f) {
  char b[64];
  std::snprintf(b, sizeof b, f, x);
  return b;
}

}  // namespace

std::string map_csv(const certify::MapResult& m, const std::vector<std::string>& header) {
  std::ostringstream os;
  for (const auto& h : header) os << "# " << h << "\n";
  os << "x_lo,x_hi,y_lo,y_hi,status,depth,sign,margin_N,det_lower,boxes,a1_pos,a2_pos,a1_neg,a2_"
        "neg\n";
  for (const certify::MapCell& c : m.leaves) {
    os << num(c.x_lo, "%.17g") << ',' << num(c.x_hi, "%.17g") << ',' << num(c.y_lo, "%.17g") << ','
       << num(c.y_hi, "%.17g") << ',' << to_string(c.status) << ',' << c.depth << ',';
    if (c.status == certify::CellStatus::kTransverse && !c.bnb_decided)
      os << c.sign << ",,";
    else if (c.status == certify::CellStatus::kTransverse)
      // Both are lower bounds (of s N and of |det H_g_bar|): rounded down.
      os << c.sign << ',' << io::lower(c.margin, 9) << ',' << io::lower(c.det_lower, 9);
    else
      os << ",,";
    os << ',' << c.boxes << ',';
    if (c.status == certify::CellStatus::kNotTransverse && c.bnb_decided)
      os << num(c.alpha_pos[0], "%.17g") << ',' << num(c.alpha_pos[1], "%.17g") << ','
         << num(c.alpha_neg[0], "%.17g") << ',' << num(c.alpha_neg[1], "%.17g");
    else
      os << ",,,";
    os << '\n';
  }
  return os.str();
}

std::string map_gnuplot(const certify::Slice& s, const certify::MapResult& m,
                        const std::string& png, const std::string& png_terminal,
                        const std::string& svg, const std::string& title) {
  std::ostringstream g;
  g << "# written by skateproof map; data inline\n$cells << EOD\n";
  for (const certify::MapCell& c : m.leaves)
    g << num(c.x_lo, "%.17g") << ' ' << num(c.x_hi, "%.17g") << ' ' << num(c.y_lo, "%.17g") << ' '
      << num(c.y_hi, "%.17g") << ' '
      << (c.status == certify::CellStatus::kTransverse      ? 1
          : c.status == certify::CellStatus::kNotTransverse ? 2
                                                            : 0)
      << '\n';
  g << "EOD\n$b38 << EOD\n";
  for (const auto& q : condition_38_boundary(s, 256))
    g << num(q[0], "%.9g") << ' ' << num(q[1], "%.9g") << '\n'
      << num(q[2], "%.9g") << ' ' << num(q[3], "%.9g") << "\n\n";
  g << "EOD\n$c38 << EOD\n";
  constexpr int kDots = 48;  // where (38) holds, as a sparse grid of dots
  for (int i = 0; i < kDots; ++i)
    for (int j = 0; j < kDots; ++j) {
      const double x = s.x.lo + (s.x.hi - s.x.lo) * (i + 0.5) / kDots;
      const double y = s.y.lo + (s.y.hi - s.y.lo) * (j + 0.5) / kDots;
      const auto e = slice_eps(s, x, y);
      if (model::condition_38(e[0], e[1], e[2], e[3]))
        g << num(x, "%.9g") << ' ' << num(y, "%.9g") << '\n';
    }
  g << "EOD\n";
  if (s.mark)
    g << "$mark << EOD\n"
      << num((*s.mark)[0], "%.17g") << ' ' << num((*s.mark)[1], "%.17g") << "\nEOD\n";
  g << "set title " << quote(title) << " noenhanced\n"
    << "set xlabel " << quote(label(s.x.name)) << "\nset ylabel " << quote(label(s.y.name)) << "\n"
    << "set xrange [" << num(s.x.lo, "%.17g") << ":" << num(s.x.hi, "%.17g") << "]\n"
    << "set yrange [" << num(s.y.lo, "%.17g") << ":" << num(s.y.hi, "%.17g") << "]\n"
    << "set key outside right top box opaque\nset tics out\n";
  const int d = s.max_depth;
  g << "plot $cells using (($1+$2)/2):(($3+$4)/2):(($2-$1)/2):(($4-$3)/2):"
       "($5==1 ? 0x74c476 : $5==2 ? 0xfb6a4a : 0xbdbdbd) with boxxyerror fs solid 1.0 noborder "
       "lc rgb variable notitle, \\\n"
    << "  $cells using (($1+$2)/2):(($3+$4)/2):(($2-$1)/2):(($4-$3)/2) with boxxyerror fs empty "
       "lw 0.3 lc rgb '#636363' notitle, \\\n"
    << "  NaN with boxes fs solid 1.0 lc rgb '#74c476' title 'transverse (proven, every point)', "
       "\\\n"
    << "  NaN with boxes fs solid 1.0 lc rgb '#fb6a4a' title 'not transverse (proven, every "
       "point)', \\\n"
    << "  NaN with boxes fs solid 1.0 lc rgb '#bdbdbd' title 'undecided at depth " << d << "', \\\n"
    << "  $b38 with lines lw 2 lc rgb 'black' title 'boundary of (38)', \\\n"
    << "  $c38 with points pt 7 ps 0.25 lc rgb 'black' title '(38) holds'";
  if (s.mark)
    g << ", \\\n  $mark with points pt 9 ps 2 lc rgb '#08519c' title " << quote(s.mark_label);
  g << "\n";
  std::ostringstream out;
  out << "set terminal " << png_terminal << " size 1400,900 enhanced\nset output " << quote(png)
      << "\n"
      << g.str() << "set terminal svg size 1400,900 enhanced background '#ffffff'\nset output "
      << quote(svg) << "\nreplot\nunset output\n";
  return out.str();
}

void write_map(const std::string& prefix, const certify::Slice& s, const certify::MapResult& m,
               const std::vector<std::string>& header, const std::optional<MapPlot>& plot) {
  const std::string csv = prefix + ".csv", png = prefix + ".png", svg = prefix + ".svg";
  io::write_file_atomic(csv + ".part", map_csv(m, header));  // renamed below
  if (plot) {
    // gnuplot runs in the output directory and writes files of fixed, plain names there, which
    // are renamed afterwards: no part of the user's path (a quote, a newline) is in the script.
    const std::filesystem::path dir = std::filesystem::path(prefix).has_parent_path()
                                          ? std::filesystem::path(prefix).parent_path()
                                          : std::filesystem::path(".");
    const std::string tag = ".skateproof-map-" + std::to_string(::getpid());
    const std::string png_tmp = tag + ".png", svg_tmp = tag + ".svg";
    io::write_file_atomic((dir / (tag + ".gp")).string(),
                          map_gnuplot(s, m, png_tmp, plot->terminal, svg_tmp, plot->title));
    const bool ok = io::run_gnuplot(dir.string(), tag + ".gp");
    std::error_code ec;
    std::filesystem::remove(dir / (tag + ".gp"), ec);
    if (!ok || !std::filesystem::exists(dir / png_tmp) || !std::filesystem::exists(dir / svg_tmp)) {
      for (const auto& f : {std::filesystem::path(csv + ".part"), dir / png_tmp, dir / svg_tmp})
        std::filesystem::remove(f, ec);
      throw InputError("gnuplot: failed to draw " + png + " / " + svg + "; nothing written");
    }
    std::filesystem::rename(dir / png_tmp, png);
    std::filesystem::rename(dir / svg_tmp, svg);
  }
  std::filesystem::rename(csv + ".part", csv);
}
}  // namespace skateproof::cli
