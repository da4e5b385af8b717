#pragma once
// How an insertion's tracking is scored, the one rule every program uses (needlesteer run's
// summary, needlesteerd's status, hence needlectl insert's figures): the target error |t(c) - tip|
// counts from the first step solved with the tip in the gel. The step that punctures was solved
// with the tip pressed on the surface (the switch comes at its end), and the gel it leaves is
// still the indented one: the target beneath the tip is carried millimetres deep until the next
// solve lets the surface relax (docs/controller.md).
#include <algorithm>

#include "fem/sim/insertion_step.hpp"

namespace needlesteer::runtime {

/// Whether a committed step's errors count. Real-time safe.
inline bool counts_toward_errors(const fem::StepReport& step) {
  return step.phase == fem::ContactPhase::punctured && !step.punctured_now;
}

/// Mean and largest target error over the counted steps, and the last step's. Real-time safe.
class ErrorStatistics {
 public:
  void add(bool counted, double error_m) {
    final_m_ = error_m;
    if (counted) {
      ++count_;
      sum_m_ += error_m;
      max_m_ = std::max(max_m_, error_m);
    }
  }
  [[nodiscard]] int count() const { return count_; }
  [[nodiscard]] double mean_m() const { return count_ > 0 ? sum_m_ / count_ : 0.0; }
  [[nodiscard]] double max_m() const { return max_m_; }
  /// The last step's error, counted or not.
  [[nodiscard]] double final_m() const { return final_m_; }

 private:
  int count_ = 0;
  double sum_m_ = 0.0;
  double max_m_ = 0.0;
  double final_m_ = 0.0;
};

}  // namespace needlesteer::runtime
