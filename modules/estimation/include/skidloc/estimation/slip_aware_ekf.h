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
#include <skidloc/estimation/standstill.h>
#include <skidloc/estimation/track_width_estimate.h>
#include <skidloc/kinematics/s_model.h>
#include <skidloc/kinematics/skid_steer_motion.h>

#include <map>
#include <optional>
#include <string>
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
	struct Parameters
	{
		/** Which body-velocity pseudo-measurements the filter applies (`constraints`):
		 *  slip_aware, the paper's (5)–(10) as `scheme` selects, gated, with standstill
		 *  updates; no_slip, a conventional EKF with differential-drive odometry (v_Bz = 0,
		 *  v_Bx from the wheels without slip, v_Gy = 0: what a robot_localization user gets);
		 *  none, IMU-only strapdown integration. Keys that have no effect with a choice are
		 *  errors (inapplicableKeys()). */
		enum class Constraints
		{
			slip_aware,
			no_slip,
			none
		} constraints = Constraints::slip_aware;
		int scheme = 3;                ///< the paper's measurement set 1, 2 or 3
		bool estimate_biases = false;  ///< 15 states with IMU biases instead of 9
		/** 20 states (needs estimate_biases): the constraints' errors e_x, e_y as first-order
		 *  Markov states of correlation time `model_error_time` [s], and the robot
		 *  parameters of the online calibration. Without: the constraints' errors are white,
		 *  as in the paper. */
		bool model_errors = false;
		double model_error_time = 1.0;
		/** With model_errors, the white part of the v_Bx, v_By constraints [m/s]. */
		double constraint_white_std = 0.005;
		/** σ of the constraints' error while the gate reports a slide [m/s]; with
		 *  slide_widens_position the speed at which the slide may move the body beyond them,
		 *  which the position's σ takes on instead. */
		double slide_error_std = 0.3;
		/** With model_errors: the gate also counts the estimated errors' own normalised
		 *  squares ê_x²/σ_x² + ê_y²/σ_y², so that a slide the states e_x, e_y have absorbed
		 *  still counts (the innovation alone stays within 3σ: docs/equations.md, "The slide
		 *  gate"). */
		bool gate_model_errors = false;
		/** With model_errors, what a slide the gate reports changes: false, the constraints
		 *  (e_x, e_y take σ slide_error_std, and they teach no bias, tilt or robot
		 *  parameter); true, only the covariance of the horizontal position, whose variance
		 *  grows by (slide_error_std t)², t the slide's age: the estimate is that of a
		 *  filter without the gate, its covariance admits the slide. */
		bool slide_widens_position = false;
		estimation::ImuNoise imu;
		/** Measure the IMU's white noise from its samples as the robot drives and filter
		 *  with it where it is clearly above `imu` (ImuNoiseMeter): a vibrating or decimated
		 *  IMU is 10–50× noisier than its datasheet. */
		bool imu_noise_from_data = true;
		/** σ of the constraints' errors: σ(v_Bx) = vx_std + vx_rel |v| [m/s], σ(v_By) =
		 *  vy_std + s_std |ψ̇| [m/s], s_std [m] being the spread of S around Ŝ(γ). With
		 *  model_errors the σ of the correlated errors e_x, e_y. */
		double vx_std = 0.03, vx_rel = 0.02;
		double vy_std = 0.03, s_std = 0.05;
		/** The body's velocity lags the wheels' by about this long (inertia, slip building
		 *  up) [s]: each constraint's σ grows by it times the rate of change of its model
		 *  value, so that starts, stops and turn entries are not taken for robot parameters
		 *  or slides. */
		double response_time = 0.15;
		/** Huber weight of the v_By constraint (8) [innovation σ]: an innovation of z > vy_huber
		 *  standard deviations counts as one of vy_huber σ (its variance grows by z/vy_huber).
		 *  0: the paper's plain update. */
		double vy_huber = 1.0;
		double vz_std = 0.02;  ///< σ(v_Bz) [m/s]
		/** The slide gate: the constraints' joint normalised innovation squared, low-passed
		 *  over `gate_time` [s]; above `gate_raise` the robot slides (their error σ becomes
		 *  slide_error_std, and they teach no bias, tilt or robot parameter; with
		 *  slide_widens_position only the position's covariance grows) until it falls below
		 *  `gate_clear`. gate_raise 0: off (and gate_model_errors, slide_widens_position with
		 *  it). */
		estimation::ConstraintGate::Parameters gate;
		/** Whether v_Bx (6) uses the slip estimates (7) (schemes 2 and 3): `vx_slip` true (the
		 *  paper's (6), the code's default; config/skidloc.yaml sets auto), false, or auto: yes
		 * unless the online calibration learns the wheel-radius scale. While turning, the slip
		 * common to both sides and the scale are one observable (the ratio of the body's speed to
		 * the rims'); fed back as both, the scale takes the part of the slip that ends with the
		 * turn and carries it into the straights (+3 % on the kinematic ICR data; auto: within 0.4
		 * %). The slips are still estimated: γ (9), the monitor and states.csv use them
		 * (docs/equations.md, "Slip and the wheel-radius scale"). config/skidloc.yaml sets auto. */
		enum class VxSlip
		{
			always,
			never,
			automatic
		} vx_slip = VxSlip::always;
		/** Low-pass of the slip estimates [s]. The raw estimate (2) comes from the filter's own
		 *  v_Gx, whose error swings with the body rotation; 3 s averages that out
		 *  (docs/results.md, "Slip estimate low-pass"). */
		double slip_time_constant = 3.0;
		double min_rim_speed = 0.05;  ///< no slip estimate below this rim speed [m/s]
		double s_min_yaw_rate = 0.1;  ///< S = −v_Gy/ψ̇ only above this |ψ̇| [rad/s]
		/** Wheel data older than this, or than kWheelIntervals of the data's own mean wheel
		 *  interval if that is longer, is not used by the constraints [s]. Standstill takes
		 *  this alone: a zero-velocity and zero-rate update claims rest to 1 cm/s, which only a
		 *  fresh zero reading supports (a robot whose wheels report at 4 Hz has started to move
		 *  a quarter of a second before its wheels say so). */
		double wheel_timeout = 0.1;
		double max_gap = 0.5;         ///< an IMU gap longer than this inflates the covariance [s]
		double alignment_time = 1.0;  ///< static alignment at rest before moving [s]
		/** `imu_timestamp`: "end" (a sample is the mean over the interval ending at its stamp:
		 *  integrating MEMS parts, the simulator; integrated with the mid-interval attitude)
		 *  or "start" (eq. (13) as printed: the sample of k−1 drives the step to k). */
		bool imu_timestamp_end = true;
		/** Zero-velocity (and, with bias states, zero-rate) updates whenever the wheels have
		 *  stood still for `standstill_settle` [s]; σ of the zero velocity [m/s]. */
		bool standstill_updates = true;
		double standstill_settle = 0.2, zupt_std = 0.01;
		/** Which states the body-velocity pseudo-measurements (5)–(8) may correct:
		 *  `constraints_correct`, a list of position, velocity, tilt (roll and pitch), yaw,
		 *  accel_bias, gyro_bias (the robot parameters and model errors of the 20-state
		 *  filter always). They are models of the ground contact, not measurements of the
		 *  heading: a filter that lets them steer the yaw or the gyro bias turns a good gyro
		 *  into a wrong heading while the robot slides. The others are consider states for
		 *  them (Schmidt), corrected only at standstill (docs/equations.md, "What the
		 *  constraints may correct"). */
		bool correct_position = true, correct_velocity = true, correct_tilt = true;
		bool correct_yaw = false, correct_accel_bias = true, correct_gyro_bias = false;
		/** Online calibration (with model_errors): Ŝ(0), Ŝ(±1) of eq. (10) (as ln S0, ln S1)
		 *  and the wheel-radius scale are learned, from robot.yaml's law and 1 with these σ
		 *  [-] (relative for S0, S1), and random walks [1/√s]. `online_calibration`: true,
		 *  false, or auto (the default: the wheel-radius scale always, Ŝ(γ) when robot.yaml
		 *  has no s_model, i.e. nobody fitted (10) to this robot). `s_anchor_std` defaults to
		 *  0.3 (±35 %) around a fitted law, 1.5 (a factor of 4.5) around the paper's. Off: they
		 *  stay at robot.yaml's. */
		enum class Calibration
		{
			off,
			on,
			automatic
		} online_calibration = Calibration::automatic;
		double s_anchor_std = -1, s_anchor_walk = 0.01;  ///< −1: automatic
		/** `s_anchor_std` in effect: as given, or automatic (0.3 around a fitted law, 1.5
		 *  without one). */
		double sAnchorStd(bool fitted) const
		{
			return s_anchor_std > 0 ? s_anchor_std : (fitted ? 0.3 : 1.5);
		}
		double wheel_scale_std = 0.05, wheel_scale_walk = 1e-4;
		/** The effective track width W_e (TrackWidthEstimate), learned with the wheel-radius
		 *  scale from steady turns: prior σ relative to robot.yaml's `effective_track_width`
		 *  (−1: automatic, 0.1 around a calibrated one, 0.5 around track_width without), its
		 *  random walk [1/√s] and a sample's relative spread [-]. It does not feed back
		 *  into the filter (the yaw is the gyro's): wheel odometry uses it. */
		double track_width_std = -1, track_width_walk = 1e-3, track_width_spread = 0.1;
		double trackWidthStd(bool calibrated) const
		{
			return track_width_std > 0 ? track_width_std : (calibrated ? 0.1 : 0.5);
		}
		/** ... and only from samples whose model residual is within this many σ [-], the
		 *  wheel-radius scale (and β below) only while |ψ̇| is at least this [rad/s]. */
		double calibration_max_z = 2.0, calibration_min_yaw_rate = 0.3;
		/** Prior σ of the IMU's mounting pitch β relative to B [rad], learned from v_Bz (5)
		 *  with model_errors (v_Mz = β v_Mx, docs/equations.md "The IMU's mounting pitch");
		 *  0: β = 0, the IMU's axes are B's (robot.yaml has no IMU rotation). An IMU pitched
		 *  0.5° unknown to the filter makes the height drift at 1 % of the forward speed
		 *  (2.6× the 3-D ATE, 2° 10×; docs/results.md). */
		double imu_pitch_std = 0.0;
		/** [rad]: the world frame starts at the first pose, so its yaw is known (almost)
		 *  exactly. */
		double init_yaw_std = 1e-4;
		double init_velocity_std = 0.05;  ///< [m/s]
		/** Initial bias uncertainty, 15-state only: a low-cost MEMS part's turn-on bias
		 *  (0.05 m/s², 0.3 °/s). */
		double init_accel_bias_std = 0.05, init_gyro_bias_std = 0.005;

		void loadFrom(io::YamlSection& p);
		/** The keys that do nothing with `c` (none for slip_aware). */
		static const std::vector<std::string>& inapplicableKeys(Constraints c);
	};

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
	estimation::EkfCore<9> core9_;
	estimation::EkfCore<15> core15_;
	estimation::EkfCore<20> core20_;
	estimation::EkfCore<21> core21_;  ///< the 20 states and the IMU's mounting pitch
	bool initialized_ = false;
	std::size_t steps_ = 0;
	double last_dt_ = 0;
	Eigen::Matrix3d W2_ = Eigen::Matrix3d::Zero();  ///< velocity block of this step's gains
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
	double sd_x_ = 0, sd_y_ = 0;  ///< this step's σ of the constraints' errors [m/s]
	/** The wheels' forward [m/s²] and yaw [rad/s²] accelerations, low-passed, and their
	 *  envelope. */
	Eigen::Vector2d wheel_accel_ = Eigen::Vector2d::Zero(),
	                accel_envelope_ = Eigen::Vector2d::Zero();
	Eigen::Vector2d accel_ref_ = Eigen::Vector2d::Zero();  ///< speeds at accel_ref_t_
	double accel_ref_t_ = -1;
	Eigen::Vector3d innovation_ = Eigen::Vector3d::Constant(estimation::EstimatorState::kNaN);
	Eigen::Vector3d innovation_std_ = Eigen::Vector3d::Constant(estimation::EstimatorState::kNaN);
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
	template <class Core>
	void applyMeasurements(Core& c, double t);
	// The pieces of applyMeasurements (src/slip_aware_ekf_constraints.cpp).
	template <class Core>
	struct ConstraintModel;
	struct WheelStep;
	template <class Core>
	void applyVerticalConstraint(Core& c, const Eigen::Vector3d& lever, bool turning,
	                             const typename Core::Vec& mask, typename Core::Vec& K);
	template <class Core>
	ConstraintModel<Core> forwardModel(const Core& c, const WheelStep& w) const;
	template <class Core>
	ConstraintModel<Core> lateralModel(const Core& c, const WheelStep& w, bool s_law) const;
	/** The v_Bx, v_By updates' R; also sets sd_x_, sd_y_ (this step's σ of e_x, e_y), which
	 *  the gate, the calibration's sample test and the next driveParameters read. */
	template <class Core>
	Eigen::Vector2d constraintVariances(const Core& c, const WheelStep& w, bool s_law);
	template <class Core>
	void updateGate(const Core& c, const MeasurementSet& m, bool vy,
	                const typename Core::Pending& px, const typename Core::Pending& py,
	                const Eigen::Vector2d& R);
	/** Which robot parameters this sample may teach (mask) and the track width's update. */
	template <class Core>
	void selectCalibrationSamples(const Core& c, const MeasurementSet& m, bool vy,
	                              const WheelStep& w, const typename Core::Pending& px,
	                              const typename Core::Pending& py, typename Core::Vec& mask);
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
