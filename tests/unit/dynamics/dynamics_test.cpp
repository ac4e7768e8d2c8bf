// The planar robot dynamics: symmetry, rotation, momentum and power balance, agreement with the
// printed (26a)–(26c), and convergence of the fixed-step integration.

#include <skidloc/dynamics/integrator.h>
#include <skidloc/dynamics/paper_dynamics.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace skidloc::dynamics;

namespace
{
constexpr double kRpm = 2 * M_PI / 60;

std::array<const TerrainMaterial*, kWheels> on(const TerrainMaterial& m)
{
	return {&m, &m, &m, &m};
}

TerrainMaterial concrete()
{
	TerrainMaterial m;
	m.longitudinal = {8.0, 0.1, 0.7};
	m.lateral = {1.0, 0.7, 0.8};
	m.rolling_resistance = 0.02;
	return m;
}

PlanarState drive(const RobotDynamicsParams& p, const TerrainMaterial& m, double wl, double wr,
                  double seconds, double dt = 1e-3)
{
	PlanarState s;
	const int n = static_cast<int>(std::lround(seconds / dt));
	for (int k = 0; k < n; ++k)
	{
		const double f = std::min(1.0, k * dt / 0.5);  // 0.5 s ramp from rest
		s = rk4Step(p, s, f * wl, f * wr, on(m), dt);
	}
	return s;
}
}  // namespace

TEST(RobotDynamics, StraightDrivingKeepsYawAndLateralVelocityZero)
{
	RobotDynamicsParams p;
	p.mass_centre_x = 0.03;
	const auto s = drive(p, concrete(), 60 * kRpm, 60 * kRpm, 10.0);
	EXPECT_NEAR(s.yaw, 0.0, 1e-12);
	EXPECT_NEAR(s.yaw_rate, 0.0, 1e-12);
	EXPECT_NEAR(s.v_y, 0.0, 1e-12);
	EXPECT_NEAR(s.y, 0.0, 1e-12);
	// Rolling resistance needs a small driving slip: slightly below the rim speed.
	const double rim = p.wheel_radius * 60 * kRpm;
	EXPECT_LT(s.v_x, rim);
	EXPECT_GT(s.v_x, 0.97 * rim);
}

TEST(RobotDynamics, PureRotationStaysInPlace)
{
	RobotDynamicsParams p;  // mass centre at G
	const auto s = drive(p, concrete(), -40 * kRpm, 40 * kRpm, 5.0);
	EXPECT_NEAR(s.x, 0.0, 1e-9);
	EXPECT_NEAR(s.y, 0.0, 1e-9);
	EXPECT_NEAR(s.v_x, 0.0, 1e-9);
	EXPECT_GT(s.yaw_rate, 0.3);  // counter-clockwise, but far below the no-slip value
	EXPECT_LT(s.yaw_rate, p.wheel_radius * 80 * kRpm / p.track_width);
}

TEST(RobotDynamics, MirrorSymmetry)
{
	RobotDynamicsParams p;
	p.mass_centre_x = 0.03;
	const auto a = drive(p, concrete(), 80 * kRpm, 40 * kRpm, 6.0);
	const auto b = drive(p, concrete(), 40 * kRpm, 80 * kRpm, 6.0);
	EXPECT_NEAR(a.x, b.x, 1e-9);
	EXPECT_NEAR(a.y, -b.y, 1e-9);
	EXPECT_NEAR(a.yaw, -b.yaw, 1e-9);
	EXPECT_NEAR(a.v_y, -b.v_y, 1e-9);
}

TEST(RobotDynamics, MomentumIsConservedWithoutFriction)
{
	RobotDynamicsParams p;
	p.mass_centre_x = 0.05;
	TerrainMaterial ice;
	ice.longitudinal.K = 0;
	ice.lateral.K = 0;
	ice.rolling_resistance = 0;
	PlanarState s;
	s.v_x = 0.5;
	s.v_y = 0.1;
	s.yaw_rate = 0.8;
	// The mass centre moves in a straight line at constant speed; the yaw rate is constant.
	const auto centre = [&](const PlanarState& q)
	{
		return Eigen::Vector2d(q.x + std::cos(q.yaw) * p.mass_centre_x,
		                       q.y + std::sin(q.yaw) * p.mass_centre_x);
	};
	const Eigen::Vector2d c0 = centre(s);
	PlanarState q = s;
	for (int k = 0; k < 2000; ++k) q = rk4Step(p, q, 5.0, 3.0, on(ice), 1e-3);
	const Eigen::Vector2d v_c(0.5, 0.1 + 0.8 * p.mass_centre_x);  // velocity of C at t = 0
	EXPECT_NEAR((centre(q) - c0 - 2.0 * v_c).norm(), 0.0, 1e-9);
	EXPECT_NEAR(q.yaw_rate, 0.8, 1e-12);
}

