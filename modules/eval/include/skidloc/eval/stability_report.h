#pragma once
// Files of `skidloc stability --empirical`: the sweep's runs as CSV and the stability map
// (the simulator's runs and boundary against eq. (31) and the derived condition) as PNG.

#include <skidloc/dynamics/stability_sweep.h>

#include <string>
#include <vector>

namespace skidloc::eval
{
/** One row per run: terrain, outer_speed, radius, omega_l, omega_r, v_x, v_y, yaw_rate, S,
 *  sliding_share, s_drift, vy_drift, yaw_ratio, past_peak, diverging, turn_lost, stable,
 *  stable_paper, stable_derived. */
void writeStabilityCsv(const std::vector<dynamics::StabilityComparison>& c,
                       const std::string& path);

/** A PNG with one panel per terrain: outer rim speed against no-slip turning radius (log
 *  scale; pivot turns at the left edge), stable and unstable runs, the simulator's boundary,
 *  the derived one and (31)'s R_min. Throws std::runtime_error if gnuplot fails. */
void writeStabilityMap(const std::vector<dynamics::StabilityComparison>& c,
                       const std::string& title, const std::string& png);
}  // namespace skidloc::eval
