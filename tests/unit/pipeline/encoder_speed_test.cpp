// Wheel speeds from tick counts: an encoder coarser than robot.yaml says is found from its
// counts and its speeds are taken over a window that keeps the rounding small; an encoder
// that resolves robot.yaml's ticks keeps the one-reading speed.

#include <skidloc/mrpt/CActionSkidSteerMovement.h>
#include <skidloc/pipeline/encoder_speed.h>
#include <skidloc/pipeline/observation_adapter.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <vector>

using skidloc::CActionSkidSteerMovement;
using skidloc::pipeline::EncoderSpeed;

namespace
{
constexpr long kTicks = 19150;     // robot.yaml's ticks per revolution
constexpr double kRadius = 0.108;  // [m]
constexpr double kRate = 50.0;     // readings [Hz]

/** A drive of `duration` s: at rest, a ramp from rest, a steady speed, a slow sine, a ramp
 *  down to a slower steady speed, the two sides different; the speed is continuous. Wheel angle
 * [rad] at t [s], integrated finely. */
struct Drive
{
	std::vector<double> t, angle_l, angle_r;
	static double omega(double t, double scale)
	{
		if (t < 0.5) return 0;
		if (t < 1.5) return scale * 8.0 * (t - 0.5);  // a constant acceleration from rest
		if (t < 4.0) return scale * 8.0;
		const double end_of_sine = 8.0 + 2.0 * std::sin(1.3 * 5.0);
		if (t < 9.0) return scale * (8.0 + 2.0 * std::sin(1.3 * (t - 4.0)));
		if (t < 10.0) return scale * (end_of_sine + (3.0 - end_of_sine) * (t - 9.0));
		return scale * 3.0;
	}
	explicit Drive(double duration)
	{
		const double h = 1e-4;
		double al = 0, ar = 0, tt = 0;
		for (int k = 0; tt <= duration; ++k)
		{
			if (k % static_cast<int>(1.0 / (kRate * h) + 0.5) == 0)
				t.push_back(tt), angle_l.push_back(al), angle_r.push_back(ar);
			al += h * omega(tt, 1.0);
			ar += h * omega(tt, 0.6);
			tt += h;
		}
	}
};

/** Counts of an encoder with `real` ticks per revolution, reported in kTicks (floor of
 *  each, as firmware that scales its counts does). */
int32_t counts(double angle, long real)
{
	const double own = std::floor(angle * real / (2 * M_PI));
	return static_cast<int32_t>(real == kTicks ? own : std::floor(own * kTicks / real));
}

struct Scored
{
	EncoderSpeed speed{kTicks, kRadius, {}};
	double rms_error = 0;      ///< of the left rim speed against the truth over its interval
	double rms_error_one = 0;  ///< the same with the one-reading speed
	double detected_at = std::numeric_limits<double>::quiet_NaN();  ///< when coarse() first held
};

/** Feeds the drive's readings (skipping those `lost` says) and scores the left rim speed
 *  against the true mean speed over the interval it was taken from, after `settle` s. */
Scored feed(
    const Drive& d, long real, double settle = 3.0,
    const std::function<bool(std::size_t)>& lost = [](std::size_t) { return false; })
{
	Scored r;
	const double rad = 2 * M_PI / kTicks;
	double se = 0, se1 = 0;
	std::size_t n = 0, prev = 0;
	for (std::size_t k = 0; k < d.t.size(); ++k)
	{
		if (lost(k)) continue;
		r.speed.add({d.t[k], counts(d.angle_l[k], real), counts(d.angle_r[k], real)});
		if (r.speed.coarse() && std::isnan(r.detected_at)) r.detected_at = d.t[k];
		const auto* from = r.speed.from();
		if (from && d.t[k] >= settle)
		{
			// The truth over the same interval the estimate spans.
			std::size_t j = k;
			while (j > 0 && d.t[j] > from->t + 1e-9) --j;
			const double T = d.t[k] - d.t[j];
			const double truth = kRadius * (d.angle_l[k] - d.angle_l[j]) / T;
			const double est = kRadius * (counts(d.angle_l[k], real) - from->ticks_l) * rad / T;
			const double T1 = d.t[k] - d.t[prev];
			const double truth1 = kRadius * (d.angle_l[k] - d.angle_l[prev]) / T1;
			const double one =
			    kRadius * (counts(d.angle_l[k], real) - counts(d.angle_l[prev], real)) * rad / T1;
			se += std::pow(est - truth, 2);
			se1 += std::pow(one - truth1, 2);
			++n;
		}
		prev = k;
	}
	r.rms_error = std::sqrt(se / static_cast<double>(n));
	r.rms_error_one = std::sqrt(se1 / static_cast<double>(n));
	return r;
}
}  // namespace

