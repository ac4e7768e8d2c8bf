// The EKF core (13)–(16) and SlipAwareEKF on synthetic input.

#include "../../common/ekf_fixtures.h"
#include "../../common/numeric_jacobian.h"
#include "../../common/test_robot.h"

#include <skidloc/estimation/ekf_core.h>
#include <skidloc/estimation/estimator_factory.h>
#include <skidloc/estimation/slip_aware_ekf.h>
#include <skidloc/mrpt/register.h>

#include <gtest/gtest.h>

#include <random>

using namespace skidloc;
using namespace skidloc::estimation;
using test::makeEkf;
using test::someState;

namespace
{

template <int N>
void checkPredictionJacobian()
{
	const Eigen::Vector3d a(0.3, -0.7, 9.9), w(0.02, -0.01, -1.05);
	const auto x = someState<N>();
	Eigen::Matrix<double, N, N> F;
	EkfCore<N>::predictState(x, a, w, 0.008, &F);
	const auto num =
	    test::numericJacobian<N, N>([&](const Eigen::Matrix<double, N, 1>& z)
	                                { return EkfCore<N>::predictState(z, a, w, 0.008); },
	                                x);
	EXPECT_TRUE(F.isApprox(num, 1e-6)) << F << "\nvs\n" << num;
}

}  // namespace

TEST(EkfCore, PredictionJacobianF15MatchesNumeric9States)
{
	checkPredictionJacobian<9>();
}
TEST(EkfCore, PredictionJacobianF15MatchesNumeric15States)
{
	checkPredictionJacobian<15>();
}

TEST(EkfCore, MeasurementJacobianH16MatchesNumeric)
{
	const auto x = someState<15>();
	for (int axis = 0; axis < 3; ++axis)
	{
		Eigen::Matrix<double, 1, 15> H;
		EkfCore<15>::bodyVelocity(x, axis, &H);
		const auto num = test::numericJacobian<1, 15>(
		    [&](const Eigen::Matrix<double, 15, 1>& z)
		    { return Eigen::Matrix<double, 1, 1>(EkfCore<15>::bodyVelocity(z, axis)); },
		    x);
		EXPECT_TRUE(H.isApprox(num, 1e-6)) << H << "\nvs\n" << num;
	}
}

TEST(EkfCore, JosephUpdateMatchesTheTextbookFormAndStaysPositiveDefinite)
{
	EkfCore<9> c;
	c.x = someState<9>();
	c.P = test::randomSpd<9>(3, 0.01, 1e-4);
	// Reference: (I − KH) P (I − KH)ᵀ + K R Kᵀ with explicit matrices.
	Eigen::Matrix<double, 1, 9> H;
	const double h = EkfCore<9>::bodyVelocity(c.x, 1, &H);
	const double R = 0.03 * 0.03, y = h + 0.02;
	const double S = (H * c.P * H.transpose()).value() + R;
	const Eigen::Matrix<double, 9, 1> K = c.P * H.transpose() / S;
	const Eigen::Matrix<double, 9, 9> IKH = Eigen::Matrix<double, 9, 9>::Identity() - K * H;
	const Eigen::Matrix<double, 9, 9> P_ref = IKH * c.P * IKH.transpose() + K * R * K.transpose();
	const Eigen::Matrix<double, 9, 1> x_ref = c.x + K * 0.02;
	EXPECT_NEAR(c.updateBodyVelocity(1, y, R), 0.02, 1e-12);
	EXPECT_TRUE(c.P.isApprox(P_ref, 1e-10));
	EXPECT_TRUE(c.x.isApprox(x_ref, 1e-12));
	EXPECT_TRUE(c.healthy());
	EXPECT_EQ(c.P, c.P.transpose());  // exactly
}

