// The slide monitor end to end on the committed datasets: replay writes alerts.jsonl and the
// slide flag, and `skidloc eval --slides --alerts` scores them.

#include "../common/test_utils.h"

#include <skidloc/io/csv_table.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <set>
#include <sstream>

using namespace skidloc::test;
using nlohmann::json;
namespace fs = std::filesystem;

namespace
{
const std::string kSrc = SKIDLOC_SOURCE_DIR;

struct Scored
{
	json summary, score;
	fs::path out;
};

/** Replays `base`.rawlog into `out` (with `extra` replay options) and scores its alerts
 *  against `base`.slides.json. */
Scored replayAndScoreAt(const std::string& base, const fs::path& out, const std::string& extra = "")
{
	Scored s;
	s.out = out;
	const auto r = run(quote(SKIDLOC_EXE) + " replay --quiet --rawlog " + quote(base + ".rawlog") +
	                   " --out " + quote(s.out.string()) + extra);
	EXPECT_EQ(r.exit_code, 0) << r.output;
	s.summary = json::parse(slurp(s.out / "summary.json"));
	const auto e =
	    run(quote(SKIDLOC_EXE) + " eval --json --gt " + quote(base + ".gt.tum") + " --est " +
	        quote((s.out / "trajectory.tum").string()) + " --slides " +
	        quote(base + ".slides.json") + " --alerts " + quote((s.out / "alerts.jsonl").string()));
	EXPECT_EQ(e.exit_code, 0) << e.output;
	s.score = json::parse(e.output.substr(0, e.output.rfind('}') + 1))["slides"];
	return s;
}

Scored replayAndScore(const std::string& name)
{
	return replayAndScoreAt(kSrc + "/rawlogs/" + name, freshDir("monitor_" + name));
}

/** Simulates `scenario` with another seed (and robot), then replays and scores it with the
 *  default thresholds. */
Scored simulateAndScore(const std::string& scenario, int seed, const std::string& robot = "")
{
	const auto dir = freshDir("monitor_sim_" + scenario + "_" + std::to_string(seed) +
	                          (robot.empty() ? "" : "_robot2"));
	const std::string base = (dir / "x").string();
	const auto r = run(quote(SKIDLOC_EXE) + " sim --quiet --scenario " + scenario + " --seed " +
	                   std::to_string(seed) + " --out " + quote(base + ".rawlog") +
	                   (robot.empty() ? "" : " --robot " + quote(robot)));
	EXPECT_EQ(r.exit_code, 0) << r.output;
	// The default pipeline (estimator, monitor thresholds) with the other robot.
	const std::string config = robot.empty() ? "" : " --robot " + quote(robot);
	return replayAndScoreAt(base, dir / "out", " --no-map" + config);
}

const std::string kRobot2 = kSrc + "/config/robots/jackal_like.yaml";
}  // namespace

TEST(MonitorOtherSeeds, ConcreteRunsStayQuiet)
{
	// The same thresholds on runs simulated with other seeds: no alert where nothing slides.
	for (int seed : {2, 3})
		for (const std::string sc : {"figure8", "straight"})
		{
			const auto s = simulateAndScore(sc, seed);
			EXPECT_EQ(s.score["true_slides"], 0) << sc << " seed " << seed;
			EXPECT_EQ(s.score["alerts"], 0) << sc << " seed " << seed;
		}
}

TEST(MonitorOtherSeeds, EverySandSlideOfCircleSandIsAlerted)
{
	for (int seed : {2, 3, 7})  // 7: a seed the thresholds were not chosen on
	{
		const auto s = simulateAndScore("circle_sand", seed);
		EXPECT_GT(s.score["true_slides"].get<int>(), 5) << seed;
		EXPECT_EQ(s.score["recall"], 1.0) << seed;
		EXPECT_EQ(s.score["precision"], 1.0) << seed;
		EXPECT_LT(s.score["latency_median"].get<double>(), 0.3) << seed;
	}
}

TEST(MonitorSecondRobot, ConcreteRunsStayQuiet)
{
	for (const std::string sc : {"figure8", "straight"})
	{
		const auto s = simulateAndScore(sc, 1, kRobot2);
		EXPECT_EQ(s.score["true_slides"], 0) << sc;
		EXPECT_EQ(s.score["alerts"], 0) << sc;
	}
}