TEST(EncoderSpeed, AnEncoderThatResolvesRobotYamlsTicksKeepsTheOneReadingSpeed)
{
	const Drive d(20.0);
	EncoderSpeed s(kTicks, kRadius, {});
	for (std::size_t k = 0; k < d.t.size(); ++k)
	{
		s.add({d.t[k], counts(d.angle_l[k], kTicks), counts(d.angle_r[k], kTicks)});
		EXPECT_FALSE(s.coarse()) << "t = " << d.t[k];
		EXPECT_EQ(s.window(), 0.0);
		if (k > 0)
		{
			ASSERT_NE(s.from(), nullptr);
			EXPECT_EQ(s.from()->t, d.t[k - 1]);  // the previous reading, as before
		}
	}
	EXPECT_EQ(s.step(), 1.0);
	EXPECT_FALSE(s.warning());
}

TEST(EncoderSpeed, A500LineEncoderReportedInFinerTicksIsFoundAndAveraged)
{
	const Drive d(20.0);
	const Scored r = feed(d, 500);
	const double step = static_cast<double>(kTicks) / 500;  // 38.3
	EXPECT_NEAR(r.speed.step(), step, 0.02 * step);
	// The window that keeps the rounding at quantisation_std: r q (2π/N) / (√6 σ) = 0.110 s.
	const double expected = kRadius * step * (2 * M_PI / kTicks) / (std::sqrt(6.0) * 0.005);
	EXPECT_NEAR(r.speed.window(), expected, 0.03 * expected);
	EXPECT_NEAR(r.speed.roundingStd(r.speed.step(), r.speed.window()), 0.005, 2e-4);
	// Found within the first seconds of driving (it starts at 0.5 s).
	EXPECT_LT(r.detected_at, 4.0);
	// The speed's error is the rounding σ asked for, not the 2.8 cm/s of one reading.
	EXPECT_LT(r.rms_error, 1.5 * 0.005);
	EXPECT_GT(r.rms_error_one, 4.0 * r.rms_error);
	const auto w = r.speed.warning();
	ASSERT_TRUE(w);
	EXPECT_NE(w->find("steps of 38."), std::string::npos) << *w;
	EXPECT_NE(w->find(" per wheel revolution; robot.yaml says 19150"), std::string::npos) << *w;
	EXPECT_NE(w->find("0.11 s"), std::string::npos) << *w;
}

TEST(EncoderSpeed, LostReadingsNeitherHideTheStepNorShortenTheWindow)
{
	const Drive d(20.0);
	// 5 % of the readings lost, in bursts of 3.
	const Scored r = feed(d, 500, 3.0, [](std::size_t k) { return (k / 3) % 20 == 7; });
	EXPECT_NEAR(r.speed.step(), 38.3, 0.8);
	EXPECT_NEAR(r.speed.window(), 0.110, 0.003);
	EXPECT_LT(r.rms_error, 1.5 * 0.005);
}

TEST(EncoderSpeed, ACoarseEncoderThatRobotYamlDescribesIsAveragedFromTheConfigAlone)
{
	// robot.yaml says 500 ticks and the counts are 500 ticks: no step to find, but one
	// reading's rounding (r 2π/500 / (√6 · 20 ms) = 2.8 cm/s) needs the same window.
	EncoderSpeed s(500, kRadius, {});
	const Drive d(10.0);
	const auto own = [](double angle)
	{ return static_cast<int32_t>(std::floor(angle * 500 / (2 * M_PI))); };
	for (std::size_t k = 0; k < d.t.size(); ++k)
		s.add({d.t[k], own(d.angle_l[k]), own(d.angle_r[k])});
	EXPECT_FALSE(s.coarse());
	EXPECT_NEAR(s.window(), kRadius * (2 * M_PI / 500) / (std::sqrt(6.0) * 0.005), 1e-3);
	ASSERT_NE(s.from(), nullptr);
	EXPECT_GE(d.t.back() - s.from()->t, s.window() - 1e-9);
	EXPECT_FALSE(s.warning());
}

