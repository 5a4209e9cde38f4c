#pragma once
/// The one TOML parse path (parse, parse_text: one size limit, one key-depth guard, one syntax
/// message) and the validation helpers of the TOML readers: every problem becomes one
/// InputError line `FILE: KEY: problem`.
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <initializer_list>
#include <set>
#include <string>
#include <toml++/toml.h>

#include "skateproof/io/error.hpp"

namespace skateproof::tomlcheck {

[[noreturn]] inline void fail(const std::string& file, const std::string& key,
                              const std::string& what) {
  throw InputError(file + ": " + key + ": " + what);
}

inline std::string join(const std::string& prefix, const std::string& key) {
  return prefix.empty() ? key : prefix + "." + key;
}

/// The largest TOML input read (1 MiB; the shipped files are a few kB): a larger one is an
/// InputError, not an allocation. toml++ itself limits nesting of arrays and inline tables to
/// TOML_MAX_NESTED_VALUES (256) levels.
inline constexpr std::size_t kMaxTomlBytes = std::size_t{1} << 20;
/// The most parts a key path may have: a table header's and the dotted keys on one line
/// together (`[a.b]` then `c.d = {e = 1}` is 5). toml++ recurses once per part, and 50 000
/// parts (100 kB of `a.a.a...`) overflow the stack.
inline constexpr std::size_t kMaxTomlKeyParts = 64;

/// Throws InputError (`FILE: (file): ...`) when a key path of `text` has more than
/// kMaxTomlKeyParts parts. Reads only the lexical structure: strings, comments, arrays.
void check_key_depth(const std::string& text, const std::string& file);

/// The one TOML parse path of every reader (the checker's included): `text`, named `file` in
/// messages, larger than kMaxTomlBytes, with a key path deeper than kMaxTomlKeyParts, or not
/// TOML is one InputError `FILE: (file): problem`.
toml::table parse_text(const std::string& text, const std::string& file);

/// The text of a TOML file (at most kMaxTomlBytes); missing, not a regular file, unreadable or
/// larger is one InputError `FILE: (file): problem` (io::read_file).
std::string read_text(const std::string& path);

/// parse_text(read_text(path), path).
toml::table parse(const std::string& path);

inline void reject_unknown(const std::string& file, const toml::table& t, const std::string& prefix,
                           const std::set<std::string>& allowed) {
  for (const auto& [k, v] : t) {
    const std::string key(k.str());
    if (!allowed.count(key)) fail(file, join(prefix, key), "unknown key");
  }
}

inline double number(const std::string& file, const std::string& key, const toml::node& n) {
  double x = 0;
  if (const auto* f = n.as_floating_point()) {
    x = f->get();
  } else if (const auto* i = n.as_integer()) {
    x = static_cast<double>(i->get());
  } else {
    fail(file, key, "expected a number");
  }
  if (!std::isfinite(x)) fail(file, key, "must be finite (got NaN or infinity)");
  return x;
}

inline const toml::node& require(const std::string& file, const toml::table& t,
                                 const std::string& prefix, const std::string& name) {
  const toml::node* n = t.get(name);
  if (!n) fail(file, join(prefix, name), "missing key");
  return *n;
}

inline double require_number(const std::string& file, const toml::table& t,
                             const std::string& prefix, const std::string& name) {
  return number(file, join(prefix, name), require(file, t, prefix, name));
}

inline double optional_number(const std::string& file, const toml::table& t,
                              const std::string& prefix, const std::string& name, double dflt) {
  const toml::node* n = t.get(name);
  return n ? number(file, join(prefix, name), *n) : dflt;
}

inline long long integer(const std::string& file, const std::string& key, const toml::node& n) {
  const auto* i = n.as_integer();
  if (!i) fail(file, key, "expected an integer");
  return i->get();
}

inline const toml::table& require_table(const std::string& file, const toml::table& t,
                                        const std::string& prefix, const std::string& name) {
  const toml::node& n = require(file, t, prefix, name);
  const toml::table* tt = n.as_table();
  if (!tt) fail(file, join(prefix, name), "expected a table");
  return *tt;
}

inline std::string require_string(const std::string& file, const toml::table& t,
                                  const std::string& prefix, const std::string& name) {
  const toml::node& n = require(file, t, prefix, name);
  const auto* s = n.as_string();
  if (!s) fail(file, join(prefix, name), "expected a string");
  return s->get();
}

/// `rel` resolved against the folder of `file`, the file that names it (absolute paths
/// unchanged): a path written in a data file means the same from any working directory.
inline std::string resolve_path(const std::string& file, const std::string& rel) {
  const std::filesystem::path p(rel);
  if (p.is_absolute()) return rel;
  return (std::filesystem::path(file).parent_path() / p).lexically_normal().string();
}

}  // namespace skateproof::tomlcheck
