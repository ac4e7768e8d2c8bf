// The pieces that make SlipAwareEKF robust: standstill detection and the static alignment,
// consider (masked) updates, the slide gate, the mid-interval prediction, the 20-state
// measurement gradients, and the filter's behaviour built from them.

#include "../../common/ekf_fixtures.h"
#include "../../common/numeric_jacobian.h"
#include "../../common/test_robot.h"

#include <skidloc/estimation/constraint_gate.h>
#include <skidloc/estimation/ekf_core.h>
#include <skidloc/estimation/estimator_factory.h>
#include <skidloc/estimation/slip_aware_ekf.h>
#include <skidloc/estimation/standstill.h>
#include <skidloc/kinematics/s_model.h>
#include <skidloc/mrpt/register.h>

#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>

#include <random>

using namespace skidloc;
using namespace skidloc::estimation;
using test::makeEkf;
using test::someState;

TEST(Standstill, StillOnlyAfterTheSettleTimeAndWhileWheelDataIsFresh)
{
	StandstillDetector::Parameters p;
	p.settle_time = 0.2;
	p.wheel_timeout = 0.1;
	StandstillDetector d(p);
	EXPECT_FALSE(d.wheelsKnown(0.0));
	EXPECT_FALSE(d.still(0.0));
	d.onWheels({0.02, 0.02, 0.0, 0.0});  // still over (0, 0.02]
	EXPECT_TRUE(d.wheelsKnown(0.03));
	EXPECT_FALSE(d.still(0.1));  // 0.1 s still: not yet
	EXPECT_FALSE(d.moving(0.1));
	for (int k = 2; k <= 12; ++k) d.onWheels({0.02 * k, 0.02, 0.0, 0.0});
	EXPECT_TRUE(d.still(0.24));
	EXPECT_FALSE(d.still(0.5));  // the last reading is 0.26 s old
	d.onWheels({0.26, 0.02, 0.5, 0.5});
	EXPECT_TRUE(d.moving(0.26));
	EXPECT_FALSE(d.still(0.26));
}

TEST(StaticAlignment, WaitsForTheWheelsThenEndsOnceWhenTheyTurn)
{
	// The IMU comes first, the first wheel speed two encoder readings later (speeds need two
	// readings): that start is the case the alignment used to miss.
	StandstillDetector wheels;
	StaticAlignment a(1.0, 10);
	int ended = 0, k = 0;
	for (; k < 200; ++k)
	{
		const double t = k / 125.0;
		if (k > 0 && k % 3 == 0 && t > 0.03) wheels.onWheels({t, 0.02, t < 1.2 ? 0.0 : 2.0, 0.0});
		ended += a.add({t, {0.1, 0.0, 9.8}, {0.0, 0.0, 0.004}}, wheels);
	}
	EXPECT_EQ(ended, 1);
	EXPECT_FALSE(a.active());
	EXPECT_GE(a.samples(), 120);  // the whole second (125 samples), the provisional ones too
	EXPECT_NEAR(a.meanGyro().z(), 0.004, 1e-12);
	EXPECT_NEAR(a.meanAccel().x(), 0.1, 1e-12);
}

TEST(StaticAlignment, GivesNothingWhenTheRobotIsMovingFromTheStart)
{
	StandstillDetector wheels;
	StaticAlignment a(1.0, 10);
	int ended = 0;
	for (int k = 0; k < 200; ++k)
	{
		const double t = k / 125.0;
		if (k % 3 == 0 && k > 0) wheels.onWheels({t, 0.02, 3.0, 3.0});
		ended += a.add({t, {0.1, 0.0, 9.8}, {0.0, 0.0, 0.004}}, wheels);
	}
	EXPECT_EQ(ended, 0);
	EXPECT_FALSE(a.active());
}