TEST(EkfCore, HuberWeightInflatesOnlyOutlyingInnovations)
{
	EkfCore<9> base;
	base.x = someState<9>();
	base.P = test::randomSpd<9>(3, 1e-4, 1e-6);  // HPHᵀ of the order of R
	Eigen::Matrix<double, 1, 9> H;
	const double h = EkfCore<9>::bodyVelocity(base.x, 1, &H);
	const double R = 0.03 * 0.03, sigma = std::sqrt((H * base.P * H.transpose()).value() + R);
	// Half a sigma, weight 1: the plain update, bit for bit.
	EkfCore<9> a = base, b = base;
	a.updateBodyVelocity(1, h + 0.5 * sigma, R);
	b.updateBodyVelocity(1, h + 0.5 * sigma, R, nullptr, 1.0);
	EXPECT_EQ(a.x, b.x);
	EXPECT_EQ(a.P, b.P);
	// Four sigmas with huber = 1: the update of a measurement with 4 R, which moves the state
	// less than the plain one does.
	EkfCore<9> plain = base, robust = base, inflated = base;
	plain.updateBodyVelocity(1, h + 4 * sigma, R);
	robust.updateBodyVelocity(1, h + 4 * sigma, R, nullptr, 1.0);
	inflated.updateBodyVelocity(1, h + 4 * sigma, 4 * R);
	EXPECT_TRUE(robust.x.isApprox(inflated.x, 1e-12));
	EXPECT_TRUE(robust.P.isApprox(inflated.P, 1e-12));
	// The step K ν shrinks by S / S' = (HPHᵀ + R) / (HPHᵀ + 4 R).
	const double hph = (H * base.P * H.transpose()).value();
	EXPECT_NEAR((robust.x - base.x).norm() / (plain.x - base.x).norm(), (hph + R) / (hph + 4 * R),
	            1e-9);
	EXPECT_TRUE(robust.healthy());
}

TEST(SlipAwareEKF, MeasurementSetsOfTheThreeSchemes)
{
	const auto s1 = MeasurementSet::scheme(1), s2 = MeasurementSet::scheme(2),
	           s3 = MeasurementSet::scheme(3);
	EXPECT_TRUE(s1.vz && s1.vx && !s1.vx_slip && !s1.vy);
	EXPECT_TRUE(s2.vz && s2.vx && s2.vx_slip && !s2.vy);
	EXPECT_TRUE(s3.vz && s3.vx && s3.vx_slip && s3.vy);
}

TEST(SlipAwareEKF, StationaryImuKeepsTheEstimateStill)
{
	for (const char* biases : {"false", "true"})
	{
		auto ekf = makeEkf(std::string("{scheme: 3, estimate_biases: ") + biases + "}");
		std::mt19937 rng(1);
		std::normal_distribution<double> n;
		const double t0 = 1.7e9;
		int estimates = 0;
		for (int k = 0; k < 1250; ++k)  // 10 s at 125 Hz, standing still, biased MEMS IMU
		{
			const double t = t0 + k / 125.0;
			if (k % 3 == 0) ekf->onWheelSpeeds({t, 0.02, 0.0, 0.0});
			ImuSample s{t,
			            {0.03 + 0.03 * n(rng), -0.02 + 0.03 * n(rng), 9.81 + 0.03 * n(rng)},
			            {0.003 + 0.002 * n(rng), -0.002 + 0.002 * n(rng), 0.004 + 0.002 * n(rng)}};
			estimates += ekf->onImu(s);
		}
		const auto st = ekf->state();
		EXPECT_EQ(estimates, 1250);
		// Zero wheel speed pins v_Bx, v_Bz = 0 pins the vertical, v_By = (x_M − Ŝ)ψ̇ ≈ 0: no
		// more than a few centimetres in 10 s; the static alignment (1 s) removes the gyro
		// offset (0.004 rad/s would give 0.04 rad) and levels away the horizontal accel bias.
		EXPECT_LT(st.position.head<2>().norm(), 0.05) << biases;
		EXPECT_LT(std::abs(st.euler.z()), 0.01) << biases;
		EXPECT_LT(st.velocity_body.norm(), 0.02) << biases;
		EXPECT_EQ(ekf->events().at("static_alignment"), 1u);
	}
}

TEST(SlipAwareEKF, BadSamplesAreSkippedAndCounted)
{
	auto ekf = makeEkf("{scheme: 3, max_gap: 0.5}");
	const double t0 = 1.7e9;
	ImuSample s{t0, {0, 0, 9.81}, {0, 0, 0}};
	EXPECT_TRUE(ekf->onImu(s));
	s.t = t0 + 0.008;
	EXPECT_TRUE(ekf->onImu(s));
	EXPECT_FALSE(ekf->onImu(s));  // repeated time
	s.t = t0 + 0.004;
	EXPECT_FALSE(ekf->onImu(s));  // backwards
	s.t = t0 + 0.02;
	s.accel_body.x() = std::nan("");
	EXPECT_FALSE(ekf->onImu(s));
	s.accel_body.x() = 0;
	s.t = t0 + 3.0;  // a 3 s gap
	EXPECT_TRUE(ekf->onImu(s));
	const auto ev = ekf->events();
	EXPECT_EQ(ev.at("imu_out_of_order"), 2u);
	EXPECT_EQ(ev.at("imu_non_finite"), 1u);
	EXPECT_EQ(ev.at("imu_gaps"), 1u);
	const auto st = ekf->state();
	EXPECT_TRUE(st.position.allFinite());
	EXPECT_GT(st.pose_cov(0, 0) + st.pose_cov(1, 1), 0.0);
	EXPECT_FALSE(ekf->onWheelSpeeds({t0 + 3.0, 0.02, 1, 1}));
	ekf->onWheelSpeeds({t0 + 2.0, 0.02, 1, 1});  // older than the last
	EXPECT_EQ(ekf->events().at("wheel_out_of_order"), 1u);
}

