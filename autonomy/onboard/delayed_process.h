#pragma once

#include <functional>
#include <limits>

namespace lander::onboard {

// one on-board process in simulated time: it takes an input stamped t, works on it for its
// latency, and its output reaches the rest of the vehicle at t + latency; until then the vehicle
// acts on the previous output. it works on one input at a time, as a single worker thread does:
// an input that arrives while it is busy is dropped, and counted. the latency is a model (the
// work itself runs when the output is delivered), so runs stay deterministic whatever the
// machine. a latency of 0 delivers at once, inside Submit.
class DelayedProcess {
 public:
  // latency: s, >= 0 (checked by LatencyOptions)
  explicit DelayedProcess(double latency) : latency_(latency) {}

  // busy at sim time t (s): an input taken earlier is still being worked on
  bool Busy(double t) const { return job_ && t < due_; }
  // takes the input stamped t (s) unless busy; `deliver` makes and hands on the output when it
  // is due. false (and counted as dropped) when busy
  bool Submit(double t, std::function<void()> deliver);
  // s, when the output in work is due; infinity when idle
  double due() const { return job_ ? due_ : std::numeric_limits<double>::infinity(); }
  // delivers the output if it is due at t (s); true when it did
  bool DeliverDue(double t);

  double latency() const { return latency_; }
  int taken() const { return taken_; }
  int dropped() const { return dropped_; }

 private:
  double latency_;
  double due_ = 0.0;
  std::function<void()> job_;
  int taken_ = 0;
  int dropped_ = 0;
};

}  // namespace lander::onboard
