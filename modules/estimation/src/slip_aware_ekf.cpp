// SlipAwareEKF: the step (prediction (13)–(15), standstill updates, the health check) and the
// start (static alignment). Its parameters are in slip_aware_ekf_parameters.cpp, the
// constraints in slip_aware_ekf_constraints.cpp, the published state in slip_aware_ekf_state.cpp.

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

void SlipAwareEKF::initialize(const io::RobotConfig& robot, io::YamlSection& params)
{
	params_.loadFrom(params);
	robot_ = robot;
	if (!params_.estimate_biases)
		core_.emplace<EkfCore<9>>();
	else if (!params_.model_errors)
		core_.emplace<EkfCore<15>>();
	else if (params_.imu_pitch_std > 0)
		core_.emplace<EkfCore<21>>();
	else
		core_.emplace<EkfCore<20>>();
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
	noise_ = params_.imu;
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
	if (wheels_ && s.t - wheels_->t <= kMaxWheelInterval)
	{
		// The data's own wheel rate: a reading stays fresh for a few of its intervals (a
		// robot logging its wheels at 8 Hz is not without wheels between readings).
		const double gap = s.t - wheels_->t;
		wheel_interval_ =
		    wheel_interval_ > 0 ? wheel_interval_ + 0.1 * (gap - wheel_interval_) : gap;
	}
	if (wheels_ && s.t - wheels_->t <= wheelTimeout())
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
	return wheels_ && std::abs(t - wheels_->t) <= wheelTimeout();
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
	return std::visit([&](auto& core) { return step(core, s); }, core_);
}

EstimatorState SlipAwareEKF::state() const
{
	return std::visit([&](const auto& core) { return stateOf(core); }, core_);
}

Eigen::MatrixXd SlipAwareEKF::covariance() const
{
	return std::visit([](const auto& core) { return Eigen::MatrixXd(core.P); }, core_);
}

template <class Core>
std::pair<typename Core::ParameterVec, typename Core::ParameterMat> SlipAwareEKF::parameterStart(
    const Core& c) const
{
	// Learned robot parameters survive a restart (the alignment, a reset); the first start
	// takes robot.yaml's values.
	constexpr int np = Core::kParameters;
	typename Core::ParameterVec px;
	typename Core::ParameterMat pP;
	if constexpr (kCalibrating<Core>)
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
	return {px, pP};
}

template <class Core>
void SlipAwareEKF::start(Core& c, const ImuSample& s, bool aligned)
{
	// Level from gravity, yaw 0, G at the origin (the world frame starts at the first pose).
	const Eigen::Vector3d a = aligned ? alignment_.meanAccel() : s.accel_body;
	const Euler th(std::atan2(a.y(), a.z()), std::atan2(-a.x(), std::hypot(a.y(), a.z())), 0.0);
	const auto [px, pP] = parameterStart(c);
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
	// The means are known to the configured noise over T, or to the samples' own scatter
	// where that is clearly larger (imu_noise_from_data: a noisier IMU than configured).
	const auto known = [&](double density, double scatter)
	{
		const double configured = density * density / T;
		constexpr double r2 = ImuNoiseMeter::kRatio * ImuNoiseMeter::kRatio;
		return params_.imu_noise_from_data && scatter > r2 * configured ? scatter : configured;
	};
	const double sn2 =
	    aligned ? known(noise_.accel_noise_density, alignment_.accelMeanVariance()) : 0.0;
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
			const double sg2 = known(noise_.gyro_noise_density, alignment_.gyroMeanVariance());
			c.P.diagonal().template segment<3>(kBg).setConstant(
			    std::min(sg2, std::pow(params_.init_gyro_bias_std, 2)));
		}
	}
	else if (aligned)
		gyro_offset_ = alignment_.meanGyro();
	if constexpr (kCalibrating<Core>)
	{
		constexpr int np = Core::kParameters;
		c.x.template tail<np>() = px;
		c.P.template bottomRightCorner<np, np>() = pP;
		c.P(kEx, kEx) = std::pow(params_.vx_std, 2);
		c.P(kEy, kEy) = std::pow(params_.vy_std, 2);
	}
}

template <class Core>
void SlipAwareEKF::driveParameters(Core& c, double dt) const
{
	if constexpr (kCalibrating<Core>)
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
		const double sx = widen ? params_.slide_error_std : error_sd_.x();
		const double sy = widen ? params_.slide_error_std : error_sd_.y();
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
void SlipAwareEKF::propagate(Core& c, const ImuSample& s, double dt)
{
	// (13): X(k) = X(k−1) + ΔT f(X(k−1), u(k−1)). The sample that describes
	// (t_{k−1}, t_k]: with `imu_timestamp: end` (a MEMS part's mean over the interval
	// ending at its stamp, as the simulator writes) the new one, with the attitude at
	// the middle of the interval; with `start` the previous one, as printed in (13).
	const bool end = params_.imu_timestamp_end;
	c.predict(end ? s.accel_body : last_acc_, (end ? s.gyro_body : last_gyro_) - gyro_offset_, dt,
	          noise_, end);
	driveParameters(c, dt);
	// A slide the 20-state filter keeps its constraints through (slide_widens_position)
	// moves the body at up to slide_error_std beyond them, one way for the slide's
	// length: its position error grows as slide_error_std times the slide's age. Nothing
	// measures the position, so its variance is all this changes (docs/equations.md,
	// "The slide gate").
	if constexpr (kCalibrating<Core>)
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

void SlipAwareEKF::measureNoise(const ImuSample& s, double dt)
{
	// Across a gap the samples' difference is motion, not noise.
	if (dt > params_.max_gap) noise_meter_.restart();
	noise_meter_.add(s.gyro_body, s.accel_body, dt);
	noise_ = noise_meter_.effective(params_.imu);
}

template <class Core>
bool SlipAwareEKF::step(Core& c, const ImuSample& s)
{
	if (!initialized_) start(c, s, false), initialized_ = true;
	if (params_.imu_noise_from_data) measureNoise(s, t_ > 0 ? s.t - t_ : 0.0);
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
		propagate(c, s, dt);
	last_acc_ = s.accel_body;
	last_gyro_ = s.gyro_body;
	// The body's rate about its own axes. (3), (6) and (8) are rigid-body relations in the
	// plane of the ground, so their ψ̇ is ω_z, which equals the Euler rate (4e) on level
	// ground (docs/equations.md, "Body velocities at the IMU").
	omega_ = s.gyro_body - gyro_offset_ - c.gyroBias();
	yaw_rate_ = omega_.z();
	t_ = s.t;

	report_ = applyMeasurements(c, s.t);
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
		const double Rg = std::pow(noise_.gyro_noise_density, 2) / dt;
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
		const double Rg = std::pow(noise_.gyro_noise_density, 2) / dt;
		for (int i = 0; i < 3; ++i) c.updateState(kBg + i, s.gyro_body[i], Rg);
		omega_ = s.gyro_body - c.gyroBias();
		yaw_rate_ = omega_.z();
	}
}

}  // namespace skidloc
