#include "sim/camera_options.h"

#include "core/validation.h"

namespace lander::sim {

std::string StereoCameraOptions::Validate() const {
  if (!IsPositive(baseline)) return FieldError("baseline", baseline, "must be > 0");
  if (!IsPositive(drop)) return FieldError("drop", drop, "must be > 0");
  if (width < 16 || width > 4096) return FieldError("width", width, "must be in [16, 4096] px");
  if (height < 16 || height > 4096) return FieldError("height", height, "must be in [16, 4096] px");
  if (!IsPositive(fovy_deg) || fovy_deg >= 170.0)
    return FieldError("fovy_deg", fovy_deg, "must be in (0, 170) deg");
  if (!IsPositive(rate)) return FieldError("rate", rate, "must be > 0");
  if (!IsPositive(znear)) return FieldError("znear", znear, "must be > 0");
  if (!IsPositive(zfar) || zfar <= znear) return FieldError("zfar", zfar, "must be > znear");
  return "";
}

}  // namespace lander::sim