TEST(SlipAwareEKF, DivergenceIsResetAndCounted)
{
	auto ekf = makeEkf("{scheme: 3}");
	const double t0 = 1.7e9;
	for (int k = 0; k < 50; ++k)
	{
		const double t = t0 + k / 125.0;
		ekf->onWheelSpeeds({t, 0.008, 5, 5});
		// An absurd IMU (1e12 m/s²) drives the state and covariance to overflow.
		ekf->onImu({t, {k > 10 ? 1e300 : 0.0, 0, 9.81}, {0, 0, k > 10 ? 1e300 : 0.0}});
	}
	EXPECT_GE(ekf->events().at("filter_resets"), 1u);
	const auto st = ekf->state();
	EXPECT_TRUE(st.position.allFinite());
	EXPECT_TRUE(st.pose_cov.allFinite());
}

TEST(SlipAwareEKF, SchemeOptionIsChecked)
{
	EXPECT_EQ(makeEkf("{}")->parameters().scheme, 3);
	EXPECT_EQ(makeEkf("{scheme: 1}")->parameters().scheme, 1);  // what --scheme 1 sets
	EXPECT_THROW(makeEkf("{scheme: 5}"), io::ConfigError);
	EXPECT_THROW(makeEkf("{s_std: -1}"), io::ConfigError);
	EXPECT_THROW(makeEkf("{bogus: 1}"), io::ConfigError);
}

TEST(EkfCore, BlockSparseCovariancePropagationEqualsTheDenseProduct)
{
	EkfCore<15> c;
	c.x = someState<15>();
	c.P = test::randomSpd<15>(9);
	Eigen::Matrix<double, 15, 15> F;
	EkfCore<15>::predictState(c.x, {0.2, 0.5, 9.8}, {0.01, 0.02, -0.9}, 0.008, &F);
	const Eigen::Matrix<double, 15, 15> dense = F * c.P * F.transpose();
	c.propagateCovariance(F);
	EXPECT_TRUE(c.P.isApprox(dense, 1e-12));
}

TEST(EkfCore, CachedTrigonometryFollowsEveryChangeOfTheAttitude)
{
	EkfCore<15> c;
	const auto expectTrigOf = [&](const Eigen::Vector3d& e)
	{
		const kinematics::EulerTrig fresh(e);
		const kinematics::EulerTrig& t = c.trig();
		EXPECT_EQ(t.sf, fresh.sf);
		EXPECT_EQ(t.cf, fresh.cf);
		EXPECT_EQ(t.st, fresh.st);
		EXPECT_EQ(t.ct, fresh.ct);
		EXPECT_EQ(t.sp, fresh.sp);
		EXPECT_EQ(t.cp, fresh.cp);
	};
	expectTrigOf(Eigen::Vector3d::Zero());
	c.x = someState<15>();  // a direct write, as a reset does
	expectTrigOf(c.euler());
	c.x[kTh + 2] += 0.3;  // one angle only
	expectTrigOf(c.euler());
	c.P = test::randomSpd<15>(4);
	c.predict({0.2, 0.5, 9.8}, {0.1, -0.2, 0.9}, 0.008, ImuNoise{});
	expectTrigOf(c.euler());
	c.updateBodyVelocity(1, 0.05, 1e-4);
	expectTrigOf(c.euler());

	// The step through the cache equals the pure functions, which compute their own.
	EkfCore<15> d;
	d.x = someState<15>();
	d.P = test::randomSpd<15>(5);
	Eigen::Matrix<double, 15, 15> F;
	const auto x_pure = EkfCore<15>::predictState(d.x, {0.2, 0.5, 9.8}, {0.1, -0.2, 0.9}, 0.01, &F);
	d.predict({0.2, 0.5, 9.8}, {0.1, -0.2, 0.9}, 0.01, ImuNoise{});
	EXPECT_EQ(d.x, x_pure);
	Eigen::Matrix<double, 1, 15> H;
	const double v_pure = EkfCore<15>::bodyVelocity(d.x, 0, &H);
	const double y = v_pure + 0.1;
	EXPECT_EQ(d.updateBodyVelocity(0, y, 1e-3), y - v_pure);
}