TEST(MonitorSecondRobot, SandSlidesAlertedWithoutFalseAlarms)
{
	// The heavier robot with its mass centre behind G, with the first robot's thresholds: no
	// false alarm and every slide alerted. Its sand entries (front wheels first) move S below
	// the model, and its last slide (0.3 s, braking with one front wheel on sand) shows only
	// that way (residual_fall_raise; without it, 7 of 8 alerted, 0.84 s median latency).
	// Seeds 1 and 7 were the test's until 2026-12-23 (7 is one the thresholds were not chosen
	// on); it now takes ten. Their latency is the median over all their slides: one seed's
	// median is one slide's latency, and seed 1's (slide 6, S falling within a millimetre of
	// the fall threshold) moved from 0.27 to 0.39 s when the default took `vx_slip: auto`,
	// while the median over the ten seeds' 78 slides went from 0.265 to 0.258 s
	// (docs/results.md, "Slip in v_Bx and the wheel-radius scale"). Seeds 3 and 6 each miss
	// one slide of eight with either default.
	std::vector<double> latencies;
	for (int seed = 1; seed <= 10; ++seed)
	{
		const auto s = simulateAndScore("circle_sand", seed, kRobot2);
		EXPECT_GT(s.score["true_slides"].get<int>(), 5) << seed;
		EXPECT_EQ(s.score["precision"], 1.0) << seed;
		if (seed == 3 || seed == 6)
			EXPECT_GE(s.score["recall"].get<double>(), 0.875) << seed;
		else
			EXPECT_EQ(s.score["recall"], 1.0) << seed;
		// Since issue 33 a latency counts from when the alert was raised (`raised`), which is
		// min_duration (0.1 s) after the evidence first crossed (its `start`, what it counted
		// from before): each bound is the earlier one plus min_duration.
		EXPECT_LT(s.score["latency_median"].get<double>(), 0.7) << seed;  // worst: 0.61 s
		for (const auto& l : s.score["latencies"]) latencies.push_back(l.get<double>());
	}
	ASSERT_GT(latencies.size(), 60u);
	std::nth_element(latencies.begin(), latencies.begin() + latencies.size() / 2, latencies.end());
	EXPECT_LT(latencies[latencies.size() / 2], 0.4);  // 0.371 s (0.258 s from `start`)
}

TEST(Monitor, EverySandSlideOfCircleSandIsAlertedQuickly)
{
	const auto s = replayAndScore("circle_sand");
	EXPECT_EQ(s.score["true_slides"], 9);
	EXPECT_EQ(s.score["recall"], 1.0);
	EXPECT_EQ(s.score["precision"], 1.0);
	// Measured −0.05 s: five of the nine alerts start 0.05–0.44 s before the slide, as the
	// front wheels roll onto the sand and S dips, the other four 0.08–0.40 s after it starts.
	EXPECT_LT(s.score["latency_median"].get<double>(), 0.3);
	EXPECT_EQ(s.summary["alerts"], s.score["alerts"]);

	// alerts.jsonl: a start line before each end line; the slide flag of states.csv is on
	// inside the alerts and off outside them.
	std::ifstream f(s.out / "alerts.jsonl");
	std::vector<std::pair<double, double>> ended;
	std::set<double> started;
	for (std::string line; std::getline(f, line);)
	{
		const auto j = json::parse(line);
		if (j["event"] == "start")
			started.insert(j["start"].get<double>());
		else
		{
			EXPECT_TRUE(started.count(j["start"].get<double>())) << line;
			ended.emplace_back(j["start"], j["end"]);
			EXPECT_GT(j["peak_S"].get<double>(), 0.1);
		}
	}
	const auto t = skidloc::io::CsvTable::read((s.out / "states.csv").string());
	const auto time = t.numbers("t"), slide = t.numbers("slide");
	std::size_t on = 0;
	for (std::size_t i = 0; i < time.size(); ++i)
	{
		bool inside = false;
		for (const auto& [a, b] : ended) inside = inside || (time[i] >= a + 0.15 && time[i] <= b);
		if (inside)
		{
			EXPECT_EQ(slide[i], 1) << time[i];
		}
		on += slide[i] != 0;
	}
	EXPECT_GT(on, 100u);
}

TEST(Monitor, NoAlertWhereTheRobotDoesNotSlide)
{
	for (const char* name : {"figure8", "straight", "random_mixed"})
	{
		const auto s = replayAndScore(name);
		EXPECT_EQ(s.score["true_slides"], 0) << name;
		EXPECT_EQ(s.score["alerts"], 0) << name;
		EXPECT_EQ(s.summary["alerts"], 0) << name;
	}
}

