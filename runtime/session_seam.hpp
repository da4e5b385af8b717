#pragma once
// A test's way into an insertion session's computation (ARCHITECTURE.md section 5c): the tests
// show what the fault boundaries make of a control step that throws, is slow or turns non-finite,
// and of a compliance worker that throws or is slow, by handing the session a seam of their own
// (tests/fault_injection.hpp). A production session has none: its control step and its worker
// read no test setting and take no test branch beyond one null pointer check.
#include "fem/inverse/inverse_step.hpp"

namespace needlesteer::runtime {

class SessionSeam {
 public:
  SessionSeam() = default;
  SessionSeam(const SessionSeam&) = delete;
  SessionSeam& operator=(const SessionSeam&) = delete;
  SessionSeam(SessionSeam&&) = delete;
  SessionSeam& operator=(SessionSeam&&) = delete;
  virtual ~SessionSeam() = default;

  /// In the control thread, before each step's computation; steps: the steps committed so far.
  /// May throw (a failing step), sleep (a slow one) or change the inverse step's options.
  virtual void before_step(int steps, fem::InverseOptions& options) = 0;
  /// In the compliance worker thread, before each refresh it computes. May throw or sleep.
  virtual void before_refresh() = 0;
};

}  // namespace needlesteer::runtime