TEST(EncoderSpeed, TheWindowIsBoundedByMaxWindow)
{
	EncoderSpeed::Parameters p;
	p.quantisation_std = 1e-4;  // would need 5.5 s
	p.max_window = 0.2;
	EncoderSpeed s(kTicks, kRadius, p);
	const Drive d(20.0);
	for (std::size_t k = 0; k < d.t.size(); ++k)
		s.add({d.t[k], counts(d.angle_l[k], 500), counts(d.angle_r[k], 500)});
	EXPECT_DOUBLE_EQ(s.window(), 0.2);
	ASSERT_NE(s.from(), nullptr);
	const double span = d.t.back() - s.from()->t;
	EXPECT_GE(span, 0.2 - 1e-9);
	EXPECT_LT(span, 0.2 + 1.5 / kRate);
}

TEST(EncoderSpeed, CountsAcrossTheInt32WrapAroundAreStillSteps)
{
	const Drive d(20.0);
	EncoderSpeed s(kTicks, kRadius, {}), unwrapped(kTicks, kRadius, {});
	// The left wheel's count wraps after about 10 revolutions (near 9.3 s).
	const int64_t offset = std::numeric_limits<int32_t>::max() - 200000;
	const auto wrap = [&](int32_t c)
	{ return static_cast<int32_t>(static_cast<uint32_t>(static_cast<int64_t>(c) + offset)); };
	bool crossed = false;
	for (std::size_t k = 0; k < d.t.size(); ++k)
	{
		const int32_t l = counts(d.angle_l[k], 500), r = counts(d.angle_r[k], 500);
		s.add({d.t[k], wrap(l), wrap(r)});
		unwrapped.add({d.t[k], l, r});
		crossed = crossed || wrap(l) < 0;
		if (k > 0)
		{
			ASSERT_TRUE(s.speeds());
			EXPECT_EQ(s.speeds()->first, unwrapped.speeds()->first) << "t = " << d.t[k];
		}
	}
	EXPECT_TRUE(crossed);
	EXPECT_NEAR(s.step(), 38.3, 0.8);
}

TEST(EncoderSpeed, APlannersAccelerationCornersAreNoStep)
{
	// A fine encoder under a trapezoidal profile: the acceleration jumps between 0 and
	// ±20 rad/s² (2.2 m/s² at the rim) at once, 40 times in a minute. Each corner is an E of
	// 20 · 0.02² / (2π/19150) = 24 ticks (or two of 12 when it falls inside an interval), and
	// nothing else exceeds 3: a cluster, but on 5 % of the readings, not the 16-42 % of a
	// coarse encoder's steps.
	EncoderSpeed s(kTicks, kRadius, {});
	double angle = 0, omega = 0, t = 0;
	const double h = 1e-4;
	for (int k = 0; t < 60.0; ++k)
	{
		if (k % 200 == 0) s.add({t, counts(angle, kTicks), counts(angle, kTicks)});
		const double phase = std::fmod(t, 3.0);
		const double alpha = phase < 0.5 ? 20.0 : (phase >= 1.5 && phase < 2.0 ? -20.0 : 0.0);
		omega += alpha * h;
		angle += omega * h;
		t += h;
	}
	EXPECT_FALSE(s.coarse()) << s.step();
	EXPECT_EQ(s.window(), 0.0);
}

TEST(EncoderSpeed, AFoundStepIsKeptThroughALongCruise)
{
	// A coarse encoder's resolution does not change during a run. After the drive that finds
	// it, ten minutes at a steady speed that moves the wheels by almost exactly 10 steps per
	// reading: the counts then cross a step about once in 200 readings, so the steps show on
	// 1 % of the readings instead of 16-42 %. The step found stays, and so does the window
	// (one reading's speed would be 38 ticks off at every crossing: 0.24 m/s).
	const Drive d(20.0);
	EncoderSpeed s(kTicks, kRadius, {});
	for (std::size_t k = 0; k < d.t.size(); ++k)
		s.add({d.t[k], counts(d.angle_l[k], 500), counts(d.angle_r[k], 500)});
	ASSERT_TRUE(s.coarse());
	const double step = s.step();
	const double q = 2 * M_PI / 500;          // one step [rad]
	const double omega = 10.005 * q * kRate;  // [rad/s]
	const double t0 = d.t.back(), al0 = d.angle_l.back(), ar0 = d.angle_r.back();
	// From the drive's last speeds to the cruise speed in 2 s, then 600 s at it.
	const double wl0 = Drive::omega(t0, 1.0), wr0 = Drive::omega(t0, 0.6);
	const auto angle = [&](double tau, double w0, double a0)
	{
		const double T = 2.0;
		if (tau < T) return a0 + w0 * tau + 0.5 * (omega - w0) / T * tau * tau;
		return a0 + 0.5 * (w0 + omega) * T + omega * (tau - T);
	};
	for (int k = 1; k <= 602 * 50; ++k)
	{
		const double tau = k / kRate;
		s.add({t0 + tau, counts(angle(tau, wl0, al0), 500), counts(angle(tau, wr0, ar0), 500)});
		ASSERT_TRUE(s.coarse()) << "lost at " << tau << " s into the cruise";
		ASSERT_NEAR(s.window(), 0.110, 0.003) << tau;
	}
	EXPECT_NEAR(s.step(), step, 0.01 * step);
}

