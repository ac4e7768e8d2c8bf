// The slide monitor on synthetic series, and the scoring of alerts against true intervals.

#include <skidloc/eval/slide_scoring.h>
#include <skidloc/io/errors.h>
#include <skidloc/monitor/alert_writer.h>
#include <skidloc/monitor/hysteresis.h>
#include <skidloc/monitor/slide_monitor.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

using namespace skidloc;
using monitor::Hysteresis;
using monitor::Severity;
using monitor::SlideCause;
using monitor::SlideEvent;
using monitor::SlideMonitor;

TEST(Hysteresis, RaisesAfterMinDurationWithTheFirstCrossingTime)
{
	Hysteresis h(1.0, 0.5, 0.1, 0.3);
	EXPECT_FALSE(h.update(0.00, 2.0));  // above, but not for 0.1 s yet
	EXPECT_FALSE(h.update(0.05, 2.0));
	const auto r = h.update(0.10, 2.0);
	ASSERT_TRUE(r);
	EXPECT_TRUE(r->raised);
	EXPECT_DOUBLE_EQ(r->t, 0.00);
	EXPECT_TRUE(h.active());
}

TEST(Hysteresis, ShortBlipsDoNotRaise)
{
	Hysteresis h(1.0, 0.5, 0.1, 0.3);
	for (double t = 0; t < 2; t += 0.01)
		EXPECT_FALSE(h.update(t, std::fmod(t, 0.2) < 0.05 ? 2.0 : 0.0));
}

TEST(Hysteresis, ClearsOnlyBelowTheClearLevelForTheClearDuration)
{
	Hysteresis h(1.0, 0.5, 0.0, 0.3);
	ASSERT_TRUE(h.update(0.0, 2.0));
	for (double t = 0.01; t < 2; t += 0.01)
		EXPECT_FALSE(h.update(t, 0.7));  // between: stays raised
	EXPECT_FALSE(h.update(2.0, 0.1));
	EXPECT_FALSE(h.update(2.2, 0.1));
	const auto c = h.update(2.31, 0.1);
	ASSERT_TRUE(c);
	EXPECT_FALSE(c->raised);
	EXPECT_DOUBLE_EQ(c->t, 2.0);
}

namespace
{
/** The estimate of a robot turning at −1.05 rad/s, 0.67 m/s, with S = Ŝ(γ) = 7 cm and small
 *  slips, at time t. */
estimation::EstimatorState turningState(double t)
{
	estimation::EstimatorState st;
	st.t = t;
	st.velocity_body = {0.67, 0.07, 0};
	st.yaw_rate = -1.05;
	st.s_hat = 0.07;
	st.s_measured = 0.07;
	st.slip_l = 0.02;
	st.slip_r = -0.02;
	st.innovation = {0, 0, 0};
	return st;
}

/** A turning robot at 125 Hz (S = Ŝ = 7 cm, small slips) for `seconds`; `f(k, st)` changes
 *  sample k's fields. Returns the ended events; the slide flags and skipped count if asked. */
std::vector<SlideEvent> drive(double seconds,
                              const std::function<void(int, estimation::EstimatorState&)>& f,
                              std::size_t* skipped = nullptr, std::vector<bool>* flags = nullptr,
                              const SlideMonitor::Parameters& params = {})
{
	std::vector<SlideEvent> ended;
	SlideMonitor m(params, 0.5,
	               [&](const SlideEvent& e, bool started)
	               {
		               if (!started) ended.push_back(e);
	               });
	m.onWheels({0, 0.02, 8.38, 4.19}, 0.1075, 0.4);  // R = 0.6 m > 0.5 m: no margin warning
	for (int k = 0; k < seconds * 125; ++k)
	{
		estimation::EstimatorState st = turningState(k / 125.0);
		f(k, st);
		const bool flag = m.update(st);
		if (flags) flags->push_back(flag);
	}
	m.finish();
	if (skipped) *skipped = m.skipped();
	return ended;
}

/** The same robot whose measured S follows `S(t)`, with one broken state (sample 10). */
std::vector<SlideEvent> run(const std::function<double(double)>& S, double seconds,
                            std::size_t* skipped = nullptr, std::vector<bool>* flags = nullptr)
{
	return drive(
	    seconds,
	    [&](int k, estimation::EstimatorState& st)
	    {
		    st.s_measured = S(st.t);
		    if (k == 10) st.position.x() = NAN;  // a broken state: skipped, counted
	    },
	    skipped, flags);
}
}  // namespace

