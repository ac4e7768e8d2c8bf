// A logger that repeats the latest message (sample-and-hold) is found and its repeats are
// dropped and counted; a sensor that really repeats (a standing robot's zero wheel speeds)
// is not taken for one.

#include <skidloc/recordings/sample_hold.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace skidloc::recordings;

namespace
{
/** An 8 Hz IMU and wheels logged by a 20 Hz sample-and-hold logger. */
Recording heldAt20Hz(double seconds)
{
	Recording r;
	for (int k = 0; k < int(20 * seconds); ++k)
	{
		const double t = 100 + 0.05 * k;
		const int sensor = int(std::floor(t * 8));  // the sensor's latest message
		ImuRecord s;
		s.t = t;
		s.gyro = {0.01 * std::sin(sensor), 0.0, 0.3 + 0.001 * sensor};
		s.accel = {0.1 * std::cos(sensor), 0.0, 9.8};
		r.imu.push_back(s);
		const bool moving = t > 100 + seconds / 2;
		r.wheels.push_back(
		    {t, moving ? 1.0 + 0.01 * sensor : 0.0, moving ? 2.0 + 0.01 * sensor : 0.0});
	}
	return r;
}
}  // namespace

TEST(SampleAndHold, HeldStreamsLoseTheirRepeatsButOneEveryMaxHold)
{
	auto r = heldAt20Hz(10);
	ImportOptions o;  // repeats: auto, max_hold 0.25 s
	dropRepeats(r, o);
	EXPECT_TRUE(r.imu_stats.sample_and_hold);
	EXPECT_TRUE(r.wheel_stats.sample_and_hold);
	// 8 distinct IMU messages a second are left of the logger's 20
	EXPECT_NEAR(double(r.imu.size()), 8 * 10, 2);
	EXPECT_EQ(r.imu_stats.dropped.at("repeats") + r.imu.size(), 200u);
	for (std::size_t i = 1; i < r.imu.size(); ++i)
		EXPECT_FALSE(r.imu[i].gyro == r.imu[i - 1].gyro && r.imu[i].accel == r.imu[i - 1].accel &&
		             r.imu[i].t - r.imu[i - 1].t < o.max_hold);
	// while the wheels stand still their zeros come at least every max_hold
	for (std::size_t i = 1; i < r.wheels.size(); ++i)
		EXPECT_LE(r.wheels[i].t - r.wheels[i - 1].t, o.max_hold + 0.05 + 1e-9);
}

TEST(SampleAndHold, AStandingRobotsZerosAreNotAHold)
{
	Recording r;
	for (int k = 0; k < 200; ++k)
	{
		const double t = 100 + 0.01 * k;
		ImuRecord s;
		s.t = t;
		s.gyro = {1e-4 * std::sin(k), 1e-4 * std::cos(k), 1e-4 * std::sin(2 * k)};
		s.accel = {0.0, 0.0, 9.8 + 1e-3 * std::cos(3 * k)};
		r.imu.push_back(s);
		if (k % 5 == 0) r.wheels.push_back({t, 0.0, 0.0});
	}
	dropRepeats(r, ImportOptions{});
	EXPECT_FALSE(r.imu_stats.sample_and_hold);
	EXPECT_FALSE(r.wheel_stats.sample_and_hold);
	EXPECT_EQ(r.imu.size(), 200u);
	EXPECT_EQ(r.wheels.size(), 40u);
	EXPECT_TRUE(r.wheel_stats.dropped.empty());
}

TEST(SampleAndHold, KeepAndDropOverrideTheDetection)
{
	auto kept = heldAt20Hz(4);
	ImportOptions keep;
	keep.repeats = ImportOptions::Repeats::keep;
	dropRepeats(kept, keep);
	EXPECT_TRUE(kept.imu_stats.sample_and_hold);  // found, and said
	EXPECT_EQ(kept.imu.size(), 80u);              // but kept as asked
	auto dropped = heldAt20Hz(4);
	ImportOptions drop;
	drop.repeats = ImportOptions::Repeats::drop;
	drop.max_hold = 10;
	dropRepeats(dropped, drop);
	// the zeros of the first half go too, to one every 10 s
	EXPECT_LT(dropped.wheels.size(), 4u * 8u / 2u + 3u);
}
