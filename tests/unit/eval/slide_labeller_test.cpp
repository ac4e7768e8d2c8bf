// Slides labelled from a reference trajectory (issue 33): a lateral slide of a synthetic drive
// found where it was, the reference's jitter and 10 Hz rate no slide, gaps and ICP-like jumps
// skipped and counted, and a reference in another frame or time base one clear error.

#include <skidloc/eval/slide_labeller.h>
#include <skidloc/io/errors.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

using namespace skidloc;
using namespace skidloc::eval;

namespace
{
io::RobotConfig robot()
{
	io::RobotConfig r;
	r.wheel_radius = 0.1, r.track_width = 0.4, r.wheelbase = 0.3, r.mass = 10, r.yaw_inertia = 1;
	r.encoder_ticks_per_rev = 1000;
	return r;
}

struct Drive
{
	std::vector<io::StampedPose> ref;
	std::vector<estimation::ImuSample> imu;
	std::vector<estimation::WheelSpeedSample> wheels;
};

/** 60 s of circling at 1 m/s, 0.5 rad/s, S = 0.1 m; a sideways slide of `slide` m/s from
 *  t0 + 20 to t0 + 22 s; the reference at 10 Hz with 20 ms of stamp jitter and 5 mm of noise. */
Drive drive(double slide = 0.3, double t0 = 1.7e9)
{
	Drive d;
	std::mt19937 rng(5);
	std::normal_distribution<double> jitter(0, 0.02), noise(0, 0.005);
	const double v = 1.0, w = 0.5, S = 0.1, dt = 0.001;
	double x = 0, y = 0, yaw = 0, next_ref = 0;
	for (int i = 0; i <= 60000; ++i)
	{
		const double t = i * dt;
		const double vy = -S * w + (t >= 20 && t < 22 ? -slide : 0.0);
		if (t >= next_ref)
		{
			io::StampedPose p;
			p.t = t0 + t + jitter(rng);
			p.position = {x + noise(rng), y + noise(rng), 0};
			p.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
			if (d.ref.empty() || p.t > d.ref.back().t) d.ref.push_back(p);
			next_ref += 0.1;
		}
		if (i % 10 == 0) d.imu.push_back({t0 + t, {0, 0, 9.81}, {0, 0, w}});
		if (i % 20 == 0)
			d.wheels.push_back({t0 + t, 0.02, (v - 0.3 * w) / 0.1, (v + 0.3 * w) / 0.1});
		x += dt * (v * std::cos(yaw) - vy * std::sin(yaw));
		y += dt * (v * std::sin(yaw) + vy * std::cos(yaw));
		yaw += dt * w;
	}
	return d;
}

std::string errorOf(const Drive& d)
{
	try
	{
		labelSlides(d.ref, d.imu, d.wheels, robot(), {}, "ref.tum");
	}
	catch (const io::InputError& e)
	{
		return e.what();
	}
	return "";
}
}  // namespace

TEST(SlideLabeller, TheSlideIsFoundWhereItWasAndNothingElse)
{
	const auto d = drive();
	const auto l = labelSlides(d.ref, d.imu, d.wheels, robot(), {}, "ref.tum");
	ASSERT_EQ(l.slides.size(), 1u);
	EXPECT_NEAR(l.slides[0].start - 1.7e9, 20.0, 0.35);
	EXPECT_NEAR(l.slides[0].end - 1.7e9, 22.0, 0.35);
	EXPECT_NEAR(l.yaw_rate_slope, 1.0, 0.05);
	// the kinematics are learned from the reference's own turns, the slide left out
	EXPECT_NEAR(l.model(0.3), 0.1, 0.02);
	EXPECT_EQ(l.gaps + l.jumps, 0u);
	// the same drive without the slide: nothing
	const auto quiet = drive(0.0);
	EXPECT_TRUE(
	    labelSlides(quiet.ref, quiet.imu, quiet.wheels, robot(), {}, "ref.tum").slides.empty());
}

TEST(SlideLabeller, GapsAndJumpsOfTheReferenceAreSkippedNotLabelled)
{
	auto d = drive(0.0);
	// an ICP relocalisation: 0.8 m in one sample at 30 s; and no reference from 40 to 41.5 s
	for (auto& p : d.ref)
		if (p.t - 1.7e9 >= 30.0) p.position.x() += 0.8;
	d.ref.erase(
	    std::remove_if(d.ref.begin(), d.ref.end(),
	                   [](const auto& p) { return p.t - 1.7e9 > 40.0 && p.t - 1.7e9 < 41.5; }),
	    d.ref.end());
	const auto l = labelSlides(d.ref, d.imu, d.wheels, robot(), {}, "ref.tum");
	EXPECT_TRUE(l.slides.empty()) << l.slides.size() << " slides, first at "
	                              << (l.slides.empty() ? 0 : l.slides[0].start - 1.7e9);
	EXPECT_EQ(l.jumps, 1u);
	EXPECT_EQ(l.gaps, 1u);
	ASSERT_EQ(l.skipped.size(), 2u);
	EXPECT_EQ(l.skipped[0].cause, "jump");
	EXPECT_EQ(l.skipped[1].cause, "gap");
	EXPECT_GT(l.skipped_time, 1.5);
	// and the labels' file says so
	const auto j = l.toJson({});
	EXPECT_EQ(j["reference_jumps"], 1);
	EXPECT_EQ(j["skipped"].size(), 2u);
}

TEST(SlideLabeller, ARelocalisationSpreadOverSamplesIsAJumpNotASlide)
{
	// 0.4 m sideways over 0.2 s (two samples of the 10 Hz reference): 2 m/s, no step faster
	// than max_speed, but far more than the wheels rolled
	auto d = drive(0.0);
	for (auto& p : d.ref)
	{
		const double t = p.t - 1.7e9;
		const double shift = std::clamp((t - 30.0) / 0.2, 0.0, 1.0) * 0.4;
		p.position.x() += shift * std::cos(0.5 * t + M_PI / 2);
		p.position.y() += shift * std::sin(0.5 * t + M_PI / 2);
	}
	const auto l = labelSlides(d.ref, d.imu, d.wheels, robot(), {}, "ref.tum");
	EXPECT_TRUE(l.slides.empty()) << l.slides.size() << " slides, first at "
	                              << (l.slides.empty() ? 0 : l.slides[0].start - 1.7e9);
	EXPECT_EQ(l.jumps, 1u);
}

TEST(SlideLabeller, AnotherFrameOrTimeBaseIsOneClearError)
{
	auto flipped = drive();
	for (auto& p : flipped.ref)  // z down: the yaw runs the other way
		p.orientation = Eigen::Quaterniond(p.orientation.w(), p.orientation.x(), p.orientation.y(),
		                                   -p.orientation.z());
	auto e = errorOf(flipped);
	EXPECT_NE(e.find("ref.tum"), std::string::npos) << e;
	EXPECT_NE(e.find("frame"), std::string::npos) << e;  // its heading or its yaw rate says so
	auto sideways = drive();
	for (auto& p : sideways.ref)  // a sensor's frame, turned 90 degrees
		p.orientation = p.orientation *
		                Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));
	e = errorOf(sideways);
	EXPECT_NE(e.find("direction of travel"), std::string::npos) << e;
	auto shifted = drive();
	for (auto& p : shifted.ref) p.t -= 1.7e9;  // relative times
	e = errorOf(shifted);
	EXPECT_NE(e.find("another time base"), std::string::npos) << e;
}
