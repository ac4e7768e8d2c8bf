#pragma once
// PNG plots of an evaluation, drawn by gnuplot: XY trajectories (paper Fig. 4(a)), slips
// estimated against true (Fig. 4(b)), and S over time with the true sliding intervals shaded
// (Fig. 5, 6(b)).

#include <string>
#include <utility>
#include <vector>

namespace skidloc::eval
{
struct PlotInputs
{
	std::string gt_tum;
	std::vector<std::string> est_tums, names;  ///< one name per estimate
	std::string states_csv;                    ///< of the first estimate, "" if none
	std::string truth_csv;                     ///< "" if none
	double t0 = 0;                             ///< time origin of the time axes [s]
	std::string velocity_error_csv;            ///< VelocityErrorSeries::writeCsv output, "" if none
	std::vector<std::pair<double, double>> alerts;  ///< alerted intervals [s], drawn on s.png
};

/** Writes xy.png and, with states and truth, slips.png, s.png and velocity_error.png into
 *  `dir` (created).
 *  Returns the files written. */
std::vector<std::string> writeEvalPlots(const PlotInputs& in, const std::string& dir);
}  // namespace skidloc::eval
