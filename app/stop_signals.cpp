#include "app/stop_signals.hpp"

namespace needlesteer::app {

namespace {

volatile std::sig_atomic_t g_stop_signalled = 0;

extern "C" void on_stop_signal(int /*signal*/) { g_stop_signalled = 1; }

}  // namespace

void flag_stop_signals() {
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGTERM, &action, nullptr);
  sigaction(SIGINT, &action, nullptr);
}

const volatile std::sig_atomic_t& stop_flag() { return g_stop_signalled; }

bool stop_signalled() { return g_stop_signalled != 0; }

}  // namespace needlesteer::app
