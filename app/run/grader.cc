#include "app/run/grader.h"

namespace lander::run {

worlds::GroundTruthOptions GraderTruthOptions(const scenario::Scenario& scenario) {
  worlds::GroundTruthOptions options;
  options.safety.footprint_radius = scenario.sim.vehicle.FootprintRadius();
  options.safety.max_slope_deg = scenario.success.max_slope_deg;
  options.safety.max_roughness = scenario.success.max_roughness_m;
  options.safety.max_protrusion = scenario.success.max_protrusion_m;
  return options;
}

}  // namespace lander::run
