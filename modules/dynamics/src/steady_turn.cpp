#include <skidloc/dynamics/steady_turn.h>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

namespace skidloc::dynamics
{
StabilityGeometry stabilityGeometry(const RobotDynamicsParams& p)
{
	return {p.wheel_radius, p.track_width, p.wheelbase, p.mass, p.yaw_inertia};
}

SDynamics derivedSDynamics(const StabilityGeometry& g, double K, double K_y, double omega_l,
                           double omega_r, double v_x, double yaw_rate, double gravity)
{
	const double r = g.wheel_radius, W = g.track_width, L = g.wheelbase;
	const double m = g.mass, I = g.yaw_inertia;
	const double u1 = 1.0 / (r * omega_l), u2 = 1.0 / (r * omega_r);
	const double v1 = u1 - u2, v2 = u1 + u2;  // (26), stable region
	// From Ṡψ̇ + Sψ̈ = −v̇_Gy (3) with v_Gy = −Sψ̇ and the corrected (26b), (26c).
	SDynamics d;
	d.rate = 0.5 * gravity *
	         (v2 * (K_y - m * (K * W * W + K_y * L * L) / (4 * I)) +
	          m * K * W / (2 * I) * (v_x / yaw_rate) * v1);
	d.forcing = v_x;
	return d;
}

namespace
{
/** (v̇_x, v̇_y, ψ̈) of robotDynamics() with the friction laws continued linearly. */
Eigen::Vector3d linearDynamics(const RobotDynamicsParams& p, const TerrainMaterial& m, double wl,
                               double wr, const Eigen::Vector3d& z)
{
	const double vx = z[0], vy = z[1], w = z[2], xc = p.mass_centre_x;
	double Fx = 0, Fy = 0, Mc = 0;
	for (int i = 0; i < kWheels; ++i)
	{
		const Eigen::Vector2d pos = p.wheelPosition(i);
		const double rim = p.wheel_radius * (i < 2 ? wl : wr);
		const double u = 1.0 / std::max(std::abs(rim), p.slip_speed_floor);
		const double wx = vx - w * pos.y(), wy = vy + w * pos.x();
		const double N = p.normalLoad(i);
		// N K λ along the rolling direction is N K (rω − v_ix)/|rω| for either sign of rω.
		const double fx = N * m.longitudinal.K * (rim - wx) * u -
		                  m.rolling_resistance * N * std::tanh(wx / p.slip_speed_floor);
		const double fy = -N * m.lateral.K * wy * u;
		Fx += fx;
		Fy += fy;
		Mc += (pos.x() - xc) * fy - pos.y() * fx;
	}
	return {Fx / p.mass + w * (vy + w * xc), Fy / p.mass - w * vx, Mc / p.yaw_inertia};
}

void fillSlips(const RobotDynamicsParams& p, const TerrainMaterial& m, double wl, double wr,
               SteadyTurn& t)
{
	double worst = 0;
	for (int i = 0; i < kWheels; ++i)
	{
		const Eigen::Vector2d pos = p.wheelPosition(i);
		const double rim = p.wheel_radius * (i < 2 ? wl : wr);
		t.slip[i] = regularisedSlip(rim, t.v_x - t.yaw_rate * pos.y(), p.slip_speed_floor);
		t.lateral_slip[i] =
		    (t.v_y + t.yaw_rate * pos.x()) / std::max(std::abs(rim), p.slip_speed_floor);
		worst = std::max({worst, std::abs(t.slip[i]) / m.longitudinal.lambda_m,
		                  std::abs(t.lateral_slip[i]) / m.lateral.lambda_m});
	}
	t.friction_reserve = 1.0 - worst;
	if (std::abs(t.yaw_rate) >= 1e-9) t.S = -t.v_y / t.yaw_rate;  // eq. (3)
}
}  // namespace

SteadyTurn steadyTurn(const RobotDynamicsParams& p, const TerrainMaterial& ground, double wl,
                      double wr)
{
	const double r = p.wheel_radius;
	// Newton's method from the no-slip turn, with a numeric Jacobian and step halving.
	Eigen::Vector3d z(0.5 * r * (wl + wr), 0.0, r * (wr - wl) / p.track_width);
	const auto f = [&](const Eigen::Vector3d& x) { return linearDynamics(p, ground, wl, wr, x); };
	Eigen::Vector3d res = f(z);
	SteadyTurn t;
	for (int it = 0; it < 50 && !t.converged; ++it)
	{
		Eigen::Matrix3d J;
		for (int c = 0; c < 3; ++c)
		{
			const double h = 1e-6 * std::max(1.0, std::abs(z[c]));
			Eigen::Vector3d a = z, b = z;
			a[c] += h;
			b[c] -= h;
			J.col(c) = (f(a) - f(b)) / (2 * h);
		}
		Eigen::Vector3d dz = -J.fullPivLu().solve(res);
		for (int k = 0; k < 20 && f(z + dz).norm() > res.norm(); ++k) dz *= 0.5;
		z += dz;
		res = f(z);
		t.converged = res.lpNorm<Eigen::Infinity>() < 1e-10;
	}
	t.v_x = z[0];
	t.v_y = z[1];
	t.yaw_rate = z[2];
	fillSlips(p, ground, wl, wr, t);
	return t;
}

std::array<double, 2> wheelSpeedsForTurn(const RobotDynamicsParams& p, double outer_speed,
                                         double radius)
{
	const double outer = outer_speed / p.wheel_radius, half = 0.5 * p.track_width;
	return {outer * (radius - half) / (radius + half), outer};
}

double smallestStableRadius(const std::function<bool(double)>& stable, double max_radius,
                            double tolerance)
{
	if (stable(0.0)) return 0.0;
	if (!stable(max_radius)) return std::numeric_limits<double>::infinity();
	double lo = 0.0, hi = max_radius;
	while (hi - lo > tolerance)
	{
		const double mid = 0.5 * (lo + hi);
		(stable(mid) ? hi : lo) = mid;
	}
	return hi;
}

double derivedMinStableRadius(const RobotDynamicsParams& p, const TerrainMaterial& ground,
                              double outer_speed, double max_radius)
{
	return smallestStableRadius(
	    [&](double radius)
	    {
		    const auto w = wheelSpeedsForTurn(p, outer_speed, radius);
		    return steadyTurn(p, ground, w[0], w[1]).friction_reserve >= 0;
	    },
	    max_radius, 1e-3);
}

DerivedStabilityBoundary::DerivedStabilityBoundary(const RobotDynamicsParams& p,
                                                   const TerrainMaterial& ground, double step)
    : p_(p), ground_(ground), step_(step)
{
}

double DerivedStabilityBoundary::at(std::size_t i)
{
	if (i >= radius_.size()) radius_.resize(i + 1, std::numeric_limits<double>::quiet_NaN());
	if (std::isnan(radius_[i]))
		radius_[i] = derivedMinStableRadius(p_, ground_, std::max(i * step_, 0.5 * step_));
	return radius_[i];
}

double DerivedStabilityBoundary::operator()(double omega_l, double omega_r)
{
	const double v = p_.wheel_radius * std::max(std::abs(omega_l), std::abs(omega_r));
	const auto i = static_cast<std::size_t>(v / step_);
	const double f = v / step_ - i, a = at(i), b = at(i + 1);
	if (!std::isfinite(a) || !std::isfinite(b)) return f < 0.5 ? a : b;
	return a + f * (b - a);
}

}  // namespace skidloc::dynamics
