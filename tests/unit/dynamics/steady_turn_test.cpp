// The stability analysis re-derived from the corrected (26): the S dynamics against the
// rigid-body dynamics, the steady turn against the simulated one, and the derived boundary
// (docs/equations.md, "(28)–(31) Stability").

#include <skidloc/dynamics/integrator.h>
#include <skidloc/dynamics/stability.h>
#include <skidloc/dynamics/steady_turn.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace skidloc::dynamics;

namespace
{
std::array<const TerrainMaterial*, kWheels> on(const TerrainMaterial& m)
{
	return {&m, &m, &m, &m};
}

RobotDynamicsParams firstRobot()  // config/robot.yaml
{
	RobotDynamicsParams p;
	p.mass_centre_x = 0.03;
	return p;
}

/** The paper's setting: friction linear far beyond the slips used, no rolling resistance. */
TerrainMaterial linearGround(double K, double K_y)
{
	return {"linear", FrictionCurve{K, 0.99, 1.0}, FrictionCurve{K_y, 0.99, 1.0}, 0.0};
}

PlanarState simulate(const RobotDynamicsParams& p, const TerrainMaterial& m, double wl, double wr,
                     double seconds)
{
	PlanarState s;
	const double dt = 1e-3;
	for (int k = 0; k < std::lround(seconds / dt); ++k)
	{
		const double f = std::min(1.0, k * dt / 0.5);
		s = rk4Step(p, s, f * wl, f * wr, on(m), dt);
	}
	return s;
}
}  // namespace

TEST(DerivedSDynamics, MatchesTheRigidBodyDynamics)
{
	// Ṡ = −(v̇_y ψ̇ − v_y ψ̈)/ψ̇² from robotDynamics() (mass centre at G, linear friction) at an
	// arbitrary state, against −rate·S + forcing; the printed (28) has no forcing and the
	// opposite sign of both m/I_G terms, and misses it.
	const RobotDynamicsParams p;  // mass centre at G
	for (const double K_y : {8.0, 1.0})
	{
		const TerrainMaterial m = linearGround(8.0, K_y);
		const PlanarState s{0, 0, 0, 0.4, 0.02, 0.8};
		const double wl = 3.0, wr = 6.0;
		const auto d = robotDynamics(p, s, wl, wr, on(m));
		const double dvy = d.state_dot[4], ddpsi = d.state_dot[5];
		const double S = -s.v_y / s.yaw_rate;
		const double S_dot = -(dvy * s.yaw_rate - s.v_y * ddpsi) / (s.yaw_rate * s.yaw_rate);
		const auto sd = derivedSDynamics(stabilityGeometry(p), 8.0, K_y, wl, wr, s.v_x, s.yaw_rate);
		EXPECT_NEAR(-sd.rate * S + sd.forcing, S_dot, 1e-9 * std::abs(S_dot)) << K_y;
		EXPECT_EQ(sd.forcing, s.v_x);
		const double printed =
		    -sDecayRate28(stabilityGeometry(p), 8.0, wl, wr, s.v_x / s.yaw_rate) * S;
		EXPECT_GT(std::abs(printed - S_dot), 0.3) << K_y;
	}
}

TEST(DerivedSDynamics, WithoutSlipTheRateDoesNotDependOnTheRadius)
{
	// (v_Gx/ψ̇) v1/v2 = W/2 without slip: rate = (g K_y v2/2)(1 − m L²/(4 I_G)) > 0 for both
	// robots, so S decays in every turn and the S dynamics give no minimum radius.
	const RobotDynamicsParams p;
	const StabilityGeometry g = stabilityGeometry(p);
	const double K = 8.0, K_y = 1.0, r = p.wheel_radius, W = p.track_width;
	for (const double wl : {1.0, 3.0, 5.0, 7.0})
	{
		const double wr = 8.0, v2 = (1 / wl + 1 / wr) / r;
		const auto sd = derivedSDynamics(g, K, K_y, wl, wr, 0.5 * r * (wl + wr), r * (wr - wl) / W);
		const double expected =
		    0.5 * 9.81 * K_y * v2 * (1 - g.mass * g.wheelbase * g.wheelbase / (4 * g.yaw_inertia));
		EXPECT_NEAR(sd.rate, expected, 1e-9 * expected) << wl;
		EXPECT_GT(sd.rate, 0) << wl;
	}
	// config/robots/jackal_like.yaml: 1 − 17 · 0.262² / (4 · 0.63) = 0.537 > 0 as well.
	EXPECT_GT(1 - 17.0 * 0.262 * 0.262 / (4 * 0.63), 0.5);
}

TEST(SteadyTurn, IsTheSteadyStateOfTheSDynamics)
{
	// At the steady turn (mass centre at G, no rolling resistance) the rate is g K_y v2/2 and
	// S = forcing/rate = 2 v_Gx/(g K_y v2) (docs/simulator.md's S for x_c = 0).
	const RobotDynamicsParams p;
	const TerrainMaterial m = linearGround(8.0, 1.0);
	const double wl = 4.0, wr = 8.0, v2 = (1 / wl + 1 / wr) / p.wheel_radius;
	const auto t = steadyTurn(p, m, wl, wr);
	ASSERT_TRUE(t.converged);
	const auto sd = derivedSDynamics(stabilityGeometry(p), 8.0, 1.0, wl, wr, t.v_x, t.yaw_rate);
	EXPECT_NEAR(sd.rate, 0.5 * 9.81 * 1.0 * v2, 1e-6);
	EXPECT_NEAR(t.S, sd.forcing / sd.rate, 1e-9);
	EXPECT_NEAR(t.S, 2 * t.v_x / (9.81 * 1.0 * v2), 1e-9);
}