TEST(EncoderSpeed, TimestampJitterIsNoStep)
{
	// Stamps rounded to whole milliseconds at 30 Hz (intervals of 33 and 34 ms) at a steady
	// 8 rad/s: a millisecond more moves a 19150-tick wheel by 24 ticks, which shows as E of
	// 24 and 48 every third reading unless intervals that differ are not compared.
	EncoderSpeed s(kTicks, kRadius, {});
	for (int k = 0; k < 1800; ++k)
	{
		const double t = std::round(k * 1000.0 / 30) / 1000;
		s.add({t, counts(8.0 * t, kTicks), counts(5.0 * t, kTicks)});
	}
	EXPECT_FALSE(s.coarse()) << s.step();
}

TEST(EncoderSpeed, AReadingThatDoesNotFollowReplacesTheOnesItDoesNotFollow)
{
	EncoderSpeed s(kTicks, kRadius, {});
	EXPECT_EQ(s.from(), nullptr);
	s.add({1.00, 0, 0});
	EXPECT_EQ(s.from(), nullptr);
	s.add({1.02, 100, 100});
	s.add({1.04, 200, 200});
	ASSERT_NE(s.from(), nullptr);
	EXPECT_EQ(s.from()->t, 1.02);
	s.add({1.04, 210, 210});  // the same time again: replaces the reading at 1.04
	EXPECT_EQ(s.from()->t, 1.02);
	s.add({1.03, 150, 150});  // older: replaces 1.04 as well
	EXPECT_EQ(s.from()->t, 1.02);
	EXPECT_EQ(s.from()->ticks_l, 100);
}

TEST(EncoderSpeed, TheSameReadingTwiceIsOneReading)
{
	const Drive d(20.0);
	EncoderSpeed once(kTicks, kRadius, {}), twice(kTicks, kRadius, {});
	for (std::size_t k = 0; k < d.t.size(); ++k)
	{
		const EncoderSpeed::Reading r{d.t[k], counts(d.angle_l[k], 500), counts(d.angle_r[k], 500)};
		once.add(r);
		twice.add(r);
		twice.add(r);
	}
	EXPECT_TRUE(twice.coarse());
	EXPECT_EQ(twice.step(), once.step());
	EXPECT_EQ(twice.window(), once.window());
}

namespace
{
skidloc::io::RobotConfig robotWithTicks(long ticks)
{
	skidloc::io::RobotConfig r;
	r.wheel_radius = kRadius;
	r.track_width = 0.4;
	r.encoder_ticks_per_rev = ticks;
	return r;
}

/** The wheel samples an adapter makes of the drive's readings, as CObservationOdometry ticks
 *  (`observations`) and/or CActionSkidSteerMovement with ticks and its own one-reading speeds
 *  (`actions`), in that order for each reading. */
std::vector<skidloc::estimation::WheelSpeedSample> adapt(const Drive& d, long real,
                                                         bool observations, bool actions)
{
	using namespace skidloc;
	pipeline::ObservationAdapter adapter(robotWithTicks(kTicks), {});
	std::vector<estimation::WheelSpeedSample> out;
	const auto keep = [&](const std::optional<pipeline::Sample>& s)
	{
		if (s) out.push_back(std::get<estimation::WheelSpeedSample>(*s));
	};
	const double rad = 2 * M_PI / kTicks;
	for (std::size_t k = 0; k < d.t.size(); ++k)
	{
		const int32_t l = counts(d.angle_l[k], real), r = counts(d.angle_r[k], real);
		const auto stamp = mrpt::Clock::fromDouble(1.7e9 + d.t[k]);
		if (actions && k > 0)
		{
			CActionSkidSteerMovement a;
			a.timestamp = stamp;
			a.dt = d.t[k] - d.t[k - 1];
			a.omega_left = (l - counts(d.angle_l[k - 1], real)) * rad / a.dt;
			a.omega_right = (r - counts(d.angle_r[k - 1], real)) * rad / a.dt;
			a.has_encoder_ticks = true;
			a.encoder_ticks_left = l;
			a.encoder_ticks_right = r;
			keep(adapter.fromAction(a));
		}
		if (observations)
		{
			mrpt::obs::CObservationOdometry o;
			o.timestamp = stamp;
			o.hasEncodersInfo = true;
			o.encoderLeftTicks = l;
			o.encoderRightTicks = r;
			keep(adapter.fromObservation(o));
		}
	}
	return out;
}

double rmsLeftSpeedError(const std::vector<skidloc::estimation::WheelSpeedSample>& w)
{
	// Against the true speed 55 ms before (the middle of a 0.11 s window; one reading's is
	// off by its rounding anyway), over the slow sine (3-9 s), where that offset costs
	// at most 2.6 rad/s² · 5 ms.
	double se = 0;
	std::size_t n = 0;
	for (const auto& s : w)
	{
		const double t = s.t - 1.7e9;
		if (t < 3.0 || t > 9.0) continue;
		se += std::pow(s.omega_l - Drive::omega(t - 0.055, 1.0), 2);
		++n;
	}
	return std::sqrt(se / static_cast<double>(n));
}
}  // namespace

