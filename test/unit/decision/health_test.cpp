#include "nmr_deliberation/decision/health.h"

#include <gtest/gtest.h>

namespace nmr_deliberation::decision {
namespace {

Decision Cycle(std::uint64_t n, Outcome outcome, const std::string& cause = "",
               double total_ms = 10.0) {
  Decision d;
  d.cycle = n;
  d.outcome = outcome;
  d.fallback_cause = cause;
  d.reason = cause.empty() ? "verified step 0 of 3"
                           : cause + ": planner: the planner crashed";
  d.total_ms = total_ms;
  return d;
}

bool Has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// A planner that fails every cycle was reported OK with "cycle 250:
// continue": a fallback is WARN with its cause, ERROR when it persists.
TEST(HealthMonitorTest, FallbacksWarnThenErrorWhenTheyPersist) {
  HealthMonitor monitor(1.0, 3);
  Health h = monitor.Judge(Cycle(1, Outcome::kPlan), 0);
  EXPECT_EQ(h.level, HealthLevel::kOk);
  EXPECT_EQ(h.message, "cycle 1: plan");

  h = monitor.Judge(Cycle(2, Outcome::kFallback, "planner_failed"), 0);
  EXPECT_EQ(h.level, HealthLevel::kWarn);
  EXPECT_TRUE(Has(h.message,
                  "cycle 2: fallback planner_failed: "
                  "planner_failed: planner: the planner crashed"))
      << h.message;
  // The fallback action running on is still a cycle that did not decide.
  h = monitor.Judge(Cycle(3, Outcome::kContinue, "planner_failed"), 0);
  EXPECT_EQ(h.level, HealthLevel::kWarn);
  EXPECT_TRUE(Has(h.message, "(2 cycles in a row)")) << h.message;
  h = monitor.Judge(Cycle(4, Outcome::kContinue, "planner_timeout"), 0);
  EXPECT_EQ(h.level, HealthLevel::kError);
  EXPECT_TRUE(Has(h.message, "fallback planner_timeout (3 cycles in a row)"))
      << h.message;
  EXPECT_EQ(monitor.fallback_streak(), 3);

  h = monitor.Judge(Cycle(5, Outcome::kContinue), 0);
  EXPECT_EQ(h.level, HealthLevel::kOk);
  EXPECT_EQ(monitor.fallback_streak(), 0);
  h = monitor.Judge(Cycle(6, Outcome::kFallback, "unsolvable"), 0);
  EXPECT_EQ(h.level, HealthLevel::kWarn);
}

TEST(HealthMonitorTest, OverlongCyclesAndMissedPeriodsWarn) {
  HealthMonitor monitor(0.5, 5);
  Health h = monitor.Judge(Cycle(1, Outcome::kPlan, "", 700.0), 0);
  EXPECT_EQ(h.level, HealthLevel::kWarn);
  EXPECT_EQ(h.message, "cycle 1: took 700.0 ms, over its period of 500.0 ms");
  h = monitor.Judge(Cycle(2, Outcome::kPlan), 3);
  EXPECT_EQ(h.level, HealthLevel::kWarn);
  EXPECT_EQ(h.message,
            "cycle 2: 3 period(s) missed before it (skipped, not queued)");
  monitor.Judge(Cycle(3, Outcome::kPlan), 2);
  EXPECT_EQ(monitor.missed_periods(), 5u);
  // A fallback that persists and is late: ERROR, both said.
  HealthMonitor strict(1.0, 1);
  h = strict.Judge(Cycle(1, Outcome::kFallback, "planner_timeout", 1500.0), 1);
  EXPECT_EQ(h.level, HealthLevel::kError);
  EXPECT_TRUE(Has(h.message, "fallback planner_timeout: ")) << h.message;
  EXPECT_TRUE(Has(h.message, "; took 1500.0 ms")) << h.message;
  EXPECT_TRUE(Has(h.message, "; 1 period(s) missed")) << h.message;
}

TEST(HealthMonitorTest, MissedPeriodsBetweenTwoCycles) {
  const HealthMonitor monitor(1.0, 5);
  EXPECT_EQ(monitor.MissedBetween(10.0, 11.0), 0u);
  EXPECT_EQ(monitor.MissedBetween(10.0, 11.4), 0u);  // a late timer
  EXPECT_EQ(monitor.MissedBetween(10.0, 12.0), 1u);
  EXPECT_EQ(monitor.MissedBetween(10.0, 30.0), 19u);
  EXPECT_EQ(monitor.MissedBetween(10.0, 5.0), 0u);  // time went back
}

TEST(ClockWatchTest, StallResumeAndJumpBack) {
  ClockWatch watch(3.0);
  using Event = ClockWatch::Event;
  EXPECT_EQ(watch.Check(100.0, 0.0).event, Event::kNone);
  EXPECT_EQ(watch.Check(101.0, 1.0).event, Event::kNone);
  // /clock stops: nothing until the timeout, then a stall at every check.
  EXPECT_EQ(watch.Check(101.0, 3.9).event, Event::kNone);
  ClockWatch::Reading r = watch.Check(101.0, 4.0);
  EXPECT_EQ(r.event, Event::kStalled);
  EXPECT_DOUBLE_EQ(r.stalled_for_s, 3.0);
  EXPECT_TRUE(watch.stalled());
  EXPECT_EQ(watch.Check(101.0, 9.0).event, Event::kStalled);
  r = watch.Check(101.5, 10.0);
  EXPECT_EQ(r.event, Event::kResumed);
  EXPECT_DOUBLE_EQ(r.stalled_for_s, 9.0);
  EXPECT_FALSE(watch.stalled());
  // The simulator restarts: time goes back.
  r = watch.Check(2.0, 11.0);
  EXPECT_EQ(r.event, Event::kJumpedBack);
  EXPECT_DOUBLE_EQ(r.jumped_by_s, 99.5);
  EXPECT_EQ(watch.Check(3.0, 12.0).event, Event::kNone);
  // A stall right after the jump is measured from the jump.
  EXPECT_EQ(watch.Check(3.0, 14.9).event, Event::kNone);
  EXPECT_EQ(watch.Check(3.0, 15.0).event, Event::kStalled);
}

}  // namespace
}  // namespace nmr_deliberation::decision
