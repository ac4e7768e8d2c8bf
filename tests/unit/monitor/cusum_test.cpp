// The slide detector's CUSUM on synthetic streams of normalised innovations (issue 33): quiet on
// noise, quick on a persistent offset, the onset estimated, the same at any sample rate, and the
// monitor's `lateral_cusum` events, of kind `slide`, starting at that onset.

#include <skidloc/monitor/cusum.h>
#include <skidloc/monitor/slide_monitor.h>

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

using namespace skidloc;
using namespace skidloc::monitor;

namespace
{
struct Alarm
{
	double onset, raised, cleared = NAN;
};

/** Runs `z(t)` sampled at `rate` Hz for `seconds` through a Cusum; its alarms. */
/** k = 2 σ, h = 0.5 σ·s: the numbers below are easy to check by hand. */
Cusum::Parameters k2()
{
	Cusum::Parameters p;
	p.reference = 2.0;
	p.threshold = 0.5;
	return p;
}

template <class F>
std::vector<Alarm> run(F&& z, double rate, double seconds, const Cusum::Parameters& p = k2())
{
	Cusum c(p);
	std::vector<Alarm> out;
	for (int i = 0; i <= int(seconds * rate); ++i)
	{
		const double t = i / rate;
		if (const auto tr = c.update(t, z(t)))
		{
			if (tr->raised)
				out.push_back({tr->onset, tr->t});
			else
				out.back().cleared = tr->t;
		}
	}
	return out;
}
}  // namespace

TEST(Cusum, WhiteNoiseRaisesNothingInTenMinutes)
{
	for (double rate : {20.0, 125.0})
	{
		std::mt19937 rng(7);
		std::normal_distribution<double> n;
		for (const auto& p : {k2(), Cusum::Parameters{}})  // and the shipped k = 1
		{
			const auto alarms = run([&](double) { return n(rng); }, rate, 600, p);
			EXPECT_TRUE(alarms.empty()) << rate << " Hz: " << alarms.size() << " alarms";
		}
	}
}

TEST(Cusum, APersistentOffsetIsRaisedQuicklyWithItsOnset)
{
	// 4 sigma from t = 10 s for 1.5 s: h / (4 - k) = 0.5 / 2 = 0.25 s after the onset
	std::mt19937 rng(3);
	std::normal_distribution<double> n(0, 0.3);
	const auto alarms =
	    run([&](double t) { return (t >= 10 && t < 11.5 ? 4.0 : 0.0) + n(rng); }, 125, 20);
	ASSERT_EQ(alarms.size(), 1u);
	EXPECT_NEAR(alarms[0].onset, 10.0, 0.05);
	EXPECT_NEAR(alarms[0].raised, 10.25, 0.06);
	// cleared once the sum (capped at 2h = 1) has fallen back to zero at k = 2 σ a second and
	// stayed there 0.3 s
	EXPECT_GT(alarms[0].cleared, 11.5);
	EXPECT_LT(alarms[0].cleared, 11.5 + 0.5 + 0.3 + 0.1);
	// the other side the same way
	const auto neg = run([](double t) { return t >= 5 && t < 6 ? -5.0 : 0.0; }, 125, 10);
	ASSERT_EQ(neg.size(), 1u);
	EXPECT_NEAR(neg[0].onset, 5.0, 0.01);
	EXPECT_NEAR(neg[0].raised, 5.0 + 0.5 / 3.0, 0.01);
}

TEST(Cusum, TheSameAtTwentyAndAHundredAndTwentyFiveHertz)
{
	const auto z = [](double t) { return t >= 3 && t < 4 ? 3.0 : 0.5; };
	const auto slow = run(z, 20, 8), fast = run(z, 125, 8);
	ASSERT_EQ(slow.size(), 1u);
	ASSERT_EQ(fast.size(), 1u);
	EXPECT_NEAR(slow[0].onset, fast[0].onset, 0.05 + 1e-9);
	EXPECT_NEAR(slow[0].raised, fast[0].raised, 0.05 + 1e-9);
	EXPECT_NEAR(fast[0].raised, 3.5, 0.01);  // h / (3 - 2)
}

TEST(Cusum, ShortTransientsAndBelowReferenceOffsetsDoNotRaise)
{
	// a turn entry: 6 sigma for 50 ms; and a model error of 1.5 sigma that lasts
	EXPECT_TRUE(run([](double t) { return t >= 2 && t < 2.05 ? 6.0 : 0.0; }, 125, 5).empty());
	EXPECT_TRUE(run([](double) { return 1.5; }, 125, 60).empty());
	// and no evidence (NaN: standing, no constraint) restarts the sums
	EXPECT_TRUE(run([](double t) { return std::fmod(t, 0.2) < 0.1 ? 3.0 : NAN; }, 125, 10).empty());
}

TEST(SlideMonitorCusum, RaisesASlideAtTheOnsetFromTheFiltersNormalisedInnovation)
{
	SlideMonitor::Parameters p;
	p.detector = SlideMonitor::Parameters::Detector::cusum;
	std::vector<std::pair<SlideEvent, bool>> events;
	SlideMonitor m(p, 0.1,
	               [&](const SlideEvent& e, bool started) {
		               events.push_back({e, started});
	               });
	for (int i = 0; i < 1000; ++i)
	{
		estimation::EstimatorState st;
		st.t = 100 + 0.01 * i;
		st.velocity_body = {0.5, 0, 0};
		st.yaw_rate = 0.4;
		st.innovation_std = {0.02, 0.02, 0.02};
		// 0.1 m/s beyond the lateral model (5 sigma) from t = 104 to 105
		st.innovation = {0, st.t >= 104 && st.t < 105 ? 0.1 : 0.004, 0};
		m.update(st);
	}
	m.finish();
	ASSERT_EQ(events.size(), 2u);
	EXPECT_TRUE(events[0].second);
	EXPECT_EQ(events[0].first.cause, SlideCause::lateral_cusum);
	EXPECT_EQ(kindOf(events[0].first.cause), AlertKind::slide);
	EXPECT_STREQ(toString(kindOf(events[0].first.cause)), "slide");
	EXPECT_NEAR(events[0].first.start, 104.0, 0.02);
	EXPECT_FALSE(events[1].second);
	EXPECT_GT(events[1].first.end, 105.0);
	EXPECT_EQ(m.counts().at(SlideCause::lateral_cusum), 1u);
	// the other kinds
	EXPECT_EQ(kindOf(SlideCause::stability_margin), AlertKind::stability_warning);
	EXPECT_EQ(kindOf(SlideCause::slip), AlertKind::wheel_slip);
	EXPECT_EQ(kindOf(SlideCause::S_spike), AlertKind::slide);
}
