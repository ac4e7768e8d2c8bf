#pragma once
// Slip and S estimates (states.csv) against the simulator's truth (X.truth.csv).

#include <skidloc/eval/trajectory_metrics.h>

#include <string>

namespace skidloc::eval
{
struct StateMetrics
{
	ErrorStats slip_left, slip_right;  ///< |λ̂ − λ| over rows where the rim turns
	ErrorStats s;                      ///< |Ŝ_measured − S| where both exist
};

/** Matches rows by time (within 1 ms). Throws io::InputError for missing columns. */
StateMetrics compareStates(const std::string& states_csv, const std::string& truth_csv);
}  // namespace skidloc::eval