TEST(ConstraintGate, RaisesOnPersistentOutliersClearsWithHysteresisAndIsBounded)
{
	ConstraintGate::Parameters p;
	p.raise = 9;
	p.clear = 4;
	p.time_constant = 0.1;
	p.max_duration = 3.0;
	p.holdoff = 1.0;
	ConstraintGate g(p);
	const double dt = 0.008;
	// One outlier does not raise (the low-pass), a persistent one does within ~0.1 s.
	EXPECT_FALSE(g.sliding(100, dt));
	for (int k = 0; k < 20; ++k) g.sliding(1, dt);
	int steps = 0;
	while (!g.sliding(30, dt)) ++steps;
	EXPECT_LT(steps * dt, 0.1);
	// Between the levels it stays raised; below the clear level it ends.
	for (int k = 0; k < 100; ++k) EXPECT_TRUE(g.sliding(6, dt));
	for (int k = 0; k < 100; ++k) g.sliding(1, dt);
	EXPECT_FALSE(g.sliding(1, dt));
	EXPECT_EQ(g.slides(), 1u);
	// A residual that never goes away: the slide ends after max_duration, and none starts
	// during the hold-off.
	double t = 0;
	while (t < 0.5) g.sliding(1, dt), t += dt;  // past the hold-off of the first end
	bool was = false;
	std::vector<double> starts, lengths;
	for (t = 0; t < 10; t += dt)
	{
		const bool s = g.sliding(50, dt);
		if (s && !was) starts.push_back(t), lengths.push_back(0);
		if (s) lengths.back() += dt;
		was = s;
	}
	ASSERT_GE(starts.size(), 2u);
	EXPECT_NEAR(starts[1] - starts[0], p.max_duration + p.holdoff, 0.05);
	for (double l : lengths) EXPECT_LE(l, p.max_duration + 1.5 * dt);
	EXPECT_GE(g.timeouts(), 1u);
}

TEST(EkfCore, AMaskedUpdateLeavesConsiderStatesAndIsTheJosephFormOfItsGain)
{
	EkfCore<15> c;
	c.x = someState<15>();
	c.P = test::randomSpd<15>(3, 0.01, 1e-4);
	const EkfCore<15> before = c;
	EkfCore<15>::Vec mask = EkfCore<15>::Vec::Ones();
	mask[kTh + 2] = 0;
	mask.segment<3>(kBg).setZero();
	EkfCore<15>::Vec K;
	const double R = 4e-4, y = 0.3;
	EkfCore<15>::Row H;
	EkfCore<15>::bodyVelocity(before.x, 1, &H);
	const double nu = c.updateBodyVelocity(1, y, R, &K, 0, &mask);
	EXPECT_EQ(c.x[kTh + 2], before.x[kTh + 2]);
	EXPECT_TRUE((c.x.segment<3>(kBg) - before.x.segment<3>(kBg)).isZero(0));
	EXPECT_EQ(K[kTh + 2], 0.0);
	// The optimal gain, masked, and P from the Joseph form with that gain.
	const double S = (H * before.P * H.transpose()).value() + R;
	const EkfCore<15>::Vec K_ref = (before.P * H.transpose() / S).cwiseProduct(mask);
	EXPECT_TRUE(K.isApprox(K_ref, 1e-12));
	const EkfCore<15>::Mat IKH = EkfCore<15>::Mat::Identity() - K_ref * H;
	const EkfCore<15>::Mat P_ref = IKH * before.P * IKH.transpose() + K_ref * R * K_ref.transpose();
	EXPECT_TRUE(c.P.isApprox(P_ref, 1e-10));
	EXPECT_TRUE((c.x - before.x).isApprox(K_ref * nu, 1e-12));
	EXPECT_TRUE(c.healthy());
	// A consider state's variance never shrinks.
	EXPECT_GE(c.P(kTh + 2, kTh + 2), before.P(kTh + 2, kTh + 2) - 1e-15);
}

TEST(EkfCore, MidIntervalPredictionJacobianMatchesNumeric)
{
	const Eigen::Vector3d a(0.3, -0.7, 9.9), w(0.02, -0.01, -1.05);
	const auto check = [&](auto core)
	{
		using C = decltype(core);
		const auto x = someState<C::Vec::RowsAtCompileTime>();
		typename C::Mat F;
		C::predictState(x, a, w, 0.008, &F, true);
		const auto num =
		    test::numericJacobian<C::Vec::RowsAtCompileTime, C::Vec::RowsAtCompileTime>(
		        [&](const typename C::Vec& z)
		        { return C::predictState(z, a, w, 0.008, nullptr, true); },
		        x);
		EXPECT_TRUE(F.isApprox(num, 1e-6)) << F - num;
		// The block-structured F P Fᵀ equals the dense product.
		C c;
		c.x = x;
		c.P = test::randomSpd<C::Vec::RowsAtCompileTime>(5, 0.01, 1e-4);
		const typename C::Mat dense = F * c.P * F.transpose();
		c.propagateCovariance(F);
		EXPECT_TRUE(c.P.isApprox(dense, 1e-10));
	};
	check(EkfCore<9>{});
	check(EkfCore<15>{});
	check(EkfCore<20>{});
}

