// (28), (30), (31): a_I, the minimum stable turning radius and the S dynamics.

#include <skidloc/dynamics/stability.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace skidloc::dynamics;

TEST(Stability, HandComputedForTheDefaultRobot)
{
	const StabilityGeometry g{0.1075, 0.40, 0.27, 12.0, 0.5};
	// a_I = 1 + 12 (0.16 + 0.0729) / 2 = 2.3974; R_min = 2·2.3974·0.5/(12·0.4) = 0.49946 m.
	EXPECT_NEAR(aI(g), 2.3974, 1e-12);
	EXPECT_NEAR(minStableTurningRadius(g), 2 * 2.3974 * 0.5 / 4.8, 1e-12);
}

TEST(Stability, PredictTurn)
{
	const StabilityGeometry g{0.1075, 0.40, 0.27, 12.0, 0.5};
	constexpr double rpm = 2 * M_PI / 60;
	const auto p = predictTurn(g, skidloc::kinematics::SModel{}, 80 * rpm, 40 * rpm);
	EXPECT_NEAR(p.turning_radius, -0.6, 1e-12);  // (W/2)(ωL+ωR)/(ωR−ωL), turning right
	EXPECT_NEAR(p.gamma, 1.0 / 3.0, 1e-12);
	EXPECT_NEAR(p.s_hat, 0.176, 5e-4);
	EXPECT_TRUE(p.stable);
	EXPECT_FALSE(predictTurn(g, {}, 80 * rpm, 30 * rpm).stable);  // R = 0.44 m
	EXPECT_TRUE(std::isinf(predictTurn(g, {}, 50 * rpm, 50 * rpm).turning_radius));
}

TEST(Stability, SDecaysForWideTurnsAndGrowsBeyondTheLimit)
{
	// (28) with ω_L ≤ ω_R, v1 ≥ 0: the rate changes sign where y_Gc·v1/v2 = 2 I a_I/(m W).
	const StabilityGeometry g{0.1075, 0.40, 0.27, 12.0, 0.5};
	const double wl = 4.0, wr = 8.0;
	const double v1 = (1 / wl - 1 / wr) / g.wheel_radius, v2 = (1 / wl + 1 / wr) / g.wheel_radius;
	const double y_crit = 2 * g.yaw_inertia * aI(g) / (g.mass * g.track_width) * v2 / v1;
	EXPECT_GT(sDecayRate28(g, 8.0, wl, wr, 0.5 * y_crit), 0);
	EXPECT_NEAR(sDecayRate28(g, 8.0, wl, wr, y_crit), 0, 1e-9);
	EXPECT_LT(sDecayRate28(g, 8.0, wl, wr, 2 * y_crit), 0);
}

TEST(Stability, Zeta30)
{
	const StabilityGeometry g{0.1075, 0.40, 0.27, 12.0, 0.5};
	const skidloc::kinematics::SModel s;
	const auto z = zeta30(g, s, 8.0, 10.0, 0.6);
	EXPECT_NEAR(z.zeta1, 0.5 * 9.81 * 8 * 10 * (aI(g) + 12 * 0.4 * 0.6 * 0.039 / (2 * 0.5 * 0.249)),
	            1e-9);
	EXPECT_NEAR(z.zeta2,
	            std::sqrt(2.0) * 9.81 * 8 * 10 * 12 * 0.4 * 0.6 * 0.02148 / (8 * 0.5 * 0.249),
	            1e-9);
}
