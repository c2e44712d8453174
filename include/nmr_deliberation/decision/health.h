// The decision node's health as /diagnostics reports it, ROS-free: the level
// and message of each cycle (fallbacks, overlong cycles, missed periods) and
// the watch of the node's clock against the wall clock (README.md, "The
// decision node", "Health").
#ifndef NMR_DELIBERATION_DECISION_HEALTH_H_
#define NMR_DELIBERATION_DECISION_HEALTH_H_

#include <cstdint>
#include <string>

#include "nmr_deliberation/decision/decision.h"

namespace nmr_deliberation::decision {

// diagnostic_msgs/DiagnosticStatus's OK, WARN, ERROR.
enum class HealthLevel { kOk = 0, kWarn = 1, kError = 2 };

struct Health {
  HealthLevel level = HealthLevel::kOk;
  std::string message;
};

// Judges the cycles one after the other.
//  - A fallback is WARN, with its cause and reason; ERROR from the
//    `fallback_error_cycles`-th fallback in a row on (any cause: the node
//    has not decided for that many cycles).
//  - A cycle that took longer than its period, or that came after missed
//    periods, is at least WARN. Cycles are skipped, never queued: a cycle
//    that overruns delays the next one, which runs on the latest
//    observations, and the periods between are lost.
//  - Otherwise OK, "cycle N: <outcome>".
class HealthMonitor {
 public:
  HealthMonitor(double period_s, int fallback_error_cycles);

  // The health of cycle `decision`, which ran `missed_periods` periods
  // after the one expected (0 when on time).
  Health Judge(const Decision& decision, std::uint64_t missed_periods);

  // Fallback cycles in a row, the latest included.
  int fallback_streak() const { return fallback_streak_; }
  // Periods missed since the start.
  std::uint64_t missed_periods() const { return missed_total_; }
  // The number of whole periods lost between two cycles at `previous` and
  // `now` (seconds of the node's clock): 0 when they are one period apart.
  std::uint64_t MissedBetween(double previous, double now) const;

 private:
  double period_s_;
  int fallback_error_cycles_;
  int fallback_streak_ = 0;
  std::uint64_t missed_total_ = 0;
};

// Watches the node's clock (ROS time: /clock under /use_sim_time) against
// the wall clock. Check() is called with both readings, from the cycle and
// from a wall-clock timer that runs whether the node's clock moves or not.
class ClockWatch {
 public:
  enum class Event {
    kNone,        // time advances
    kStalled,     // no advance for `timeout_s` of wall time (repeated)
    kResumed,     // advances again after a stall
    kJumpedBack,  // went backwards: a restarted simulator or bag
  };
  struct Reading {
    Event event = Event::kNone;
    double stalled_for_s = 0.0;  // wall seconds without an advance
    double jumped_by_s = 0.0;    // how far back (kJumpedBack)
  };

  explicit ClockWatch(double timeout_s) : timeout_s_(timeout_s) {}

  // `now`: the node's clock; `wall`: wall seconds (any origin).
  Reading Check(double now, double wall);
  bool stalled() const { return stalled_; }

 private:
  double timeout_s_;
  bool started_ = false;
  bool stalled_ = false;
  double last_now_ = 0.0;
  double last_advance_wall_ = 0.0;
};

}  // namespace nmr_deliberation::decision

#endif  // NMR_DELIBERATION_DECISION_HEALTH_H_
