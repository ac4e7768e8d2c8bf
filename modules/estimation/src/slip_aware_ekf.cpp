#include <skidloc/estimation/slip_aware_ekf.h>
#include <skidloc/kinematics/body_velocity.h>
#include <skidloc/kinematics/icr.h>
#include <skidloc/kinematics/s_model.h>
#include <skidloc/kinematics/wheel_slip.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

IMPLEMENTS_MRPT_OBJECT(SlipAwareEKF, skidloc::Estimator, skidloc)

namespace skidloc
{
using estimation::EstimatorState;
using namespace skidloc::kinematics;

MeasurementSet MeasurementSet::scheme(int n)
{
	MeasurementSet m;
	m.vz = m.vx = true;  // all three schemes: (5) and v_Bx
	m.vx_slip = n >= 2;  // 2, 3: with slip feedback (6)–(7)
	m.vy = n >= 3;       // 3: v_By from Ŝ(γ), (8)–(10)
	return m;
}

void SlipAwareEKF::Parameters::loadFrom(io::YamlSection& p)
{
	using io::YamlSection;
	const auto pos = YamlSection::positive(), nonneg = YamlSection::nonNegative();
	scheme = static_cast<int>(p.integer("scheme", scheme, YamlSection::between(1, 3)));
	estimate_biases = p.boolean("estimate_biases", estimate_biases);
	imu.accel_noise_density = p.number("accel_noise_density", imu.accel_noise_density, pos);
	imu.gyro_noise_density = p.number("gyro_noise_density", imu.gyro_noise_density, pos);
	imu.accel_bias_walk = p.number("accel_bias_walk", imu.accel_bias_walk, nonneg);
	imu.gyro_bias_walk = p.number("gyro_bias_walk", imu.gyro_bias_walk, nonneg);
	vx_std = p.number("vx_std", vx_std, pos);
	vx_rel = p.number("vx_rel", vx_rel, nonneg);
	vy_std = p.number("vy_std", vy_std, pos);
	s_std = p.number("s_std", s_std, nonneg);
	vy_huber = p.number("vy_huber", vy_huber, nonneg);
	vz_std = p.number("vz_std", vz_std, pos);
	slip_time_constant = p.number("slip_time_constant", slip_time_constant, nonneg);
	min_rim_speed = p.number("min_rim_speed", min_rim_speed, pos);
	s_min_yaw_rate = p.number("s_min_yaw_rate", s_min_yaw_rate, pos);
	wheel_timeout = p.number("wheel_timeout", wheel_timeout, pos);
	max_gap = p.number("max_gap", max_gap, pos);
	alignment_time = p.number("alignment_time", alignment_time, nonneg);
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
}

void SlipAwareEKF::setScheme(int scheme)
{
	if (scheme < 1 || scheme > 3)
		throw std::invalid_argument("scheme must be 1, 2 or 3, got " + std::to_string(scheme));
	params_.scheme = scheme;
}

bool SlipAwareEKF::onWheelSpeeds(const estimation::WheelSpeedSample& s)
{
	if (wheels_ && s.t <= wheels_->t)
	{
		++events_["wheel_out_of_order"];
		return false;
	}
	wheels_ = s;
	return false;
}

bool SlipAwareEKF::wheelsFresh(double t) const
{
	return wheels_ && std::abs(t - wheels_->t) <= params_.wheel_timeout;
}

bool SlipAwareEKF::standingStill() const
{
	return wheels_ && std::abs(wheels_->omega_l) < 1e-3 && std::abs(wheels_->omega_r) < 1e-3;
}

bool SlipAwareEKF::onImu(const estimation::ImuSample& s)
{
	if (!s.accel_body.allFinite() || !s.gyro_body.allFinite() || !std::isfinite(s.t))
	{
		++events_["imu_non_finite"];
		return false;
	}
	if (initialized_ && s.t <= t_)
	{
		++events_["imu_out_of_order"];
		return false;
	}
	return params_.estimate_biases ? step(core15_, s) : step(core9_, s);
}

template <class Core>
void SlipAwareEKF::start(Core& c, const estimation::ImuSample& s)
{
	// Level from gravity, yaw 0, G at the origin (the world frame starts at the first pose).
	const Eigen::Vector3d a = align_n_ > 0 ? Eigen::Vector3d(align_acc_ / align_n_) : s.accel_body;
	const Euler th(std::atan2(a.y(), a.z()), std::atan2(-a.x(), std::hypot(a.y(), a.z())), 0.0);
	c.x.setZero();
	c.x.template segment<3>(estimation::kTh) = th;
	c.x.template segment<3>(estimation::kP) = rotationBodyToInertial(th) * robot_.imu_position;
	c.P.setZero();
	c.P.diagonal().template segment<3>(estimation::kP).setConstant(1e-6);
	c.P.diagonal()
	    .template segment<3>(estimation::kV)
	    .setConstant(std::pow(params_.init_velocity_std, 2));
	c.P.diagonal().template segment<2>(estimation::kTh).setConstant(std::pow(0.02, 2));
	c.P(estimation::kTh + 2, estimation::kTh + 2) = std::pow(params_.init_yaw_std, 2);
	if constexpr (Core::kBiases)
	{
		c.P.diagonal()
		    .template segment<3>(estimation::kBa)
		    .setConstant(std::pow(params_.init_accel_bias_std, 2));
		c.P.diagonal()
		    .template segment<3>(estimation::kBg)
		    .setConstant(std::pow(params_.init_gyro_bias_std, 2));
		if (align_n_ > 0) c.x.template segment<3>(estimation::kBg) = align_gyro_ / align_n_;
	}
	else if (align_n_ > 0)
		gyro_offset_ = align_gyro_ / align_n_;
}

template <class Core>
bool SlipAwareEKF::step(Core& c, const estimation::ImuSample& s)
{
	if (!initialized_)
	{
		start(c, s);
		initialized_ = true;
		align_start_ = s.t;
	}
	else if (align_start_ >= 0)
	{
		// Static alignment: average the IMU while the wheels stand still at the start, then
		// restart level, with the gyro offset removed, at the origin.
		const bool still = standingStill();
		if (still && s.t - align_start_ <= params_.alignment_time)
		{
			align_acc_ += s.accel_body;
			align_gyro_ += s.gyro_body;
			++align_n_;
		}
		else
		{
			// Done: the alignment time is over, or the robot started moving.
			if (align_n_ >= 10) start(c, s), ++events_["static_alignment"];
			align_start_ = -1;
		}
	}

	const double dt = s.t - t_;
	last_dt_ = t_ > 0 ? dt : 0.0;
	const auto backup_x = c.x;
	const auto backup_P = c.P;
	if (t_ > 0 && dt > params_.max_gap)
	{
		// No IMU for a while: the motion in between is unknown. Keep the estimate, inflate
		// the velocity and attitude uncertainty, and say so.
		++events_["imu_gaps"];
		c.P.template block<3, 3>(estimation::kV, estimation::kV).diagonal().array() += 1.0;
		c.P.template block<3, 3>(estimation::kTh, estimation::kTh).diagonal().array() += 1e-3 * dt;
	}
	else if (t_ > 0)
	{
		// (13): X(k) = X(k−1) + ΔT f(X(k−1), u(k−1)), with the previous IMU sample.
		c.predict(last_acc_, last_gyro_ - gyro_offset_, dt, params_.imu);
	}
	last_acc_ = s.accel_body;
	last_gyro_ = s.gyro_body;
	const Eigen::Vector3d w = s.gyro_body - gyro_offset_ - c.gyroBias();
	yaw_rate_ = eulerRates(c.trig(), w)[2];  // (4e)
	t_ = s.t;

	applyMeasurements(c, s.t);
	// A cheap check every step (finite, positive variances), the full Cholesky test of
	// positive definiteness every 32 steps.
	const bool cheap_ok = c.x.allFinite() && c.P.allFinite() && (c.P.diagonal().array() > 0).all();
	if (!cheap_ok || (++steps_ % 32 == 0 && !c.healthy()))
	{
		++events_["filter_resets"];
		c.x = backup_x;
		c.P = backup_P;
		c.P.diagonal().template segment<3>(estimation::kV).array() +=
		    std::pow(params_.init_velocity_std, 2);
		c.P = 0.5 * (c.P + c.P.transpose()).eval();
		if (!c.healthy()) start(c, s);
	}
	updateSlips(c, dt > 0 && dt <= params_.max_gap ? dt : 0.0);
	return true;
}

template <class Core>
void SlipAwareEKF::applyMeasurements(Core& c, double t)
{
	const MeasurementSet m = measurementSet();
	innovation_.setConstant(EstimatorState::kNaN);
	W2_.setZero();
	typename Core::Vec K;
	const auto keep = [&](int axis) { W2_.col(axis) = K.template segment<3>(estimation::kV); };
	if (m.vz)
	{
		innovation_.z() =
		    c.updateBodyVelocity(2, imuVerticalVelocity(), std::pow(params_.vz_std, 2), &K);  // (5)
		keep(2);
	}
	if (!wheelsFresh(t))
	{
		if (wheels_) ++events_["wheel_data_stale"];
		return;
	}
	const auto& wh = *wheels_;
	const Eigen::Vector3d& M = robot_.imu_position;
	if (m.vx)
	{
		const double ll = m.vx_slip ? slip_l_ : 0.0, lr = m.vx_slip ? slip_r_ : 0.0;
		const double v_Gx = forwardSpeedFromWheels(robot_.wheel_radius,
		                                           {wh.omega_l, wh.omega_r, ll, lr});  // (6), (7)
		const double sd = params_.vx_std + params_.vx_rel * std::abs(v_Gx);
		innovation_.x() =
		    c.updateBodyVelocity(0, imuForwardVelocity(v_Gx, yaw_rate_, M.y()), sd * sd, &K);
		keep(0);
	}
	if (m.vy)
	{
		const double gamma = gammaFromWheels(wh.omega_l, wh.omega_r, slip_l_, slip_r_);  // (9)
		const double S = robot_.s_model(gamma);                                          // (10)
		const double sd = params_.vy_std + params_.s_std * std::abs(yaw_rate_);
		innovation_.y() = c.updateBodyVelocity(1, imuLateralVelocity(S, yaw_rate_, M.x()), sd * sd,
		                                       &K, params_.vy_huber);  // (8)
		keep(1);
	}
	else if (m.vy_zero)
	{
		innovation_.y() = c.updateBodyVelocity(1, imuLateralVelocity(0.0, yaw_rate_, M.x()),
		                                       std::pow(params_.vy_std, 2), &K);
		keep(1);
	}
}

template <class Core>
void SlipAwareEKF::updateSlips(const Core& c, double dt)
{
	if (!wheelsFresh(t_)) return;
	const auto& wh = *wheels_;
	const double r = robot_.wheel_radius, W = robot_.track_width;
	const Eigen::Vector3d v_B = inertialToBody(c.trig(), c.velocity());
	const double v_Gx = v_B.x() + yaw_rate_ * robot_.imu_position.y();
	const auto slip = [&](double omega, double v)
	{
		if (std::abs(r * omega) < params_.min_rim_speed) return 0.0;
		return std::clamp(wheelSlip(r, omega, v), -1.0, 1.0);  // (2)
	};
	// Slip is only observable while turning: then the centripetal acceleration ψ̇ v_x gives the
	// forward speed independently of the wheels. Driving straight, the velocity is known only
	// through the wheels themselves, and feeding a slip estimate back into v_Bx (6) would let
	// it run away (docs/equations.md, "Slip estimation"); the estimate relaxes to 0 instead.
	const bool observable = std::abs(yaw_rate_) >= params_.s_min_yaw_rate;
	const double raw_l = observable ? slip(wh.omega_l, v_Gx - 0.5 * W * yaw_rate_) : 0.0;
	const double raw_r = observable ? slip(wh.omega_r, v_Gx + 0.5 * W * yaw_rate_) : 0.0;
	const double a = params_.slip_time_constant > 0 ? dt / (params_.slip_time_constant + dt) : 1.0;
	slip_l_ += a * (raw_l - slip_l_);
	slip_r_ += a * (raw_r - slip_r_);
}

template <class Core>
EstimatorState SlipAwareEKF::stateOf(const Core& c) const
{
	EstimatorState st;
	st.t = t_;
	const Euler th = c.euler();
	RotationDerivatives d;
	const kinematics::EulerTrig& trig = c.trig();
	const Eigen::Matrix3d C = rotationBodyToInertial(trig, &d);
	const Eigen::Vector3d& M = robot_.imu_position;
	st.position = c.position() - C * M;  // G = IMU − C r_M
	st.euler = th;
	const Eigen::Vector3d w = last_gyro_ - gyro_offset_ - c.gyroBias();
	st.velocity_body = C.transpose() * c.velocity() - w.cross(M);
	st.yaw_rate = yaw_rate_;
	// pose_cov = J P Jᵀ with J = ∂[G, Θ]/∂X non-zero in the P and Θ columns only: on those six
	// states, J = [I A; 0 I] with A = −[∂C/∂φ M, ∂C/∂θ M, ∂C/∂ψ M].
	Eigen::Matrix<double, 6, 6> J = Eigen::Matrix<double, 6, 6>::Identity(), P6;
	J.block<3, 1>(0, 3) = -d.d_roll * M;
	J.block<3, 1>(0, 4) = -d.d_pitch * M;
	J.block<3, 1>(0, 5) = -d.d_yaw * M;
	P6.block<3, 3>(0, 0) = c.P.template block<3, 3>(estimation::kP, estimation::kP);
	P6.block<3, 3>(0, 3) = c.P.template block<3, 3>(estimation::kP, estimation::kTh);
	P6.block<3, 3>(3, 0) = c.P.template block<3, 3>(estimation::kTh, estimation::kP);
	P6.block<3, 3>(3, 3) = c.P.template block<3, 3>(estimation::kTh, estimation::kTh);
	const Eigen::Matrix<double, 6, 6> JP = J.lazyProduct(P6);
	st.pose_cov = JP.lazyProduct(J.transpose());
	st.slip_l = slip_l_;
	st.slip_r = slip_r_;
	if (wheels_)
	{
		st.gamma = gammaFromWheels(wheels_->omega_l, wheels_->omega_r, slip_l_, slip_r_);
		st.s_hat = robot_.s_model(st.gamma);
	}
	if (const auto S = longitudinalIcr({st.velocity_body.x(), st.velocity_body.y(), yaw_rate_},
	                                   params_.s_min_yaw_rate))
		st.s_measured = *S;
	st.innovation = innovation_;
	// G = C_B0ᵀ W2 of (24), with C_B0 the yaw-only rotation of (23).
	const double cy = trig.cp, sy = trig.sp;
	Eigen::Matrix3d C0;
	C0 << cy, -sy, 0, sy, cy, 0, 0, 0, 1;
	st.velocity_gain = C0.transpose() * W2_;
	st.accel_horizontal = last_acc_.head<2>() - c.accelBias().template head<2>();
	st.dt = last_dt_;
	return st;
}

EstimatorState SlipAwareEKF::state() const
{
	return params_.estimate_biases ? stateOf(core15_) : stateOf(core9_);
}

}  // namespace skidloc
