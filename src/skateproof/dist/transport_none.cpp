// transport.hpp without MPI (SKATEPROOF_MPI=OFF): always one process, so the commands take
// their one-process path and neither the dispatcher, the start gate nor a worker is ever made.
#include <stdexcept>

#include "skateproof/dist/transport.hpp"

namespace skateproof::dist {

Session::Session() = default;
Session::~Session() { (void)initialised_; }  // never set without MPI
int Session::leave(int code) const { return code; }

StartGate::StartGate(const Session& s) : s_(s) {
  throw std::logic_error("distribute: built without MPI");
}
StartGate::~StartGate() = default;
void StartGate::open(const std::string&) {}

std::optional<std::string> await_start(const Session&) {
  throw std::logic_error("distribute: built without MPI");
}

Dispatcher::Dispatcher(const Session& s, Timing t) : size_(s.size()), timing_(t) {
  throw std::logic_error("distribute: built without MPI");
}
Dispatcher::~Dispatcher() = default;

double Dispatcher::stall_timeout() const { return 0; }

bool Dispatcher::round(const std::vector<std::string>&,
                       const std::function<void(std::size_t, std::string&&)>&,
                       const std::atomic<bool>*) {
  throw std::logic_error("distribute: built without MPI");
}

void serve(const Session&, long, const Compute&, const std::atomic<bool>*) {
  throw std::logic_error("distribute: built without MPI");
}

}  // namespace skateproof::dist
