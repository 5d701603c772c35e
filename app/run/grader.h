#pragma once

#include "app/scenario/scenario.h"
#include "worlds/ground_truth.h"

namespace lander::run {

// the ground truth the grader judges a landing on: the safety maps under the vehicle's own
// footprint (the airframe's rotor tips and feet) with the success thresholds of `success:`.
// nothing of the autonomy's options enters, so the system under test cannot ease its grade
worlds::GroundTruthOptions GraderTruthOptions(const scenario::Scenario& scenario);

}  // namespace lander::run
