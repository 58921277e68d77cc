// How many threads the REM engine's next steps run on, chosen from measured step times.
//
// A time step has two parallel loops, and each ends at a barrier: a step is as slow as its
// slowest thread. On a machine where other work holds a core (a CFD run, a second study), the
// thread that shares that core gets a fraction of it, and every barrier waits for it: the run can
// take many times longer than on fewer threads (docs/rem.md#shared-cores). Since the bed is
// the same bit for bit for any thread count (docs/rem.md#determinism), the engine may change the
// count between steps freely; this class decides, by trying: steps run in windows of
// kWindowSteps, now and then one window runs on a neighbouring count (half or double the
// current), and the engine moves to it when its time per step is clearly lower. The first probe
// follows the first window; later ones back off (8 to 64 windows apart) while the current count
// keeps winning, so on a quiet machine they cost about 1 %; and a probe that is losing ends as
// soon as it has taken longer than a whole window on the current count (window_budget).
#pragma once

#include <cstdint>
#include <limits>

namespace pb::rem {

class ThreadGovernor {
 public:
  static constexpr std::int64_t kWindowSteps = 64;

  // adaptive = false: always max_threads (the caller asked for a thread count).
  ThreadGovernor(int max_threads, bool adaptive);

  // Threads for the window being run.
  int threads() const { return probing_ ? probe_ : current_; }
  // Seconds after which the window being run may end early: a probe that has taken longer than a
  // whole window on the current count has lost already. Infinite when not probing.
  double window_budget() const;
  // The window just run on threads() took `seconds_per_step`; chooses the next window's count.
  void record(double seconds_per_step);

 private:
  int max_threads_, current_, probe_ = 0;
  bool adaptive_, probing_ = false, probe_down_next_ = true;
  double current_time_ = 0;     // seconds per step of the last window at current_
  int interval_ = kMinInterval;  // windows between probes
  int countdown_ = 1;  // the first probe right after the first window
  static constexpr int kMinInterval = 8, kMaxInterval = 64;
  static constexpr double kSwitchGain = 0.9;  // move when the probe takes < 90 % of the time
};

}  // namespace pb::rem