TEST(SlideMonitor, SSpikesBecomeEvents)
{
	// Two spikes of S to 20 cm (residual 13 cm) at 2–3 s and 6–6.5 s.
	std::size_t skipped = 0;
	std::vector<bool> flags;
	const auto ev =
	    run([](double t) { return (t > 2 && t < 3) || (t > 6 && t < 6.5) ? 0.20 : 0.07; }, 10,
	        &skipped, &flags);
	ASSERT_EQ(ev.size(), 2u);
	EXPECT_EQ(ev[0].cause, SlideCause::S_spike);
	EXPECT_NEAR(ev[0].start, 2.0, 0.05);  // the low-pass delays the crossing by ~τ·ln(...)
	EXPECT_NEAR(ev[0].end, 3.0, 0.1);
	EXPECT_NEAR(ev[0].peak_S, 0.20, 1e-9);
	EXPECT_NEAR(ev[0].peak_residual, 0.13, 1e-9);
	EXPECT_EQ(ev[0].severity, Severity::critical);  // residual above twice the raise level
	EXPECT_NEAR(ev[1].start, 6.0, 0.05);
	EXPECT_EQ(skipped, 1u);
	EXPECT_TRUE(flags[int(2.5 * 125)]);
	EXPECT_FALSE(flags[int(4.5 * 125)]);
}

TEST(SlideMonitor, CloseEventsMergeAndShortOnesAreIgnored)
{
	// Spikes 0.2 s apart merge into one event; a 30 ms blip does not count.
	const auto ev = run(
	    [](double t)
	    {
		    if (t > 2 && t < 2.5) return 0.2;
		    if (t > 2.7 && t < 3.2) return 0.2;
		    if (t > 5 && t < 5.03) return 0.2;
		    return 0.07;
	    },
	    8);
	ASSERT_EQ(ev.size(), 1u);
	EXPECT_NEAR(ev[0].start, 2.0, 0.05);
	EXPECT_NEAR(ev[0].end, 3.2, 0.1);
}

TEST(SlideMonitor, QuietWhenSStaysNearTheModelOrTheRobotDoesNotTurn)
{
	EXPECT_TRUE(run([](double t) { return 0.07 + 0.02 * std::sin(t); }, 10).empty());
	// A huge S while the yaw rate is tiny means nothing: gated, never divided by ψ̇ ≈ 0.
	std::vector<SlideEvent> ended;
	SlideMonitor m({}, 0.5,
	               [&](const SlideEvent& e, bool s)
	               {
		               if (!s) ended.push_back(e);
	               });
	for (int k = 0; k < 500; ++k)
	{
		estimation::EstimatorState st;
		st.t = k / 125.0;
		st.velocity_body = {0.5, 0.0, 0};
		st.yaw_rate = 1e-4;
		st.s_hat = 0.07;
		st.s_measured = 50.0;
		m.update(st);
	}
	m.finish();
	EXPECT_TRUE(ended.empty());
}

TEST(SlideMonitor, StabilityMarginWarnsBeforeAnySliding)
{
	std::vector<SlideEvent> started;
	SlideMonitor m({}, 0.5,
	               [&](const SlideEvent& e, bool s)
	               {
		               if (s) started.push_back(e);
	               });
	m.onWheels({0, 0.02, 8.38, 2.72}, 0.1075, 0.4);  // 80/26 rpm: R = 0.39 m < 0.5 m
	for (int k = 0; k < 100; ++k)
	{
		estimation::EstimatorState st;
		st.t = k / 125.0;
		st.velocity_body = {0.6, 0.05, 0};
		st.yaw_rate = -1.4;
		st.s_hat = st.s_measured = 0.07;
		m.update(st);
	}
	ASSERT_EQ(started.size(), 1u);
	EXPECT_EQ(started[0].cause, SlideCause::stability_margin);
	EXPECT_EQ(started[0].severity, Severity::warning);
}

