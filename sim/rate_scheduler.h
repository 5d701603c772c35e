#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

namespace lander::sim {

// fires multi-rate events on the physics step grid. an event of rate r fires at the first step
// at or after each instant n / r, decided in step counts (not by accumulating float time) so
// it never drifts and repeats exactly. a rate that does not divide the physics rate fires with
// a one-step jitter, as a real sensor clock against the simulator's would.
class RateScheduler {
 public:
  explicit RateScheduler(double physics_rate) : physics_rate_(physics_rate) {}

  // registers an event of the given rate (Hz, > 0); returns its id. it fires at step 0 first.
  int Add(double rate) {
    events_.push_back({rate, 0});
    return static_cast<int>(events_.size()) - 1;
  }

  // whether event id is due at this step; call once per step per event, steps increasing
  bool Due(int id, int64_t step) {
    Event& e = events_[id];
    // the n-th instant n / rate falls at step ceil(n physics_rate / rate)
    const double due_step = std::ceil(static_cast<double>(e.count) * physics_rate_ / e.rate - 1e-9);
    if (static_cast<double>(step) < due_step) return false;
    ++e.count;
    return true;
  }

 private:
  struct Event {
    double rate;    // Hz
    int64_t count;  // events fired so far
  };
  double physics_rate_;  // Hz
  std::vector<Event> events_;
};

}  // namespace lander::sim
