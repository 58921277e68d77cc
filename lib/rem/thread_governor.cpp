#include "rem/thread_governor.h"

#include <algorithm>

namespace pb::rem {

ThreadGovernor::ThreadGovernor(int max_threads, bool adaptive)
    : max_threads_(std::max(1, max_threads)), current_(max_threads_), adaptive_(adaptive && max_threads_ > 1) {}

double ThreadGovernor::window_budget() const {
  return probing_ ? current_time_ * static_cast<double>(kWindowSteps) : std::numeric_limits<double>::infinity();
}

void ThreadGovernor::record(double seconds_per_step) {
  if (!adaptive_) return;
  if (probing_) {
    probing_ = false;
    if (seconds_per_step < kSwitchGain * current_time_) {
      current_ = probe_;
      current_time_ = seconds_per_step;
      interval_ = kMinInterval;  // the load changed: look again soon
    } else {
      interval_ = std::min(kMaxInterval, 2 * interval_);
    }
    countdown_ = interval_;
    return;
  }
  current_time_ = seconds_per_step;
  if (--countdown_ > 0) return;
  // Probe a neighbouring count: half and double in turn, where they exist.
  const int down = std::max(1, current_ / 2), up = std::min(max_threads_, 2 * current_);
  const bool can_down = down < current_, can_up = up > current_;
  const bool go_down = can_down && (probe_down_next_ || !can_up);
  probe_ = go_down ? down : (can_up ? up : current_);
  probe_down_next_ = !go_down;
  if (probe_ == current_) {
    countdown_ = interval_;
    return;
  }
  probing_ = true;
}

}  // namespace pb::rem
