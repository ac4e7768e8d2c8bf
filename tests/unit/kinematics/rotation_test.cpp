// eq. (1) rotation, (4c–e) Euler rates and the Jacobians used by (15), (16).

#include "../../common/numeric_jacobian.h"

#include <skidloc/kinematics/euler_rates.h>
#include <skidloc/kinematics/rotation.h>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

using namespace skidloc::kinematics;
using skidloc::test::numericJacobian;

namespace
{
const Euler kAttitudes[] = {
    {0, 0, 0}, {0.1, -0.2, 0.3}, {-0.4, 0.35, 2.5}, {0.05, 0.6, -1.2}, {1.0, -0.9, 3.0}};
}

TEST(Rotation, MatchesZYXComposition)
{
	for (const auto& e : kAttitudes)
	{
		const Eigen::Matrix3d expected = (Eigen::AngleAxisd(e[2], Eigen::Vector3d::UnitZ()) *
		                                  Eigen::AngleAxisd(e[1], Eigen::Vector3d::UnitY()) *
		                                  Eigen::AngleAxisd(e[0], Eigen::Vector3d::UnitX()))
		                                     .toRotationMatrix();
		EXPECT_TRUE(rotationBodyToInertial(e).isApprox(expected, 1e-12));
	}
}

TEST(Rotation, HandComputedYaw90)
{
	// Pure yaw of +90°: body x points along inertial Y.
	const Eigen::Vector3d v = bodyToInertial({0, 0, M_PI / 2}, {1, 0, 0});
	EXPECT_NEAR(v.x(), 0, 1e-12);
	EXPECT_NEAR(v.y(), 1, 1e-12);
	EXPECT_NEAR(v.z(), 0, 1e-12);
}

TEST(Rotation, IsOrthonormal)
{
	for (const auto& e : kAttitudes)
	{
		const Eigen::Matrix3d C = rotationBodyToInertial(e);
		EXPECT_TRUE((C * C.transpose()).isApprox(Eigen::Matrix3d::Identity(), 1e-12));
		EXPECT_NEAR(C.determinant(), 1.0, 1e-12);
	}
}

TEST(Rotation, PartialDerivativesMatchNumeric)
{
	for (const auto& e : kAttitudes)
	{
		RotationDerivatives d;
		rotationBodyToInertial(e, &d);
		const Eigen::Matrix3d* analytic[3] = {&d.d_roll, &d.d_pitch, &d.d_yaw};
		for (int k = 0; k < 3; ++k)
		{
			Euler ep = e, em = e;
			ep[k] += 1e-6;
			em[k] -= 1e-6;
			const Eigen::Matrix3d num =
			    (rotationBodyToInertial(ep) - rotationBodyToInertial(em)) / 2e-6;
			EXPECT_TRUE(analytic[k]->isApprox(num, 1e-7)) << "angle " << k << "\n"
			                                              << *analytic[k] << "\nvs\n"
			                                              << num;
		}
	}
}

TEST(Rotation, VectorJacobiansMatchNumeric)
{
	const Eigen::Vector3d a(0.3, -1.2, 9.7), v(1.1, 0.2, -0.05);
	for (const auto& e : kAttitudes)
	{
		Eigen::Matrix3d F_V, H_Th, H_V;
		bodyToInertial(e, a, &F_V);
		inertialToBody(e, v, &H_Th, &H_V);
		const auto num_FV = numericJacobian<3, 3>(
		    [&](const Eigen::Vector3d& x) { return bodyToInertial(x, a); }, e);
		const auto num_HT = numericJacobian<3, 3>(
		    [&](const Eigen::Vector3d& x) { return inertialToBody(x, v); }, e);
		const auto num_HV = numericJacobian<3, 3>(
		    [&](const Eigen::Vector3d& x) { return inertialToBody(e, x); }, v);
		EXPECT_TRUE(F_V.isApprox(num_FV, 1e-6));
		EXPECT_TRUE(H_Th.isApprox(num_HT, 1e-6));
		EXPECT_TRUE(H_V.isApprox(num_HV, 1e-6));
	}
}

