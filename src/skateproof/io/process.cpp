#include "skateproof/io/process.hpp"

#include <cerrno>
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

namespace skateproof::io {

int run_program(const std::vector<std::string>& argv, const std::string& cwd) {
  if (argv.empty()) return -1;
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    const int null = ::open("/dev/null", O_RDWR);
    if (null >= 0) {
      ::dup2(null, 0);
      ::dup2(null, 1);
      ::dup2(null, 2);
    }
    if (!cwd.empty() && ::chdir(cwd.c_str()) != 0) ::_exit(127);
    ::execvp(args[0], args.data());
    ::_exit(127);
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  if (!WIFEXITED(status)) return -1;
  const int code = WEXITSTATUS(status);
  return code == 127 ? -1 : code;
}

bool gnuplot_available() { return run_program({"gnuplot", "--version"}) == 0; }

std::string gnuplot_png_terminal() {
  return run_program({"gnuplot", "-e", "set terminal pngcairo"}) == 0 ? "pngcairo" : "png";
}

bool run_gnuplot(const std::string& dir, const std::string& script) {
  return run_program({"gnuplot", script}, dir) == 0;
}

}  // namespace skateproof::io