TEST(EkfCore, AModelThatDependsOnParameterStatesHasTheirGradientInH)
{
	// 0 = v_By − y(x) with y depending on two parameter states: H = H_vB − ∂y/∂x.
	EkfCore<20> c;
	c.x = someState<20>();
	c.x[kX] = 0.07, c.x[kX + 1] = 0.05;
	c.P = test::randomSpd<20>(9, 0.01, 1e-4);
	const double w = -0.9, gamma = 0.3;
	const auto y = [&](const EkfCore<20>::Vec& x)
	{
		const kinematics::SAnchors an{x[kX], x[kX + 1]};
		return -an(gamma) * w;
	};
	double d0, d1;
	kinematics::SAnchors{c.x[kX], c.x[kX + 1]}(gamma, &d0, &d1);
	EkfCore<20>::Row g = EkfCore<20>::Row::Zero();
	g[kX] = -w * d0;
	g[kX + 1] = -w * d1;
	const auto pend = c.prepareBodyVelocity(1, y(c.x), &g);
	const auto num = test::numericJacobian<1, 20>(
	    [&](const EkfCore<20>::Vec& z)
	    { return Eigen::Matrix<double, 1, 1>(EkfCore<20>::bodyVelocity(z, 1) - y(z)); },
	    c.x);
	const EkfCore<20>::Row HP_ref = num * c.P;
	EXPECT_TRUE(pend.HP.isApprox(HP_ref, 1e-6));
	EXPECT_NEAR(pend.HPH, (num * c.P * num.transpose()).value(), 1e-9);
}

TEST(SAnchors, IsEquationTenThroughItsTwoValues)
{
	const kinematics::SModel m;  // the paper's coefficients
	const auto an = kinematics::SAnchors::of(m);
	for (double g : {-1.0, -0.6, -0.1, 0.0, 0.2, 0.5, 0.9, 1.0}) EXPECT_NEAR(an(g), m(g), 1e-12);
	const auto back = an.coefficients(m.a1);
	EXPECT_NEAR(back.a2, m.a2, 1e-12);
	EXPECT_NEAR(back.a3, m.a3, 1e-12);
	double d0, d1;
	an(0.4, &d0, &d1);
	const double h = 1e-7;
	EXPECT_NEAR(d0, (kinematics::SAnchors{an.s0 + h, an.s1}(0.4) - an(0.4)) / h, 1e-5);
	EXPECT_NEAR(d1, (kinematics::SAnchors{an.s0, an.s1 + h}(0.4) - an(0.4)) / h, 1e-5);
	// A constant ICR offset is S0 = S1.
	EXPECT_NEAR((kinematics::SAnchors{0.04, 0.04}(0.7)), 0.04, 1e-15);
}

TEST(SlipAwareEKF, AlignsWhenTheWheelDataComesAfterTheImu)
{
	// The regression behind issue 15: the first wheel speed needs two encoder readings, so it
	// arrives 20-40 ms after the first IMU sample; the alignment used to end right there and
	// never remove the gyro bias (0.015 rad/s drifted a figure-eight's heading by 25 degrees).
	for (const char* cfg : {"{scheme: 3}", "{scheme: 3, estimate_biases: true}",
	                        "{scheme: 3, estimate_biases: true, model_errors: true}"})
	{
		auto ekf = makeEkf(cfg);
		std::mt19937 rng(4);
		std::normal_distribution<double> n;
		const double t0 = 1.7e9;
		for (int k = 0; k < 625; ++k)  // 5 s at rest
		{
			const double t = t0 + k / 125.0;
			if (k >= 5 && k % 3 == 2) ekf->onWheelSpeeds({t, 0.02, 0.0, 0.0});
			ekf->onImu({t,
			            {0.02 + 0.01 * n(rng), -0.01 + 0.01 * n(rng), 9.81 + 0.01 * n(rng)},
			            {0.001 * n(rng), 0.001 * n(rng), 0.015 + 0.002 * n(rng)}});
		}
		const auto st = ekf->state();
		EXPECT_EQ(ekf->events().at("static_alignment"), 1u) << cfg;
		EXPECT_LT(std::abs(st.euler.z()), 0.002) << cfg;  // 0.075 rad without the alignment
		if (std::string(cfg).find("biases") != std::string::npos)
		{
			EXPECT_NEAR(st.gyro_bias.z(), 0.015, 5e-4) << cfg;
		}
	}
}

