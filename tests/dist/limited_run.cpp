// Test helper: `limited_run [--fsize BYTES] [--status FILE] PROGRAM ARGS...` runs PROGRAM with
// its argument vector (no shell).
//   --fsize BYTES  RLIMIT_FSIZE = BYTES and SIGXFSZ ignored, so that a write past the limit fails
//                  with EFBIG, as a full disk fails one with ENOSPC, instead of killing the
//                  process.
//   --status FILE  PROGRAM runs as a child and its exit status is written to FILE ("exit N" or
//                  "signal N"); this process ignores SIGINT and SIGTERM meanwhile, so that under
//                  mpirun (which signals the whole process group of a rank) it outlives PROGRAM
//                  and reports what PROGRAM returned, whatever mpirun itself then exits with.
// Exits with PROGRAM's code (128 + N for a signal), or 127 when PROGRAM cannot be started.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

int main(int argc, char** argv) {
  int at = 1;
  const char* status_file = nullptr;
  while (at + 1 < argc && argv[at][0] == '-') {
    const std::string flag = argv[at];
    if (flag == "--fsize") {
      const rlim_t bytes = std::strtoull(argv[at + 1], nullptr, 10);
      const rlimit lim{bytes, bytes};
      if (::setrlimit(RLIMIT_FSIZE, &lim) != 0) {
        std::perror("limited_run: setrlimit");
        return 127;
      }
      std::signal(SIGXFSZ, SIG_IGN);  // inherited across exec: writes fail with EFBIG instead
    } else if (flag == "--status") {
      status_file = argv[at + 1];
    } else {
      break;
    }
    at += 2;
  }
  if (at >= argc) {
    std::fprintf(stderr, "usage: limited_run [--fsize BYTES] [--status FILE] PROGRAM ARGS...\n");
    return 127;
  }
  if (!status_file) {
    ::execvp(argv[at], argv + at);
    std::perror("limited_run: exec");
    return 127;
  }
  std::signal(SIGINT, SIG_IGN);
  std::signal(SIGTERM, SIG_IGN);
  const pid_t child = ::fork();
  if (child < 0) {
    std::perror("limited_run: fork");
    return 127;
  }
  if (child == 0) {
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
    ::execvp(argv[at], argv + at);
    std::perror("limited_run: exec");
    std::_Exit(127);
  }
  int st = 0;
  while (::waitpid(child, &st, 0) < 0) {
  }
  const bool exited = WIFEXITED(st);
  const int code = exited ? WEXITSTATUS(st) : WTERMSIG(st);
  if (FILE* f = std::fopen(status_file, "w")) {
    std::fprintf(f, "%s %d\n", exited ? "exit" : "signal", code);
    std::fclose(f);
  }
  return exited ? code : 128 + code;
}