namespace
{
std::shared_ptr<Estimator> makeNamed(const std::string& cls, const std::string& yaml)
{
	registerAllClasses_skidloc_mrpt();
	auto e = estimation::createEstimator(cls);
	io::YamlSection p(mrpt::containers::yaml::FromText(yaml), "test.yaml", "estimator.params");
	e->initialize(test::testRobot(), p);
	return e;
}

std::string configError(const std::string& cls, const std::string& yaml)
{
	try
	{
		makeNamed(cls, yaml);
	}
	catch (const io::ConfigError& e)
	{
		return e.what();
	}
	return "";
}
}  // namespace

// Issue 17: the baselines are configurations of one filter, not subclasses, and their YAML
// has no key they would ignore.
TEST(SlipAwareEKF, TheBaselinesAreItsConstraintsParameter)
{
	const auto conv = makeNamed("skidloc::ConventionalEKF", "{vx_std: 0.02}");
	const auto* fixed = dynamic_cast<const FixedConstraintsEKF*>(conv.get());
	ASSERT_NE(fixed, nullptr);
	EXPECT_EQ(fixed->parameters().constraints, SlipAwareEKF::Parameters::Constraints::no_slip);
	EXPECT_EQ(fixed->parameters().vx_std, 0.02);
	EXPECT_EQ(dynamic_cast<const SlipAwareEKF*>(conv.get()), nullptr);  // composition
	const auto imu = makeNamed("skidloc::ImuStrapdown", "{}");
	EXPECT_EQ(dynamic_cast<const FixedConstraintsEKF&>(*imu).parameters().constraints,
	          SlipAwareEKF::Parameters::Constraints::none);

	// The same filter by either name: identical estimates, sample for sample.
	const auto by_param = makeNamed("skidloc::SlipAwareEKF", "{constraints: no_slip}");
	const auto by_name = makeNamed("skidloc::ConventionalEKF", "{}");
	double t = 0;
	for (int k = 0; k < 2000; ++k, t += 0.008)
	{
		estimation::ImuSample s;
		s.t = t;
		s.accel_body = {0.2 * std::sin(t), 0.1, 9.81};
		s.gyro_body = {0, 0, 0.3 * std::sin(0.5 * t)};
		if (k % 5 == 0)
		{
			const estimation::WheelSpeedSample w{t, 0.04, 2.0 + std::sin(t), 2.5};
			by_param->onWheelSpeeds(w);
			by_name->onWheelSpeeds(w);
		}
		by_param->onImu(s);
		by_name->onImu(s);
	}
	const auto a = by_param->state(), b = by_name->state();
	EXPECT_EQ(a.position, b.position);
	EXPECT_EQ(a.euler, b.euler);
	EXPECT_EQ(a.pose_cov, b.pose_cov);
	EXPECT_GT(a.position.norm(), 0.1);  // it moved: the comparison is not of two zeros
}

TEST(SlipAwareEKF, KeysWithoutEffectForAConstraintSetAreErrors)
{
	// Each names the key, the file, and why.
	auto e = configError("skidloc::ConventionalEKF", "{scheme: 2}");
	EXPECT_NE(e.find("test.yaml"), std::string::npos) << e;
	EXPECT_NE(e.find("estimator.params.scheme"), std::string::npos) << e;
	EXPECT_NE(e.find("no effect with constraints: no_slip"), std::string::npos) << e;
	for (const char* k :
	     {"gate_raise: 9", "vy_huber: 1", "s_std: 0.04", "zupt_std: 0.01", "vx_slip: true"})
		EXPECT_NE(configError("skidloc::ConventionalEKF", std::string("{") + k + "}"), "") << k;
	for (const char* k : {"vx_std: 0.01", "online_calibration: auto", "constraints_correct: [yaw]"})
		EXPECT_NE(configError("skidloc::ImuStrapdown", std::string("{") + k + "}"), "") << k;
	// What applies is accepted.
	EXPECT_EQ(configError("skidloc::ConventionalEKF", "{vx_std: 0.01, estimate_biases: true}"), "");
	EXPECT_EQ(configError("skidloc::ImuStrapdown", "{gyro_noise_density: 1.0e-4}"), "");
	// The class fixes its constraints.
	e = configError("skidloc::ImuStrapdown", "{constraints: slip_aware}");
	EXPECT_NE(e.find("is fixed by skidloc::ImuStrapdown (none)"), std::string::npos) << e;
	EXPECT_NE(configError("skidloc::SlipAwareEKF", "{constraints: bogus}"), "");
}
