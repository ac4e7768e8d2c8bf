#include <skidloc/dynamics/integrator.h>

namespace skidloc::dynamics
{
PlanarState rk4Step(const RobotDynamicsParams& p, const PlanarState& s, double wl, double wr,
                    const std::array<const TerrainMaterial*, kWheels>& ground, double dt,
                    DynamicsOutput* out)
{
	using V = Eigen::Matrix<double, 6, 1>;
	const auto f = [&](const V& x)
	{ return robotDynamics(p, PlanarState::fromVec(x), wl, wr, ground); };
	const V x0 = s.vec();
	const DynamicsOutput d1 = f(x0);
	const V k1 = d1.state_dot;
	const V k2 = f(x0 + 0.5 * dt * k1).state_dot;
	const V k3 = f(x0 + 0.5 * dt * k2).state_dot;
	const V k4 = f(x0 + dt * k3).state_dot;
	if (out) *out = d1;
	return PlanarState::fromVec(x0 + dt / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4));
}
}  // namespace skidloc::dynamics
