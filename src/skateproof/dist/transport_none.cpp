// transport.hpp without MPI (SKATEPROOF_MPI=OFF): always one process, so the commands take
// their one-process path and neither the dispatcher nor a worker is ever made.
#include <stdexcept>

#include "skateproof/dist/transport.hpp"

namespace skateproof::dist {

Session::Session() = default;
Session::~Session() { (void)initialised_; }  // never set without MPI

Dispatcher::Dispatcher(const Session& s) : size_(s.size()) {
  throw std::logic_error("distribute: built without MPI");
}
Dispatcher::~Dispatcher() = default;

bool Dispatcher::round(const std::vector<std::string>&,
                       const std::function<void(std::size_t, std::string&&)>&,
                       const std::atomic<bool>*) {
  throw std::logic_error("distribute: built without MPI");
}

void serve(const Session&, long, const Compute&) {
  throw std::logic_error("distribute: built without MPI");
}

}  // namespace skateproof::dist