TEST(SlideMonitor, NonsensicalThresholdsAreConfigErrors)
{
	const auto load = [](const std::string& yaml)
	{
		SlideMonitor::Parameters p;
		io::YamlSection y(mrpt::containers::yaml::FromText(yaml), "cfg.yaml", "monitor");
		p.loadFrom(y);
	};
	EXPECT_NO_THROW(load("{residual_raise: 0.06}"));
	EXPECT_THROW(load("{residual_raise: 0.05, residual_clear: 0.08}"), io::ConfigError);
	EXPECT_THROW(load("{min_duration: -1}"), io::ConfigError);
	EXPECT_THROW(load("{slip_clear: 0.5}"), io::ConfigError);
	EXPECT_THROW(load("{bogus: 1}"), io::ConfigError);
	EXPECT_THROW(load("{min_yaw_rate: 0.5, full_yaw_rate: 0.4}"), io::ConfigError);
	EXPECT_THROW(load("{residual_fall_raise: 0.03, residual_fall_clear: 0.04}"), io::ConfigError);
	EXPECT_NO_THROW(load("{residual_fall_raise: 0, residual_fall_clear: 0.04}"));  // falls off
	EXPECT_THROW(load("{fall_holdoff: -0.5}"), io::ConfigError);
	EXPECT_THROW(load("{fall_reference_up: 1.5}"), io::ConfigError);  // slower than the baseline
	EXPECT_THROW(load("{fall_reference_up: -0.1}"), io::ConfigError);
	EXPECT_NO_THROW(load("{stability_model: derived, stability_terrain: sand}"));
	EXPECT_NO_THROW(load("{stability_model: paper}"));
	EXPECT_THROW(load("{stability_model: eq31}"), io::ConfigError);
	EXPECT_THROW(load("{stability_terrain: ice}"), io::ConfigError);
}

TEST(SlideMonitor, StabilityMarginUsesTheRadiusOfTheCommandedWheelSpeeds)
{
	// A derived-style R_min that grows with speed: the same 0.6 m turn is fine at 40/20 rpm
	// and warned at 80/40 rpm; the monitor asks for R_min with the commanded wheel speeds.
	std::vector<std::pair<double, double>> asked;
	const auto r_min = [&](double wl, double wr)
	{
		asked.emplace_back(wl, wr);
		return 0.1075 * std::max(std::abs(wl), std::abs(wr)) < 0.5 ? 0.3 : 0.8;
	};
	for (const double scale : {0.5, 1.0})
	{
		std::vector<SlideEvent> ended;
		SlideMonitor m({}, r_min,
		               [&](const SlideEvent& e, bool s)
		               {
			               if (!s) ended.push_back(e);
		               });
		m.onWheels({0, 0.02, 8.38 * scale, 4.19 * scale}, 0.1075, 0.4);  // R = 0.6 m
		for (int k = 0; k < 100; ++k)
		{
			estimation::EstimatorState st;
			st.t = k / 125.0;
			st.velocity_body = {0.67 * scale, 0.05, 0};
			st.yaw_rate = -1.05 * scale;
			st.s_hat = st.s_measured = 0.07;
			m.update(st);
		}
		m.finish();
		ASSERT_EQ(ended.size(), scale < 1 ? 0u : 1u) << scale;
		if (scale == 1.0)
		{
			EXPECT_EQ(ended[0].cause, SlideCause::stability_margin);
			EXPECT_NEAR(ended[0].min_margin, 0.6 / 0.8 - 1, 1e-9);
		}
		ASSERT_FALSE(asked.empty());
		EXPECT_DOUBLE_EQ(asked.back().first, 8.38 * scale);
		EXPECT_DOUBLE_EQ(asked.back().second, 4.19 * scale);
	}
}

TEST(AlertWriter, OneLineAtStartAndOneAtEnd)
{
	const auto f = std::filesystem::temp_directory_path() /
	               ("skidloc_alerts_" + std::to_string(::getpid()) + ".jsonl");
	{
		monitor::AlertWriter w(f.string());
		SlideEvent e;
		e.cause = SlideCause::slip;
		e.severity = Severity::alert;
		e.start = 10;
		e.end = 11.5;
		e.max_slip = 0.4;
		w.write(e, true);
		w.write(e, false);
		w.commit();
	}
	std::ifstream in(f);
	std::string a, b;
	std::getline(in, a);
	std::getline(in, b);
	const auto ja = nlohmann::json::parse(a), jb = nlohmann::json::parse(b);
	EXPECT_EQ(ja["event"], "start");
	EXPECT_EQ(ja["cause"], "slip");  // the cause and severity by their names
	EXPECT_EQ(ja["severity"], "alert");
	EXPECT_FALSE(ja.contains("end"));
	EXPECT_EQ(jb["event"], "end");
	EXPECT_EQ(jb["end"], 11.5);
	EXPECT_EQ(jb["max_slip"], 0.4);
	const auto alerts = eval::readAlerts(f.string());
	ASSERT_EQ(alerts.size(), 1u);
	EXPECT_EQ(alerts[0].cause, "slip");
}

