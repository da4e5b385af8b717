#pragma once
// needlesteerd's command line and life (docs/DAEMON.md): the scenario options, the log level,
// the daemon built and run until SIGTERM. The program is this function; a test program adds
// options of its own and a session seam (tests/fault_injecting_daemon.cpp), so that it is the
// same daemon in every other respect.
#include <functional>

#include <CLI/CLI.hpp>

#include "runtime/session_seam.hpp"

namespace needlesteer::daemon {

/// The exit status (app/run_cli.hpp's). add_options: more options on the same command line;
/// seam: in every session, null in production.
int needlesteerd_main(int argc, char** argv, const std::function<void(CLI::App&)>& add_options = {},
                      runtime::SessionSeam* seam = nullptr);

}  // namespace needlesteer::daemon
