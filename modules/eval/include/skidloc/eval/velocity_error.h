#pragma once
// The velocity-error analysis of paper §III-C: the body-frame velocity error that the yaw
// error alone predicts through (23)–(24), beside the real error (Fig. 4(c)).

#include <skidloc/eval/trajectory_metrics.h>
#include <skidloc/io/csv_table.h>

#include <string>
#include <vector>

namespace skidloc::eval
{
struct VelocityErrorSeries
{
	std::vector<double> t;                   ///< [s]
	std::vector<double> pred_x, pred_y;      ///< predicted e_v(k|k) in B [m/s]
	std::vector<double> real_x, real_y;      ///< true minus estimated v_G in B [m/s]
	ErrorStats real, predicted, difference;  ///< of the horizontal norms

	/** Writes t, pred_x, pred_y, real_x, real_y as CSV with a header. */
	void writeCsv(const std::string& path) const;
};

/** Runs (23)–(24) over the rows of states.csv (which carry G = C_B0ᵀ W2, a_B and ΔT) with
 *  the yaw error Δψ = ψ_true − ψ̂ from the truth CSV at the same times. Throws
 *  io::InputError when a file lacks the needed columns. */
VelocityErrorSeries predictVelocityErrors(const io::CsvTable& states, const io::CsvTable& truth);
/** The same, reading the two files. */
VelocityErrorSeries predictVelocityErrors(const std::string& states_csv,
                                          const std::string& truth_csv);
}  // namespace skidloc::eval