TEST(SlideScoring, HandMadeIntervals)
{
	using eval::Interval;
	const std::vector<Interval> truth = {{10, 12, ""}, {20, 21, ""}, {30, 31, ""}};
	const std::vector<Interval> alerts = {
	    {10.2, 11.0, "S_spike"},          // matches the first, latency 0.2
	    {19.5, 20.5, "slip"},             // matches the second, latency −0.5 (early)
	    {40, 41, "S_spike"},              // false alarm
	    {29, 30.5, "stability_margin"}};  // an early warning lasting into the third
	const auto s = eval::scoreSlides(truth, alerts, 60.0);
	EXPECT_EQ(s.alerts, 4u);
	EXPECT_EQ(s.warnings, 1u);
	EXPECT_EQ(s.detected, 3u);
	EXPECT_NEAR(s.recall, 1.0, 1e-12);
	EXPECT_NEAR(s.precision, 3.0 / 4, 1e-12);
	ASSERT_EQ(s.latencies.size(), 3u);
	EXPECT_NEAR(s.latencies[0], 0.2, 1e-12);
	EXPECT_NEAR(s.latencies[1], -0.5, 1e-12);
	EXPECT_NEAR(s.latencies[2], -1.0, 1e-12);
	EXPECT_NEAR(s.false_alarms_per_minute, 1.0 / ((60.0 - 4.0) / 60.0), 1e-12);
	EXPECT_EQ(s.warnings_before_or_during_slides, 1u);
	// Nothing to detect and nothing raised: perfect by convention.
	const auto quiet = eval::scoreSlides({}, {}, 60.0);
	EXPECT_EQ(quiet.precision, 1.0);
	EXPECT_EQ(quiet.recall, 1.0);
}

TEST(SlideMonitor, SlipRightAfterStartingFromRestIsNotASlide)
{
	// At rest for 2 s, then driving: the slip estimate overshoots to 0.5 for 0.5 s while the
	// wheels spin up. Only slip that lasts past slip_settle (1 s of motion) counts.
	const auto ev = drive(6,
	                      [](int, estimation::EstimatorState& st)
	                      {
		                      const double t = st.t;
		                      if (t < 2) st.velocity_body.x() = 0, st.yaw_rate = 0;
		                      if (t >= 2 && t < 2.5) st.slip_l = 0.5;
		                      if (t >= 4 && t < 5) st.slip_l = 0.5;  // a real one, later
	                      });
	ASSERT_EQ(ev.size(), 1u);
	EXPECT_EQ(ev[0].cause, SlideCause::slip);
	EXPECT_NEAR(ev[0].start, 4.0, 0.05);
}

TEST(SlideMonitor, ANewTurnIsJudgedAgainstTheModelNotTheLastTurn)
{
	// One turn with S 6 cm below the model, a straight stretch (S unobserved), then a turn
	// with S at the model: no spike, although S rose 6 cm from the last value seen.
	const auto quiet = drive(8,
	                         [](int, estimation::EstimatorState& st)
	                         {
		                         const double t = st.t;
		                         if (t < 3) st.s_measured = 0.01;
		                         if (t >= 3 && t < 5) st.yaw_rate = 0.0, st.s_measured = NAN;
	                         });
	EXPECT_TRUE(quiet.empty());
	// The same, but the new turn starts 10 cm above the model: a slide, from the first sample.
	const auto ev = drive(8,
	                      [](int, estimation::EstimatorState& st)
	                      {
		                      const double t = st.t;
		                      if (t < 3) st.s_measured = 0.01;
		                      if (t >= 3 && t < 5) st.yaw_rate = 0.0, st.s_measured = NAN;
		                      if (t >= 5 && t < 6) st.s_measured = 0.17;
	                      });
	ASSERT_EQ(ev.size(), 1u);
	EXPECT_NEAR(ev[0].start, 5.0, 0.1);
}

