#pragma once
// Fitting Ŝ(γ) of eq. (10) to a simulated (or measured) calibration run, as the paper did
// for its robot: (γ, S) pairs from X.truth.csv, sliding samples excluded.

#include <skidloc/kinematics/s_model_fit.h>

#include <string>
#include <vector>

namespace skidloc::sim
{
struct SCalibration
{
	kinematics::SModelFit fit;
	std::vector<kinematics::SSample> samples;  ///< the samples used
	std::size_t excluded_sliding = 0, excluded_no_s = 0;
};

/** Reads the `gamma`, `S` and `sliding` columns of truth CSV files and fits (10) with a1
 *  fixed to `a1` [m]. Throws io::InputError for unreadable files. */
SCalibration calibrateSModel(const std::vector<std::string>& truth_csvs, double a1);

/** Writes a PNG of the samples, the fitted curve and the paper's curve. */
void plotSCalibration(const SCalibration& c, const std::string& png);

}  // namespace skidloc::sim
