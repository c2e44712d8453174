#include "nmr_deliberation/decision/health.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace nmr_deliberation::decision {
namespace {

std::string Ms(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.1f", value);
  return buffer;
}

}  // namespace

HealthMonitor::HealthMonitor(double period_s, int fallback_error_cycles)
    : period_s_(period_s), fallback_error_cycles_(fallback_error_cycles) {}

std::uint64_t HealthMonitor::MissedBetween(double previous, double now) const {
  const double periods = (now - previous) / period_s_;
  // Half a period of slack: a timer fires a little late or early.
  if (!(periods >= 1.5)) return 0;
  return static_cast<std::uint64_t>(std::llround(periods)) - 1;
}

Health HealthMonitor::Judge(const Decision& decision,
                            std::uint64_t missed_periods) {
  missed_total_ += missed_periods;
  // The fallback action still running (outcome continue) is a fallback
  // cycle too: the cycle did not decide.
  const bool fallback = !decision.fallback_cause.empty();
  fallback_streak_ = fallback ? fallback_streak_ + 1 : 0;

  Health health;
  const std::string prefix = "cycle " + std::to_string(decision.cycle) + ": ";
  std::vector<std::string> parts;
  if (fallback) {
    health.level = fallback_streak_ >= fallback_error_cycles_
                       ? HealthLevel::kError
                       : HealthLevel::kWarn;
    std::string part = "fallback " + decision.fallback_cause;
    if (fallback_streak_ > 1) {
      part += " (" + std::to_string(fallback_streak_) + " cycles in a row)";
    }
    part += ": " + decision.reason;
    parts.push_back(part);
  }
  const double period_ms = period_s_ * 1000.0;
  if (decision.total_ms > period_ms) {
    health.level = std::max(health.level, HealthLevel::kWarn);
    parts.push_back("took " + Ms(decision.total_ms) +
                    " ms, over its period of " + Ms(period_ms) + " ms");
  }
  if (missed_periods > 0) {
    health.level = std::max(health.level, HealthLevel::kWarn);
    parts.push_back(std::to_string(missed_periods) +
                    " period(s) missed before it (skipped, not queued)");
  }
  if (parts.empty()) {
    health.message = prefix + OutcomeName(decision.outcome);
    return health;
  }
  health.message = prefix;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (i > 0) health.message += "; ";
    health.message += parts[i];
  }
  return health;
}

ClockWatch::Reading ClockWatch::Check(double now, double wall) {
  Reading reading;
  if (!started_) {
    started_ = true;
    last_now_ = now;
    last_advance_wall_ = wall;
    return reading;
  }
  if (now < last_now_) {
    reading.event = Event::kJumpedBack;
    reading.jumped_by_s = last_now_ - now;
    stalled_ = false;
    last_now_ = now;
    last_advance_wall_ = wall;
    return reading;
  }
  if (now > last_now_) {
    if (stalled_) reading.event = Event::kResumed;
    reading.stalled_for_s = wall - last_advance_wall_;
    stalled_ = false;
    last_now_ = now;
    last_advance_wall_ = wall;
    return reading;
  }
  reading.stalled_for_s = wall - last_advance_wall_;
  if (reading.stalled_for_s >= timeout_s_) {
    stalled_ = true;
    reading.event = Event::kStalled;
  }
  return reading;
}

}  // namespace nmr_deliberation::decision
