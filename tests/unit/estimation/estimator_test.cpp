// Estimators created by class name, and skidloc::WheelOdometry's dead reckoning.

#include <skidloc/estimation/estimator_factory.h>
#include <skidloc/estimation/wheel_odometry.h>
#include <skidloc/mrpt/register.h>

#include <gtest/gtest.h>

using namespace skidloc;

namespace
{
/** r = 0.1 m keeps the hand-computed values below simple. */
io::RobotConfig robot()
{
	io::RobotConfig r;
	r.wheel_radius = 0.1;
	r.track_width = 0.4;
	r.wheelbase = 0.27;
	r.mass = 12;
	r.yaw_inertia = 0.5;
	r.encoder_ticks_per_rev = 500;
	return r;
}

std::shared_ptr<Estimator> makeOdometry(const std::string& params_yaml = "{}",
                                        const io::RobotConfig& r = robot())
{
	registerAllClasses_skidloc_mrpt();
	auto est = estimation::createEstimator("skidloc::WheelOdometry");
	io::YamlSection p(mrpt::containers::yaml::FromText(params_yaml), "test.yaml",
	                  "estimator.params");
	est->initialize(r, p);
	return est;
}
}  // namespace

TEST(EstimatorFactory, CreatesRegisteredEstimatorByName)
{
	auto est = makeOdometry();
	EXPECT_NE(std::dynamic_pointer_cast<WheelOdometry>(est), nullptr);
	const auto names = estimation::registeredEstimators();
	EXPECT_NE(std::find(names.begin(), names.end(), "skidloc::WheelOdometry"), names.end());
}

TEST(EstimatorFactory, UnknownClassSuggestsPlugins)
{
	registerAllClasses_skidloc_mrpt();
	try
	{
		estimation::createEstimator("acme::FancyFilter");
		FAIL();
	}
	catch (const std::runtime_error& e)
	{
		const std::string m = e.what();
		EXPECT_NE(m.find("acme::FancyFilter"), std::string::npos);
		EXPECT_NE(m.find("--plugins"), std::string::npos);
		EXPECT_NE(m.find("skidloc::WheelOdometry"), std::string::npos) << "lists the known ones";
	}
}

TEST(EstimatorFactory, RegisteredClassThatIsNotAnEstimatorIsRejected)
{
	registerAllClasses_skidloc_mrpt();
	EXPECT_THROW(estimation::createEstimator("mrpt::obs::CObservationIMU"), std::runtime_error);
	EXPECT_THROW(estimation::createEstimator("skidloc::Estimator"),
	             std::runtime_error);  // abstract
}

TEST(WheelOdometry, UnknownParameterIsAnError)
{
	EXPECT_THROW(makeOdometry("{omega_rel: 0.01, bogus: 1}"), io::ConfigError);
	EXPECT_THROW(makeOdometry("{s_std: -1}"), io::ConfigError);
}

TEST(WheelOdometry, StraightLine)
{
	auto est = makeOdometry();
	for (int k = 1; k <= 100; ++k) est->onWheelSpeeds({k * 0.01, 0.01, 5.0, 5.0});
	const auto st = est->state();
	EXPECT_NEAR(st.t, 1.0, 1e-12);
	EXPECT_NEAR(st.position.x(), 0.5, 1e-9);  // 5 rad/s · 0.1 m · 1 s
	EXPECT_NEAR(st.position.y(), 0.0, 1e-12);
	EXPECT_NEAR(st.euler.z(), 0.0, 1e-12);
	EXPECT_NEAR(st.gamma, 0.0, 1e-12);
	EXPECT_GT(st.pose_cov(0, 0), 0);
}

TEST(WheelOdometry, FullCircleReturnsToStartWithGrowingUncertainty)
{
	// 8/4 rad/s: ψ̇ = −1 rad/s, so 2π s is one full turn; with the lateral S term the circle
	// is still closed (constant twist).
	auto est = makeOdometry();
	const int n = 6283;
	double prev_var = 0;
	for (int k = 1; k <= n; ++k)
	{
		est->onWheelSpeeds({k * 1e-3, 1e-3, 8.0, 4.0});
		if (k % 1000 == 0)
		{
			EXPECT_GT(est->state().pose_cov(5, 5), prev_var);
			prev_var = est->state().pose_cov(5, 5);
		}
	}
	const double dt_rest = 2 * M_PI - n * 1e-3;
	est->onWheelSpeeds({n * 1e-3 + dt_rest, dt_rest, 8.0, 4.0});
	const auto st = est->state();
	EXPECT_NEAR(st.position.x(), 0.0, 1e-6);
	EXPECT_NEAR(st.position.y(), 0.0, 1e-6);
	EXPECT_NEAR(st.yaw_rate, -1.0, 1e-12);
	EXPECT_NEAR(st.velocity_body.y(), st.s_hat, 1e-12);  // v_y = −Ŝψ̇, ψ̇ = −1
}

TEST(WheelOdometry, TurnsAtTheRateOfTheEffectiveTrackWidth)
{
	// r (ω_R − ω_L)/W: 0.1 · 4 / 0.4 = 1 rad/s with the wheel spacing, 1/1.5 rad/s with a
	// calibrated W_e of 1.5 W (robot.yaml's effective_track_width).
	auto plain = makeOdometry();
	auto r = robot();
	r.effective_track_width = 0.6;
	auto calibrated = makeOdometry("{}", r);
	for (auto* e : {plain.get(), calibrated.get()}) e->onWheelSpeeds({0.01, 0.01, 4.0, 8.0});
	EXPECT_NEAR(plain->state().yaw_rate, 1.0, 1e-12);
	EXPECT_NEAR(calibrated->state().yaw_rate, 1.0 / 1.5, 1e-12);
}

TEST(WheelOdometry, OdometryIncrementsCompose)
{
	auto est = makeOdometry();
	estimation::OdometryIncrementSample s;
	s.dt = 1.0;
	s.delta = {1.0, 0.0, M_PI / 2};
	for (int k = 1; k <= 4; ++k)
	{
		s.t = k;
		est->onOdometryIncrement(s);
	}
	const auto st = est->state();  // a unit square: back at the origin
	EXPECT_NEAR(st.position.x(), 0.0, 1e-12);
	EXPECT_NEAR(st.position.y(), 0.0, 1e-12);
	EXPECT_NEAR(std::remainder(st.euler.z(), 2 * M_PI), 0.0, 1e-12);
}