TEST(EulerRates, LevelAttitudeGivesBodyRates)
{
	const Eigen::Vector3d w(0.1, -0.2, 0.7);
	EXPECT_TRUE(eulerRates({0, 0, 1.3}, w).isApprox(w, 1e-12));
}

TEST(EulerRates, HandComputed)
{
	// φ = 0.3, θ = 0.2, ω_B = (0, 0, 1): (4c) tanθ cosφ, (4d) −sinφ, (4e) cosφ/cosθ.
	const Eigen::Vector3d r = eulerRates({0.3, 0.2, 0}, {0, 0, 1});
	EXPECT_NEAR(r[0], std::tan(0.2) * std::cos(0.3), 1e-12);
	EXPECT_NEAR(r[1], -std::sin(0.3), 1e-12);
	EXPECT_NEAR(r[2], std::cos(0.3) / std::cos(0.2), 1e-12);
}

TEST(EulerRates, JacobiansMatchNumeric)
{
	const Eigen::Vector3d w(0.4, -0.3, 1.1);
	for (const auto& e : kAttitudes)
	{
		Eigen::Matrix3d F_Th, J_w;
		eulerRates(e, w, &F_Th, &J_w);
		const auto num_e =
		    numericJacobian<3, 3>([&](const Eigen::Vector3d& x) { return eulerRates(x, w); }, e);
		const auto num_w =
		    numericJacobian<3, 3>([&](const Eigen::Vector3d& x) { return eulerRates(e, x); }, w);
		EXPECT_TRUE(F_Th.isApprox(num_e, 1e-6)) << F_Th << "\nvs\n" << num_e;
		EXPECT_TRUE(J_w.isApprox(num_w, 1e-6));
	}
}

TEST(EulerRates, IntegratingRatesReproducesRotation)
{
	// Integrate (4c–e) for a constant body rate and compare with the exact rotation.
	const Eigen::Vector3d w(0.2, -0.1, 0.5);
	Euler e(0.1, 0.05, -0.3);
	const Eigen::Matrix3d C0 = rotationBodyToInertial(e);
	const double dt = 1e-4;
	for (int k = 0; k < 10000; ++k)  // 1 s, RK4
	{
		const auto k1 = eulerRates(e, w);
		const auto k2 = eulerRates(e + 0.5 * dt * k1, w);
		const auto k3 = eulerRates(e + 0.5 * dt * k2, w);
		const auto k4 = eulerRates(e + dt * k3, w);
		e += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
	}
	const Eigen::Matrix3d expected =
	    C0 * Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix();
	EXPECT_TRUE(rotationBodyToInertial(e).isApprox(expected, 1e-9));
}

TEST(EulerTrig, PrecomputedTrigGivesTheSameResults)
{
	// The EKF evaluates (1), (4b), (4c)–(4e) and (11) from one EulerTrig per attitude.
	const Euler e(0.3, -0.4, 2.5);
	const EulerTrig t(e);
	const Eigen::Vector3d v(0.7, -0.2, 0.1), w(0.05, -0.3, 1.1);
	Eigen::Matrix3d J1, J2, K1, K2;
	EXPECT_TRUE(eulerRates(e, w, &J1, &K1).isApprox(eulerRates(t, w, &J2, &K2), 1e-14));
	EXPECT_TRUE(J1.isApprox(J2, 1e-14));
	EXPECT_TRUE(K1.isApprox(K2, 1e-14));
	EXPECT_TRUE(bodyToInertial(e, v, &J1).isApprox(bodyToInertial(t, v, &J2), 1e-15));
	EXPECT_TRUE(J1.isApprox(J2, 1e-15));
	EXPECT_TRUE(inertialToBody(e, v, &J1, &K1).isApprox(inertialToBody(t, v, &J2, &K2), 1e-15));
	EXPECT_TRUE(J1.isApprox(J2, 1e-15) && K1.isApprox(K2, 1e-15));
	EXPECT_DOUBLE_EQ(t.sp, std::sin(2.5));
	EXPECT_DOUBLE_EQ(t.ct, std::cos(-0.4));
}
