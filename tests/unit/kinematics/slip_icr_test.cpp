// eq. (2) slip, (7) clipping, (3) S and ICRs, (5)–(8) body velocities.

#include <skidloc/kinematics/body_velocity.h>
#include <skidloc/kinematics/icr.h>
#include <skidloc/kinematics/wheel_slip.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace skidloc::kinematics;

TEST(WheelSlip, HandComputed)
{
	// r = 0.1 m, ω = 10 rad/s: rim speed 1 m/s; wheel centre at 0.8 m/s gives λ = 0.2.
	EXPECT_NEAR(wheelSlip(0.1, 10, 0.8), 0.2, 1e-12);
	EXPECT_NEAR(wheelSlip(0.1, 10, 1.0), 0.0, 1e-12);
	EXPECT_NEAR(wheelSlip(0.1, 10, 1.25), -0.25, 1e-12);  // braking
	EXPECT_NEAR(wheelSlip(0.1, -10, -0.8), 0.2, 1e-12);   // reverse, same slip
	EXPECT_EQ(wheelSlip(0.1, 0.0, 0.3), 0.0);             // standstill: defined as 0
	EXPECT_NEAR(wheelCentreSpeed(0.1, 10, wheelSlip(0.1, 10, 0.73)), 0.73, 1e-12);
}

TEST(WheelSlip, ClippingRule7)
{
	// ω_L > ω_R (turning right): left keeps λ ≥ 0, right keeps λ ≤ 0.
	auto c = clipSlips(8, 4, 0.1, 0.05);
	EXPECT_EQ(c.left, 0.1);
	EXPECT_EQ(c.right, 0.0);
	c = clipSlips(8, 4, -0.1, -0.05);
	EXPECT_EQ(c.left, 0.0);
	EXPECT_EQ(c.right, -0.05);
	// Mirror: ω_L < ω_R.
	c = clipSlips(4, 8, 0.05, 0.1);
	EXPECT_EQ(c.left, 0.0);
	EXPECT_EQ(c.right, 0.1);
	// Equal speeds: both sides count as the "≥" branch: driving slip kept.
	c = clipSlips(5, 5, 0.1, -0.1);
	EXPECT_EQ(c.left, 0.1);
	EXPECT_EQ(c.right, 0.0);
}

TEST(Icr, SFromEq3AndGating)
{
	PlanarTwist t{1.0, -0.05, 0.5};
	ASSERT_TRUE(longitudinalIcr(t, 0.01).has_value());
	EXPECT_NEAR(*longitudinalIcr(t, 0.01), 0.1, 1e-12);
	t.yaw_rate = 0.001;
	EXPECT_FALSE(longitudinalIcr(t, 0.01).has_value());
	t.yaw_rate = std::nan("");
	EXPECT_FALSE(longitudinalIcr(t, 0.01).has_value());
}

TEST(Icr, NoSlipPutsSideIcrsOnTheWheelLines)
{
	const double r = 0.1, W = 0.4;
	const WheelState w{4.0, 8.0, 0, 0};
	const PlanarTwist t = twistFromWheels(r, W, w, 0.0);
	const auto icr = icrLocations(t, r, w.omega_l, w.omega_r, 1e-6);
	ASSERT_TRUE(icr);
	EXPECT_NEAR(icr->y_left, W / 2, 1e-12);
	EXPECT_NEAR(icr->y_right, -W / 2, 1e-12);
	EXPECT_NEAR(icr->y_body, t.v_x / t.yaw_rate, 1e-12);
	// v = 0.6 m/s, ψ̇ = 1 rad/s → turning radius 0.6 m.
	EXPECT_NEAR(icr->y_body, 0.6, 1e-12);
}

TEST(Icr, SlipMovesSideIcrsOutward)
{
	// With skidding, the treads' ICRs lie outside the wheel lines (|y_l|, |y_r| > W/2).
	const double r = 0.1, W = 0.4;
	const WheelState w{4.0, 8.0, -0.1, 0.2};  // inner (left) brakes, outer (right) drives
	const PlanarTwist t = twistFromWheels(r, W, w, 0.05, false);
	const auto icr = icrLocations(t, r, w.omega_l, w.omega_r, 1e-6);
	ASSERT_TRUE(icr);
	EXPECT_GT(icr->y_left, W / 2);
	EXPECT_LT(icr->y_right, -W / 2);
	EXPECT_NEAR(icr->x, 0.05, 1e-12);  // all ICRs share x = S
}

TEST(BodyVelocity, ForwardSpeedEq6)
{
	const double r = 0.1;
	// No slip: mean rim speed.
	EXPECT_NEAR(forwardSpeedFromWheels(r, {8, 4, 0, 0}), 0.6, 1e-12);
	// Slip feedback with the clipping of (7): ω_L > ω_R keeps λ_L = 0.1, drops λ_R = 0.05.
	// v = 0.05 [(8 + 4) − (0.1·8 + 0·4)] = 0.56
	EXPECT_NEAR(forwardSpeedFromWheels(r, {8, 4, 0.1, 0.05}), 0.56, 1e-12);
	// Without clipping: 0.05 [12 − (0.8 + 0.2)] = 0.55
	EXPECT_NEAR(forwardSpeedFromWheels(r, {8, 4, 0.1, 0.05}, false), 0.55, 1e-12);
}

TEST(BodyVelocity, ImuOffsetsFollowRigidBody)
{
	// IMU at (x_M, y_M) = (0.2, 0.1); G moves at (1, −0.05) with ψ̇ = 0.5.
	// Rigid body: v_M = v_G + ψ̇ ẑ × r_M = (1 − 0.5·0.1, −0.05 + 0.5·0.2) = (0.95, 0.05).
	const double S = 0.1;  // = −v_Gy/ψ̇
	EXPECT_NEAR(imuForwardVelocity(1.0, 0.5, 0.1), 0.95, 1e-12);
	EXPECT_NEAR(imuLateralVelocity(S, 0.5, 0.2), 0.05, 1e-12);
	EXPECT_EQ(imuVerticalVelocity(), 0.0);  // eq. (5)
}

TEST(BodyVelocity, MirrorSymmetry)
{
	// Swapping the sides mirrors the motion: same v_x, opposite ψ̇ and v_y.
	const double r = 0.11, W = 0.4;
	const WheelState w{7.0, 3.0, 0.08, -0.04}, m{3.0, 7.0, -0.04, 0.08};
	const auto a = twistFromWheels(r, W, w, 0.12), b = twistFromWheels(r, W, m, 0.12);
	EXPECT_NEAR(a.v_x, b.v_x, 1e-12);
	EXPECT_NEAR(a.yaw_rate, -b.yaw_rate, 1e-12);
	EXPECT_NEAR(a.v_y, -b.v_y, 1e-12);
}
