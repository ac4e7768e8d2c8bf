// The reference's clock against the rawlog's (time_offset.h): the shift that aligns the
// reference's yaw rate with the gyro's is found to 20 ms, and not claimed where
// the yaw rate does not vary or does not follow the gyro's.

#include <skidloc/eval/time_offset.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

using namespace skidloc;
using namespace skidloc::eval;

namespace
{
/** A yaw rate that steps between turns every few seconds, smoothed (a DRIVE-like drive). */
double yawRate(double t)
{
	const double steps[] = {0.0, 0.8, -0.5, 1.2, 0.0, -1.0, 0.4, -0.2};
	const double x = t / 3.0;
	const int i = static_cast<int>(std::floor(x));
	const double u = std::clamp((x - i) * 3.0, 0.0, 1.0);  // a 1 s ramp into each step
	const double a = steps[(i + 7) % 8], b = steps[i % 8];
	return a + u * (b - a);
}

struct Signals
{
	std::vector<double> t, wz;
	std::vector<estimation::ImuSample> imu;
};

/** The gyro at 20 Hz on the rawlog's clock; the reference's yaw rate at 20 Hz with its stamps
 *  `late` s after the motion they describe, and `noise` rad/s of noise on both. */
Signals signals(double late, double noise, double (*rate)(double) = yawRate)
{
	Signals s;
	std::mt19937 rng(3);
	std::normal_distribution<double> n(0, noise);
	const double t0 = 1.7e9;
	for (double t = 0; t < 120; t += 0.05)
	{
		s.imu.push_back({t0 + t, {0, 0, 9.81}, {0, 0, rate(t) + n(rng)}});
		s.t.push_back(t0 + t + late);
		s.wz.push_back(rate(t) + n(rng));
	}
	return s;
}
}  // namespace

TEST(TimeOffset, AReferencesLatencyIsFoundTo20Milliseconds)
{
	for (const double late : {0.0, 0.13, 0.32, -0.45, 2.7})
	{
		const auto s = signals(late, 0.02);
		const auto o = estimateTimeOffset(s.t, s.wz, s.imu, 5.0, 5.0);
		ASSERT_TRUE(o.estimated) << late;
		EXPECT_NEAR(o.offset, -late, 0.02) << late;  // add −late to its stamps
		EXPECT_GT(o.correlation, 0.95);
	}
}

TEST(TimeOffset, TheParabolaFindsAnOffsetBetweenTheGridsSteps)
{
	const auto s = signals(0.137, 0.0);
	const auto o = estimateTimeOffset(s.t, s.wz, s.imu, 5.0, 5.0);
	ASSERT_TRUE(o.estimated);
	EXPECT_NEAR(o.offset, -0.137, 0.005);
}

TEST(TimeOffset, AnAlignmentBeyondTheLatencyLookedForIsReportedApart)
{
	// 2.7 s late, a latency of at most 1 s looked for over ±5 s: the one beyond is the clear
	// best (another time base), and what lies within is no alignment.
	const auto s = signals(2.7, 0.02);
	const auto o = estimateTimeOffset(s.t, s.wz, s.imu, 1.0, 5.0);
	EXPECT_NEAR(o.beyond_offset, -2.7, 0.02);
	EXPECT_GT(o.beyond_correlation, 0.95);
	EXPECT_GT(o.beyond_correlation, (o.estimated ? o.correlation : 0.0) + 0.1);
	// and with the latency within, nothing beyond beats it
	const auto p = estimateTimeOffset(signals(0.3, 0.02).t, signals(0.3, 0.02).wz,
	                                  signals(0.3, 0.02).imu, 1.0, 5.0);
	ASSERT_TRUE(p.estimated);
	EXPECT_FALSE(p.beyond_correlation > p.correlation);
}

TEST(TimeOffset, WithoutTurnsOrAgainstTheGyroItIsNotClaimed)
{
	// A constant yaw rate (a circle) has no feature to align.
	auto s = signals(0.3, 0.01, [](double) { return 0.5; });
	EXPECT_FALSE(estimateTimeOffset(s.t, s.wz, s.imu, 5.0, 5.0).estimated);
	// The reference's yaw rate the opposite of the gyro's (z down): no positive peak.
	s = signals(0.3, 0.02);
	for (auto& w : s.wz) w = -w;
	EXPECT_FALSE(estimateTimeOffset(s.t, s.wz, s.imu, 5.0, 5.0).estimated);
	// Too few samples.
	s = signals(0.3, 0.02);
	s.t.resize(50), s.wz.resize(50);
	EXPECT_FALSE(estimateTimeOffset(s.t, s.wz, s.imu, 5.0, 5.0).estimated);
	// IMU stamps that do not span a sane interval (a stray 0 among 1.7e9 s).
	s = signals(0.3, 0.02);
	s.imu.front().t = 0;
	EXPECT_FALSE(estimateTimeOffset(s.t, s.wz, s.imu, 5.0, 5.0).estimated);
	// Times and rates of different lengths are a programming error.
	s = signals(0.3, 0.02);
	s.wz.pop_back();
	EXPECT_THROW(estimateTimeOffset(s.t, s.wz, s.imu, 5.0, 5.0), std::invalid_argument);
}
