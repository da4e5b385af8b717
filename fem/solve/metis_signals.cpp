#include "fem/solve/metis_signals.hpp"

namespace needlesteer::fem {

namespace {

std::mutex& metis_calls() {
  static std::mutex calls;
  return calls;
}

}  // namespace

MetisSignalGuard::MetisSignalGuard() : one_at_a_time_(metis_calls()) {
  sigaction(SIGABRT, nullptr, &abort_);
  sigaction(SIGTERM, nullptr, &terminate_);
}

MetisSignalGuard::~MetisSignalGuard() {
  sigaction(SIGABRT, &abort_, nullptr);
  sigaction(SIGTERM, &terminate_, nullptr);
}

}  // namespace needlesteer::fem
