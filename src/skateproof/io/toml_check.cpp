#include "skateproof/io/toml_check.hpp"

#include <filesystem>
#include <sstream>
#include <vector>

#include "skateproof/io/files.hpp"

namespace skateproof::tomlcheck {

void check_key_depth(const std::string& text, const std::string& file) {
  std::size_t header = 0, line = 0;  // parts of the current table header; of this line's keys
  int arrays = 0;                    // open arrays (values may span lines inside them)
  std::vector<int> tables;           // open inline tables, with the arrays open at each
  bool in_key = true, in_header = false;
  auto count = [&](std::size_t& n) {
    if (++n + (in_header ? 0 : header) > kMaxTomlKeyParts)
      fail(file, "(file)",
           "a key path has more than " + std::to_string(kMaxTomlKeyParts) + " parts");
  };
  const std::size_t n = text.size();
  for (std::size_t i = 0; i < n; ++i) {
    const char c = text[i];
    if (c == '#') {  // a comment runs to the end of the line
      while (i + 1 < n && text[i + 1] != '\n') ++i;
    } else if (c == '"' || c == '\'') {  // a string, basic or literal, one line or three quotes
      const bool multi = text.compare(i, 3, std::string(3, c)) == 0;
      i += multi ? 3 : 1;
      while (i < n && !(multi ? text.compare(i, 3, std::string(3, c)) == 0 : text[i] == c)) {
        if (c == '"' && text[i] == '\\') ++i;
        ++i;
      }
      if (multi) i += 2;
    } else if (c == '\n') {
      line = 0;
      if (arrays == 0) in_key = true;
      in_header = false;
    } else if (in_key) {
      if (c == '[' && line == 0 && !in_header) {
        in_header = true;
        header = 0;
        count(header);
      } else if (c == ']') {
        in_header = false;
      } else if (c == '.') {
        count(in_header ? header : line);
      } else if (c == '=') {
        count(line);
        in_key = false;
      }
    } else if (c == '[') {
      ++arrays;
    } else if (c == ']') {
      --arrays;
    } else if (c == '{') {  // an inline table: keys follow, and follow each of its ','
      tables.push_back(arrays);
      in_key = true;
    } else if (c == ',') {
      in_key = !tables.empty() && tables.back() == arrays;
    } else if (c == '}' && !tables.empty()) {
      tables.pop_back();
    }
  }
}

std::string read_text(const std::string& path) { return io::read_file(path, kMaxTomlBytes); }

toml::table parse_text(const std::string& text, const std::string& file) {
  if (text.size() > kMaxTomlBytes)
    fail(file, "(file)",
         "larger than " + std::to_string(kMaxTomlBytes) + " bytes (" + std::to_string(text.size()) +
             ")");
  check_key_depth(text, file);
  try {
    return toml::parse(text, file);
  } catch (const toml::parse_error& e) {
    std::ostringstream os;
    os << "TOML syntax error at line " << e.source().begin.line << ": " << e.description();
    fail(file, "(file)", os.str());
  }
}

toml::table parse(const std::string& path) { return parse_text(read_text(path), path); }

}  // namespace skateproof::tomlcheck
