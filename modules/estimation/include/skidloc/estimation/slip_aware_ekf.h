#pragma once
// skidloc::SlipAwareEKF: the IMU-driven EKF of paper §III-B with the slip-aware body-velocity
// constraints, and the baselines that share its machinery.
//
// Three state layouts (docs/equations.md, "The EKF (13)–(16) as implemented"):
//   9   [P_I, V_I, Θ]                           the paper's filter
//   15  + accelerometer and gyro biases
//   20  + Ŝ(0), Ŝ(±1), wheel-radius scale (online calibration) and the correlated errors
//       e_x, e_y of the v_Bx, v_By constraints (`model_errors: true`, the shipped default)

#include <skidloc/estimation/constraint_gate.h>
#include <skidloc/estimation/ekf_core.h>
#include <skidloc/estimation/estimator.h>
#include <skidloc/estimation/imu_noise_meter.h>
#include <skidloc/estimation/slip_aware_ekf_parameters.h>
#include <skidloc/estimation/standstill.h>
#include <skidloc/estimation/track_width_estimate.h>
#include <skidloc/kinematics/s_model.h>
#include <skidloc/kinematics/skid_steer_motion.h>

#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace skidloc
{
/** Which pseudo-measurements of v_B an estimator applies at each IMU step. */
struct MeasurementSet
{
	bool vz = false;       ///< v_Bz = 0, eq. (5)
	bool vx = false;       ///< v_Bx from the wheels, eq. (6)
	bool vx_slip = false;  ///< ... with the estimated slips and the clipping (7)
	bool vy = false;       ///< v_By from Ŝ(γ), eq. (8)–(10)
	bool vy_zero = false;  ///< v_Gy = 0: the differential-drive (no skid) assumption
	/** Zero-velocity and zero-rate updates whenever the wheels stand still (when the
	 *  parameters allow them): the IMU's biases are measured there, not in motion. */
	bool standstill = false;
	/** The constraints (6), (8) pass the slide gate (ConstraintGate). */
	bool gated = false;

	/** The paper's three schemes (§V). */
	static MeasurementSet scheme(int n);
};

class SlipAwareEKF : public Estimator
{
	DEFINE_MRPT_OBJECT(SlipAwareEKF, skidloc)

public:
	/** Its parameters: slip_aware_ekf_parameters.h. */
	using Parameters = SlipAwareEkfParameters;

	void initialize(const io::RobotConfig& robot, io::YamlSection& params) override;
	bool needsImu() const override { return true; }
	bool onImu(const estimation::ImuSample& s) override;
	bool onWheelSpeeds(const estimation::WheelSpeedSample& s) override;
	estimation::EstimatorState state() const override;
	/** The full state covariance of the layout in use (9, 15, 20 or 21 states, in the order
	 *  of ekf_core.h and src/slip_aware_ekf_layout.h), for diagnostics and tests. */
	Eigen::MatrixXd covariance() const;
	std::map<std::string, std::size_t> events() const override;

	const Parameters& parameters() const { return params_; }

private:
	MeasurementSet measurementSet() const;

	Parameters params_;
	io::RobotConfig robot_;
	bool calibrating_s_ = false, calibrating_wheels_ = false;  ///< in effect (after `auto`)
	double s_anchor_std_ = 0.03;                               ///< in effect [m]
	/** The one state layout of this filter, chosen by initialize() from the parameters: 9
	 *  states, 15 (estimate_biases), 20 (model_errors) or 21 (imu_pitch_std > 0: the 20 and
	 *  the IMU's mounting pitch). */
	std::variant<estimation::EkfCore<9>, estimation::EkfCore<15>, estimation::EkfCore<20>,
	             estimation::EkfCore<21>>
	    core_;
	bool initialized_ = false;
	std::size_t steps_ = 0;
	double last_dt_ = 0;
	double t_ = 0;
	std::optional<estimation::WheelSpeedSample> wheels_;
	estimation::StandstillDetector standstill_;
	estimation::StaticAlignment alignment_{1.0, 10};
	estimation::ImuNoiseMeter noise_meter_;
	estimation::ImuNoise noise_;  ///< in effect: params_.imu, or what noise_meter_ measured
	estimation::ConstraintGate gate_;
	estimation::TrackWidthEstimate track_width_;
	bool was_still_ = false, was_sliding_ = false;
	double slide_age_ = 0;                                   ///< since the gate's slide started [s]
	Eigen::Vector3d gyro_offset_ = Eigen::Vector3d::Zero();  ///< from the alignment (9 states)
	Eigen::Vector3d last_acc_ = Eigen::Vector3d::Zero(), last_gyro_ = Eigen::Vector3d::Zero();
	Eigen::Vector3d omega_ = Eigen::Vector3d::Zero();  ///< bias-corrected body rate [rad/s]
	double slip_l_ = 0, slip_r_ = 0, yaw_rate_ = 0;
	/** The σ of the constraints' errors e_x, e_y at the last step with fresh wheel data
	 *  [m/s]: what the next driveParameters keeps them at. */
	Eigen::Vector2d error_sd_ = Eigen::Vector2d::Zero();
	/** The wheels' forward [m/s²] and yaw [rad/s²] accelerations, low-passed, and their
	 *  envelope. */
	Eigen::Vector2d wheel_accel_ = Eigen::Vector2d::Zero(),
	                accel_envelope_ = Eigen::Vector2d::Zero();
	Eigen::Vector2d accel_ref_ = Eigen::Vector2d::Zero();  ///< speeds at accel_ref_t_
	double accel_ref_t_ = -1;
	/** What one step's body-velocity constraints report (state() publishes the last one's):
	 *  their innovations and predicted σ, NaN for those not applied, and the velocity block
	 *  of their gains, zero for those not applied. */
	struct StepReport
	{
		Eigen::Vector3d innovation = Eigen::Vector3d::Constant(estimation::EstimatorState::kNaN);
		Eigen::Vector3d innovation_std =
		    Eigen::Vector3d::Constant(estimation::EstimatorState::kNaN);
		Eigen::Matrix3d velocity_gain = Eigen::Matrix3d::Zero();
	} report_;
	/** One step's σ of e_x, e_y [m/s] and the v_Bx, v_By updates' variances R. */
	struct ConstraintNoise
	{
		double sd_x = 0, sd_y = 0;
		Eigen::Vector2d R = Eigen::Vector2d::Zero();
	};
	/** What happened, counted per sample: plain counters (a string map in the per-sample path
	 *  cost a lookup and an allocation per IMU step), named for summary.json by named(). */
	struct Events
	{
		std::size_t wheel_data_stale = 0, wheel_out_of_order = 0, imu_non_finite = 0,
		            imu_out_of_order = 0, imu_gaps = 0, static_alignment = 0, filter_resets = 0,
		            gate_slides = 0, gate_sliding_samples = 0, standstill_periods = 0,
		            standstill_rate_rejected = 0, calibration_s_samples = 0,
		            calibration_wheel_samples = 0;
		/** The non-zero counters by name (summary.json's estimator_events). */
		std::map<std::string, std::size_t> named() const;
	} events_;

	template <class Core>
	bool step(Core& c, const estimation::ImuSample& s);
	/** Feeds a sample dt [s] after the last to noise_meter_ and updates noise_. */
	void measureNoise(const estimation::ImuSample& s, double dt);
	template <class Core>
	void start(Core& c, const estimation::ImuSample& s, bool aligned);
	/** The robot parameters and model errors a (re)start begins with: the learned ones after
	 *  a restart, robot.yaml's on the first. */
	template <class Core>
	std::pair<typename Core::ParameterVec, typename Core::ParameterMat> parameterStart(
	    const Core& c) const;
	/** (13)–(15) over dt, the parameters' random walks and a slide's position widening. */
	template <class Core>
	void propagate(Core& c, const estimation::ImuSample& s, double dt);
	template <class Core>
	void driveParameters(Core& c, double dt) const;
	/** The body-velocity constraints (5)–(10) of this step; what they report. */
	template <class Core>
	StepReport applyMeasurements(Core& c, double t);
	// The pieces of applyMeasurements (src/slip_aware_ekf_constraints.cpp).
	template <class Core>
	struct ConstraintModel;
	struct WheelStep;
	/** (5); its innovation (K: its gain). */
	template <class Core>
	double applyVerticalConstraint(Core& c, const Eigen::Vector3d& lever, bool turning,
	                               const typename Core::Vec& mask, typename Core::Vec& K);
	template <class Core>
	ConstraintModel<Core> forwardModel(const Core& c, const WheelStep& w) const;
	template <class Core>
	ConstraintModel<Core> lateralModel(const Core& c, const WheelStep& w, bool s_law) const;
	/** This step's σ of e_x, e_y and the updates' R, which the gate, the calibration's
	 *  sample test and (error_sd_) the next driveParameters read. */
	template <class Core>
	ConstraintNoise constraintNoise(const Core& c, const WheelStep& w, bool s_law) const;
	template <class Core>
	void updateGate(const Core& c, const MeasurementSet& m, bool vy,
	                const typename Core::Pending& px, const typename Core::Pending& py,
	                const ConstraintNoise& n);
	/** Which robot parameters this sample may teach (mask) and the track width's update. */
	template <class Core>
	void selectCalibrationSamples(const Core& c, const MeasurementSet& m, bool vy,
	                              const WheelStep& w, const typename Core::Pending& px,
	                              const typename Core::Pending& py, const ConstraintNoise& n,
	                              const StepReport& r, typename Core::Vec& mask);
	template <class Core>
	void applyStandstill(Core& c, double t, const estimation::ImuSample& s, double dt);
	template <class Core>
	typename Core::Vec constraintMask(bool sliding) const;
	template <class Core>
	double wheelScale(const Core& c) const;
	template <class Core>
	kinematics::SAnchors anchors(const Core& c) const;
	template <class Core>
	void updateSlips(const Core& c, double dt);
	template <class Core>
	estimation::EstimatorState stateOf(const Core& c) const;
	bool wheelsFresh(double t) const;
	/** Parameters::wheel_timeout, or kWheelIntervals of the mean wheel interval. */
	double wheelTimeout() const
	{
		return std::max(params_.wheel_timeout, kWheelIntervals * wheel_interval_);
	}
	static constexpr double kWheelIntervals = 2.5;
	/** Longer intervals are dropouts, not the data's rate [s]. */
	static constexpr double kMaxWheelInterval = 1.0;
	double wheel_interval_ = 0;  ///< running mean of the wheel readings' intervals [s]
	/** (6) takes the slip estimates (Parameters::vx_slip, after `auto`). */
	bool slipInVx() const
	{
		return params_.vx_slip == Parameters::VxSlip::always ||
		       (params_.vx_slip == Parameters::VxSlip::automatic && !calibrating_wheels_);
	}
};

/** The baselines, by their own class names: a SlipAwareEKF with `constraints` fixed, by
 *  composition (their YAML is the filter's, less the keys that do nothing for them). */
class FixedConstraintsEKF : public Estimator
{
public:
	void initialize(const io::RobotConfig& robot, io::YamlSection& params) override;
	bool needsImu() const override { return true; }
	bool onImu(const estimation::ImuSample& s) override { return ekf_.onImu(s); }
	bool onWheelSpeeds(const estimation::WheelSpeedSample& s) override
	{
		return ekf_.onWheelSpeeds(s);
	}
	estimation::EstimatorState state() const override { return ekf_.state(); }
	std::map<std::string, std::size_t> events() const override { return ekf_.events(); }
	const SlipAwareEKF::Parameters& parameters() const { return ekf_.parameters(); }

protected:
	explicit FixedConstraintsEKF(const char* constraints) : constraints_(constraints) {}

private:
	const char* constraints_;
	SlipAwareEKF ekf_;
};

/** IMU-only strapdown integration: the same prediction, no constraints at all. */
class ImuStrapdown : public FixedConstraintsEKF
{
	DEFINE_MRPT_OBJECT(ImuStrapdown, skidloc)
public:
	ImuStrapdown() : FixedConstraintsEKF("none") {}
};

/** A conventional EKF fusing the IMU with differential-drive odometry and no slip model
 *  (what a robot_localization user gets): v_Bx from the wheels without slip, v_Gy = 0,
 *  v_Bz = 0. */
class ConventionalEKF : public FixedConstraintsEKF
{
	DEFINE_MRPT_OBJECT(ConventionalEKF, skidloc)
public:
	ConventionalEKF() : FixedConstraintsEKF("no_slip") {}
};

}  // namespace skidloc