TEST(SlideMonitor, InnovationNeedsSToMoveToo)
{
	// The v_By innovation jumps by 0.1 m/s while S stays on the model: the filter is being
	// corrected, the robot is not sliding (innovation_min_residual).
	EXPECT_TRUE(drive(6,
	                  [](int, estimation::EstimatorState& st)
	                  {
		                  const double t = st.t;
		                  if (t > 3 && t < 4) st.innovation.y() = 0.1;
	                  })
	                .empty());
	// With S rising 3 cm as well (below residual_raise alone), the innovation raises.
	const auto ev = drive(6,
	                      [](int, estimation::EstimatorState& st)
	                      {
		                      const double t = st.t;
		                      if (t > 3 && t < 4) st.innovation.y() = 0.1, st.s_measured = 0.10;
	                      });
	ASSERT_EQ(ev.size(), 1u);
	EXPECT_EQ(ev[0].cause, SlideCause::S_spike);
}

TEST(SlideMonitor, ATurnWindingDownIsNoSlide)
{
	// The filter's lateral velocity is 4 cm/s off while the yaw rate winds down from 1.05 to
	// 0.3 rad/s: the measured S = −v_Gy/ψ̇ climbs from 11 to 20 cm above the model although
	// nothing slides. Weighted by |ψ̇|/full_yaw_rate the residual stays flat.
	const auto windDown = [](int, estimation::EstimatorState& st)
	{
		const double t = st.t;
		const double w = t < 3 ? 1.05 : std::max(0.3, 1.05 - 0.75 * (t - 3) / 0.8);
		st.yaw_rate = -w;
		st.s_measured = st.s_hat + 0.04 / w;  // 4 cm/s of lateral velocity error
	};
	EXPECT_TRUE(drive(5, windDown).empty());
	// Without the weighting (full_yaw_rate = min_yaw_rate) the same series raises an alert.
	SlideMonitor::Parameters unweighted;
	unweighted.full_yaw_rate = unweighted.min_yaw_rate;
	const auto ev = drive(5, windDown, nullptr, nullptr, unweighted);
	ASSERT_EQ(ev.size(), 1u);
	EXPECT_EQ(ev[0].cause, SlideCause::S_spike);
	EXPECT_GT(ev[0].start, 3.0);
	// A real spike at full yaw rate still raises with the weighting (SSpikesBecomeEvents has
	// more); and the event reports the residual itself, not the weighted one.
	const auto spike = drive(5,
	                         [](int, estimation::EstimatorState& st)
	                         {
		                         if (st.t > 2 && st.t < 3) st.s_measured = st.s_hat + 0.10;
	                         });
	ASSERT_EQ(spike.size(), 1u);
	EXPECT_NEAR(spike[0].peak_residual, 0.10, 1e-9);
}

TEST(SlideMonitor, SFallingBelowTheModelIsASlideToo)
{
	// Front wheels washing out while the rear ones grip move the ICR backwards: S drops 6 cm
	// below Ŝ(γ) at 2–3 s. That raises an S_spike event whose residual is negative.
	const auto fall = [](int, estimation::EstimatorState& st)
	{
		if (st.t > 2 && st.t < 3) st.s_measured = st.s_hat - 0.06;
	};
	const auto ev = drive(5, fall);
	ASSERT_EQ(ev.size(), 1u);
	EXPECT_EQ(ev[0].cause, SlideCause::S_spike);
	EXPECT_NEAR(ev[0].start, 2.0, 0.1);  // the low-pass reaches 3.25 of 6 cm after ~0.05 s
	// S back at the model is, for a moment, a rise above the fallen baseline: the event ends
	// once the baseline has caught up (measured 3.57 s), not at 3 s.
	EXPECT_GT(ev[0].end, 3.0);
	EXPECT_LT(ev[0].end, 3.7);
	EXPECT_NEAR(ev[0].peak_residual, -0.06, 1e-9);
	EXPECT_EQ(ev[0].severity, Severity::alert);  // |−6 cm| < twice the raise level (8 cm)
	// With falls switched off the same series is quiet, and a fall smaller than the raise
	// level (3 cm < 3.25 cm) is quiet too.
	SlideMonitor::Parameters no_falls;
	no_falls.residual_fall_raise = 0;
	EXPECT_TRUE(drive(5, fall, nullptr, nullptr, no_falls).empty());
	EXPECT_TRUE(drive(5,
	                  [](int, estimation::EstimatorState& st)
	                  {
		                  if (st.t > 2 && st.t < 3) st.s_measured = st.s_hat - 0.03;
	                  })
	                .empty());
}

