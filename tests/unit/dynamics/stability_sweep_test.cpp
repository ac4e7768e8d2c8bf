// The empirical stability sweep: runs judged from what the dynamics do.

#include <skidloc/dynamics/stability_sweep.h>
#include <skidloc/dynamics/steady_turn.h>

#include <gtest/gtest.h>

using namespace skidloc::dynamics;

namespace
{
RobotDynamicsParams firstRobot()  // config/robot.yaml
{
	RobotDynamicsParams p;
	p.mass_centre_x = 0.03;
	return p;
}
}  // namespace

TEST(StabilitySweep, WideTurnsAreStableTightOnesPastThePeak)
{
	const RobotDynamicsParams p = firstRobot();
	const TerrainMaterial& m = builtinMaterials().at("concrete");
	const auto wide = runSteadyTurn(p, m, 0.6, 1.0);
	EXPECT_TRUE(wide.stable());
	EXPECT_EQ(wide.sliding_share, 0.0);
	EXPECT_LT(wide.s_drift, 1e-6);  // settled
	EXPECT_NEAR(wide.yaw_ratio, 0.94, 0.02);
	EXPECT_NEAR(wide.S, steadyTurn(p, m, wide.omega_l, wide.omega_r).S, 1e-6);
	for (const double radius : {0.0, 0.3})  // a pivot turn and a tight one
	{
		const auto run = runSteadyTurn(p, m, 0.6, radius);
		EXPECT_TRUE(run.past_peak) << radius;
		EXPECT_FALSE(run.stable()) << radius;
		EXPECT_EQ(run.sliding_share, 1.0) << radius;
	}
	// The yaw-rate criterion: demanding 99 % of the commanded yaw rate fails a skid-steered
	// robot even in a wide turn (it turns at about 94 %).
	SweepOptions strict;
	strict.min_yaw_ratio = 0.99;
	const auto lost = runSteadyTurn(p, m, 0.6, 1.0, strict);
	EXPECT_TRUE(lost.turn_lost);
	EXPECT_FALSE(lost.stable());
}

TEST(StabilitySweep, GridAndBoundary)
{
	const RobotDynamicsParams p = firstRobot();
	const TerrainMaterial& m = builtinMaterials().at("concrete");
	SweepOptions o;
	o.outer_speeds = {0.9};
	o.radii = {0.2, 0.4, 0.6, 2.0};
	const auto runs = sweepStability(p, m, o);
	ASSERT_EQ(runs.size(), 4u);
	EXPECT_FALSE(runs[0].stable());
	EXPECT_FALSE(runs[1].stable());
	EXPECT_TRUE(runs[2].stable());
	EXPECT_TRUE(runs[3].stable());
	// In the stable region the derived steady turn is the simulated one, so the two
	// boundaries agree to the bisection's tolerance.
	const double empirical = empiricalMinStableRadius(p, m, 0.9, o, 0.005);
	EXPECT_NEAR(empirical, derivedMinStableRadius(p, m, 0.9), 0.01);
}

TEST(StabilitySweep, CompareStability)
{
	// Concrete at 0.6 m/s: the simulator's boundary is 0.45 m; (31) says 0.4995 m and the
	// derived S dynamics say every turn is stable.
	SweepOptions o;
	o.outer_speeds = {0.6};
	o.radii = {0.2, 0.4, 0.6, 1.0};
	const auto c = compareStability(firstRobot(), builtinMaterials().at("concrete"), 0.4995, o);
	ASSERT_EQ(c.runs.size(), 4u);
	ASSERT_EQ(c.empirical.size(), 1u);
	EXPECT_NEAR(c.empirical[0], c.derived[0], 0.01);
	EXPECT_EQ(c.derived_stable, (std::vector<bool>{false, false, true, true}));
	EXPECT_EQ(c.agreement_derived, 1.0);
	EXPECT_EQ(c.agreement_paper, 1.0);
	EXPECT_EQ(c.agreement_s_dynamics, 0.5);
	EXPECT_EQ(c.unstable, 2u);
	EXPECT_EQ(c.past_peak, 2u);
	EXPECT_EQ(c.diverging + c.turn_lost, 0u);
}
