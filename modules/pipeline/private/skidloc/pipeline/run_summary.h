#pragma once
// Blocks of a run's summary.json computed from the estimator's state.

#include <skidloc/estimation/estimator_state.h>
#include <skidloc/pipeline/pipeline_config.h>

#include <nlohmann/json.hpp>

namespace skidloc::pipeline
{
/** The online calibration at the end of the run (summary.json's `calibration`): Ŝ(0), Ŝ(±1)
 *  and (10)'s coefficients for a1 kept at robot.yaml's, the wheel-radius scale and the
 *  effective wheel radius, and where learned the effective track width and the IMU's mounting
 *  pitch, each with its σ. */
nlohmann::json calibrationSummary(const estimation::EstimatorState& st, const PipelineConfig& c);

}  // namespace skidloc::pipeline
