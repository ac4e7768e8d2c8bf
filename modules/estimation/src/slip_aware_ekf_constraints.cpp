// SlipAwareEKF: the body-velocity pseudo-measurements (5)–(10), what they may correct, and the
// slide gate.

#include "slip_aware_ekf_layout.h"

#include <skidloc/estimation/slip_aware_ekf.h>
#include <skidloc/kinematics/body_velocity.h>
#include <skidloc/kinematics/s_model.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace skidloc
{
using namespace skidloc::estimation;
using kinematics::SAnchors;

template <class Core>
double SlipAwareEKF::wheelScale(const Core& c) const
{
	if constexpr (kCalibrating<Core>) return c.x[kWheelScale];
	return 1.0;
}

template <class Core>
SAnchors SlipAwareEKF::anchors(const Core& c) const
{
	// The states are ln S0, ln S1: (10) keeps one sign (a1, a2|γ| + a3 > 0), and a robot's S
	// may be a factor of 30 from the paper's law, a relative error that the logarithm makes
	// additive (and the EKF's linearisation mild).
	if constexpr (kCalibrating<Core>) return {std::exp(c.x[kS0]), std::exp(c.x[kS1])};
	return SAnchors::of(robot_.s_model);
}

template <class Core>
typename Core::Vec SlipAwareEKF::constraintMask(bool sliding) const
{
	const auto& p = params_;
	typename Core::Vec mask = Core::Vec::Zero();
	mask.template segment<3>(kP).setConstant(p.correct_position);
	mask.template segment<3>(kV).setConstant(p.correct_velocity);
	// While the robot slides the constraints teach nothing slow: the tilt and the
	// accelerometer bias are correlated (the static alignment), and either would keep the
	// slide after it ends.
	mask.template segment<2>(kTh).setConstant(p.correct_tilt && !sliding);
	mask[kTh + 2] = p.correct_yaw;
	if constexpr (Core::kBiases)
	{
		mask.template segment<3>(kBa).setConstant(p.correct_accel_bias && !sliding);
		mask.template segment<3>(kBg).setConstant(p.correct_gyro_bias);
	}
	if constexpr (kCalibrating<Core>)
	{
		mask.template segment<2>(kS0).setConstant(calibrating_s_ && !sliding);
		mask[kWheelScale] = calibrating_wheels_ && !sliding;
		if constexpr (kMounting<Core>) mask[kImuPitch] = !sliding;
		mask[kEx] = mask[kEy] = 1;
	}
	return mask;
}

/** One horizontal constraint's model: its value, the e_x or e_y part of it, and the value's
 *  gradient by the state (the robot parameters and errors of the 20-state filter). */
template <class Core>
struct SlipAwareEKF::ConstraintModel
{
	double value = 0, error = 0;
	typename Core::Row gradient = Core::Row::Zero();
};

/** What the horizontal constraints of one step are computed from: the wheels' forward speed
 *  for (6) (with the slips (7) or without), γ (9), the lever-arm velocity, and whether the
 *  robot turns (|ψ̇| ≥ calibration_min_yaw_rate: the wheel-radius scale, the track width and
 *  the IMU's pitch learn only then). */
struct SlipAwareEKF::WheelStep
{
	double v_wheels = 0, gamma = 0;
	Eigen::Vector3d lever = Eigen::Vector3d::Zero();
	bool turning = false;
};

template <class Core>
double SlipAwareEKF::applyVerticalConstraint(Core& c, const Eigen::Vector3d& lever, bool turning,
                                             const typename Core::Vec& mask, typename Core::Vec& K)
{
	double vz = kinematics::imuVerticalVelocity() + lever.z();  // (5)
	typename Core::Row g;
	const typename Core::Row* dvz = nullptr;
	if constexpr (kMounting<Core>)
	{
		// An IMU pitched by β against B sees β times the forward speed on its z axis
		// (docs/equations.md, "The IMU's mounting pitch").
		const double vx = Core::bodyVelocity(c.x, c.trig(), 0);
		vz += c.x[kImuPitch] * vx;
		g.setZero();
		if (turning) g[kImuPitch] = vx;
		dvz = &g;
	}
	return c.apply(c.prepareBodyVelocity(2, vz, dvz), std::pow(params_.vz_std, 2), &K, 0, &mask);
}

template <class Core>
SlipAwareEKF::ConstraintModel<Core> SlipAwareEKF::forwardModel(const Core& c,
                                                               const WheelStep& w) const
{
	ConstraintModel<Core> o;
	const double v_Gx = wheelScale(c) * w.v_wheels;  // (6), (7)
	o.value = v_Gx + w.lever.x();                    // (6) derived
	if constexpr (kCalibrating<Core>)
	{
		// The wheel-radius scale is a state only while turning, when the centripetal acceleration
		// ψ̇ v_x measures v_x apart from the wheels (docs/equations.md, "Online calibration").
		// Otherwise its gradient is 0, so that it neither moves nor widens the v_x constraint:
		// driving straight, the filter is the one without calibration, sample for sample.
		if (w.turning) o.gradient[kWheelScale] = w.v_wheels;
		o.gradient[kEx] = 1;
		o.value += o.error = c.x[kEx];
	}
	return o;
}

template <class Core>
SlipAwareEKF::ConstraintModel<Core> SlipAwareEKF::lateralModel(const Core& c, const WheelStep& w,
                                                               bool s_law) const
{
	ConstraintModel<Core> o;
	double dS0 = 0, dS1 = 0;
	const auto an = anchors(c);
	const double S = s_law ? an(w.gamma, &dS0, &dS1) : 0.0;  // (10); 0 for vy_zero
	o.value = -S * yaw_rate_ + w.lever.y();                  // (8) derived, with (3)
	if constexpr (kCalibrating<Core>)
	{
		// ∂/∂ln S = S ∂/∂S
		o.gradient[kS0] = -yaw_rate_ * dS0 * an.s0;
		o.gradient[kS1] = -yaw_rate_ * dS1 * an.s1;
		o.gradient[kEy] = 1;
		o.value += o.error = c.x[kEy];
	}
	return o;
}

template <class Core>
SlipAwareEKF::ConstraintNoise SlipAwareEKF::constraintNoise(const Core& c, const WheelStep& w,
                                                            bool s_law) const
{
	// The errors' σ, and their transient part while the wheels speed up or turn harder: the
	// body lags them by about response_time (a white error: it lasts that long).
	const double T = params_.response_time;
	ConstraintNoise n;
	n.sd_x = params_.vx_std + params_.vx_rel * std::abs(wheelScale(c) * w.v_wheels);
	n.sd_y = s_law ? params_.vy_std + params_.s_std * std::abs(yaw_rate_) : params_.vy_std;
	const double tx = T * accel_envelope_.x(),
	             ty = s_law ? T * anchors(c)(w.gamma) * accel_envelope_.y() : 0.0;
	// The variances the gate compares with (the errors' own σ, or with e_x, e_y as states
	// their white part, since HPHᵀ then holds the rest), and the ones the update uses.
	double Rx = n.sd_x * n.sd_x, Ry = n.sd_y * n.sd_y;
	if constexpr (kCalibrating<Core>) Rx = Ry = std::pow(params_.constraint_white_std, 2);
	n.R = {Rx + tx * tx, Ry + ty * ty};
	return n;
}

template <class Core>
void SlipAwareEKF::updateGate(const Core& c, const MeasurementSet& m, bool vy,
                              const typename Core::Pending& px, const typename Core::Pending& py,
                              const ConstraintNoise& n)
{
	// One gate for the pair: a slide moves the body velocity in a direction that turns with
	// the robot, so it shows in one axis or the other.
	double nis = (m.vx ? std::pow(px.normalised(n.R.x()), 2) : 0.0) +
	             (vy ? std::pow(py.normalised(n.R.y()), 2) : 0.0);
	// With e_x, e_y as states each update moves most of a slide into them before the next:
	// their own normalised squares keep the slide in the NIS.
	if constexpr (kCalibrating<Core>)
		if (params_.gate_model_errors)
			nis += std::pow(c.x[kEx] / n.sd_x, 2) + (vy ? std::pow(c.x[kEy] / n.sd_y, 2) : 0.0);
	const bool sliding = gate_.sliding(nis, last_dt_);
	if (sliding && !was_sliding_) ++events_.gate_slides;
	if (sliding) ++events_.gate_sliding_samples;
	was_sliding_ = sliding;
}

template <class Core>
void SlipAwareEKF::selectCalibrationSamples(const Core& c, const MeasurementSet& m, bool vy,
                                            const WheelStep& w, const typename Core::Pending& px,
                                            const typename Core::Pending& py,
                                            const ConstraintNoise& n, const StepReport& r,
                                            typename Core::Vec& mask)
{
	// The robot parameters learn only from samples the model explains: a residual beyond
	// calibration_max_z of what the covariance and the errors' σ allow is a slide starting, a
	// bump, a turn entry, not this robot's S or wheel radius.
	const auto z = [](double nu, double hph, double sd)
	{ return std::abs(nu) / std::sqrt(hph + sd * sd); };
	const double zmax = params_.calibration_max_z;
	const bool explained = !((m.vx && z(r.innovation.x(), px.HPH, n.sd_x) > zmax) ||
	                         (vy && z(r.innovation.y(), py.HPH, n.sd_y) > zmax));
	if (!explained) mask.template segment<3>(kS0).setZero();
	if (!w.turning) mask[kWheelScale] = 0;
	// What the calibration has learned from, for `skidloc calibrate` and summary.json.
	if (calibrating_s_ && mask[kS0] != 0 && m.vy && std::abs(yaw_rate_) >= params_.s_min_yaw_rate)
		++events_.calibration_s_samples;
	if (calibrating_wheels_ && mask[kWheelScale] != 0 && m.vx) ++events_.calibration_wheel_samples;
	// The effective track width from the same steady, non-sliding turns, where the wheels'
	// yaw rate k r (ω_R − ω_L)/W_e and the gyro's agree: not while the wheels' yaw rate
	// changes faster than its spread within response_time (the body lags them).
	const auto& wh = *wheels_;
	const double spread = params_.track_width_spread * std::abs(yaw_rate_);
	if (calibrating_wheels_ && w.turning && explained && !was_sliding_ &&
	    params_.response_time * accel_envelope_.y() <= spread && last_dt_ > 0)
		track_width_.update(wheelScale(c) * robot_.wheel_radius * (wh.omega_r - wh.omega_l),
		                    yaw_rate_, last_dt_);
}

template <class Core>
SlipAwareEKF::StepReport SlipAwareEKF::applyMeasurements(Core& c, double t)
{
	const MeasurementSet m = measurementSet();
	StepReport r;
	typename Core::Vec K;
	// A slide that widens only the position changes nothing the constraints correct.
	typename Core::Vec mask = constraintMask<Core>(
	    was_sliding_ && !(kCalibrating<Core> && params_.slide_widens_position));
	// β is told apart from the tilt only by turning: a consider state otherwise, so that the
	// straights move it neither directly nor through its correlations.
	WheelStep w;
	w.turning = std::abs(yaw_rate_) >= params_.calibration_min_yaw_rate;
	if constexpr (kMounting<Core>)
		if (!w.turning) mask[kImuPitch] = 0;
	// The IMU point M moves with v_G + ω × r_M (docs/equations.md, "Body velocities at the
	// IMU"): the lever-arm part of each body-velocity constraint.
	w.lever = omega_.cross(robot_.imu_position);
	if (m.vz)
	{
		r.innovation.z() = applyVerticalConstraint(c, w.lever, w.turning, mask, K);
		r.velocity_gain.col(2) = K.template segment<3>(kV);
	}
	if (!wheelsFresh(t))
	{
		if (wheels_) ++events_.wheel_data_stale;
		return r;
	}
	const auto& wh = *wheels_;
	// The model values. With the 20-state filter the wheel-radius scale k, Ŝ(0), Ŝ(±1) and
	// the errors e_x, e_y are states, and the values depend on them (gradients dy_x, dy_y).
	// (6) with the slip estimates (7) unless the wheel-radius scale carries the slip common to
	// both sides (vx_slip, docs/equations.md "Slip and the wheel-radius scale").
	const bool use_slip = m.vx_slip && slipInVx();
	const double ll = use_slip ? slip_l_ : 0.0, lr = use_slip ? slip_r_ : 0.0;
	w.v_wheels =
	    kinematics::forwardSpeedFromWheels(robot_.wheel_radius, {wh.omega_l, wh.omega_r, ll, lr});
	w.gamma = kinematics::gammaFromWheels(wh.omega_l, wh.omega_r, slip_l_, slip_r_);  // (9)
	const bool vy = m.vy || m.vy_zero;
	const ConstraintNoise n = constraintNoise(c, w, m.vy);
	error_sd_ = {n.sd_x, n.sd_y};
	Eigen::Vector2d R = n.R;
	const auto mx = forwardModel(c, w);
	const auto my = lateralModel(c, w, m.vy);
	const auto px = c.prepareBodyVelocity(0, mx.value, &mx.gradient);
	const auto py = c.prepareBodyVelocity(1, my.value, &my.gradient);
	// Published: the residual of the model itself (without e_x, e_y), which the slide
	// monitor watches.
	if (m.vx) r.innovation.x() = px.innovation - mx.error;
	if (vy) r.innovation.y() = py.innovation - my.error;
	// Their σ: the filter's (HPHᵀ), the white part and, with e_x, e_y as states, the errors'
	// own spread, which the published residual leaves in.
	const double ex2 = kCalibrating<Core> ? n.sd_x * n.sd_x : 0.0,
	             ey2 = kCalibrating<Core> ? n.sd_y * n.sd_y : 0.0;
	if (m.vx) r.innovation_std.x() = std::sqrt(px.HPH + R.x() + ex2);
	if (vy) r.innovation_std.y() = std::sqrt(py.HPH + R.y() + ey2);
	if (m.gated) updateGate(c, m, vy, px, py, n);
	// Without e_x, e_y a slide widens the constraints themselves.
	if (!kCalibrating<Core> && was_sliding_) R.setConstant(std::pow(params_.slide_error_std, 2));
	if constexpr (kCalibrating<Core>) selectCalibrationSamples(c, m, vy, w, px, py, n, r, mask);
	if (m.vx)
	{
		c.apply(px, R.x(), &K, 0, &mask);
		r.velocity_gain.col(0) = K.template segment<3>(kV);
	}
	if (vy)
	{
		// Re-prepared: the v_Bx update has moved the state.
		const auto my2 = lateralModel(c, w, m.vy);
		c.apply(c.prepareBodyVelocity(1, my2.value, &my2.gradient), R.y(), &K,
		        m.vy ? params_.vy_huber : 0.0, &mask);
		r.velocity_gain.col(1) = K.template segment<3>(kV);
	}
	return r;
}

#define SKIDLOC_INSTANTIATE(CORE)                                                           \
	template SlipAwareEKF::StepReport SlipAwareEKF::applyMeasurements<CORE>(CORE&, double); \
	template double SlipAwareEKF::wheelScale<CORE>(const CORE&) const;                      \
	template SAnchors SlipAwareEKF::anchors<CORE>(const CORE&) const;
SKIDLOC_SLIP_AWARE_EKF_INSTANTIATE(SKIDLOC_INSTANTIATE)
#undef SKIDLOC_INSTANTIATE

}  // namespace skidloc
