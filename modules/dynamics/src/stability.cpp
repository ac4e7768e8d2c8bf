#include <skidloc/dynamics/stability.h>

#include <cmath>
#include <limits>

namespace skidloc::dynamics
{
double aI(const StabilityGeometry& g)
{
	const double W = g.track_width, L = g.wheelbase;
	return 1.0 + g.mass / (4.0 * g.yaw_inertia) * (W * W + L * L);  // after (28)
}

double minStableTurningRadius(const StabilityGeometry& g)
{
	return 2.0 * aI(g) * g.yaw_inertia / (g.mass * g.track_width);  // eq. (31)
}

double sDecayRate28(const StabilityGeometry& g, double K, double omega_l, double omega_r,
                    double y_Gc, double gravity)
{
	const double r = g.wheel_radius;
	const double v1 = (1.0 / omega_l - 1.0 / omega_r) / r;  // stable region, §IV-B
	const double v2 = (1.0 / omega_l + 1.0 / omega_r) / r;
	return 0.5 * gravity * K * v2 *
	       (aI(g) - g.mass / (2.0 * g.yaw_inertia) * g.track_width * y_Gc * v1 / v2);  // (28)
}

Zeta zeta30(const StabilityGeometry& g, const kinematics::SModel& s, double K, double v2,
            double y_Gc, double gravity)
{
	const double W = g.track_width, m = g.mass, I = g.yaw_inertia;
	Zeta z{};
	z.zeta1 = 0.5 * gravity * K * v2 * (aI(g) + m * W * y_Gc * s.a3 / (2 * I * s.a2));
	z.zeta2 = std::sqrt(2.0) * gravity * K * v2 * m * W * y_Gc * s.a1 / (8 * I * s.a2);
	return z;
}

TurnPrediction predictTurn(const StabilityGeometry& g, const kinematics::SModel& s, double omega_l,
                           double omega_r)
{
	TurnPrediction p{};
	const double v = 0.5 * g.wheel_radius * (omega_l + omega_r);
	const double w = g.wheel_radius * (omega_r - omega_l) / g.track_width;
	p.turning_radius = w == 0 ? std::numeric_limits<double>::infinity() * (v >= 0 ? 1 : -1)
	                          : v / w;  // y_Gc of (31)
	p.gamma = kinematics::gammaFromWheels(omega_l, omega_r, 0, 0);
	p.s_hat = s(p.gamma);
	p.min_stable_radius = minStableTurningRadius(g);
	p.stable = std::abs(p.turning_radius) >= p.min_stable_radius;
	return p;
}

}  // namespace skidloc::dynamics
