// SlipAwareEKF: the slip estimates (2), the published state of G and what happened (events).

#include "slip_aware_ekf_layout.h"

#include <skidloc/estimation/slip_aware_ekf.h>
#include <skidloc/kinematics/icr.h>
#include <skidloc/kinematics/s_model.h>
#include <skidloc/kinematics/wheel_slip.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace skidloc
{
using namespace skidloc::estimation;
using namespace skidloc::kinematics;

template <class Core>
void SlipAwareEKF::updateSlips(const Core& c, double dt)
{
	if (!wheelsFresh(t_)) return;
	const auto& wh = *wheels_;
	const double r = wheelScale(c) * robot_.wheel_radius, W = robot_.track_width;
	const Eigen::Vector3d v_B = inertialToBody(c.trig(), c.velocity());
	const double v_Gx = v_B.x() - omega_.cross(robot_.imu_position).x();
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
	P6.block<3, 3>(0, 0) = c.P.template block<3, 3>(kP, kP);
	P6.block<3, 3>(0, 3) = c.P.template block<3, 3>(kP, kTh);
	P6.block<3, 3>(3, 0) = c.P.template block<3, 3>(kTh, kP);
	P6.block<3, 3>(3, 3) = c.P.template block<3, 3>(kTh, kTh);
	const Eigen::Matrix<double, 6, 6> JP = J.lazyProduct(P6);
	st.pose_cov = JP.lazyProduct(J.transpose());
	st.slip_l = slip_l_;
	st.slip_r = slip_r_;
	if (wheels_)
	{
		st.gamma = gammaFromWheels(wheels_->omega_l, wheels_->omega_r, slip_l_, slip_r_);
		st.s_hat = anchors(c)(st.gamma);
	}
	if (const auto S = longitudinalIcr({st.velocity_body.x(), st.velocity_body.y(), yaw_rate_},
	                                   params_.s_min_yaw_rate))
		st.s_measured = *S;
	st.innovation = report_.innovation;
	st.innovation_std = report_.innovation_std;
	// G = C_B0ᵀ W2 of (24), with C_B0 the yaw-only rotation of (23).
	const double cy = trig.cp, sy = trig.sp;
	Eigen::Matrix3d C0;
	C0 << cy, -sy, 0, sy, cy, 0, 0, 0, 1;
	st.velocity_gain = C0.transpose() * report_.velocity_gain;
	st.accel_horizontal = last_acc_.head<2>() - c.accelBias().template head<2>();
	st.dt = last_dt_;
	if constexpr (Core::kBiases)
	{
		st.accel_bias = c.accelBias();
		st.gyro_bias = c.gyroBias();
	}
	if constexpr (kCalibrating<Core>)
	{
		auto& cal = st.calibration;
		const SAnchors an = anchors(c);
		cal.s0 = an.s0;
		cal.s1 = an.s1;
		cal.wheel_scale = c.x[kWheelScale];
		// First order: σ(S) = S σ(ln S).
		cal.s0_std = an.s0 * std::sqrt(c.P(kS0, kS0));
		cal.s1_std = an.s1 * std::sqrt(c.P(kS1, kS1));
		cal.wheel_scale_std = std::sqrt(c.P(kWheelScale, kWheelScale));
		cal.s_samples = events_.calibration_s_samples;
		cal.wheel_scale_samples = events_.calibration_wheel_samples;
		cal.track_width_samples = track_width_.samples();
		if (calibrating_wheels_)  // NaN when not estimated, like every parameter held
		{
			cal.effective_track_width = track_width_.value();
			cal.effective_track_width_std = track_width_.stddev();
		}
		if constexpr (kMounting<Core>)
		{
			cal.imu_pitch = c.x[kImuPitch];
			cal.imu_pitch_std = std::sqrt(c.P(kImuPitch, kImuPitch));
		}
	}
	return st;
}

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

#define SKIDLOC_INSTANTIATE(CORE)                                       \
	template void SlipAwareEKF::updateSlips<CORE>(const CORE&, double); \
	template EstimatorState SlipAwareEKF::stateOf<CORE>(const CORE&) const;
SKIDLOC_SLIP_AWARE_EKF_INSTANTIATE(SKIDLOC_INSTANTIATE)
#undef SKIDLOC_INSTANTIATE

}  // namespace skidloc
