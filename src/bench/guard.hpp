#pragma once
/// main() of a benchmark program: bad input (a file, a key, a number argument) gives one line
/// on stderr and exit 2, as the CLI does, never an uncaught exception and SIGABRT.
#include <cstdio>
#include <stdexcept>

#include "skateproof/io/error.hpp"

namespace skateproof::bench {

template <class F>
int guarded(const char* prog, F&& body) {
  try {
    return body();
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s: %s\n", prog, e.what());
  } catch (const std::invalid_argument& e) {  // std::stoull and the like
    std::fprintf(stderr, "%s: bad argument (%s)\n", prog, e.what());
  } catch (const std::out_of_range& e) {
    std::fprintf(stderr, "%s: argument out of range (%s)\n", prog, e.what());
  }
  return 2;
}

}  // namespace skateproof::bench
