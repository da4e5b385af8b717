// needlesteerd: the real-time daemon (ARCHITECTURE.md sections 3 to 5, docs/DAEMON.md). With no
// arguments it runs on the built-in default scenario and the loopback DDS configuration.
#include "daemon/needlesteerd_main.hpp"

int main(int argc, char** argv) { return needlesteer::daemon::needlesteerd_main(argc, argv); }
