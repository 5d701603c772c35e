#include "sim/sensors/link_model.h"

#include <algorithm>
#include <stdexcept>

#include "core/validation.h"

namespace lander::sim {

std::string LinkOptions::Validate() const {
  if (!IsPositive(rate)) return FieldError("rate", rate, "must be > 0");
  return ValidateWindows("losses", losses);
}

LinkModel::LinkModel(const LinkOptions& options) : options_(options) {
  ValidOrThrow(options_, "LinkOptions");
}

msgs::LinkStatus LinkModel::Status(double t) const {
  msgs::LinkStatus status;
  status.t = t;
  status.connected = std::none_of(options_.losses.begin(), options_.losses.end(),
                                  [t](const TimeWindow& w) { return w.Contains(t); });
  return status;
}

}  // namespace lander::sim
