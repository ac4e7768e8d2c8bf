#include <skidloc/estimation/slip_aware_ekf.h>
#include <skidloc/io/gnuplot.h>
#include <skidloc/io/yaml_section.h>
#include <skidloc/kinematics/s_model.h>
#include <skidloc/pipeline/calibration_run.h>
#include <skidloc/pipeline/run.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace skidloc::pipeline
{
namespace
{
/** A parameter is observable when the data took its σ below this share of the prior's (its
 *  variance down four times: three quarters of what is known of it came from the drive).
 *  The σ is what the information says, whatever the rate the samples came at: a 20 Hz IMU
 *  with 8 Hz wheels learns as much from a turn as a 125 Hz one, in fewer samples. */
constexpr double kObservableShare = 0.5;

/** The config's estimator with the calibration of both Ŝ(γ) and the wheels switched on, and
 *  the slide monitor as its one stage (the recorder below reads its `sliding` note); no
 *  output files but summary.json. */
PipelineConfig calibratingConfig(PipelineConfig c)
{
	if (c.estimator_class != "skidloc::SlipAwareEKF")
		throw std::runtime_error(
		    "calibrate needs the estimator skidloc::SlipAwareEKF, the config "
		    "names '" +
		    c.estimator_class + "'");
	auto& p = c.estimator_params;
	p["estimate_biases"] = true;
	p["model_errors"] = true;
	p["online_calibration"] = "true";
	StageConfig monitor;
	monitor.class_name = "skidloc::SlideMonitorStage";
	monitor.path = "pipeline[0]";
	c.pipeline = std::vector<StageConfig>{monitor};
	c.stages.clear();
	return c;
}

/** The calibration's sink: the estimator's own online calibration at the last estimate, and
 *  S − Ŝ(γ) over the turning, non-sliding estimates, read as the run goes. */
class CalibrationRecorder : public Stage, public Sink
{
public:
	std::string name() const override { return "calibration"; }
	void onEstimate(const estimation::EstimatorState& st, const EstimateNotes& notes) override
	{
		last_ = st.calibration;
		const bool row = index_++ % 3 == 0;  // the plot's points: every third estimate
		if (notes.sliding || !std::isfinite(st.s_measured) || std::abs(st.yaw_rate) < kTurning)
			return;
		if (row && std::isfinite(st.gamma)) points.emplace_back(st.gamma, st.s_measured);
		if (!std::isfinite(st.s_hat)) return;
		const double e = st.s_measured - st.s_hat;
		sum_sq_ += e * e;
		turning_gamma_.push_back(std::abs(st.gamma));
	}
	const estimation::EstimatorState::Calibration& last() const { return last_; }
	/** RMS of S − Ŝ, its sample count and the median |γ| of those samples into r. */
	void residual(CalibrationResult& r)
	{
		r.residual_n = turning_gamma_.size();
		r.residual_rms = r.residual_n ? std::sqrt(sum_sq_ / r.residual_n) : 0.0;
		if (turning_gamma_.empty()) return;
		const auto mid = turning_gamma_.begin() + turning_gamma_.size() / 2;
		std::nth_element(turning_gamma_.begin(), mid, turning_gamma_.end());
		r.gamma_median = *mid;
	}
	std::vector<std::pair<double, double>> points;  ///< (γ, S [m]) for the plot

private:
	static constexpr double kTurning = 0.3;  ///< |ψ̇| [rad/s] at which S is measured well
	estimation::EstimatorState::Calibration last_;
	std::size_t index_ = 0;
	double sum_sq_ = 0;
	std::vector<double> turning_gamma_;
};

CalibratedParameter parameter(double value, double std, std::size_t samples, double prior,
                              double prior_std)
{
	CalibratedParameter p;
	p.prior = prior;
	p.prior_std = prior_std;
	p.value = std::isfinite(value) ? value : prior;
	p.std = std::isfinite(std) ? std : prior_std;
	p.samples = samples;
	p.observable = p.std < kObservableShare * prior_std;
	return p;
}
/** Ŝ(γ) of what was observable into r.robot, or the prior kept (and said why). */
void writeSModel(CalibrationResult& r, const io::RobotConfig& prior)
{
	if (!r.s0.observable && !r.s1.observable)
	{
		r.s0.value = r.s0.prior, r.s1.value = r.s1.prior;  // what is written: the prior
		return;
	}
	// (10) is fixed by both values: an unobserved one keeps what the run left it at (the
	// prior moved only along what the data told).
	kinematics::SAnchors an_cal{r.s0.value, r.s1.value};
	// (10) with a2 ≥ 0: S does not grow with |γ| (the paper's law and every fit to its
	// robots). An S1 above S0 is the data's γ range too narrow to separate the two, and
	// extrapolating it to |γ| = 1 can make S tens of centimetres: what the data does
	// tell, S at its median |γ|, is kept as a constant law instead.
	if (an_cal.s1 > an_cal.s0)
	{
		const double s_med = an_cal(r.gamma_median);
		an_cal = {s_med, s_med};
		r.s0.value = r.s1.value = s_med;
		r.s0.constant_fallback = r.s1.constant_fallback = true;
		char b[200];
		std::snprintf(b, sizeof b,
		              "S_hat(1) came out above S_hat(0) (the turns cover too narrow a range "
		              "of gamma): written as a constant S = %.2f cm, its value at |gamma| = %.2f",
		              100 * s_med, r.gamma_median);
		r.warnings.push_back(b);
	}
	const auto m = an_cal.coefficients(prior.s_model.a1);
	// robot.yaml's ranges of a2, a3 (io::RobotConfig): an S within a1/1000 of zero (the ICR
	// at G) or coefficients beyond them cannot be written as (10) and read back.
	if (!(m.a2 >= 0 && m.a2 <= 1000 && m.a3 >= 1e-4 && m.a3 <= 1000))
	{
		char b[240];
		std::snprintf(b, sizeof b,
		              "S_hat came out as %.3g cm and %.3g cm, which eq. (10) with a1 = %.4g m "
		              "cannot hold (a2 in [0, 1000], a3 in [0.0001, 1000]): the prior is kept",
		              100 * an_cal.s0, 100 * an_cal.s1, prior.s_model.a1);
		r.warnings.push_back(b);
		r.s0.rejected = r.s1.rejected = "eq. (10) cannot hold it";
		r.s0.observable = r.s1.observable = false;
		r.s0.constant_fallback = r.s1.constant_fallback = false;
		r.s0.value = r.s0.prior, r.s1.value = r.s1.prior;
		return;
	}
	r.robot.s_model = m;
	r.robot.s_model_fitted = true;
}

/** A wheel's effective radius is within kMaxScaleError of its nominal one (tyre compression,
 *  tread, slip): a scale beyond that is the filter's velocity gone wrong, not the wheel. */
void rejectImplausibleScale(CalibrationResult& r)
{
	constexpr double kMaxScaleError = 0.3;
	if (!r.wheel_scale.observable || std::abs(r.wheel_scale.value - 1) <= kMaxScaleError) return;
	char b[240];
	std::snprintf(b, sizeof b,
	              "the wheels' effective radius came out %.0f %% off robot.yaml's, more than a "
	              "wheel can be (%.0f %%): not written, check wheel_radius and the wheel data's "
	              "units",
	              100 * (r.wheel_scale.value - 1), 100 * kMaxScaleError);
	r.warnings.push_back(b);
	r.wheel_scale.rejected = "more than 30 % off robot.yaml's";
	r.wheel_scale.observable = false;
}
/** The effective track width of r into r.robot, or the prior kept: W_e is written for the
 *  radius written (over the online scale when the scale is not), and refused outside what
 *  effective_track_width may be. */
void writeTrackWidth(CalibrationResult& r, const io::RobotConfig& prior, double online_scale)
{
	// Each sample measured k r (ω_R − ω_L) = W_e ψ̇ with the online scale k: wheel odometry
	// needs W_e/r = (ω_R − ω_L)/ψ̇, so with r written unscaled W_e is written over k.
	if (r.track_width.observable && !r.wheel_scale.observable) r.track_width.value /= online_scale;
	const double multiplier = r.track_width.value / prior.track_width;
	if (r.track_width.observable &&
	    (multiplier < io::kTrackMultiplierMin || multiplier > io::kTrackMultiplierMax))
	{
		char b[260];
		std::snprintf(b, sizeof b,
		              "the effective track width came out %.2f times robot.yaml's track_width, "
		              "outside what effective_track_width may be (%.1f to %.1f): not written, "
		              "check track_width, wheel_radius and encoder_ticks_per_rev",
		              multiplier, io::kTrackMultiplierMin, io::kTrackMultiplierMax);
		r.warnings.push_back(b);
		r.track_width.rejected = "outside what effective_track_width may be";
		r.track_width.observable = false;
	}
	else if (r.track_width.observable && (multiplier < io::kPlausibleTrackMultiplierMin ||
	                                      multiplier > io::kPlausibleTrackMultiplierMax))
	{
		char b[240];
		std::snprintf(b, sizeof b,
		              "the effective track width is %.2f times robot.yaml's track_width (a "
		              "skid-steered robot gives 1 to about 2.5): check track_width, "
		              "wheel_radius and encoder_ticks_per_rev",
		              multiplier);
		r.warnings.push_back(b);
	}
	if (r.track_width.observable)
		r.robot.effective_track_width = r.track_width.value;
	else
		r.track_width.value = r.track_width.prior;
}
}  // namespace

CalibrationResult calibrate(const CalibrationOptions& o, const std::atomic<bool>& stop)
{
	ReplayOptions opt;
	opt.rawlog = o.rawlog;
	opt.config = calibratingConfig(o.config);
	opt.out_dir = o.work_dir;
	opt.map = false;
	opt.write_estimates_rawlog = false;
	const auto rec = std::make_shared<CalibrationRecorder>();
	opt.stages.push_back(rec);
	const RunResult res = runReplay(opt, stop);
	if (!res.error.empty()) throw std::runtime_error(res.error);
	if (!res.fallback.empty())
		throw std::runtime_error(o.rawlog + ": no IMU data: calibration needs an IMU and wheels");
	if (res.wheel_samples == 0)
		throw std::runtime_error(o.rawlog + ": no wheel data: calibration needs wheel speeds");

	CalibrationResult r;
	const auto& prior = o.config.robot;
	// Where the filter started (calibrate learns S always): the prior of S0, S1.
	const auto an = kinematics::SAnchors::calibrationStart(prior.s_model, prior.s_model_fitted);
	// Their σ as the filter took them (the replay above has validated these parameters).
	SlipAwareEKF::Parameters ep;
	io::YamlSection params(o.config.estimator_params, o.config.file, "estimator.params");
	ep.loadFrom(params);
	const double sd_log = ep.sAnchorStd(prior.s_model_fitted), sd_k = ep.wheel_scale_std;
	const auto& cal = rec->last();
	r.s0 = parameter(cal.s0, cal.s0_std, cal.s_samples, an.s0, an.s0 * sd_log);
	r.s1 = parameter(cal.s1, cal.s1_std, cal.s_samples, an.s1, an.s1 * sd_log);
	r.wheel_scale =
	    parameter(cal.wheel_scale, cal.wheel_scale_std, cal.wheel_scale_samples, 1.0, sd_k);
	const double w0 = prior.yawTrackWidth();
	r.track_width =
	    parameter(cal.effective_track_width, cal.effective_track_width_std, cal.track_width_samples,
	              w0, w0 * ep.trackWidthStd(prior.effective_track_width > 0));
	r.duration = res.duration;
	rec->residual(r);
	r.s_points = std::move(rec->points);

	r.robot = prior;
	writeSModel(r, prior);
	rejectImplausibleScale(r);
	if (r.wheel_scale.observable)
		r.robot.wheel_radius = prior.wheel_radius * r.wheel_scale.value;
	else
		r.wheel_scale.value = 1.0;
	writeTrackWidth(r, prior, std::isfinite(cal.wheel_scale) ? cal.wheel_scale : 1.0);
	if (!r.s0.observable && !r.s1.observable && !r.wheel_scale.observable &&
	    !r.track_width.observable)
		r.warnings.push_back(
		    "nothing observable in this data (it needs turning at several "
		    "turn ratios while moving): the prior is kept");
	if (r.wheel_scale.observable && std::abs(r.wheel_scale.value - 1) > 0.15)
	{
		char b[200];
		std::snprintf(b, sizeof b,
		              "the wheels' effective radius is %.1f %% off robot.yaml's: check "
		              "wheel_radius and encoder_ticks_per_rev",
		              100 * (r.wheel_scale.value - 1));
		r.warnings.push_back(b);
	}
	r.warnings.insert(r.warnings.end(), res.warnings.begin(), res.warnings.end());
	return r;
}

std::string calibrationHeader(const CalibrationResult& r, const std::string& rawlog)
{
	const auto line = [](const char* name, const CalibratedParameter& p, double unit, const char* u)
	{
		char b[256];
		std::snprintf(
		    b, sizeof b,
		    "#   %-12s %8.4g %s  (sigma %.2g %s; prior %.4g, sigma %.2g; %zu samples)%s\n", name,
		    p.value * unit, u, p.std * unit, u, p.prior * unit, p.prior_std * unit, p.samples,
		    p.observable          ? ""
		    : p.constant_fallback ? ": NOT observable alone, set by the warning below"
		    : p.value == p.prior  ? ": NOT observable, prior kept"
		                          : ": NOT observable alone, moved with the other anchor");
		std::string text = b;
		if (!p.rejected.empty())
		{
			std::snprintf(b, sizeof b, "#     (learned, but not written: %s; see the warning)\n",
			              p.rejected.c_str());
			text += b;
		}
		else if (!p.observable && !p.constant_fallback)
		{
			// Why: the σ the data reached against what observability needs.
			std::snprintf(b, sizeof b,
			              "#     (the data took its sigma to %.2g %s, %.0f %% of the prior's; "
			              "observable needs below %.0f %%)\n",
			              p.std * unit, u, 100 * p.std / p.prior_std, 100 * kObservableShare);
			text += b;
		}
		return text;
	};
	char b[512];
	std::snprintf(
	    b, sizeof b,
	    "# Calibrated by `skidloc calibrate` from %s (%.1f s of data): the online\n"
	    "# calibration of SlipAwareEKF, IMU and wheels only, no ground truth.\n"
	    "# S - S_hat(gamma) RMS residual %.2f cm over %zu turning, non-sliding samples.\n",
	    rawlog.c_str(), r.duration, 100 * r.residual_rms, r.residual_n);
	std::string h = b;
	h += line("S_hat(0)", r.s0, 100, "cm");
	h += line("S_hat(1)", r.s1, 100, "cm");
	h += line("wheel scale", r.wheel_scale, 1, "");
	h += line("track width", r.track_width, 100, "cm");
	for (const auto& w : r.warnings) h += "# warning: " + w + "\n";
	return h + "\n";
}

void plotCalibration(const CalibrationResult& r, const std::string& png)
{
	const auto data = std::filesystem::path(png).replace_extension(".samples.tmp");
	{
		std::ofstream d(data);
		for (const auto& [g, s] : r.s_points) d << g << ' ' << s * 100 << '\n';
	}
	const auto curve = [](const char* name, double s0, double s1)
	{
		char b[160];
		std::snprintf(b, sizeof b, "%s(x) = 100/((1-abs(x))/%.6g + abs(x)/%.6g)\n", name, s0, s1);
		return std::string(b);
	};
	std::string script = "set terminal pngcairo size 900,600 noenhanced\nset output " +
	                     io::gnuplotQuote(png) + "\n" + curve("cal", r.s0.value, r.s1.value) +
	                     curve("lo", r.s0.value - r.s0.std, r.s1.value - r.s1.std) +
	                     curve("hi", r.s0.value + r.s0.std, r.s1.value + r.s1.std) +
	                     curve("prior", r.s0.prior, r.s1.prior) +
	                     "set xlabel 'gamma (eq. 9)'\nset ylabel 'S [cm]'\nset grid\n"
	                     "set title 'S measured by the filter, calibrated eq. (10) and its band'\n"
	                     "set xrange [-1:1]\nset yrange [-5:40]\nset samples 400\nplot " +
	                     io::gnuplotQuote(data.string()) +
	                     " using 1:2 with points pt 7 ps 0.3 lc rgb '#808080' title 'measured S', "
	                     "'+' using 1:(lo($1)):(hi($1)) with filledcurves fc rgb '#f0c0c0' "
	                     "title '+-1 sigma', cal(x) with lines lw 2 lc rgb '#c00000' title "
	                     "'calibrated (10)', prior(x) with lines lw 2 dt 2 lc rgb '#0060c0' "
	                     "title 'prior (where the online calibration starts)'\n";
	io::runGnuplot(script, data.string());
}

}  // namespace skidloc::pipeline