TEST(SlideMonitor, AFallCountsFromWhereSRecoveredTo)
{
	// After a slide the filter's S sits 5 cm below the model and climbs back at 2 cm/s
	// (0.5-2.5 s); then the next sand entry drops it by 4.5 cm. A 1 s baseline lags 2 cm
	// behind the climb, so measured from it the fall is only 2.5 cm: the reference follows S
	// up within fall_reference_up (0.2 s) instead and sees the whole fall.
	const auto climb_then_fall = [](int, estimation::EstimatorState& st)
	{
		const double climbed = -0.05 + 0.02 * std::clamp(st.t - 0.5, 0.0, 2.0);
		st.s_measured = st.s_hat + (st.t < 2.5 ? climbed : st.t < 3.5 ? -0.055 : -0.03);
	};
	const auto ev = drive(5, climb_then_fall);
	ASSERT_EQ(ev.size(), 1u);
	// Measured 2.62 s: the 0.05 s low-pass, and the reference sinking with the fall.
	EXPECT_GT(ev[0].start, 2.5);
	EXPECT_LT(ev[0].start, 2.7);
	EXPECT_NEAR(ev[0].peak_residual, -0.055, 1e-9);
	// A reference as slow as the baseline misses it; the climb itself was no event either.
	SlideMonitor::Parameters lagging;
	lagging.fall_reference_up = lagging.baseline;
	EXPECT_TRUE(drive(5, climb_then_fall, nullptr, nullptr, lagging).empty());
}

TEST(SlideMonitor, SComingBackFromASpikeIsNoNewSlide)
{
	// A spike of 13 cm at 2–3 s, then S undershoots the model by 6 cm at 3.2–3.7 s (the
	// filter recovering as the slide ends): one event, the spike's, which ends near 3 s.
	const auto undershoot = [](double under_from)
	{
		return [=](int, estimation::EstimatorState& st)
		{
			if (st.t > 2 && st.t < 3) st.s_measured = st.s_hat + 0.13;
			if (st.t > under_from && st.t < under_from + 0.5) st.s_measured = st.s_hat - 0.06;
		};
	};
	const auto ev = drive(8, undershoot(3.2));
	ASSERT_EQ(ev.size(), 1u);
	EXPECT_NEAR(ev[0].peak_residual, 0.13, 1e-9);
	EXPECT_LT(ev[0].end, 3.2);
	// Without the hold-off the undershoot is an event of its own (merged into the spike's,
	// which it follows within merge_gap, it would still stretch that event past 3.5 s).
	SlideMonitor::Parameters no_holdoff;
	no_holdoff.fall_holdoff = 0;
	const auto ev2 = drive(8, undershoot(3.2), nullptr, nullptr, no_holdoff);
	ASSERT_GE(ev2.size(), 1u);
	EXPECT_GT(ev2.back().end, 3.5);
	// A fall well after the hold-off (at 5 s, 2 s after the spike) is a slide again.
	const auto later = drive(8, undershoot(5.0));
	ASSERT_EQ(later.size(), 2u);
	EXPECT_NEAR(later[1].start, 5.0, 0.1);
	EXPECT_NEAR(later[1].peak_residual, -0.06, 1e-9);
}

TEST(SlideMonitor, SWhileTheWheelsStopIsNoSlide)
{
	// The robot stops from its turn in 0.5 s (rim speed 0.67 → 0 m/s: 1.3 m/s²): the body lags
	// the wheels, the filter's S falls 9 cm below the model while the yaw rate is still above
	// min_yaw_rate. No event with the transient rule (transient_accel 0.5; off by default: a
	// slide while braking looks the same); the same fall at steady wheel speeds is one
	// (SFallingBelowTheModelIsASlideToo), and so is this one without the rule.
	const auto stopping = [](SlideMonitor::Parameters p)
	{
		std::vector<SlideEvent> ended;
		SlideMonitor m(p, 0.5,
		               [&](const SlideEvent& e, bool started)
		               {
			               if (!started) ended.push_back(e);
		               });
		for (int k = 0; k < 5 * 125; ++k)
		{
			const double t = k / 125.0, f = t < 3 ? 1.0 : std::max(0.0, 1 - (t - 3) / 0.5);
			if (k % 3 == 0) m.onWheels({t, 0.024, 8.38 * f, 4.19 * f}, 0.1075, 0.4);
			estimation::EstimatorState st = turningState(t);
			st.velocity_body.x() *= std::max(f, 0.2);
			st.yaw_rate *= std::max(f, 0.3);
			st.s_measured = t > 3.1 && t < 3.5 ? -0.02 : 0.07;
			m.update(st);
		}
		m.finish();
		return ended;
	};
	SlideMonitor::Parameters on;
	on.transient_accel = 0.5;
	EXPECT_TRUE(stopping(on).empty());
	EXPECT_EQ(stopping({}).size(), 1u);
}

