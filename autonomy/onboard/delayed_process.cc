#include "autonomy/onboard/delayed_process.h"

#include <utility>

namespace lander::onboard {

bool DelayedProcess::Submit(double t, std::function<void()> deliver) {
  DeliverDue(t);  // an output due by now goes out before the next input comes in
  if (Busy(t)) {
    ++dropped_;
    return false;
  }
  ++taken_;
  if (latency_ <= 0.0) {
    deliver();
    return true;
  }
  due_ = t + latency_;
  job_ = std::move(deliver);
  return true;
}

bool DelayedProcess::DeliverDue(double t) {
  if (!job_ || t < due_) return false;
  // the job may submit again (it never does here), so it leaves the slot before it runs
  std::function<void()> job = std::move(job_);
  job_ = nullptr;
  job();
  return true;
}

}  // namespace lander::onboard
