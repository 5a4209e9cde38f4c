#include "skateproof/cli/command.hpp"

#include <iostream>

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

}  // namespace skateproof::cli
