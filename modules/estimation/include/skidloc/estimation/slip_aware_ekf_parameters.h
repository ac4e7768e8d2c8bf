#pragma once
// SlipAwareEKF's parameters (`estimator: {class_name: skidloc::SlipAwareEKF, params: {...}}`):
// which constraints and state layout, the noise of the IMU and of the constraints, the slide
// gate, the standstill updates and the online calibration. Every key with its unit is in
// config/skidloc.yaml; loadFrom() reads and checks them.

#include <skidloc/estimation/constraint_gate.h>
#include <skidloc/estimation/ekf_core.h>

#include <string>
#include <vector>

namespace skidloc::io
{
class YamlSection;
}

namespace skidloc
{
struct SlipAwareEkfParameters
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
}  // namespace skidloc
