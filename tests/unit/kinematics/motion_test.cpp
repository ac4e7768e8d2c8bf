// The skid-steer motion model: SE(2) exponential, twist Jacobian, increments and covariance.

#include "../../common/numeric_jacobian.h"

#include <skidloc/kinematics/skid_steer_motion.h>

#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>

using namespace skidloc::kinematics;
using skidloc::test::numericJacobian;

TEST(Se2Exp, StraightAndQuarterCircle)
{
	EXPECT_TRUE(se2Exp({1.0, 0.0, 0.0}).isApprox(Eigen::Vector3d(1, 0, 0)));
	// Arc of radius 1 through 90°: ends at (1, 1) heading +90°.
	const Eigen::Vector3d q = se2Exp({M_PI / 2, 0.0, M_PI / 2});
	EXPECT_NEAR(q.x(), 1.0, 1e-12);
	EXPECT_NEAR(q.y(), 1.0, 1e-12);
	EXPECT_NEAR(q.z(), M_PI / 2, 1e-12);
}

TEST(Se2Exp, JacobianMatchesNumericAlsoNearZeroRotation)
{
	for (const Eigen::Vector3d& tau :
	     {Eigen::Vector3d(0.3, -0.02, 0.4), Eigen::Vector3d(0.1, 0.01, 2e-5),
	      Eigen::Vector3d(0.5, 0.0, -1.5), Eigen::Vector3d(0.2, 0.03, 0.0)})
	{
		Eigen::Matrix3d J;
		se2Exp(tau, &J);
		const auto num =
		    numericJacobian<3, 3>([](const Eigen::Vector3d& x) { return se2Exp(x); }, tau, 1e-7);
		EXPECT_TRUE(J.isApprox(num, 1e-6)) << J << "\nvs\n" << num;
	}
}

TEST(SkidSteerTwist, JacobianMatchesNumeric)
{
	SkidSteerGeometry g;
	for (const WheelState& w :
	     {WheelState{8, 4, 0.05, -0.03}, WheelState{3, 9, -0.1, 0.12}, WheelState{6, 6.5, 0, 0}})
	{
		Eigen::Matrix3d J;
		skidSteerTwist(g, w, 0.01, &J);
		auto f = [&](const Eigen::Vector3d& u)
		{
			const auto t = skidSteerTwist(g, {u[0], u[1], w.lambda_l, w.lambda_r}, u[2]);
			return Eigen::Vector3d(t.v_x, t.v_y, t.yaw_rate);
		};
		const auto num = numericJacobian<3, 3>(f, Eigen::Vector3d(w.omega_l, w.omega_r, 0.01));
		EXPECT_TRUE(J.isApprox(num, 1e-6)) << J << "\nvs\n" << num;
	}
}

TEST(SkidSteerTwist, LateralVelocityFromSModel)
{
	// 80/40 rpm-like ratio without slip: γ = 1/3, Ŝ ≈ 17.6 cm, v_y = −Ŝ ψ̇ (eq. (3)).
	SkidSteerGeometry g{0.1, 0.4, SModel{}};
	const auto t = skidSteerTwist(g, {8, 4, 0, 0});
	EXPECT_NEAR(t.v_x, 0.6, 1e-12);
	EXPECT_NEAR(t.yaw_rate, -1.0, 1e-12);  // left faster: clockwise
	EXPECT_NEAR(t.v_y, g.s_model(1.0 / 3.0) * 1.0, 1e-12);
	EXPECT_GT(t.v_y, 0);  // turning right, G drifts left: outward
}

TEST(SkidSteerIncrement, StraightLineHasNoLateralMotion)
{
	SkidSteerGeometry g;
	const auto inc = skidSteerIncrement(g, {5, 5, 0, 0}, 2.0, MotionNoise{});
	EXPECT_NEAR(inc.delta.x(), 5 * g.wheel_radius * 2.0, 1e-12);
	EXPECT_NEAR(inc.delta.y(), 0, 1e-12);
	EXPECT_NEAR(inc.delta.z(), 0, 1e-12);
}

TEST(SkidSteerIncrement, CovarianceIsSymmetricPsdAndGrowsWithNoise)
{
	SkidSteerGeometry g;
	MotionNoise lo, hi;
	hi.omega_rel = 2 * lo.omega_rel;
	hi.omega_abs = 2 * lo.omega_abs;
	const auto a = skidSteerIncrement(g, {8, 4, 0, 0}, 0.1, lo);
	const auto b = skidSteerIncrement(g, {8, 4, 0, 0}, 0.1, hi);
	EXPECT_TRUE(a.cov.isApprox(a.cov.transpose()));
	Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(a.cov);
	EXPECT_GE(es.eigenvalues().minCoeff(), -1e-15);
	EXPECT_GT(b.cov(0, 0), a.cov(0, 0));
	EXPECT_GT(b.cov(2, 2), a.cov(2, 2));
}

TEST(SkidSteerIncrement, SmallStepsComposeToOneArc)
{
	// A constant twist integrated in 100 steps equals one step of 100·dt.
	SkidSteerGeometry g;
	const WheelState w{8, 4, 0, 0};
	const auto one = skidSteerIncrement(g, w, 1.0, MotionNoise{});
	Eigen::Vector3d p = Eigen::Vector3d::Zero();
	for (int k = 0; k < 100; ++k)
	{
		const auto d = skidSteerIncrement(g, w, 0.01, MotionNoise{}).delta;
		const double c = std::cos(p.z()), s = std::sin(p.z());
		p += Eigen::Vector3d(c * d.x() - s * d.y(), s * d.x() + c * d.y(), d.z());
	}
	EXPECT_TRUE(p.isApprox(one.delta, 1e-9)) << p.transpose() << " vs " << one.delta.transpose();
}