TEST(RobotDynamics, KineticEnergyChangesByThePowerOfTheContactForces)
{
	RobotDynamicsParams p;
	p.mass_centre_x = 0.03;
	const auto m = concrete();
	PlanarState s;
	s.v_x = 0.4;
	s.v_y = 0.05;
	s.yaw_rate = -0.6;
	const double wl = 8.0, wr = 4.0;
	const auto energy = [&](const PlanarState& q)
	{
		const double vcx = q.v_x, vcy = q.v_y + q.yaw_rate * p.mass_centre_x;
		return 0.5 * p.mass * (vcx * vcx + vcy * vcy) +
		       0.5 * p.yaw_inertia * q.yaw_rate * q.yaw_rate;
	};
	const auto d = robotDynamics(p, s, wl, wr, on(m));
	double power = 0;  // Σ F_i · v_i over the wheel-centre velocities
	for (int i = 0; i < kWheels; ++i)
	{
		const auto pos = p.wheelPosition(i);
		power += d.wheels[i].force_x * (s.v_x - s.yaw_rate * pos.y()) +
		         d.wheels[i].force_y * (s.v_y + s.yaw_rate * pos.x());
	}
	const double h = 1e-6;
	const auto s2 = rk4Step(p, s, wl, wr, on(m), h);
	EXPECT_NEAR((energy(s2) - energy(s)) / h, power, 1e-3 * std::abs(power) + 1e-6);
}

TEST(RobotDynamics, ForcesReproduceEq26InTheStableRegion)
{
	// The paper's assumptions: mass centre at G, equal loads, no rolling resistance, lateral
	// slip v_y/(rω) with the same stiffness K, |λ| ≤ λ_m. (26) omits the centripetal terms
	// ψ̇ v_Gy (26a) and −ψ̇ v_Gx (26b) of the rotating frame: compare the force terms
	// (docs/equations.md), and ψ̈ directly.
	RobotDynamicsParams p;
	TerrainMaterial m;
	m.longitudinal = {8.0, 0.1, 0.7};
	m.lateral = {8.0, 0.999, 1.0};  // linear lateral force, stiffness K: the paper's (26b)
	m.rolling_resistance = 0;
	for (const auto& [vx, vy, w, wl, wr] :
	     std::vector<std::array<double, 5>>{{0.62, 0.04, -1.0, 8.38, 4.19},
	                                        {0.5, -0.02, 0.7, 3.6, 6.1},
	                                        {0.33, 0.0, 0.1, 3.0, 3.2}})
	{
		PlanarState s;
		s.v_x = vx;
		s.v_y = vy;
		s.yaw_rate = w;
		const auto d = robotDynamics(p, s, wl, wr, on(m));
		ASSERT_LE(std::abs(d.wheels[0].slip), m.longitudinal.lambda_m);
		ASSERT_LE(std::abs(d.wheels[2].slip), m.longitudinal.lambda_m);
		PaperDynamicsInput in{vx, vy, w, wl, wr, d.wheels[0].slip, d.wheels[2].slip};
		const auto paper = paperDynamics(m.longitudinal, p.wheel_radius, p.track_width, p.wheelbase,
		                                 p.mass, p.yaw_inertia, p.gravity, in);
		const double fx_over_m = d.state_dot[3] - w * vy;  // remove the centripetal term
		const double fy_over_m = d.state_dot[4] + w * vx;
		EXPECT_NEAR(fx_over_m, paper[0], 1e-9);    // (26a)
		EXPECT_NEAR(fy_over_m, paper[1], 1e-9);    // (26b)
		EXPECT_NEAR(d.yaw_accel, paper[2], 1e-9);  // (26c)
	}
}

TEST(RobotDynamics, HalvingTheStepChangesTheTrajectoryByLessThanAMillimetre)
{
	RobotDynamicsParams p;
	p.mass_centre_x = 0.03;
	const auto m = concrete();
	// 60 s of figure-eight-like driving: 80/40, ramps of 10 rpm/s to 40/80 and back.
	const auto command = [](double t) -> std::pair<double, double>
	{
		const double ramp = std::min(1.0, t / 0.5);
		const double ph = std::fmod(t, 24.0);
		double l = 80, r = 40;
		if (ph >= 8 && ph < 12)
			l = 80 - 10 * (ph - 8), r = 40 + 10 * (ph - 8);
		else if (ph >= 12 && ph < 20)
			l = 40, r = 80;
		else if (ph >= 20)
			l = 40 + 10 * (ph - 20), r = 80 - 10 * (ph - 20);
		return {ramp * l * kRpm, ramp * r * kRpm};
	};
	const auto run = [&](double dt)
	{
		PlanarState s;
		const long n = std::lround(60.0 / dt);
		for (long k = 0; k < n; ++k)
		{
			const auto [wl, wr] = command(k * dt);
			s = rk4Step(p, s, wl, wr, on(m), dt);
		}
		return s;
	};
	const auto a = run(1e-3), b = run(5e-4);
	EXPECT_LT(std::hypot(a.x - b.x, a.y - b.y), 1e-3);  // the requirement
	EXPECT_GT(std::hypot(a.x, a.y), 0.1) << "it went somewhere";
}

TEST(RobotDynamics, StaticLoadsFollowTheMassCentre)
{
	RobotDynamicsParams p;
	p.mass_centre_x = 0.03;
	double total = 0, moment = 0;
	for (int i = 0; i < kWheels; ++i)
	{
		total += p.normalLoad(i);
		moment += p.normalLoad(i) * p.wheelPosition(i).x();
	}
	EXPECT_NEAR(total, p.mass * p.gravity, 1e-9);
	EXPECT_NEAR(moment / total, p.mass_centre_x, 1e-12);
}
