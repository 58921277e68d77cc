// The REM engine's thread governor (lib/rem/thread_governor.h): it must keep the full count on a
// quiet machine, move to fewer threads when they are measurably faster (a busy core), move back
// when the load is gone, and never move a count the caller fixed.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "rem/thread_governor.h"

namespace {

using pb::rem::ThreadGovernor;

// Runs `windows` windows with `seconds_per_step(threads)` as the machine's answer; returns the
// number of windows run on each count (index = threads).
std::vector<int> run(ThreadGovernor& g, int windows, const std::function<double(int)>& seconds_per_step) {
  std::vector<int> used(5, 0);
  for (int w = 0; w < windows; ++w) {
    const int t = g.threads();
    ++used[static_cast<std::size_t>(t)];
    g.record(seconds_per_step(t));
  }
  return used;
}

TEST(ThreadGovernor, QuietMachineKeepsAllThreadsAndProbesRarely) {
  ThreadGovernor g(2, true);
  const auto used = run(g, 1000, [](int t) { return t == 2 ? 1.0 : 1.8; });
  EXPECT_EQ(g.threads(), 2);
  EXPECT_LT(used[1], 1000 / 40);  // probes back off to one window in 64
}

TEST(ThreadGovernor, BusyCoreMovesToFewerThreadsAndBackWhenItIsFree) {
  ThreadGovernor g(2, true);
  run(g, 50, [](int t) { return t == 2 ? 4.0 : 1.8; });  // a barrier waits on a shared core
  EXPECT_EQ(g.threads(), 1);
  const auto used = run(g, 200, [](int t) { return t == 2 ? 4.0 : 1.8; });
  EXPECT_GT(used[1], 180);
  run(g, 200, [](int t) { return t == 2 ? 1.0 : 1.8; });  // the other work ended
  EXPECT_EQ(g.threads(), 2);
}

TEST(ThreadGovernor, SmallDifferencesDoNotMakeItSwitch) {
  ThreadGovernor g(2, true);
  run(g, 500, [](int t) { return t == 2 ? 1.0 : 0.95; });  // within the 10 % margin
  EXPECT_EQ(g.threads(), 2);
}

TEST(ThreadGovernor, ClimbsAndDescendsALadderOfCounts) {
  ThreadGovernor g(4, true);
  run(g, 100, [](int t) { return t == 1 ? 1.0 : (t == 2 ? 2.0 : 3.0); });  // each halving helps
  EXPECT_EQ(g.threads(), 1);
  run(g, 400, [](int t) { return 4.0 / t; });
  EXPECT_EQ(g.threads(), 4);
}

TEST(ThreadGovernor, OnlyAProbeHasATimeBudget) {
  ThreadGovernor g(2, true);
  EXPECT_TRUE(std::isinf(g.window_budget()));
  while (g.threads() == 2) g.record(1e-3);  // the first probe comes after a few windows
  EXPECT_DOUBLE_EQ(g.window_budget(), 1e-3 * ThreadGovernor::kWindowSteps);  // one window at 2
  g.record(5e-3);  // lost
  EXPECT_EQ(g.threads(), 2);
  EXPECT_TRUE(std::isinf(g.window_budget()));
}

TEST(ThreadGovernor, AFixedCountIsNeverChanged) {
  ThreadGovernor g(2, false);
  const auto used = run(g, 300, [](int t) { return t == 2 ? 9.0 : 1.0; });
  EXPECT_EQ(used[2], 300);
  ThreadGovernor one(1, true);
  EXPECT_EQ(run(one, 50, [](int) { return 1.0; })[1], 50);
}

}  // namespace
