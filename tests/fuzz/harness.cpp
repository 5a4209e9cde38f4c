#include "harness.hpp"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace skateproof::fuzz {
namespace fs = std::filesystem;

std::string data_dir() { return SKATEPROOF_SOURCE_DIR "/data"; }

namespace {
// Removes the scratch directory at exit (remove_all does not follow the links into data/).
struct Scratch {
  std::string path;
  ~Scratch() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};
}  // namespace

const std::string& scratch_dir() {
  static const Scratch dir{[] {
    const fs::path root = fs::temp_directory_path() /
                          ("skateproof-fuzz-" + std::to_string(static_cast<long>(::getpid())));
    fs::create_directories(root / "in");
    for (const char* sub : {"params", "references", "bounds", "controllers", "scenarios",
                            "campaigns", "grids", "maps", "slices"}) {
      std::error_code ec;
      fs::create_directory_symlink(fs::path(data_dir()) / sub, root / sub, ec);
    }
    return root.string();
  }()};
  return dir.path;
}

std::string write_input(std::string_view name, const std::uint8_t* data, std::size_t size) {
  const std::string path = scratch_dir() + "/in/" + std::string(name);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  // The harness itself failing is not a finding in the reader: stop loudly.
  if (!out) throw std::runtime_error("fuzz harness: cannot write " + path);
  return path;
}

}  // namespace skateproof::fuzz