TEST(SlipAwareEKF, ConstraintsThatContradictAPerfectGyroDoNotTurnTheHeading)
{
	// The robot turns at a constant rate with a perfect IMU, while the wheels claim it slides
	// sideways (a v_By constraint 0.3 m/s off for 20 s, as on a slope): the heading must stay
	// the gyro's, in every layout.
	for (const char* cfg :
	     {"{scheme: 3, gate_raise: 0}", "{scheme: 3, estimate_biases: true, gate_raise: 0}",
	      "{scheme: 3, estimate_biases: true, model_errors: true, gate_raise: 0}"})
	{
		io::RobotConfig robot = test::testRobot();
		robot.imu_position.setZero();
		auto ekf = makeEkf(cfg, robot);
		const double t0 = 1.7e9, w = 0.5, v = 0.5;
		for (int k = 0; k < 3000; ++k)
		{
			const double t = t0 + k / 125.0;
			const bool moving = k >= 250;
			const double rate = moving ? w : 0.0, speed = moving ? v : 0.0;
			// Wheel speeds of a no-slip turn at (v, w) with a gross lateral disagreement.
			const double wl = (speed - 0.5 * robot.track_width * rate) / robot.wheel_radius;
			const double wr = (speed + 0.5 * robot.track_width * rate) / robot.wheel_radius;
			if (k % 3 == 0) ekf->onWheelSpeeds({t, 0.024, wl, wr});
			// Exact specific force of a steady turn (centripetal) and exact rate.
			ekf->onImu({t, {0.0, speed * rate, 9.81}, {0.0, 0.0, rate}});
		}
		const double true_yaw = w * (3000 - 250) / 125.0;
		const double err = std::remainder(ekf->state().euler.z() - true_yaw, 2 * M_PI);
		EXPECT_LT(std::abs(err), 0.5 * M_PI / 180) << cfg;
	}
}

TEST(SlipAwareEKF, TheCovarianceStaysPositiveSemiDefiniteThroughTheAlignmentRestart)
{
	// The alignment restarts the filter with the learned parameters kept. The constraints'
	// errors e_x, e_y start afresh: their correlations with S0, S1 and the wheel scale must go
	// with their variances, or P is left indefinite. At rest for 2 s with a noisy IMU, then a
	// turn. (At rest those correlations are small: the alignment restart's old form, which
	// kept them, passes this too; it is the invariant that is tested, through the restart.)
	for (const char* cfg : {"{scheme: 3, estimate_biases: true, model_errors: true, "
	                        "online_calibration: true}",
	                        "{scheme: 3, estimate_biases: true, model_errors: true, "
	                        "online_calibration: true, imu_pitch_std: 0.035}"})
	{
		auto ekf = makeEkf(cfg);
		auto* f = dynamic_cast<SlipAwareEKF*>(ekf.get());
		ASSERT_NE(f, nullptr);
		std::mt19937 rng(7);
		std::normal_distribution<double> n;
		const double t0 = 1.7e9;
		double worst = 0;
		bool restarted = false;
		for (int k = 0; k < 1250; ++k)
		{
			const double t = t0 + k / 125.0;
			const bool moving = k >= 250;
			const double rate = moving ? 0.6 : 0.002 * n(rng), speed = moving ? 0.5 : 0.0;
			if (k % 3 == 0) ekf->onWheelSpeeds({t, 0.024, moving ? 4.0 : 0.0, moving ? 7.0 : 0.0});
			ekf->onImu({t,
			            {0.02 * n(rng), speed * rate + 0.02 * n(rng), 9.81 + 0.02 * n(rng)},
			            {0.001 * n(rng), 0.001 * n(rng), rate}});
			const Eigen::MatrixXd P = f->covariance();
			const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(0.5 * (P + P.transpose()));
			// Relative to the largest variance: what a double can resolve.
			worst = std::min(worst, es.eigenvalues().minCoeff() / P.diagonal().maxCoeff());
			EXPECT_LT((P - P.transpose()).cwiseAbs().maxCoeff(), 1e-12) << cfg << " at " << k;
			restarted = restarted || ekf->events().count("static_alignment");
		}
		EXPECT_TRUE(restarted) << cfg;
		EXPECT_GT(worst, -1e-12) << cfg;
		EXPECT_EQ(ekf->events().count("filter_resets"), 0u) << cfg;
	}
}

