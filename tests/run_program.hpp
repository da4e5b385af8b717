#pragma once
// Runs a program of this project through the shell and captures its exit status and output.
#include <sys/wait.h>

#include <array>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace needlesteer::testing {

#ifdef NEEDLESTEER_TOOL
// The needlesteer command-line tool built with the tests (its path is set by tests/CMakeLists.txt).
inline const std::string kTool = NEEDLESTEER_TOOL;
// A short `needlesteer run` on a 600-node gel: c to 0.3 in 6 s (23 mm of the default path), then
// 0.5 s more (260 steps).
inline const std::string kShortRun =
    " --set gel.target_nodes=600 --set 'run.setpoint_schedule=[[0.0, 0.0], [6.0, 0.3]]'";
#endif

struct ProgramResult {
  int status = -1;
  std::string out;
  std::string err;
};

inline ProgramResult run_program(const std::string& command_line) {
  // A file of each call's own: a test may run two programs at once (an insertion and a status).
  static std::atomic<int> calls{0};
  const std::filesystem::path err_file =
      std::filesystem::temp_directory_path() /
      ("needlesteer-stderr-" + std::to_string(::getpid()) + "-" + std::to_string(++calls) + ".txt");
  const std::string shell = command_line + " 2>" + err_file.string();
  ProgramResult result;
  FILE* pipe = ::popen(shell.c_str(), "r");
  if (pipe == nullptr) {
    return result;
  }
  std::array<char, 4096> buffer{};
  std::size_t read = 0;
  while ((read = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) {
    result.out.append(buffer.data(), read);
  }
  const int wait_status = ::pclose(pipe);
  result.status = WIFEXITED(wait_status) ? WEXITSTATUS(wait_status) : -1;
  std::ifstream err(err_file);
  std::stringstream text;
  text << err.rdbuf();
  result.err = text.str();
  std::filesystem::remove(err_file);
  return result;
}

}  // namespace needlesteer::testing
