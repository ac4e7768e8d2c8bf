#include <skidloc/dynamics/robot_dynamics.h>

#include <algorithm>
#include <cmath>

namespace skidloc::dynamics
{
Eigen::Vector2d RobotDynamicsParams::wheelPosition(int i) const
{
	const double x = (i == 0 || i == 2) ? 0.5 * wheelbase : -0.5 * wheelbase;
	const double y = i < 2 ? 0.5 * track_width : -0.5 * track_width;
	return {x, y};
}

double RobotDynamicsParams::normalLoad(int i) const
{
	// Static moment balance about the axles: the front axle carries (L/2 + x_c)/L of the weight.
	const double front = 0.5 + mass_centre_x / wheelbase;
	const double share = (i == 0 || i == 2) ? front : 1.0 - front;
	return 0.5 * share * mass * gravity;
}

double regularisedSlip(double rim_speed, double v_x, double floor)
{
	const double den = std::max(std::abs(rim_speed), floor);
	return (rim_speed - v_x) / (rim_speed < 0 ? -den : den);  // eq. (2)
}

DynamicsOutput robotDynamics(const RobotDynamicsParams& p, const PlanarState& s, double omega_l,
                             double omega_r,
                             const std::array<const TerrainMaterial*, kWheels>& ground)
{
	DynamicsOutput out;
	const double w = s.yaw_rate, xc = p.mass_centre_x;
	double Fx = 0, Fy = 0, Mc = 0;
	for (int i = 0; i < kWheels; ++i)
	{
		const TerrainMaterial& mat = *ground[i];
		const Eigen::Vector2d pos = p.wheelPosition(i);
		const double rim = p.wheel_radius * (i < 2 ? omega_l : omega_r);
		const double vx = s.v_x - w * pos.y();  // wheel-centre velocity in B
		const double vy = s.v_y + w * pos.x();
		WheelContact& c = out.wheels[i];
		c.normal_force = p.normalLoad(i);
		c.slip = regularisedSlip(rim, vx, p.slip_speed_floor);
		c.lateral_slip = vy / std::max(std::abs(rim), p.slip_speed_floor);
		const double dir = rim < 0 ? -1.0 : 1.0;  // the wheel's rolling direction
		c.force_x = dir * c.normal_force * mat.longitudinal.mu(c.slip) -
		            mat.rolling_resistance * c.normal_force * std::tanh(vx / p.slip_speed_floor);
		c.force_y = -c.normal_force * mat.lateral.mu(c.lateral_slip);
		c.sliding = std::abs(c.slip) > mat.longitudinal.lambda_m ||
		            std::abs(c.lateral_slip) > mat.lateral.lambda_m;
		Fx += c.force_x;
		Fy += c.force_y;
		Mc += (pos.x() - xc) * c.force_y - pos.y() * c.force_x;  // about the mass centre
	}
	// Newton–Euler at the mass centre C = G + (x_c, 0), written for the velocity of G in the
	// rotating body frame (docs/equations.md).
	const double yaw_acc = Mc / p.yaw_inertia;
	const double du = Fx / p.mass + w * (s.v_y + w * xc);
	const double dv = Fy / p.mass - w * s.v_x - yaw_acc * xc;
	const double c = std::cos(s.yaw), sn = std::sin(s.yaw);
	out.state_dot << c * s.v_x - sn * s.v_y, sn * s.v_x + c * s.v_y, w, du, dv, yaw_acc;
	out.yaw_accel = yaw_acc;
	out.accel_body = {du - w * s.v_y, dv + w * s.v_x, 0.0};
	return out;
}

}  // namespace skidloc::dynamics