TEST(Monitor, TheSpiralIsWarnedBeforeItSlides)
{
	// The spiral tightens through the (31) limit: the stability-margin warning starts when
	// the commanded radius drops below 0.50 m, 1.4 s before the inner rear wheel slides.
	const auto s = replayAndScore("spiral");
	EXPECT_EQ(s.score["recall"], 1.0);
	EXPECT_EQ(s.score["precision"], 1.0);
	EXPECT_EQ(s.score["stability_warnings"], 1);
	EXPECT_LT(s.score["latency_median"].get<double>(), -1.0);
}

TEST(Monitor, BadThresholdsAreConfigErrors)
{
	const auto dir = freshDir("monitor_bad");
	const auto cfg = dir / "cfg.yaml";
	std::ofstream(cfg)
	    << "robot: " << kSrc
	    << "/config/robot.yaml\nmonitor: {residual_raise: 0.02, residual_clear: 0.05}\n";
	const auto r = run(quote(SKIDLOC_EXE) + " replay --quiet --rawlog " +
	                   quote(kSrc + "/rawlogs/straight.rawlog") + " --config " +
	                   quote(cfg.string()) + " --out " + quote((dir / "out").string()));
	EXPECT_NE(r.exit_code, 0);
	EXPECT_NE(r.err.find("monitor.residual_clear"), std::string::npos) << r.err;
}

TEST(MonitorOtherSeeds, StartsFromRestRaiseNothing)
{
	// spiral, seeds 8 and 11, both robots: while the simulated IMU sampled the acceleration at
	// the instant, its error at the start (0.17 m/s of forward speed) made the filter's S dip
	// 4.5 cm below the model 1 s into the drive, a false S_spike on all four runs. Now the one
	// event is the stability-margin warning ahead of the slide.
	for (const std::string& robot : {std::string(), kRobot2})
		for (int seed : {8, 11})
		{
			const auto s = simulateAndScore("spiral", seed, robot);
			EXPECT_EQ(s.score["alerts"], 1) << seed << robot;
			EXPECT_EQ(s.score["precision"], 1.0) << seed << robot;
			EXPECT_EQ(s.score["stability_warnings"], 1) << seed << robot;
		}
}

TEST(MonitorOtherSeeds, TurnsWindingDownAreNoSlides)
{
	// random_mixed, seed 5, both robots: one sand slide. While a turn winds down the measured
	// S = −v_Gy/ψ̇ magnifies the filter's lateral-velocity error; before the S residual was
	// weighted by |ψ̇|/full_yaw_rate this raised two false alarms on the first robot
	// (precision 0.33) and one on the second (0.50). Measured now: precision and recall 1.00.
	for (const std::string& robot : {std::string(), kRobot2})
	{
		const auto s = simulateAndScore("random_mixed", 5, robot);
		EXPECT_EQ(s.score["true_slides"], 1) << robot;
		EXPECT_EQ(s.score["precision"], 1.0) << robot;
		EXPECT_EQ(s.score["recall"], 1.0) << robot;
	}
}

namespace
{
/** A drive at 0.8 m/s whose lateral velocity varies by ±0.1 m/s over seconds (the size of
 *  the Warthog's labelled slides), integrated at 200 Hz: the IMU at 20 Hz with a_y from the
 *  motion (v_y' + ψ̇ v_x) or, with `ay_noise`, a_y of pure noise; the reference at 10 Hz. */
void writeLateralDrive(const fs::path& dir, double ay_noise)
{
	std::ofstream imu(dir / "imu.csv"), gt(dir / "x.gt.tum"), lab(dir / "x.slides.json");
	imu << "t,gx,gy,gz,ax,ay,az\n";
	std::mt19937 rng(5);
	std::normal_distribution<double> noise(0.0, ay_noise);
	const double dt = 0.005;
	double x = 0, y = 0, psi = 0, prev_v = 0;
	for (int k = 0; k < int(120 / dt); ++k)
	{
		const double t = k * dt, u = 0.8, w = 0.6 * std::sin(0.3 * t);
		const double v = 0.1 * std::sin(1.7 * t) * std::sin(0.23 * t);
		const double ay = ay_noise > 0 ? noise(rng) : (k ? (v - prev_v) / dt : 0.0) + w * u;
		prev_v = v;
		imu.precision(9), gt.precision(9);
		if (k % 10 == 0) imu << t << ",0,0," << w << ",0," << ay << ",9.81\n";
		if (k % 20 == 0)
			gt << t << ' ' << x << ' ' << y << " 0 0 0 " << std::sin(psi / 2) << ' '
			   << std::cos(psi / 2) << '\n';
		x += (u * std::cos(psi) - v * std::sin(psi)) * dt;
		y += (u * std::sin(psi) + v * std::cos(psi)) * dt;
		psi += w * dt;
	}
	lab << R"({"intervals": [{"start": 10.0, "end": 11.0}]})";
}
}  // namespace

