// SlipAwareEKF: parameters, the step (prediction (13)–(15), standstill updates) and the start
// (static alignment). The constraints are in slip_aware_ekf_constraints.cpp, the published
// state in slip_aware_ekf_state.cpp.

#include "slip_aware_ekf_layout.h"

#include <skidloc/estimation/slip_aware_ekf.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

IMPLEMENTS_MRPT_OBJECT(SlipAwareEKF, skidloc::Estimator, skidloc)

namespace skidloc
{
using namespace skidloc::estimation;
using kinematics::Euler;

std::map<std::string, std::size_t> SlipAwareEKF::Events::named() const
{
	std::map<std::string, std::size_t> m;
	const auto add = [&](const char* name, std::size_t n)
	{
		if (n) m[name] = n;
	};
	add("calibration_s_samples", calibration_s_samples);
	add("calibration_wheel_samples", calibration_wheel_samples);
	add("filter_resets", filter_resets);
	add("gate_slides", gate_slides);
	add("gate_sliding_samples", gate_sliding_samples);
	add("imu_gaps", imu_gaps);
	add("imu_non_finite", imu_non_finite);
	add("imu_out_of_order", imu_out_of_order);
	add("standstill_periods", standstill_periods);
	add("standstill_rate_rejected", standstill_rate_rejected);
	add("static_alignment", static_alignment);
	add("wheel_data_stale", wheel_data_stale);
	add("wheel_out_of_order", wheel_out_of_order);
	return m;
}

std::map<std::string, std::size_t> SlipAwareEKF::events() const
{
	auto m = events_.named();
	// The turning samples the effective track width learned from: its own count.
	if (const auto n = track_width_.samples()) m["calibration_track_samples"] = n;
	return m;
}

MeasurementSet MeasurementSet::scheme(int n)
{
	MeasurementSet m;
	m.vz = m.vx = true;  // all three schemes: (5) and v_Bx
	m.vx_slip = n >= 2;  // 2, 3: with slip feedback (6)–(7)
	m.vy = n >= 3;       // 3: v_By from Ŝ(γ), (8)–(10)
	return m;
}

MeasurementSet SlipAwareEKF::measurementSet() const
{
	MeasurementSet m;
	switch (params_.constraints)
	{
		case Parameters::Constraints::slip_aware:
			m = MeasurementSet::scheme(params_.scheme);
			m.standstill = params_.standstill_updates;
			m.gated = true;
			break;
		case Parameters::Constraints::no_slip:
			m.vz = m.vx = true;  // no-slip wheel speed
			m.vy_zero = true;    // the nonholonomic "no lateral velocity" constraint
			break;
		case Parameters::Constraints::none:
			break;
	}
	return m;
}

const std::vector<std::string>& SlipAwareEKF::Parameters::inapplicableKeys(Constraints c)
{
	// no_slip: no scheme, no slide gate (so no slide σ), no S_hat(gamma) in v_By, no standstill
	// updates. none: nor any constraint's σ, what the constraints may correct or the online
	// calibration, which learns from them.
	static const std::vector<std::string> none_of_slip_aware = {"scheme",
	                                                            "gate_raise",
	                                                            "gate_clear",
	                                                            "gate_time",
	                                                            "gate_max_time",
	                                                            "gate_holdoff",
	                                                            "slide_error_std",
	                                                            "gate_model_errors",
	                                                            "slide_widens_position",
	                                                            "vy_huber",
	                                                            "s_std",
	                                                            "standstill_updates",
	                                                            "zupt_std",
	                                                            "vx_slip"};
	static const std::vector<std::string> imu_only = []
	{
		auto k = none_of_slip_aware;
		for (const char* x :
		     {"vx_std", "vx_rel", "vy_std", "vz_std", "response_time", "constraint_white_std",
		      "constraints_correct", "online_calibration", "s_anchor_std", "s_anchor_walk",
		      "wheel_scale_std", "wheel_scale_walk", "track_width_std", "track_width_walk",
		      "track_width_spread", "calibration_max_z", "calibration_min_yaw_rate",
		      "imu_pitch_std"})
			k.push_back(x);
		return k;
	}();
	static const std::vector<std::string> all;
	return c == Constraints::none ? imu_only : c == Constraints::no_slip ? none_of_slip_aware : all;
}

namespace
{
void loadConstraintStates(io::YamlSection& p, SlipAwareEKF::Parameters& o)
{
	if (!p.has("constraints_correct")) return;
	const auto names = p.strings(
	    "constraints_correct", {"position", "velocity", "tilt", "yaw", "accel_bias", "gyro_bias"});
	const auto has = [&](const char* n)
	{ return std::find(names.begin(), names.end(), n) != names.end(); };
	o.correct_position = has("position");
	o.correct_velocity = has("velocity");
	o.correct_tilt = has("tilt");
	o.correct_yaw = has("yaw");
	o.correct_accel_bias = has("accel_bias");
	o.correct_gyro_bias = has("gyro_bias");
}
}  // namespace

void SlipAwareEKF::Parameters::loadFrom(io::YamlSection& p)
{
	using io::YamlSection;
	const auto pos = YamlSection::positive(), nonneg = YamlSection::nonNegative();
	const std::vector<std::pair<std::string, Constraints>> constraint_names = {
	    {"slip_aware", Constraints::slip_aware},
	    {"no_slip", Constraints::no_slip},
	    {"none", Constraints::none}};
	constraints = p.choice("constraints", constraints, constraint_names);
	for (const auto& k : inapplicableKeys(constraints))
		if (p.has(k))
			for (const auto& [name, c] : constraint_names)
				if (c == constraints) p.fail(k, "has no effect with constraints: " + name);
	scheme = static_cast<int>(p.integer("scheme", scheme, YamlSection::between(1, 3)));
	estimate_biases = p.boolean("estimate_biases", estimate_biases);
	model_errors = p.boolean("model_errors", model_errors);
	if (model_errors && !estimate_biases)
		p.fail("model_errors", "needs estimate_biases: true (the 20-state filter)");
	model_error_time = p.number("model_error_time", model_error_time, pos);
	constraint_white_std = p.number("constraint_white_std", constraint_white_std, pos);
	slide_error_std = p.number("slide_error_std", slide_error_std, pos);
	gate_model_errors = p.boolean("gate_model_errors", gate_model_errors);
	slide_widens_position = p.boolean("slide_widens_position", slide_widens_position);
	imu.accel_noise_density = p.number("accel_noise_density", imu.accel_noise_density, pos);
	imu.gyro_noise_density = p.number("gyro_noise_density", imu.gyro_noise_density, pos);
	imu.accel_bias_walk = p.number("accel_bias_walk", imu.accel_bias_walk, nonneg);
	imu.gyro_bias_walk = p.number("gyro_bias_walk", imu.gyro_bias_walk, nonneg);
	vx_std = p.number("vx_std", vx_std, pos);
	vx_rel = p.number("vx_rel", vx_rel, nonneg);
	vy_std = p.number("vy_std", vy_std, pos);
	s_std = p.number("s_std", s_std, nonneg);
	vy_huber = p.number("vy_huber", vy_huber, nonneg);
	response_time = p.number("response_time", response_time, nonneg);
	vz_std = p.number("vz_std", vz_std, pos);
	gate.raise = p.number("gate_raise", gate.raise, nonneg);
	gate.clear = p.number("gate_clear", gate.clear, nonneg);
	gate.time_constant = p.number("gate_time", gate.time_constant, nonneg);
	gate.max_duration = p.number("gate_max_time", gate.max_duration, pos);
	gate.holdoff = p.number("gate_holdoff", gate.holdoff, nonneg);
	if (gate.raise > 0 && gate.clear > gate.raise)
		p.fail("gate_clear", "must not exceed gate_raise");
	vx_slip =
	    p.choice("vx_slip", vx_slip,
	             {{"true", VxSlip::always}, {"false", VxSlip::never}, {"auto", VxSlip::automatic}});
	slip_time_constant = p.number("slip_time_constant", slip_time_constant, nonneg);
	min_rim_speed = p.number("min_rim_speed", min_rim_speed, pos);
	s_min_yaw_rate = p.number("s_min_yaw_rate", s_min_yaw_rate, pos);
	wheel_timeout = p.number("wheel_timeout", wheel_timeout, pos);
	max_gap = p.number("max_gap", max_gap, pos);
	alignment_time = p.number("alignment_time", alignment_time, nonneg);
	const std::string stamp = p.string("imu_timestamp", imu_timestamp_end ? "end" : "start");
	if (stamp != "end" && stamp != "start")
		p.fail("imu_timestamp", "must be 'end' or 'start', got '" + stamp + "'");
	imu_timestamp_end = stamp == "end";
	standstill_updates = p.boolean("standstill_updates", standstill_updates);
	standstill_settle = p.number("standstill_settle", standstill_settle, nonneg);
	zupt_std = p.number("zupt_std", zupt_std, pos);
	loadConstraintStates(p, *this);
	online_calibration = p.choice("online_calibration", online_calibration,
	                              {{"true", Calibration::on},
	                               {"on", Calibration::on},
	                               {"false", Calibration::off},
	                               {"off", Calibration::off},
	                               {"auto", Calibration::automatic}});
	if (p.has("s_anchor_std")) s_anchor_std = p.number("s_anchor_std", pos);
	s_anchor_walk = p.number("s_anchor_walk", s_anchor_walk, nonneg);
	wheel_scale_std = p.number("wheel_scale_std", wheel_scale_std, pos);
	wheel_scale_walk = p.number("wheel_scale_walk", wheel_scale_walk, nonneg);
	if (p.has("track_width_std")) track_width_std = p.number("track_width_std", pos);
	track_width_walk = p.number("track_width_walk", track_width_walk, nonneg);
	track_width_spread = p.number("track_width_spread", track_width_spread, pos);
	imu_pitch_std = p.number("imu_pitch_std", imu_pitch_std, nonneg);
	if (imu_pitch_std > 0 && !model_errors)
		p.fail("imu_pitch_std", "needs model_errors: true (a state of the 20-state filter)");
	for (const char* key : {"track_width_std", "track_width_walk", "track_width_spread"})
		if (p.has(key) && !model_errors)
			p.fail(key,
			       "needs model_errors: true (learned with the 20-state filter's wheel scale)");
	for (const auto& [key, on] : {std::pair{"gate_model_errors", gate_model_errors},
	                              std::pair{"slide_widens_position", slide_widens_position}})
		if (on && !model_errors)
			p.fail(key, "needs model_errors: true (the 20-state filter's e_x, e_y)");
	calibration_max_z = p.number("calibration_max_z", calibration_max_z, pos);
	calibration_min_yaw_rate =
	    p.number("calibration_min_yaw_rate", calibration_min_yaw_rate, nonneg);
	init_yaw_std = p.number("init_yaw_std", init_yaw_std, pos);
	init_velocity_std = p.number("init_velocity_std", init_velocity_std, pos);
	init_accel_bias_std = p.number("init_accel_bias_std", init_accel_bias_std, pos);
	init_gyro_bias_std = p.number("init_gyro_bias_std", init_gyro_bias_std, pos);
	p.rejectUnknownKeys();
}

void SlipAwareEKF::initialize(const io::RobotConfig& robot, io::YamlSection& params)
{
	params_.loadFrom(params);
	robot_ = robot;
	// `auto`: the wheel-radius scale is always learned (tyres wear, pressure varies), Ŝ(γ) only
	// when nobody fitted (10) to this robot.
	using Cal = Parameters::Calibration;
	const auto mode = params_.online_calibration;
	calibrating_s_ = params_.model_errors &&
	                 (mode == Cal::on || (mode == Cal::automatic && !robot.s_model_fitted));
	calibrating_wheels_ = params_.model_errors && mode != Cal::off;
	s_anchor_std_ = params_.sAnchorStd(robot.s_model_fitted);
	StandstillDetector::Parameters sp;
	sp.settle_time = params_.standstill_settle;
	sp.wheel_timeout = params_.wheel_timeout;
	standstill_ = StandstillDetector(sp);
	alignment_ = StaticAlignment(params_.alignment_time, 10);
	gate_ = ConstraintGate(params_.gate);
	TrackWidthEstimate::Parameters tp;
	const bool calibrated = robot.effective_track_width > 0;
	tp.prior_std = params_.trackWidthStd(calibrated);
	tp.walk = params_.track_width_walk;
	tp.spread = params_.track_width_spread;
	tp.correlation_time = params_.model_error_time;
	track_width_ = TrackWidthEstimate(robot.yawTrackWidth(), tp);
}

bool SlipAwareEKF::onWheelSpeeds(const WheelSpeedSample& s)
{
	if (wheels_ && s.t <= wheels_->t)
	{
		++events_.wheel_out_of_order;
		return false;
	}
	if (wheels_ && s.t - wheels_->t <= params_.wheel_timeout)
	{
		// The wheels' forward and yaw accelerations over the last 0.1 s or more (single
		// readings of a coarse encoder jump by a tick), and their envelope decaying with
		// response_time: a body lagging the wheels by T keeps an error of a·T·e^(−t/T) after a
		// ramp of a ends.
		const double r = robot_.wheel_radius, W = robot_.track_width;
		const Eigen::Vector2d speed(0.5 * r * (s.omega_l + s.omega_r),
		                            r * (s.omega_r - s.omega_l) / W);
		const double span = s.t - accel_ref_t_;
		if (accel_ref_t_ < 0 || span > 0.5)
			accel_ref_t_ = s.t, accel_ref_ = speed;
		else if (span >= 0.1)
		{
			wheel_accel_ = (speed - accel_ref_) / span;
			accel_ref_t_ = s.t, accel_ref_ = speed;
		}
		const double decay =
		    params_.response_time > 0 ? std::exp(-(s.t - wheels_->t) / params_.response_time) : 0;
		accel_envelope_ = (decay * accel_envelope_).cwiseMax(wheel_accel_.cwiseAbs());
	}
	wheels_ = s;
	standstill_.onWheels(s);
	return false;
}

bool SlipAwareEKF::wheelsFresh(double t) const
{
	return wheels_ && std::abs(t - wheels_->t) <= params_.wheel_timeout;
}

bool SlipAwareEKF::onImu(const ImuSample& s)
{
	if (!s.accel_body.allFinite() || !s.gyro_body.allFinite() || !std::isfinite(s.t))
	{
		++events_.imu_non_finite;
		return false;
	}
	if (initialized_ && s.t <= t_)
	{
		++events_.imu_out_of_order;
		return false;
	}
	if (!params_.estimate_biases) return step(core9_, s);
	if (!params_.model_errors) return step(core15_, s);
	return params_.imu_pitch_std > 0 ? step(core21_, s) : step(core20_, s);
}

EstimatorState SlipAwareEKF::state() const
{
	if (!params_.estimate_biases) return stateOf(core9_);
	if (!params_.model_errors) return stateOf(core15_);
	return params_.imu_pitch_std > 0 ? stateOf(core21_) : stateOf(core20_);
}

Eigen::MatrixXd SlipAwareEKF::covariance() const
{
	if (!params_.estimate_biases) return core9_.P;
	if (!params_.model_errors) return core15_.P;
	return params_.imu_pitch_std > 0 ? Eigen::MatrixXd(core21_.P) : Eigen::MatrixXd(core20_.P);
}

template <class Core>
void SlipAwareEKF::start(Core& c, const ImuSample& s, bool aligned)
{
	// Level from gravity, yaw 0, G at the origin (the world frame starts at the first pose).
	const Eigen::Vector3d a = aligned ? alignment_.meanAccel() : s.accel_body;
	const Euler th(std::atan2(a.y(), a.z()), std::atan2(-a.x(), std::hypot(a.y(), a.z())), 0.0);
	// Learned robot parameters survive a restart (the alignment, a reset); the first start
	// takes robot.yaml's values.
	constexpr int np = Core::kParameters;
	Eigen::Matrix<double, np, 1> px;
	Eigen::Matrix<double, np, np> pP;
	if constexpr (kRobust<Core>)
	{
		if (initialized_)
			px = c.x.template tail<np>(), pP = c.P.template bottomRightCorner<np, np>();
		else
		{
			// Learning S without a fitted law, the start is a constant S (an ICR offset, the
			// kinematic model's view) at the paper's S(±1); held fixed, the law is robot.yaml's.
			const auto an = kinematics::SAnchors::calibrationStart(
			    robot_.s_model, robot_.s_model_fitted || !calibrating_s_);
			px.setZero();
			px.template head<3>() << std::log(an.s0), std::log(an.s1), 1.0;
			pP.setZero();
			if (calibrating_s_) pP(0, 0) = pP(1, 1) = std::pow(s_anchor_std_, 2);
			if (calibrating_wheels_) pP(2, 2) = std::pow(params_.wheel_scale_std, 2);
			if constexpr (kMounting<Core>)
				pP(kImuPitch - kX, kImuPitch - kX) = std::pow(params_.imu_pitch_std, 2);
		}
		// e_x, e_y start afresh (the constraints' errors of the new start, set below): zero
		// value and no correlation with the parameters, which would otherwise be left from
		// before the restart without the variances they belonged to (a non-PSD P).
		px.template segment<2>(kEx - kX).setZero();
		pP.template middleRows<2>(kEx - kX).setZero();
		pP.template middleCols<2>(kEx - kX).setZero();
	}
	c.x.setZero();
	c.x.template segment<3>(kTh) = th;
	c.x.template segment<3>(kP) = kinematics::rotationBodyToInertial(th) * robot_.imu_position;
	c.P.setZero();
	c.P.diagonal().template segment<3>(kP).setConstant(1e-6);
	c.P.diagonal().template segment<3>(kV).setConstant(std::pow(params_.init_velocity_std, 2));
	c.P(kTh + 2, kTh + 2) = std::pow(params_.init_yaw_std, 2);
	// At rest the accelerometer reads f = C_B^Iᵀ (0, 0, g) + b_a: levelling from the mean
	// takes the horizontal bias for tilt, δθ = b_ax/g, δφ = −b_ay/g, so tilt and bias errors
	// are correlated, and what the filter integrates, b_a − g·tilt, is known to the mean's
	// white noise (docs/equations.md, "Static alignment").
	const double T = aligned ? std::max(params_.alignment_time, 1e-3) : 0.0;
	const double sn2 = aligned ? std::pow(params_.imu.accel_noise_density, 2) / T : 0.0;
	const double sb2 = Core::kBiases ? std::pow(params_.init_accel_bias_std, 2) : 0.0;
	const double tilt2 = aligned ? (sb2 + sn2) / (kGravity * kGravity) : std::pow(0.02, 2);
	c.P(kTh, kTh) = c.P(kTh + 1, kTh + 1) = std::max(tilt2, 1e-10);
	if constexpr (Core::kBiases)
	{
		c.P.diagonal().template segment<3>(kBa).setConstant(sb2);
		c.P.diagonal().template segment<3>(kBg).setConstant(
		    std::pow(params_.init_gyro_bias_std, 2));
		if (aligned)
		{
			c.P(kTh + 1, kBa) = c.P(kBa, kTh + 1) = sb2 / kGravity;   // pitch, b_ax
			c.P(kTh, kBa + 1) = c.P(kBa + 1, kTh) = -sb2 / kGravity;  // roll, b_ay
			c.x[kBa + 2] = a.norm() - kGravity;                       // b_az (g known to ±0.03)
			c.P(kBa + 2, kBa + 2) = std::min(sb2, sn2 + std::pow(0.03, 2));
			// The mean rate at rest is the gyro bias, known to the white noise over the
			// alignment.
			c.x.template segment<3>(kBg) = alignment_.meanGyro();
			const double sg2 = std::pow(params_.imu.gyro_noise_density, 2) / T;
			c.P.diagonal().template segment<3>(kBg).setConstant(
			    std::min(sg2, std::pow(params_.init_gyro_bias_std, 2)));
		}
	}
	else if (aligned)
		gyro_offset_ = alignment_.meanGyro();
	if constexpr (kRobust<Core>)
	{
		c.x.template tail<np>() = px;
		c.P.template bottomRightCorner<np, np>() = pP;
		c.P(kEx, kEx) = std::pow(params_.vx_std, 2);
		c.P(kEy, kEy) = std::pow(params_.vy_std, 2);
	}
}

template <class Core>
void SlipAwareEKF::driveParameters(Core& c, double dt) const
{
	if constexpr (kRobust<Core>)
	{
		// The robot's parameters drift slowly (ground, load, tyre wear): random walks.
		if (calibrating_s_)
		{
			const double qs = std::pow(params_.s_anchor_walk, 2) * dt;
			c.P(kS0, kS0) += qs;
			c.P(kS1, kS1) += qs;
		}
		if (calibrating_wheels_)
			c.P(kWheelScale, kWheelScale) += std::pow(params_.wheel_scale_walk, 2) * dt;
		// The constraints' errors: first-order Markov, e ← φe + w, stationary σ of this
		// step's conditions (slide_error_std while the gate reports a slide).
		const double phi = std::exp(-dt / params_.model_error_time);
		const bool widen = was_sliding_ && !params_.slide_widens_position;
		const double sx = widen ? params_.slide_error_std : sd_x_;
		const double sy = widen ? params_.slide_error_std : sd_y_;
		for (const auto& [k, sd] : {std::pair{kEx, sx}, std::pair{kEy, sy}})
		{
			c.x[k] *= phi;
			c.P.row(k) *= phi;
			c.P.col(k) *= phi;
			c.P(k, k) += sd * sd * (1 - phi * phi);
		}
	}
}

template <class Core>
bool SlipAwareEKF::step(Core& c, const ImuSample& s)
{
	if (!initialized_) start(c, s, false), initialized_ = true;
	// Static alignment: average the IMU while the wheels stand still at the start, then
	// restart level, with the gyro bias removed, at the origin.
	if (alignment_.active() && alignment_.add(s, standstill_))
		start(c, s, true), ++events_.static_alignment;

	const double dt = s.t - t_;
	last_dt_ = t_ > 0 ? dt : 0.0;
	const auto backup_x = c.x;
	const auto backup_P = c.P;
	if (t_ > 0 && dt > params_.max_gap)
	{
		// No IMU for a while: the motion in between is unknown. Keep the estimate, inflate
		// the velocity and attitude uncertainty, and say so.
		++events_.imu_gaps;
		c.P.template block<3, 3>(kV, kV).diagonal().array() += 1.0;
		c.P.template block<3, 3>(kTh, kTh).diagonal().array() += 1e-3 * dt;
	}
	else if (t_ > 0)
	{
		// (13): X(k) = X(k−1) + ΔT f(X(k−1), u(k−1)). The sample that describes
		// (t_{k−1}, t_k]: with `imu_timestamp: end` (a MEMS part's mean over the interval
		// ending at its stamp, as the simulator writes) the new one, with the attitude at
		// the middle of the interval; with `start` the previous one, as printed in (13).
		const bool end = params_.imu_timestamp_end;
		c.predict(end ? s.accel_body : last_acc_, (end ? s.gyro_body : last_gyro_) - gyro_offset_,
		          dt, params_.imu, end);
		driveParameters(c, dt);
		// A slide the 20-state filter keeps its constraints through (slide_widens_position)
		// moves the body at up to slide_error_std beyond them, one way for the slide's
		// length: its position error grows as slide_error_std times the slide's age. Nothing
		// measures the position, so its variance is all this changes (docs/equations.md,
		// "The slide gate").
		if constexpr (kRobust<Core>)
			if (was_sliding_ && params_.slide_widens_position)
			{
				const double s2 = std::pow(params_.slide_error_std, 2),
				             q = s2 * (std::pow(slide_age_ + dt, 2) - std::pow(slide_age_, 2));
				c.P(kP, kP) += q;
				c.P(kP + 1, kP + 1) += q;
			}
		slide_age_ = was_sliding_ ? slide_age_ + dt : 0.0;
		if (calibrating_wheels_) track_width_.predict(dt);
	}
	last_acc_ = s.accel_body;
	last_gyro_ = s.gyro_body;
	// The body's rate about its own axes. (3), (6) and (8) are rigid-body relations in the
	// plane of the ground, so their ψ̇ is ω_z, which equals the Euler rate (4e) on level
	// ground (docs/equations.md, "Body velocities at the IMU").
	omega_ = s.gyro_body - gyro_offset_ - c.gyroBias();
	yaw_rate_ = omega_.z();
	t_ = s.t;

	applyMeasurements(c, s.t);
	if (measurementSet().standstill && !alignment_.active()) applyStandstill(c, s.t, s, last_dt_);
	// A cheap check every step (finite, positive variances; a parameter held fixed has
	// zero), the full test of positive semi-definiteness every 32 steps.
	const bool cheap_ok = c.x.allFinite() && c.P.allFinite() &&
	                      (c.P.diagonal().template head<9>().array() > 0).all() &&
	                      (c.P.diagonal().array() >= 0).all();
	if (!cheap_ok || (++steps_ % 32 == 0 && !c.healthy()))
	{
		++events_.filter_resets;
		c.x = backup_x;
		c.P = backup_P;
		c.P.diagonal().template segment<3>(kV).array() += std::pow(params_.init_velocity_std, 2);
		c.P = 0.5 * (c.P + c.P.transpose()).eval();
		if (!c.healthy()) start(c, s, false);
	}
	updateSlips(c, dt > 0 && dt <= params_.max_gap ? dt : 0.0);
	return true;
}

template <class Core>
void SlipAwareEKF::applyStandstill(Core& c, double t, const ImuSample& s, double dt)
{
	const bool still = standstill_.still(t);
	if (still && !was_still_) ++events_.standstill_periods;
	was_still_ = still;
	if (!still) return;
	// Rest needs the IMU's word too: the body may still settle after the wheels stop (or be
	// carried). A rate beyond what the bias estimate and the noise allow is no standstill.
	if constexpr (Core::kBiases)
	{
		if (dt <= 0) return;
		const double Rg = std::pow(params_.imu.gyro_noise_density, 2) / dt;
		for (int i = 0; i < 3; ++i)
		{
			const int k = kBg + i;
			if (std::abs(s.gyro_body[i] - c.x[k]) > 5.0 * std::sqrt(c.P(k, k) + Rg))
			{
				++events_.standstill_rate_rejected;
				return;
			}
		}
	}
	// Zero velocity: the IMU point is at rest (a measurement, unlike the constraints: every
	// state may move).
	const double R = params_.zupt_std * params_.zupt_std;
	for (int i = 0; i < 3; ++i) c.updateState(kV + i, 0.0, R);
	if constexpr (Core::kBiases)
	{
		// Zero rate: at rest the gyro reads its bias plus white noise of variance σ²/ΔT.
		const double Rg = std::pow(params_.imu.gyro_noise_density, 2) / dt;
		for (int i = 0; i < 3; ++i) c.updateState(kBg + i, s.gyro_body[i], Rg);
		omega_ = s.gyro_body - c.gyroBias();
		yaw_rate_ = omega_.z();
	}
}

}  // namespace skidloc
