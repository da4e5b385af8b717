// The lock-free hand-overs between threads (runtime/): the queue of the publication path and the
// newest-value mailbox of the inputs.
#include <catch2/catch.hpp>

#include <thread>

#include "runtime/latest_value.hpp"
#include "runtime/spsc_queue.hpp"

using namespace needlesteer;

TEST_CASE("SpscQueue: first in, first out, and full and empty refuse", "[runtime]") {
  runtime::SpscQueue<int, 4> queue;
  int value = 0;
  CHECK_FALSE(queue.pop(value));
  for (int i = 0; i < 4; ++i) {
    CHECK(queue.push(i));
  }
  CHECK_FALSE(queue.push(4));
  CHECK(queue.size() == 4);
  for (int i = 0; i < 4; ++i) {
    REQUIRE(queue.pop(value));
    CHECK(value == i);
  }
  CHECK_FALSE(queue.pop(value));
}

TEST_CASE("SpscQueue: two threads, every value once and in order", "[runtime]") {
  runtime::SpscQueue<long, 64> queue;
  constexpr long kCount = 200000;
  std::thread producer([&] {
    for (long i = 0; i < kCount;) {
      i += queue.push(i) ? 1 : 0;
    }
  });
  long expected = 0;
  long value = 0;
  bool in_order = true;
  while (expected < kCount) {
    if (queue.pop(value)) {
      in_order = in_order && value == expected;
      ++expected;
    }
  }
  producer.join();
  CHECK(in_order);
  CHECK(queue.size() == 0);
}

TEST_CASE("LatestValue: the consumer reads the newest value, once", "[runtime]") {
  runtime::LatestValue<int> latest;
  int value = -1;
  CHECK_FALSE(latest.read_new(value));
  CHECK(value == -1);
  latest.publish(1);
  latest.publish(2);
  CHECK(latest.read_new(value));
  CHECK(value == 2);
  CHECK_FALSE(latest.read_new(value));
  latest.publish(3);
  CHECK(latest.read_new(value));
  CHECK(value == 3);
}

TEST_CASE("LatestValue: two threads, whole values only and never older ones", "[runtime]") {
  struct Pair {
    long a = 0;
    long b = 0;  // always -a when whole
  };
  runtime::LatestValue<Pair> latest;
  constexpr long kCount = 200000;
  std::thread producer([&] {
    for (long i = 1; i <= kCount; ++i) {
      latest.publish({i, -i});
    }
  });
  Pair value;
  long last = 0;
  bool whole = true;
  bool increasing = true;
  while (last < kCount) {
    if (latest.read_new(value)) {
      whole = whole && value.b == -value.a;
      increasing = increasing && value.a > last;
      last = value.a;
    }
  }
  producer.join();
  CHECK(whole);
  CHECK(increasing);
}
