#include <skidloc/sim/kinematic_icr.h>

#include <cmath>

namespace skidloc::sim
{
namespace
{
constexpr double kSlipFloor = 0.05;  // [m/s], as the dynamics regularise slip (2)

/** The parameters under the robot: the mean over its four wheels' materials. */
struct Mix
{
	double icr_left = 0, icr_right = 0, icr_x = 0, turn_gain = 0, variation = 0,
	       icr_x_variation = 0, variation_time = 0;
	Eigen::Vector2d drift = Eigen::Vector2d::Zero();  ///< world frame [m/s]
};

Mix mixOf(const KinematicIcrParams& p,
          const std::array<const dynamics::TerrainMaterial*, dynamics::kWheels>& ground)
{
	Mix m;
	for (const auto* g : ground)
	{
		const IcrMaterial& k = p.of(g->name);
		m.icr_left += k.icr_left / 4;
		m.icr_right += k.icr_right / 4;
		m.icr_x += k.icr_x / 4;
		m.turn_gain += k.turn_gain / 4;
		m.variation += k.variation / 4;
		m.icr_x_variation += k.icr_x_variation / 4;
		m.variation_time += k.variation_time / 4;
		m.drift += k.drift_speed / 4 *
		           Eigen::Vector2d(std::cos(k.drift_direction), std::sin(k.drift_direction));
	}
	return m;
}
}  // namespace

const IcrMaterial& KinematicIcrParams::of(const std::string& material) const
{
	const auto it = materials.find(material);
	return it == materials.end() ? defaults : it->second;
}

KinematicIcrModel::KinematicIcrModel(const KinematicIcrParams& p, const io::RobotConfig& robot,
                                     unsigned long seed)
    : p_(p),
      r_(robot.wheel_radius),
      W_(robot.track_width),
      L_(robot.wheelbase),
      rng_(seed ^ 0x1c4a11edULL)
{
	for (int i = 0; i < 3; ++i) variation_[i] = n_(rng_);  // stationary from the start
}

Eigen::Vector3d KinematicIcrModel::targetTwist(
    const dynamics::PlanarState& s, double wl, double wr,
    const std::array<const dynamics::TerrainMaterial*, dynamics::kWheels>& ground) const
{
	const Mix m = mixOf(p_, ground);
	const double vl = r_ * wl, vr = r_ * wr;
	const double kappa = std::abs(vr - vl) / (std::abs(vr) + std::abs(vl) + 1e-9);
	const double chi_l =
	    std::max(0.5, m.icr_left * (1 + m.variation * variation_[0]) + m.turn_gain * kappa);
	const double chi_r =
	    std::max(0.5, m.icr_right * (1 + m.variation * variation_[1]) + m.turn_gain * kappa);
	const double x_v = m.icr_x + m.icr_x_variation * variation_[2];
	// Left-side contact points move over the ground with (v_x − ψ̇y − v_l, v_y + ψ̇x), zero at
	// y = y_l: v_l = v_x − ψ̇ y_l, v_r = v_x − ψ̇ y_r (docs/equations.md, "(3) S and the ICR
	// locations"), and the body's ICR at x = x_v gives v_y = −x_v ψ̇ (3).
	const double y_l = chi_l * W_ / 2, y_r = -chi_r * W_ / 2;
	const double yaw_rate = (vr - vl) / (y_l - y_r);
	const double v_x = (vr * y_l - vl * y_r) / (y_l - y_r);
	double v_y = -x_v * yaw_rate;
	// The drift is fixed in the world (in B it turns with the robot), and comes with motion:
	// braked wheels hold the robot, rolling ones lose their lateral grip (full drift from
	// 0.2 m/s of mean rim speed).
	const double c = std::cos(s.yaw), sn = std::sin(s.yaw);
	const double rolling = std::min(1.0, 0.5 * (std::abs(vl) + std::abs(vr)) / 0.2);
	const Eigen::Vector2d d = rolling * Eigen::Vector2d(c * m.drift.x() + sn * m.drift.y(),
	                                                    -sn * m.drift.x() + c * m.drift.y());
	return {v_x + d.x(), v_y + d.y(), yaw_rate};
}

dynamics::DynamicsOutput KinematicIcrModel::evaluate(
    const dynamics::PlanarState& s, double wl, double wr,
    const std::array<const dynamics::TerrainMaterial*, dynamics::kWheels>& ground) const
{
	const Eigen::Vector3d target = targetTwist(s, wl, wr, ground);
	const Eigen::Vector3d twist(s.v_x, s.v_y, s.yaw_rate);
	const Eigen::Vector3d rate = (target - twist) / std::max(p_.response_time, 1e-3);
	dynamics::DynamicsOutput d;
	const double c = std::cos(s.yaw), sn = std::sin(s.yaw);
	d.state_dot << c * s.v_x - sn * s.v_y, sn * s.v_x + c * s.v_y, s.yaw_rate, rate.x(), rate.y(),
	    rate.z();
	d.accel_body = {rate.x() - s.yaw_rate * s.v_y, rate.y() + s.yaw_rate * s.v_x, 0.0};
	d.yaw_accel = rate.z();
	const Mix m = mixOf(p_, ground);
	const bool drifting = m.drift.norm() > 1e-6 && std::abs(wl) + std::abs(wr) > 0.1;
	for (int i = 0; i < dynamics::kWheels; ++i)
	{
		const bool left = i < 2, front = i == 0 || i == 2;
		const double x_i = front ? L_ / 2 : -L_ / 2, y_i = left ? W_ / 2 : -W_ / 2;
		const double rim = r_ * (left ? wl : wr);
		auto& w = d.wheels[i];
		w.slip = dynamics::regularisedSlip(rim, s.v_x - s.yaw_rate * y_i, kSlipFloor);  // (2)
		w.lateral_slip = (s.v_y + s.yaw_rate * x_i) / std::max(std::abs(rim), kSlipFloor);
		w.sliding = drifting && p_.of(ground[i]->name).drift_speed > 0;
	}
	return d;
}

dynamics::PlanarState KinematicIcrModel::step(
    const dynamics::PlanarState& s, double wl, double wr,
    const std::array<const dynamics::TerrainMaterial*, dynamics::kWheels>& ground, double dt)
{
	const Mix m = mixOf(p_, ground);
	const double tau = std::max(m.variation_time, 1e-3);
	const double f = std::exp(-dt / tau), g = std::sqrt(1 - f * f);
	for (int i = 0; i < 3; ++i) variation_[i] = f * variation_[i] + g * n_(rng_);

	// The twist relaxes exactly (first-order lag over dt), the pose moves with the mean of
	// the twist over the step, rotated by the mid-step heading.
	const Eigen::Vector3d target = targetTwist(s, wl, wr, ground);
	const Eigen::Vector3d twist(s.v_x, s.v_y, s.yaw_rate);
	const double k = 1 - std::exp(-dt / std::max(p_.response_time, 1e-3));
	const Eigen::Vector3d next = twist + k * (target - twist);
	const Eigen::Vector3d mean = 0.5 * (twist + next);
	const double yaw_mid = s.yaw + 0.5 * dt * mean.z();
	const double c = std::cos(yaw_mid), sn = std::sin(yaw_mid);
	dynamics::PlanarState o;
	o.x = s.x + dt * (c * mean.x() - sn * mean.y());
	o.y = s.y + dt * (sn * mean.x() + c * mean.y());
	o.yaw = s.yaw + dt * mean.z();
	o.v_x = next.x();
	o.v_y = next.y();
	o.yaw_rate = next.z();
	return o;
}

}  // namespace skidloc::sim
