// A monotonic clock for the stage timings of a cycle, so that tests can
// give a fake one.
#ifndef NMR_DELIBERATION_DECISION_CLOCK_H_
#define NMR_DELIBERATION_DECISION_CLOCK_H_

namespace nmr_deliberation::decision {

class Clock {
 public:
  virtual ~Clock() = default;
  // Milliseconds since an arbitrary origin; never decreases.
  virtual double NowMs() = 0;
};

// std::chrono::steady_clock.
class SteadyClock : public Clock {
 public:
  double NowMs() override;
};

}  // namespace nmr_deliberation::decision

#endif  // NMR_DELIBERATION_DECISION_CLOCK_H_
