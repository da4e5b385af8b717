#pragma once
// Insertion sessions between the loader thread, which builds and frees them (each new trajectory
// is a new session: its model, start pose and path), and the control thread, which runs one and
// swaps in the newest offered while it is not inserting. The control thread's side takes no lock
// and allocates or frees nothing: the session it lets go is handed back for the loader to free.
#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <string_view>
#include <vector>

#include "fem/sim/fault_text.hpp"
#include "runtime/insertion_session.hpp"
#include "runtime/latest_value.hpp"
#include "runtime/spsc_queue.hpp"

namespace needlesteer::daemon {

using runtime::CycleResult;
using runtime::InsertionSession;

/// A trajectory the loader refused, and why.
struct TrajectoryRejection {
  std::uint32_t sequence_number = 0;
  std::array<char, 256> reason{};
};

class SessionExchange {
 public:
  /// Owns `first`, the session the control thread starts with.
  explicit SessionExchange(std::unique_ptr<InsertionSession> first);
  ~SessionExchange();
  SessionExchange(const SessionExchange&) = delete;
  SessionExchange& operator=(const SessionExchange&) = delete;

  [[nodiscard]] InsertionSession& first() { return *first_; }

  // The loader thread.
  /// Offers a session; one offered before and not taken yet is freed (the newest trajectory wins).
  void offer(std::unique_ptr<InsertionSession> session);
  void reject(std::uint32_t sequence_number, std::string_view reason);
  /// The fresh session a reset asked for could not be built: the reason, for the status.
  void fail_fresh_session(std::string_view reason) {
    fresh_failure_.write_slot().set(reason);
    fresh_failure_.publish_written();
  }
  /// Frees the sessions the control thread has let go.
  void free_retired();
  /// Whether the control thread asked for a fresh session (a reset) since the last call.
  bool take_fresh_session_request() { return fresh_requested_.exchange(false); }
  /// Whether a session is offered and not taken yet.
  [[nodiscard]] bool has_offer() const { return offered_.load() != nullptr; }

  // The control thread (real-time safe).
  /// The session offered, now the caller's to run in place of `running` (which is handed back);
  /// null when none is offered.
  InsertionSession* swap(InsertionSession* running);
  /// The newest rejection, when there is a new one.
  bool take_rejection(TrajectoryRejection& rejection);
  /// Why the fresh session could not be built, when a reset's build failed since the last call.
  bool take_fresh_session_failure(fem::FaultText& reason) {
    return fresh_failure_.read_new(reason);
  }
  /// Asks the loader for a fresh session of the newest trajectory (a reset): offered, then
  /// taken by swap like a new trajectory's.
  void request_fresh_session() { fresh_requested_.store(true); }
  /// The reset took a session offered (a new trajectory's, or the fresh one): no other needed.
  void cancel_fresh_session_request() { fresh_requested_.store(false); }

 private:
  void free(InsertionSession* session);

  static constexpr std::size_t kRetiredCapacity = 8;
  runtime::SpscQueue<InsertionSession*, kRetiredCapacity> retired_;  // first: cache-line aligned
  InsertionSession* first_;
  std::atomic<InsertionSession*> offered_{nullptr};
  // Ordered by alignment, so the class is not padded.
  std::vector<std::unique_ptr<InsertionSession>> owned_;  ///< the loader's (and construction's)
  runtime::LatestValue<TrajectoryRejection> rejection_;
  std::atomic<bool> fresh_requested_{false};
  runtime::LatestValue<fem::FaultText> fresh_failure_;
};

}  // namespace needlesteer::daemon
