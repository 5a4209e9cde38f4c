#include "skateproof/io/toml_check.hpp"

#include <filesystem>
#include <sstream>

namespace skateproof::tomlcheck {

toml::table parse(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) fail(path, "(file)", "cannot read file");
  try {
    return toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    std::ostringstream os;
    os << "TOML syntax error at line " << e.source().begin.line << ": " << e.description();
    fail(path, "(file)", os.str());
  }
}

}  // namespace skateproof::tomlcheck
