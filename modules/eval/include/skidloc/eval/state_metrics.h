#pragma once
// Slip and S estimates (states.csv) against the simulator's truth (X.truth.csv).

#include <skidloc/eval/trajectory_metrics.h>
#include <skidloc/io/csv_table.h>

#include <string>

namespace skidloc::eval
{
struct StateMetrics
{
	ErrorStats slip_left, slip_right;  ///< |λ̂ − λ| over rows where the rim turns
	ErrorStats s;                      ///< |Ŝ_measured − S| where both exist
};

/** Matches rows of states.csv and X.truth.csv by time (within 1 ms). Throws io::InputError
 *  for missing columns. */
StateMetrics compareStates(const io::CsvTable& states, const io::CsvTable& truth);
}  // namespace skidloc::eval
