#include "skateproof/cli/command.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <numeric>

#include "skateproof/io/decimal.hpp"
#include "skateproof/io/files.hpp"
#include "skateproof/model/params.hpp"

namespace skateproof::cli {

int& exit_code() {
  static int code = 0;
  return code;
}

void on_run(CLI::App* sub, std::function<int()> body) {
  sub->callback([body = std::move(body)]() {
    try {
      exit_code() = body();
    } catch (const InputError& e) {
      std::cerr << e.what() << "\n";
      exit_code() = 2;
    } catch (const std::exception& e) {
      std::cerr << "skateproof: internal error: " << e.what() << "\n";
      exit_code() = 4;
    }
  });
}

const char* const kExitCodes =
    "Exit codes: 0 success (certified, verified, ok), 1 a checked property is violated, 2 bad "
    "input or usage, 3 undecided or incomplete (a budget, an unfinished run, a non-finite "
    "result), 4 internal error (a bug: please report it).";

CLI::Validator real_in(double lo, double hi, bool lo_open) {
  const std::string range =
      (lo_open ? "> " : ">= ") + io::shortest(lo) + " and <= " + io::shortest(hi);
  return CLI::Validator(
      [=](std::string& s) -> std::string {
        double x = 0;
        const auto r = std::from_chars(s.data(), s.data() + s.size(), x);
        if (r.ec != std::errc() || r.ptr != s.data() + s.size() || !std::isfinite(x))
          return "must be a number " + range + ", got '" + s + "'";
        if ((lo_open ? !(x > lo) : !(x >= lo)) || !(x <= hi))
          return "must be " + range + ", got " + s;
        return "";
      },
      std::string(lo_open ? "in (" : "in [") + io::shortest(lo) + ", " + io::shortest(hi) + "]");
}

CLI::Validator whole_in(long long lo, long long hi) {
  const std::string range = "from " + std::to_string(lo) + " to " + std::to_string(hi);
  return CLI::Validator(
      [=](std::string& s) -> std::string {
        long long x = 0;
        const auto r = std::from_chars(s.data(), s.data() + s.size(), x);
        if (r.ec != std::errc() || r.ptr != s.data() + s.size() || x < lo || x > hi)
          return "must be a whole number " + range + ", got '" + s + "'";
        return "";
      },
      range);
}

CLI::Validator thread_count() { return whole_in(0, 4096); }

CLI::Validator box_budget() { return whole_in(1, 1'000'000'000'000); }

CLI::Validator seconds_budget() { return real_in(0, 1e9, true); }

std::string nearest_name(const std::string& typed, const std::vector<std::string>& names) {
  // Levenshtein distance, one row at a time.
  const auto distance = [](const std::string& a, const std::string& b) {
    std::vector<std::size_t> row(b.size() + 1);
    std::iota(row.begin(), row.end(), std::size_t{0});
    for (std::size_t i = 1; i <= a.size(); ++i) {
      std::size_t diag = row[0];
      row[0] = i;
      for (std::size_t j = 1; j <= b.size(); ++j) {
        const std::size_t up = row[j];
        row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
        diag = up;
      }
    }
    return row[b.size()];
  };
  std::string best;
  std::size_t best_d = 4;
  for (const auto& n : names) {
    const std::size_t d = distance(typed, n);
    if (d < best_d) best = n, best_d = d;
  }
  return best;
}

void check_output_file(const std::string& path, const std::string& option) {
  namespace fs = std::filesystem;
  if (path.empty()) throw InputError("(empty): " + option + ": an empty file name");
  const fs::path p(path);
  const fs::path dir = p.has_parent_path() ? p.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw InputError(path + ": " + option + ": the folder " + dir.string() +
                     (fs::exists(dir, ec) ? " is not a folder" : " does not exist"));
  io::prepare_output_prefix(path, option);  // not a folder itself; its folder writable
}

void say_wrote(const std::string& path, const std::string& what) {
  std::cout.flush();  // after the result lines, also when both go to one pipe
  std::cerr << "wrote " << path << (what.empty() ? "" : " (" + what + ")") << "\n";
}

std::string unknown_option_hint(CLI::App& app, int argc, char** argv) {
  if (argc < 2) return "";
  CLI::App* sub = nullptr;
  for (CLI::App* s : app.get_subcommands([](CLI::App*) { return true; }))
    if (s->get_name() == argv[1]) sub = s;
  if (!sub) return "";
  std::vector<std::string> known;
  for (const CLI::App* a : {static_cast<const CLI::App*>(sub), static_cast<const CLI::App*>(&app)})
    for (const CLI::Option* opt : a->get_options())
      for (const std::string& n : opt->get_lnames()) known.push_back("--" + n);
  for (int i = 2; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--") break;  // what follows is positional
    if (arg.size() < 3 || arg.compare(0, 2, "--") != 0) continue;
    const std::string name = arg.substr(0, arg.find('='));
    if (std::find(known.begin(), known.end(), name) != known.end()) continue;
    const std::string near = nearest_name(name, known);
    return "skateproof " + sub->get_name() + ": unknown option '" + name + "'" +
           (near.empty() ? "" : "; did you mean '" + near + "'?") + " (skateproof help " +
           sub->get_name() + ")";
  }
  return "";
}

}  // namespace skateproof::cli