namespace
{
/** The turning robot of drive() with its wheels read at `wheel_hz` and S = `S(t)`. */
std::vector<SlideEvent> driveAtWheelRate(double wheel_hz, const std::function<double(double)>& S,
                                         const SlideMonitor::Parameters& p = {},
                                         const std::function<double(double)>& slip = {})
{
	std::vector<SlideEvent> ended;
	SlideMonitor m(p, 0.5,
	               [&](const SlideEvent& e, bool started)
	               {
		               if (!started) ended.push_back(e);
	               });
	double next_wheel = 0;
	for (int k = 0; k < 10 * 125; ++k)
	{
		const double t = k / 125.0;
		if (t >= next_wheel)
		{
			m.onWheels({t, 0.02, 8.38, 4.19}, 0.1075, 0.4);
			next_wheel += 1.0 / wheel_hz;
		}
		estimation::EstimatorState st = turningState(t);
		st.s_measured = S(t);
		if (slip) st.slip_l = slip(t);
		m.update(st);
	}
	m.finish();
	return ended;
}
}  // namespace

TEST(SlideMonitor, AtLowWheelRatesEvidenceMustOutlastTwoWheelReadings)
{
	// S 13 cm off the model for 0.2 s at 4 s and for 0.6 s at 7 s. At 6.5 Hz (a Husky's wheels)
	// 0.2 s is one or two readings: no slide; 0.6 s is one. At 50 Hz both are slides, and so
	// they are at 6.5 Hz with min_wheel_intervals 0 (min_duration, 0.1 s, alone).
	const auto S = [](double t) { return (t > 4 && t < 4.2) || (t > 7 && t < 7.6) ? 0.2 : 0.07; };
	const auto low = driveAtWheelRate(6.5, S);
	ASSERT_EQ(low.size(), 1u);
	EXPECT_NEAR(low[0].start, 7.0, 0.05);  // the start is still the first crossing
	EXPECT_GE(low[0].raised - low[0].start, 2 / 6.5 - 0.02);
	EXPECT_EQ(driveAtWheelRate(50, S).size(), 2u);
	SlideMonitor::Parameters off;
	off.min_wheel_intervals = 0;
	EXPECT_EQ(driveAtWheelRate(6.5, S, off).size(), 2u);
}

TEST(SlideMonitor, AtLowWheelRatesASlipMustOutlastTwoWheelReadingsToo)
{
	// |λ| 0.5 (above slip_raise, 0.35) for 0.2 s at 4 s and for 0.6 s at 7 s, S on the model.
	const auto S = [](double) { return 0.07; };
	const auto slip = [](double t)
	{ return (t > 4 && t < 4.2) || (t > 7 && t < 7.6) ? 0.5 : 0.02; };
	const auto count = [](const std::vector<SlideEvent>& ev)
	{
		return std::count_if(ev.begin(), ev.end(),
		                     [](const SlideEvent& e) { return e.cause == SlideCause::slip; });
	};
	const auto low = driveAtWheelRate(6.5, S, {}, slip);
	EXPECT_EQ(count(low), 1);
	EXPECT_EQ(count(driveAtWheelRate(50, S, {}, slip)), 2);
}

TEST(SlideMonitor, NothingIsRaisedWhileTheEstimateSettlesAtTheStart)
{
	// A recording that starts in motion: S is 30 cm off the model for the first 1.8 s while
	// the filter converges, then right; no slide with start_settle (2 s), one without it. A
	// spike after the settling time is a slide either way.
	const auto S = [](double t)
	{ return t > 0.3 && t < 1.8 ? -0.25 : (t > 5 && t < 5.5 ? 0.2 : 0.07); };
	const auto settled = driveAtWheelRate(50, S);
	ASSERT_EQ(settled.size(), 1u);
	EXPECT_NEAR(settled[0].start, 5.0, 0.05);
	SlideMonitor::Parameters none;
	none.start_settle = 0;
	const auto all = driveAtWheelRate(50, S, none);
	ASSERT_EQ(all.size(), 2u);
	EXPECT_LT(all[0].start, 0.5);
}
