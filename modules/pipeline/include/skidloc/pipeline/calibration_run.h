#pragma once
// `skidloc calibrate`: the online calibration of SlipAwareEKF run offline over a rawlog, no
// ground truth needed, and a robot.yaml made from what it learned (Ŝ(γ) of eq. (10) through
// its two identifiable values, the wheel-radius scale), or the prior kept where the data
// could not tell (no turning: nothing is observable).

#include <skidloc/pipeline/pipeline_config.h>

#include <atomic>
#include <string>
#include <utility>
#include <vector>

namespace skidloc::pipeline
{
struct CalibrationOptions
{
	std::string rawlog;
	PipelineConfig config;  ///< its robot is the prior; its estimator must be SlipAwareEKF
	std::string work_dir;   ///< where the run's summary.json goes
};

struct CalibratedParameter
{
	/** prior: where the online calibration started (SAnchors::calibrationStart; 1 for the
	 *  wheel scale), with its σ. */
	double prior = 0, value = 0, std = 0, prior_std = 0;
	std::size_t samples = 0;  ///< filter steps that learned from the data
	/** The data took its σ below half the prior's (kObservableShare), however many samples
	 *  that took. */
	bool observable = false;
	/** Why a value the data did inform was not written (a warning's reason); "" otherwise. */
	std::string rejected;
	/** Written as the constant S of the S1 > S0 fallback (a warning says so). */
	bool constant_fallback = false;
};

struct CalibrationResult
{
	CalibratedParameter s0, s1, wheel_scale;  ///< Ŝ(0), Ŝ(±1) [m], wheel-radius scale [-]
	CalibratedParameter track_width;          ///< effective track width W_e [m]
	io::RobotConfig robot;                    ///< the prior with what was observable
	double residual_rms = 0;  ///< of S − Ŝ(γ) over turning, non-sliding samples [m]
	std::size_t residual_n = 0;
	double gamma_median = 0;  ///< |γ| of those samples [-]
	double duration = 0;      ///< of the data [s]
	std::vector<std::string> warnings;
	/** (γ, S [m]) of every third estimate that turned without sliding (for the plot). */
	std::vector<std::pair<double, double>> s_points;
};

/** Runs the calibration; throws with one line on bad input (no IMU, no wheel data, a
 *  rawlog that cannot be read). `stop` interrupts it (the result then covers the data seen). */
CalibrationResult calibrate(const CalibrationOptions& o, const std::atomic<bool>& stop);

/** The comment block of a calibrated robot.yaml: data, samples, residual, σ. */
std::string calibrationHeader(const CalibrationResult& r, const std::string& rawlog);

/** S measured (the filter's −v_Gy/ψ̇) against γ, with the calibrated Ŝ(γ), its ±1σ band and
 *  the prior (PNG through gnuplot). */
void plotCalibration(const CalibrationResult& r, const std::string& png);

}  // namespace skidloc::pipeline