TEST(SteadyTurn, EqualsTheSimulatedTurnWhereNoWheelIsPastItsPeak)
{
	const RobotDynamicsParams p = firstRobot();
	const auto materials = builtinMaterials();
	for (const char* name : {"concrete", "grass"})
		for (const auto& [v, radius] : {std::pair{0.6, 1.0}, {1.2, 2.0}, {0.3, 0.7}, {0.9, 1e6}})
		{
			const TerrainMaterial& m = materials.at(name);
			const auto w = wheelSpeedsForTurn(p, v, radius);
			const auto t = steadyTurn(p, m, w[0], w[1]);
			ASSERT_TRUE(t.converged);
			ASSERT_GT(t.friction_reserve, 0) << name << " " << radius;
			const auto s = simulate(p, m, w[0], w[1], 12.0);
			EXPECT_NEAR(t.v_x, s.v_x, 1e-6) << name << " " << radius;
			EXPECT_NEAR(t.v_y, s.v_y, 1e-6) << name << " " << radius;
			EXPECT_NEAR(t.yaw_rate, s.yaw_rate, 1e-6) << name << " " << radius;
		}
}

TEST(SteadyTurn, ReserveSaysWhichWheelsThePaperWouldCallSliding)
{
	// A tight turn on concrete: the inner rear wheel's lateral slip passes β_m = 0.7, as in
	// the simulated run; a wide one keeps every wheel within its peak.
	const RobotDynamicsParams p = firstRobot();
	const TerrainMaterial& m = builtinMaterials().at("concrete");
	const auto tight = wheelSpeedsForTurn(p, 0.6, 0.3), wide = wheelSpeedsForTurn(p, 0.6, 1.0);
	const auto t = steadyTurn(p, m, tight[0], tight[1]);
	EXPECT_LT(t.friction_reserve, 0);
	EXPECT_GT(std::abs(t.lateral_slip[1]), m.lateral.lambda_m);  // rear left, inner
	EXPECT_GT(steadyTurn(p, m, wide[0], wide[1]).friction_reserve, 0.2);
	DynamicsOutput out;
	rk4Step(p, simulate(p, m, tight[0], tight[1], 8.0), tight[0], tight[1], on(m), 1e-3, &out);
	EXPECT_TRUE(out.wheels[1].sliding);
}

TEST(SteadyTurn, WheelSpeedsForTurn)
{
	const RobotDynamicsParams p;
	const double W = p.track_width;
	auto w = wheelSpeedsForTurn(p, 0.5, 0.0);
	EXPECT_NEAR(w[0], -w[1], 1e-15);  // pivot turn
	EXPECT_NEAR(w[1] * p.wheel_radius, 0.5, 1e-15);
	EXPECT_NEAR(wheelSpeedsForTurn(p, 0.5, 0.5 * W)[0], 0.0, 1e-15);  // inner wheels stopped
	w = wheelSpeedsForTurn(p, 0.8, 1.3);
	EXPECT_NEAR(0.5 * W * (w[0] + w[1]) / (w[1] - w[0]), 1.3, 1e-12);
}

TEST(SteadyTurn, DerivedBoundary)
{
	// Concrete, first robot, 0.9 m/s outer rim speed: the spiral dataset starts sliding at a
	// no-slip radius of 0.46 m (docs/simulator.md).
	const RobotDynamicsParams p = firstRobot();
	const TerrainMaterial& m = builtinMaterials().at("concrete");
	const double rb = derivedMinStableRadius(p, m, 0.9);
	EXPECT_GT(rb, 0.44);
	EXPECT_LT(rb, 0.50);
	for (const auto& [radius, sign] : {std::pair{rb + 0.002, 1}, {rb - 0.002, -1}})
	{
		const auto w = wheelSpeedsForTurn(p, 0.9, radius);
		EXPECT_EQ(steadyTurn(p, m, w[0], w[1]).friction_reserve >= 0, sign > 0) << radius;
	}
	// Sand grips far less sideways: the boundary moves out.
	EXPECT_GT(derivedMinStableRadius(p, builtinMaterials().at("sand"), 0.9), 1.0);
}

TEST(SteadyTurn, SmallestStableRadius)
{
	EXPECT_NEAR(smallestStableRadius([](double r) { return r >= 0.37; }, 10.0, 1e-4), 0.37, 1e-4);
	EXPECT_EQ(smallestStableRadius([](double) { return true; }, 10.0, 1e-4), 0.0);
	EXPECT_TRUE(std::isinf(smallestStableRadius([](double) { return false; }, 10.0, 1e-4)));
}

TEST(SteadyTurn, TabulatedBoundaryFollowsTheDirectOne)
{
	const RobotDynamicsParams p = firstRobot();
	const TerrainMaterial& m = builtinMaterials().at("grass");
	DerivedStabilityBoundary b(p, m, 0.02);
	for (const double v : {0.2, 0.5, 0.8, 0.9, 1.33})
	{
		const double w = v / p.wheel_radius;
		// The outer side is the faster one, turning either way.
		EXPECT_NEAR(b(0.3 * w, w), derivedMinStableRadius(p, m, v), 0.003) << v;
		EXPECT_EQ(b(w, -0.2 * w), b(0.3 * w, w)) << v;
	}
}
