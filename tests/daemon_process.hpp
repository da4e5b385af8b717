#pragma once
// A needlesteerd (or any program) run as a child process by a test, with extra environment
// variables, stopped with SIGTERM; and a notification socket the test owns (sd_notify's
// NOTIFY_SOCKET), to read what the daemon tells systemd.
#include <fcntl.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace needlesteer::testing {

class ChildProcess {
 public:
  /// Starts argv[0] with argv; env: variables set in the child (WATCHDOG_PID=self is replaced by
  /// the child's pid, as systemd sets it). stdout and stderr go to `log`.
  ChildProcess(const std::vector<std::string>& argv, const std::map<std::string, std::string>& env,
               const std::filesystem::path& log) {
    pid_ = ::fork();
    if (pid_ == 0) {
      for (const auto& [name, value] : env) {
        const std::string v = value == "self" ? std::to_string(::getpid()) : value;
        ::setenv(name.c_str(), v.c_str(), 1);
      }
      const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      ::dup2(fd, 1);
      ::dup2(fd, 2);
      std::vector<char*> args;
      args.reserve(argv.size() + 1);
      for (const std::string& a : argv) {
        args.push_back(
            const_cast<char*>(a.c_str()));  // NOLINT(cppcoreguidelines-pro-type-const-cast)
      }
      args.push_back(nullptr);
      ::execv(args[0], args.data());
      ::_exit(127);
    }
  }
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;
  ~ChildProcess() {
    if (pid_ > 0 && !exited_) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
  }
  [[nodiscard]] pid_t pid() const { return pid_; }

  /// SIGTERM, then the exit status: -1 when it had to be killed after `patience`, 128 + the
  /// signal's number when a signal ended it (as a shell says), so that a failed check tells which.
  int terminate(std::chrono::milliseconds patience = std::chrono::seconds(10)) {
    ::kill(pid_, SIGTERM);
    const auto until = std::chrono::steady_clock::now() + patience;
    int status = 0;
    while (::waitpid(pid_, &status, WNOHANG) == 0) {
      if (std::chrono::steady_clock::now() > until) {
        ::kill(pid_, SIGKILL);
        ::waitpid(pid_, &status, 0);
        exited_ = true;
        return -1;
      }
      ::usleep(10000);
    }
    exited_ = true;
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }

 private:
  pid_t pid_ = -1;
  bool exited_ = false;
};

/// Waits up to `timeout` until the file contains `text` (a child's log saying it is ready).
inline bool wait_for_text(const std::filesystem::path& file, const std::string& text,
                          std::chrono::milliseconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < until) {
    std::ifstream in(file);
    const std::string content((std::istreambuf_iterator<char>(in)),
                              std::istreambuf_iterator<char>());
    if (content.find(text) != std::string::npos) {
      return true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

/// A datagram socket at a fresh path, for NOTIFY_SOCKET, read continuously by a thread of its own
/// (as systemd does: a full socket queue would block the daemon's sd_notify).
class NotifySocket {
 public:
  using Clock = std::chrono::steady_clock;
  struct Message {
    Clock::time_point at;
    std::string text;
  };

  explicit NotifySocket(std::filesystem::path path) : path_(std::move(path)) {
    std::filesystem::remove(path_);
    fd_ = ::socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    sockaddr_un address{};
    address.sun_family = AF_UNIX;
    std::strncpy(address.sun_path, path_.c_str(), sizeof address.sun_path - 1);
    ::bind(fd_, reinterpret_cast<const sockaddr*>(&address),  // NOLINT
           sizeof address);
    reader_ = std::thread([this] { read(); });
  }
  NotifySocket(const NotifySocket&) = delete;
  NotifySocket& operator=(const NotifySocket&) = delete;
  ~NotifySocket() {
    stop_ = true;
    reader_.join();
    ::close(fd_);
    std::filesystem::remove(path_);
  }
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

  /// Waits up to `timeout` for a message starting with `prefix` received after `since`.
  bool wait_for(const std::string& prefix, Clock::time_point since,
                std::chrono::milliseconds timeout) {
    const auto until = Clock::now() + timeout;
    while (Clock::now() < until) {
      if (count(prefix, since, Clock::time_point::max()) > 0) {
        return true;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return false;
  }

  /// The messages containing `text` received in [from, to).
  int count(const std::string& text, Clock::time_point from, Clock::time_point to) {
    const std::lock_guard<std::mutex> lock(mutex_);
    int n = 0;
    for (const Message& m : messages_) {
      n += m.at >= from && m.at < to && m.text.find(text) != std::string::npos ? 1 : 0;
    }
    return n;
  }

 private:
  void read() {
    std::string buffer(4096, '\0');
    while (!stop_) {
      pollfd p{fd_, POLLIN, 0};
      if (::poll(&p, 1, 20) <= 0) {
        continue;
      }
      const ssize_t n = ::recv(fd_, buffer.data(), buffer.size(), 0);
      if (n > 0) {
        const std::lock_guard<std::mutex> lock(mutex_);
        messages_.push_back({Clock::now(), buffer.substr(0, static_cast<std::size_t>(n))});
      }
    }
  }

  std::filesystem::path path_;
  int fd_ = -1;
  std::atomic<bool> stop_{false};
  std::mutex mutex_;
  std::vector<Message> messages_;
  std::thread reader_;
};

}  // namespace needlesteer::testing