TEST(SlipAwareEKF, AStandstillTeachesTheGyroBiasAndMotionDoesNot)
{
	// A log that starts in motion (no static alignment), drives straight with a gyro bias of
	// 0.01 rad/s for 8 s, stops for 4 s, drives again. While moving the constraints must not
	// teach the bias (it stays at its prior, 0); the stop measures it.
	auto ekf = makeEkf("{scheme: 3, estimate_biases: true, model_errors: true}");
	const double t0 = 1.7e9;
	double bias_moving = 1, bias_after_stop = 0;
	for (int k = 0; k < 2500; ++k)
	{
		const double t = t0 + k / 125.0, s = t - t0;
		const bool moving = s < 8 || s >= 12;
		if (k % 3 == 0) ekf->onWheelSpeeds({t, 0.024, moving ? 5.0 : 0.0, moving ? 5.0 : 0.0});
		ekf->onImu({t, {0.0, 0.0, 9.81}, {0.0, 0.0, 0.01}});
		if (k == 950) bias_moving = ekf->state().gyro_bias.z();       // 7.6 s
		if (k == 1480) bias_after_stop = ekf->state().gyro_bias.z();  // 11.84 s
	}
	EXPECT_EQ(bias_moving, 0.0);
	EXPECT_NEAR(bias_after_stop, 0.01, 5e-4);
	EXPECT_EQ(ekf->events().count("static_alignment"), 0u);
	EXPECT_EQ(ekf->events().at("standstill_periods"), 1u);
}

TEST(SlipAwareEKF, ConfigErrorsNameTheKey)
{
	const auto expectError = [](const std::string& yaml, const std::string& key)
	{
		try
		{
			makeEkf(yaml);
			ADD_FAILURE() << yaml;
		}
		catch (const std::exception& e)
		{
			EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
		}
	};
	expectError("{model_errors: true}", "model_errors");
	expectError("{online_calibration: maybe}", "online_calibration");
	expectError("{vx_slip: sometimes}", "vx_slip");
	expectError("{imu_timestamp: middle}", "imu_timestamp");
	expectError("{constraints_correct: [velocity, heading]}", "constraints_correct");
	expectError("{gate_raise: 4, gate_clear: 5}", "gate_clear");
	// The IMU's mounting pitch is a state of the 20-state filter only.
	expectError("{estimate_biases: true, imu_pitch_std: 0.03}", "imu_pitch_std");
	expectError("{estimate_biases: true, model_errors: true, imu_pitch_std: -1}", "imu_pitch_std");
	EXPECT_NO_THROW(makeEkf("{estimate_biases: true, model_errors: true, imu_pitch_std: 0.03}"));
	// So are e_x, e_y, which the gate's model-error NIS and the position widening act on.
	expectError("{estimate_biases: true, gate_model_errors: true}", "gate_model_errors");
	expectError("{slide_widens_position: true}", "slide_widens_position");
	EXPECT_NO_THROW(
	    makeEkf("{estimate_biases: true, model_errors: true, gate_model_errors: true, "
	            "slide_widens_position: true}"));
	expectError("{estimate_biases: true, model_errors: true, track_width_std: 0}",
	            "track_width_std");
	expectError("{estimate_biases: true, model_errors: true, track_width_spread: -0.1}",
	            "track_width_spread");
	// The effective track width is learned with the 20-state filter's wheel scale only.
	expectError("{estimate_biases: true, track_width_walk: 0.001}", "track_width_walk");
}