TEST(SlideObservability, TheScriptSeesLateralVelocityChangesThatTheImuMeasuresAndNotNoise)
{
	// scripts/slide_observability.py (docs/results.md, "Slide alerts by kind") says whether a
	// run's IMU carries its reference's lateral velocity changes: correlation near 1 when a_y
	// is the motion's, near 0 when it is noise.
	for (const double noise : {0.0, 1.0})
	{
		const auto dir = freshDir(noise > 0 ? "observability_noise" : "observability_clean");
		writeLateralDrive(dir, noise);
		const auto r =
		    run("python3 " + quote(kSrc + "/scripts/slide_observability.py") + " " +
		        quote((dir / "imu.csv").string()) + " " + quote((dir / "x.gt.tum").string()) + " " +
		        quote((dir / "x.slides.json").string()));
		ASSERT_EQ(r.exit_code, 0) << r.output;
		const auto j = json::parse(r.output);
		EXPECT_NEAR(j["imu_hz"].get<double>(), 20.0, 0.1);
		EXPECT_GT(j["windows"].get<int>(), 1000);
		EXPECT_GT(j["slide_windows"].get<int>(), 0);
		if (noise == 0)
		{
			EXPECT_GT(j["corr"].get<double>(), 0.95) << j.dump();
			EXPECT_NEAR(j["imu_std"].get<double>(), j["ref_std"].get<double>(),
			            0.3 * j["ref_std"].get<double>());
		}
		else
		{
			EXPECT_LT(std::abs(j["corr"].get<double>()), 0.2) << j.dump();
			EXPECT_GT(j["imu_std"].get<double>(), 2 * j["ref_std"].get<double>());
		}
	}
}

TEST(SlideAlertEval, TheBodyVisibleRecallCountsTheTrueSlidesALabelOverlaps)
{
	// scripts/slide_alert_eval.sh (docs/results.md, "Slide alerts by kind") on one seed of the
	// tyre-force family: its column "recall of the slides the body shows" counts the true
	// slides a label-slides label overlaps, which its labeller table counts as "found by a
	// label", and of those the ones an alert of the row's kind overlaps.
	const auto r = run("cd " + quote(kSrc) + " && SKIDLOC_BIN=" + quote(SKIDLOC_EXE) +
	                   " bash scripts/slide_alert_eval.sh --seeds 601 --families tyre"
	                   " --robots config/robot.yaml --no-real");
	ASSERT_EQ(r.exit_code, 0) << r.output;
	const auto cells = [&](const std::string& prefix, std::size_t from = 0)
	{
		const auto at = r.output.find(prefix, from);
		EXPECT_NE(at, std::string::npos) << prefix << "\n" << r.output;
		std::vector<std::string> c;
		std::stringstream line(r.output.substr(at, r.output.find('\n', at) - at));
		for (std::string x; std::getline(line, x, '|');) c.push_back(x);
		return c;  // c[0] is empty: the line starts with '|'
	};
	const auto header = cells("| family | robot | kind |");
	ASSERT_GE(header.size(), 9u);
	EXPECT_EQ(header[8], " recall of the slides the body shows ");
	// "| tyre | robot | true slides | found by a label (share) | labels | on a true slide |"
	const auto labeller =
	    cells("| tyre | robot |", r.output.find("| family | robot | true slides | found by"));
	ASSERT_GE(labeller.size(), 5u);
	const int found = std::stoi(labeller[4]);
	// Some of this seed's slides move no label (the spiral's on concrete): the column must not
	// count them.
	ASSERT_GT(found, 0) << r.output;
	ASSERT_LT(found, std::stoi(labeller[3])) << r.output;
	int detected[2] = {0, 0};
	for (int k = 0; k < 2; ++k)
	{
		const auto row = cells(k == 0 ? "| tyre | robot | slide |" : "| tyre | robot | all |");
		ASSERT_GE(row.size(), 9u);
		int d = -1, n = -1;
		ASSERT_EQ(std::sscanf(row[8].c_str(), " %*f (%d of %d)", &d, &n), 2) << row[8];
		EXPECT_EQ(n, found) << r.output;
		EXPECT_LE(d, n);
		// no more than the row's own recall finds of all its slides (the kind's alerts)
		EXPECT_LE(d, std::lround(std::stod(row[7]) * std::stod(row[5]))) << r.output;
		detected[k] = d;
	}
	EXPECT_GE(detected[1], detected[0]);  // every alert finds at least what the slide kind does
	EXPECT_GT(detected[0], 0) << r.output;
}
