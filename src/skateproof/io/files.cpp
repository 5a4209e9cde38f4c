#include "skateproof/io/files.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>

namespace skateproof::io {
namespace fs = std::filesystem;

namespace {
[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw InputError(path + ": (file): " + what);
}
}  // namespace

std::string read_file(const std::string& path, std::size_t max_bytes) {
  std::error_code ec;
  const auto st = fs::status(path, ec);
  if (ec || !fs::exists(st)) fail(path, "cannot read file (not found)");
  if (!fs::is_regular_file(st)) fail(path, "cannot read file (not a regular file)");
  const auto size = fs::file_size(path, ec);
  if (ec) fail(path, "cannot read file (" + ec.message() + ")");
  if (size > max_bytes)
    fail(path, "file too large (" + std::to_string(size) + " bytes; the limit is " +
                   std::to_string(max_bytes) + ")");
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "cannot read file");
  std::ostringstream os;
  os << in.rdbuf();
  if (in.bad()) fail(path, "cannot read file (I/O error)");
  std::string text = std::move(os).str();
  if (text.size() > max_bytes) fail(path, "file too large");
  return text;
}

void write_file_atomic(const std::string& path, std::string_view text) {
  if (path.empty()) fail(path, "cannot write: empty path");
  std::error_code ec;
  const auto st = fs::symlink_status(path, ec);
  if (!ec && fs::exists(st) && !fs::is_regular_file(st))
    fail(path, "cannot write: exists and is not a regular file");
  const fs::path target(path);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::string tmpl = (dir / ("." + target.filename().string() + ".XXXXXX")).string();
  const int fd = ::mkstemp(tmpl.data());
  if (fd < 0) fail(path, std::string("cannot write: ") + std::strerror(errno));
  bool ok = true;
  std::size_t done = 0;
  while (ok && done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0)
      ok = false;
    else
      done += std::size_t(n);
  }
  const int err = ok ? 0 : errno;
  // New files get the usual permissions (mkstemp makes them 0600).
  const mode_t mask = ::umask(0);
  ::umask(mask);
  if (ok) ok = ::fchmod(fd, 0666 & ~mask) == 0;
  if (::close(fd) != 0) ok = false;
  if (ok && std::rename(tmpl.c_str(), path.c_str()) != 0) ok = false;
  if (!ok) {
    const int e = err ? err : errno;
    std::remove(tmpl.c_str());
    fail(path, std::string("cannot write: ") + std::strerror(e));
  }
}

namespace {

// Whether a file can be created in dir: "" or the reason it cannot.
std::string probe_writable(const fs::path& dir) {
  std::string tmpl = (dir / ".skateproof-probe.XXXXXX").string();
  const int fd = ::mkstemp(tmpl.data());
  if (fd < 0) return std::strerror(errno);
  ::close(fd);
  std::remove(tmpl.c_str());
  return "";
}

}  // namespace

void prepare_output_dir(const std::string& dir, const std::string& option) {
  if (dir.empty()) throw InputError("(empty): " + option + ": an empty directory name");
  std::error_code ec;
  const auto st = fs::status(dir, ec);
  if (fs::exists(st) && !fs::is_directory(st))
    throw InputError(dir + ": " + option + ": exists and is not a directory");
  if (!fs::exists(st)) {
    fs::create_directories(dir, ec);
    if (ec)
      throw InputError(dir + ": " + option + ": cannot create the directory (" + ec.message() +
                       ")");
  }
  if (const std::string why = probe_writable(dir); !why.empty())
    throw InputError(dir + ": " + option + ": cannot write in this directory (" + why + ")");
}

void prepare_output_prefix(const std::string& prefix, const std::string& option) {
  if (prefix.empty()) throw InputError("(empty): " + option + ": an empty output prefix");
  const fs::path p(prefix);
  std::error_code ec;
  if (fs::is_directory(p, ec))
    throw InputError(prefix + ": " + option + ": is a directory; give a prefix such as " +
                     (p / "map").string());
  const fs::path dir = p.has_parent_path() ? p.parent_path() : fs::path(".");
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw InputError(prefix + ": " + option + ": " + dir.string() + " is not a directory");
  if (!fs::exists(dir, ec)) {  // created, as prepare_output_dir creates its directory
    fs::create_directories(dir, ec);
    if (ec)
      throw InputError(prefix + ": " + option + ": cannot create the directory " + dir.string() +
                       " (" + ec.message() + ")");
  }
  if (const std::string why = probe_writable(dir); !why.empty())
    throw InputError(prefix + ": " + option + ": cannot write in " + dir.string() + " (" + why +
                     ")");
}

}  // namespace skateproof::io