TEST(EncoderSpeed, TheAdaptersObservationSpeedsOnAFineEncoderAreThoseOfOneReading)
{
	// Bit for bit what the adapter computed before EncoderSpeed: the int32 difference from
	// the previous reading times 2π/N over the epoch timestamps' interval.
	const Drive d(20.0);
	const auto w = adapt(d, kTicks, true, false);
	ASSERT_EQ(w.size(), d.t.size() - 1);
	for (std::size_t k = 0; k < w.size(); ++k)
	{
		const double t1 = mrpt::Clock::toDouble(mrpt::Clock::fromDouble(1.7e9 + d.t[k + 1])),
		             t0 = mrpt::Clock::toDouble(mrpt::Clock::fromDouble(1.7e9 + d.t[k]));
		const int32_t dl = counts(d.angle_l[k + 1], kTicks) - counts(d.angle_l[k], kTicks),
		              dr = counts(d.angle_r[k + 1], kTicks) - counts(d.angle_r[k], kTicks);
		EXPECT_EQ(w[k].omega_l, dl * (2.0 * M_PI / static_cast<double>(kTicks)) / (t1 - t0));
		EXPECT_EQ(w[k].omega_r, dr * (2.0 * M_PI / static_cast<double>(kTicks)) / (t1 - t0));
		EXPECT_EQ(w[k].dt, t1 - t0);
	}
}

TEST(EncoderSpeed, TheAdapterTakesObservationsAndActionsTicksAlike)
{
	const Drive d(20.0);
	// Fine counts: the action's own speeds, bit for bit.
	const auto fine = adapt(d, kTicks, false, true);
	ASSERT_EQ(fine.size(), d.t.size() - 1);
	for (std::size_t k = 0; k < fine.size(); ++k)
	{
		const double dt = d.t[k + 1] - d.t[k];
		EXPECT_EQ(fine[k].omega_l,
		          (counts(d.angle_l[k + 1], kTicks) - counts(d.angle_l[k], kTicks)) *
		              (2 * M_PI / kTicks) / dt);
	}
	// Coarse counts: windowed in either form, and in both interleaved (one reading each).
	const auto obs = adapt(d, 500, true, false), act = adapt(d, 500, false, true),
	           both = adapt(d, 500, true, true);
	const double e_obs = rmsLeftSpeedError(obs), e_act = rmsLeftSpeedError(act),
	             e_both = rmsLeftSpeedError(both);
	// The rounding of one 500-line reading is 2π/500 / (√6 · 20 ms) = 0.26 rad/s; windowed
	// it is 0.046 rad/s (5 mm/s at the rim).
	EXPECT_LT(e_obs, 0.08);
	EXPECT_NEAR(e_act, e_obs, 1e-9);
	EXPECT_NEAR(e_both, e_obs, 1e-9);
	// Against the coarse counts' one-reading speeds (what the action carries).
	std::vector<skidloc::estimation::WheelSpeedSample> raw;
	for (std::size_t k = 1; k < d.t.size(); ++k)
	{
		const double dt = d.t[k] - d.t[k - 1];
		raw.push_back(
		    {1.7e9 + d.t[k], dt,
		     (counts(d.angle_l[k], 500) - counts(d.angle_l[k - 1], 500)) * (2 * M_PI / kTicks) / dt,
		     0.0});
	}
	EXPECT_LT(e_obs, 0.35 * rmsLeftSpeedError(raw));
}
