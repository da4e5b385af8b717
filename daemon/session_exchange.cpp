#include "daemon/session_exchange.hpp"

#include <algorithm>

namespace needlesteer::daemon {

SessionExchange::SessionExchange(std::unique_ptr<InsertionSession> first) : first_(first.get()) {
  owned_.push_back(std::move(first));
}

SessionExchange::~SessionExchange() = default;  // every session, wherever it was, is in owned_

void SessionExchange::offer(std::unique_ptr<InsertionSession> session) {
  owned_.push_back(std::move(session));
  if (InsertionSession* const untaken = offered_.exchange(owned_.back().get())) {
    free(untaken);
  }
}

void SessionExchange::reject(std::uint32_t sequence_number, std::string_view reason) {
  TrajectoryRejection& rejection = rejection_.write_slot();
  rejection.sequence_number = sequence_number;
  const std::size_t n = std::min(reason.size(), rejection.reason.size() - 1);
  std::copy_n(reason.begin(), n, rejection.reason.begin());
  rejection.reason[n] = '\0';
  rejection_.publish_written();
}

void SessionExchange::free_retired() {
  InsertionSession* session = nullptr;
  while (retired_.pop(session)) {
    free(session);
  }
}

void SessionExchange::free(InsertionSession* session) {
  std::erase_if(owned_, [session](const auto& owned) { return owned.get() == session; });
}

InsertionSession* SessionExchange::swap(InsertionSession* running) {
  // Only the loader empties the queue: room seen now is room at the push.
  if (retired_.size() >= kRetiredCapacity || offered_.load(std::memory_order_relaxed) == nullptr) {
    return nullptr;
  }
  InsertionSession* const next = offered_.exchange(nullptr, std::memory_order_acq_rel);
  if (next != nullptr) {
    retired_.push(running);
  }
  return next;
}

bool SessionExchange::take_rejection(TrajectoryRejection& rejection) {
  return rejection_.read_new(rejection);
}

}  // namespace needlesteer::daemon
