// The estimators on data they were not tuned to (issue 15): simulated with seeds not used to
// choose any parameter, from both of the simulator's truths (the tyre-force dynamics and the
// kinematic ICR model) and with the mismatch scenarios, through the real executable.

#include "../common/test_utils.h"

#include <skidloc/io/csv_table.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <map>

using namespace skidloc;
using namespace skidloc::test;
namespace fs = std::filesystem;

namespace
{
const std::string kSrc = SKIDLOC_SOURCE_DIR;

/** A simulated run: X.rawlog, X.gt.tum, X.truth.csv under `base`. */
struct SimRun
{
	std::string base;
};

/** Simulates a committed scenario with a seed; with `exact`, its IMU has no noise and no
 *  bias (the scenario's `imu: {rate: 125}` line gets the zero noise keys); `edit` (named by
 *  `edit_name`) changes the scenario's text otherwise. */
SimRun simulate(const std::string& scenario, int seed, bool exact,
                const std::string& edit_name = "",
                const std::function<std::string(std::string)>& edit = nullptr)
{
	static std::map<std::string, SimRun> cache;
	const std::string key =
	    scenario + "_" + std::to_string(seed) + (exact ? "_exact" : "") + edit_name;
	if (auto it = cache.find(key); it != cache.end()) return it->second;
	const auto dir = freshDir("robust_" + key);
	std::string file = kSrc + "/config/scenarios/" + scenario + ".yaml";
	if (exact || edit)
	{
		std::string text = slurp(file);
		if (exact)
		{
			const std::string line = "imu: {rate: 125}";
			const auto at = text.find(line);
			EXPECT_NE(at, std::string::npos) << scenario;
			text.replace(at, line.size(),
			             "imu: {rate: 125, accel_noise_density: 0, gyro_noise_density: 0, "
			             "accel_bias_sigma: 0, gyro_bias_sigma: 0, accel_bias_walk: 0, "
			             "gyro_bias_walk: 0}");
		}
		if (edit) text = edit(text);
		file = (dir / (scenario + ".yaml")).string();
		std::ofstream(file) << text;
	}
	SimRun r{(dir / "x").string()};
	const auto res = run(quote(SKIDLOC_EXE) + " sim --quiet --scenario " + quote(file) +
	                     " --seed " + std::to_string(seed) + " --out " + quote(r.base + ".rawlog"));
	EXPECT_EQ(res.exit_code, 0) << res.output;
	return cache[key] = r;
}

/** An estimator setting: the default pipeline, or an estimator block over config/robot.yaml. */
struct Setting
{
	std::string name, estimator;  ///< estimator: "" for config/skidloc.yaml
};

const std::vector<Setting> kImuSettings = {
    {"default", ""},
    {"15 states", "{class_name: skidloc::SlipAwareEKF, params: {estimate_biases: true}}"},
    {"9 states, scheme 1", "{class_name: skidloc::SlipAwareEKF, params: {scheme: 1}}"},
    {"9 states, scheme 2", "{class_name: skidloc::SlipAwareEKF, params: {scheme: 2}}"},
    {"9 states, scheme 3", "{class_name: skidloc::SlipAwareEKF, params: {scheme: 3}}"},
    {"conventional", "{class_name: skidloc::ConventionalEKF}"},
};
const Setting kImuOnly{"IMU integration", "{class_name: skidloc::ImuStrapdown}"};

/** Replays a run; returns the folder with states.csv. */
fs::path replay(const SimRun& r, const Setting& s, const std::string& default_edit_from = "",
                const std::string& default_edit_to = "")
{
	const auto out = fs::path(r.base).parent_path() /
	                 ("out_" + std::to_string(std::hash<std::string>{}(s.name)));
	if (fs::exists(out / "states.csv")) return out;
	std::string cfg;
	if (!default_edit_from.empty())
	{
		// config/skidloc.yaml with one line changed (and its robot by absolute path).
		std::string text = slurp(kSrc + "/config/skidloc.yaml");
		const auto at = text.find(default_edit_from), robot = text.find("robot: robot.yaml");
		EXPECT_NE(at, std::string::npos) << default_edit_from;
		EXPECT_NE(robot, std::string::npos);
		text.replace(at, default_edit_from.size(), default_edit_to);
		text.replace(text.find("robot: robot.yaml"), 17, "robot: " + kSrc + "/config/robot.yaml");
		const auto f =
		    fs::path(r.base).parent_path() / ("cfg_" + out.filename().string() + ".yaml");
		std::ofstream(f) << text;
		cfg = " --config " + quote(f.string());
	}
	else if (!s.estimator.empty())
	{
		const auto f =
		    fs::path(r.base).parent_path() / ("cfg_" + out.filename().string() + ".yaml");
		std::ofstream(f) << "robot: " << kSrc << "/config/robot.yaml\nestimator: " << s.estimator
		                 << "\n";
		cfg = " --config " + quote(f.string());
	}
	const auto res = run(quote(SKIDLOC_EXE) + " replay --quiet --no-map --rawlog " +
	                     quote(r.base + ".rawlog") + " --out " + quote(out.string()) + cfg);
	EXPECT_EQ(res.exit_code, 0) << res.output;
	return out;
}

/** Errors of an estimate against the truth at each estimate's time, in the estimate's world
 *  frame (it starts at the first pose): position [m], |yaw| [deg], distance travelled [m]. */
struct Errors
{
	std::vector<double> t, position, yaw_deg, distance;
	double ate() const
	{
		double s = 0;
		for (double e : position) s += e * e;
		return std::sqrt(s / position.size());
	}
};

Errors errorsOf(const SimRun& r, const fs::path& out)
{
	const auto truth = io::CsvTable::read(r.base + ".truth.csv");
	const auto est = io::CsvTable::read((out / "states.csv").string());
	const auto tt = truth.numbers("t"), tx = truth.numbers("x"), ty = truth.numbers("y"),
	           tyaw = truth.numbers("yaw");
	const auto et = est.numbers("t"), ex = est.numbers("x"), ey = est.numbers("y"),
	           eyaw = est.numbers("yaw");
	const double c = std::cos(-tyaw[0]), s = std::sin(-tyaw[0]);
	std::vector<double> dist(tt.size(), 0.0);
	for (std::size_t k = 1; k < tt.size(); ++k)
		dist[k] = dist[k - 1] + std::hypot(tx[k] - tx[k - 1], ty[k] - ty[k - 1]);
	Errors e;
	for (std::size_t i = 0; i < et.size(); ++i)
	{
		const auto it = std::lower_bound(tt.begin(), tt.end(), et[i] - 1e-3);
		if (it == tt.end() || std::abs(*it - et[i]) > 1e-3) continue;
		const std::size_t k = it - tt.begin();
		const double dx = tx[k] - tx[0], dy = ty[k] - ty[0];
		const double px = c * dx - s * dy, py = s * dx + c * dy;
		e.t.push_back(et[i]);
		e.position.push_back(std::hypot(px - ex[i], py - ey[i]));
		e.yaw_deg.push_back(std::abs(std::remainder(tyaw[k] - tyaw[0] - eyaw[i], 2 * M_PI)) * 180 /
		                    M_PI);
		e.distance.push_back(dist[k]);
	}
	return e;
}

const std::vector<std::string> kExactScenarios = {
    "figure8", "circle_sand", "spiral", "kin_figure8", "kin_strip", "mm_geometry", "mm_imu"};
}  // namespace

TEST(ExactImu, NoEstimatorMakesAPerfectGyroWorse)
{
	// With the simulator's IMU noise and biases off, every IMU-driven estimator's heading
	// stays within 0.5 degrees of IMU integration's, at every sample, on every scenario,
	// sliding ones included: the constraints are models, and they never steer the heading
	// (measured: at most 0.11 degrees, the default on kin_figure8).
	for (const auto& sc : kExactScenarios)
	{
		const SimRun r = simulate(sc, 3, true);
		const Errors imu = errorsOf(r, replay(r, kImuOnly));
		for (const auto& s : kImuSettings)
		{
			const Errors e = errorsOf(r, replay(r, s));
			ASSERT_EQ(e.t.size(), imu.t.size()) << sc << " " << s.name;
			double worst = 0;
			for (std::size_t i = 0; i < e.t.size(); ++i)
				worst = std::max(worst, e.yaw_deg[i] - imu.yaw_deg[i]);
			EXPECT_LT(worst, 0.5) << sc << ", " << s.name;
		}
	}
}

TEST(ExactImu, TheDefaultStaysNearIntegrationWhileItsModelHolds)
{
	// Position: never more than IMU integration's error plus 10 % of the distance travelled
	// so far (plus 5 mm: at rest both are at the origin to within the filter's start-up
	// noise, 0.06 mm measured). Measured excess: none on these (the default's ATE 0.010-0.15 m,
	// integration's 0.003 m). Not on kin_strip: there the robot drifts sideways at 0.25 m/s for 14
	// of 40 s, and a filter with a MEMS-class prior on its IMU cannot tell that from its own error
	// (excess 0.20 m; every constrained estimator fails it, the conventional EKF by 0.60 m;
	// docs/results.md, "Robustness").
	for (const auto& sc :
	     std::vector<std::string>{"figure8", "circle_sand", "spiral", "kin_figure8", "mm_geometry"})
	{
		const SimRun r = simulate(sc, 3, true);
		const Errors imu = errorsOf(r, replay(r, kImuOnly));
		const Errors e = errorsOf(r, replay(r, kImuSettings[0]));
		ASSERT_EQ(e.t.size(), imu.t.size()) << sc;
		double worst = -1e9;
		for (std::size_t i = 0; i < e.t.size(); ++i)
			worst = std::max(worst, e.position[i] - imu.position[i] - 0.10 * e.distance[i] - 0.005);
		EXPECT_LE(worst, 0.0) << sc;
	}
}

TEST(HeldOutSeeds, TheDefaultDoesNotDiverge)
{
	// Seeds 311 and 312 were not used to choose anything (301-304 chose vx_slip's default,
	// scripts/compare_variants.sh). Final yaw error under 5 degrees on
	// every scenario with a standstill at the start (without one the gyro's turn-on bias is
	// never measured: the heading is then the gyro's own); ATE under 2 % of the path where no
	// slide lasts longer than the gate's 3 s (the long sand slides of random_mixed and the
	// strip of kin_strip reach 2-7 %: docs/results.md).
	const std::vector<std::string> all = {"figure8",     "circle_sand", "random_mixed", "spiral",
	                                      "straight",    "kin_figure8", "kin_random",   "kin_strip",
	                                      "mm_geometry", "mm_imu",      "mm_encoders"};
	const std::vector<std::string> bounded = {"figure8",     "circle_sand", "spiral",
	                                          "straight",    "kin_figure8", "kin_random",
	                                          "mm_geometry", "mm_encoders"};
	for (int seed : {311, 312})
		for (const auto& sc : all)
		{
			const SimRun r = simulate(sc, seed, false);
			const Errors e = errorsOf(r, replay(r, kImuSettings[0]));
			EXPECT_LT(e.yaw_deg.back(), 5.0) << sc << " seed " << seed;
			if (std::find(bounded.begin(), bounded.end(), sc) != bounded.end())
			{
				EXPECT_LT(e.ate(), 0.02 * e.distance.back()) << sc << " seed " << seed;
			}
		}
}

TEST(HeldOutSeeds, TheDefaultIsAheadOfTheConventionalEkfOnTheTyreForceDynamics)
{
	// Median over the runs of the five dynamics scenarios (seeds 311, 312) of the ATE ratio
	// default / conventional EKF at most 0.5 (measured 0.18 on the tuning seeds 101-110), and
	// the default no worse on 90 % of the runs but straight driving, where nothing slips and
	// wheel odometry is nearly exact (the conventional EKF's 9 mm against the default's 3 cm:
	// the default's constraint errors are correlated by construction, docs/results.md).
	std::vector<double> ratios;
	int no_worse = 0, turning = 0;
	for (int seed : {311, 312})
		for (const std::string sc :
		     {"figure8", "circle_sand", "random_mixed", "spiral", "straight"})
		{
			const SimRun r = simulate(sc, seed, false);
			const double d = errorsOf(r, replay(r, kImuSettings[0])).ate();
			const double c = errorsOf(r, replay(r, kImuSettings[5])).ate();
			ratios.push_back(d / c);
			if (sc != "straight") ++turning, no_worse += d <= c;
		}
	std::sort(ratios.begin(), ratios.end());
	const double median = 0.5 * (ratios[ratios.size() / 2 - 1] + ratios[ratios.size() / 2]);
	EXPECT_LE(median, 0.5);
	EXPECT_GE(no_worse, 0.9 * turning);
}

TEST(HeldOutSeeds, TheWheelScaleLearnsTheRimsNotTheTurnsSlip)
{
	// The kinematic ICR model's rims roll without a slip common to both sides: the true
	// wheel-radius scale is 1 (robot.yaml's radius). With the slips also fed back into (6)
	// (`vx_slip: true`, the default until 2026-12-23) the online scale takes the common slip
	// of the first turn and ended 3.2 % high on kin_figure8 (seeds 301-304, docs/equations.md
	// "Slip and the wheel-radius scale"); with `vx_slip: auto`, the default, within 1 %
	// (measured on 301-304: 0.04 % and 0.35 %).
	for (int seed : {311, 312})
		for (const std::string sc : {"kin_figure8", "kin_random"})
		{
			const SimRun r = simulate(sc, seed, false);
			const auto out = replay(r, kImuSettings[0]);
			const auto summary = nlohmann::json::parse(slurp(out / "summary.json"));
			ASSERT_TRUE(summary.contains("calibration")) << sc << " seed " << seed;
			EXPECT_NEAR(summary["calibration"]["wheel_scale"].get<double>(), 1.0, 0.01)
			    << sc << " seed " << seed;
		}
}

namespace
{
/** Time average of the (x, y) NEES of states.csv's covariance against the truth. */
double horizontalNees(const SimRun& r, const fs::path& out)
{
	const auto truth = io::CsvTable::read(r.base + ".truth.csv");
	const auto est = io::CsvTable::read((out / "states.csv").string());
	const auto tt = truth.numbers("t"), tx = truth.numbers("x"), ty = truth.numbers("y"),
	           tyaw = truth.numbers("yaw");
	// The estimate's world frame starts at the first pose (as errorsOf).
	const double c = std::cos(-tyaw[0]), s = std::sin(-tyaw[0]);
	const auto et = est.numbers("t"), ex = est.numbers("x"), ey = est.numbers("y"),
	           vx = est.numbers("var_x"), vy = est.numbers("var_y"), cxy = est.numbers("cov_xy");
	double sum = 0;
	int n = 0;
	for (std::size_t i = 0; i < et.size(); ++i)
	{
		const auto it = std::lower_bound(tt.begin(), tt.end(), et[i] - 1e-3);
		if (it == tt.end() || std::abs(*it - et[i]) > 1e-3) continue;
		const std::size_t k = it - tt.begin();
		const double px = tx[k] - tx[0], py = ty[k] - ty[0];
		const double dx = ex[i] - (c * px - s * py), dy = ey[i] - (s * px + c * py);
		const double det = vx[i] * vy[i] - cxy[i] * cxy[i];
		if (!(det > 0)) continue;
		sum += (vy[i] * dx * dx - 2 * cxy[i] * dx * dy + vx[i] * dy * dy) / det;
		++n;
	}
	EXPECT_GT(n, 100);
	return sum / std::max(n, 1);
}
}  // namespace

TEST(HeldOutSeeds, ASlideTheDefaultKeepsItsConstraintsThroughWidensOnlyItsPositionCovariance)
{
	// On kin_strip the robot drifts sideways at 0.25 m/s over the strip while its wheels roll.
	// The 20-state filter keeps its constraints through the slide (loosening them costs more:
	// docs/results.md, "The 20-state filter's slide gate"), so the gate's only effect is the
	// position's covariance: the estimate is the one without the gate to the last digit, and the
	// covariance admits the drift. Measured on the tuning seeds 301-304 (skidloc eval): the
	// time-averaged NEES of (x, y, yaw) 142 without the widening, 1.4 with it; this test checks
	// that of (x, y). Seeds 313, 314 were not looked at.
	const Setting no_gate{"default, gate_raise 0", ""};
	for (int seed : {313, 314})
	{
		const SimRun r = simulate("kin_strip", seed, false);
		const auto with_gate = replay(r, kImuSettings[0]);
		const auto without = replay(r, no_gate, "gate_raise: 9.0 ", "gate_raise: 0.0 ");
		const auto a = io::CsvTable::read((with_gate / "states.csv").string()),
		           b = io::CsvTable::read((without / "states.csv").string());
		// Every state but the position's own variances: pose, velocity, the yaw's (co)variances,
		// biases and the calibration.
		for (const char* col : {"x", "y", "z", "yaw", "v_x", "v_y", "var_yaw", "cov_x_yaw",
		                        "cov_y_yaw", "b_ax", "b_gz", "s0", "wheel_scale"})
		{
			const auto u = a.numbers(col), w = b.numbers(col);
			ASSERT_EQ(u.size(), w.size()) << col << ", seed " << seed;
			const auto diff = std::mismatch(u.begin(), u.end(), w.begin());
			EXPECT_TRUE(diff.first == u.end())
			    << col << ", seed " << seed << ": from sample " << (diff.first - u.begin())
			    << " on, " << *diff.first << " against " << *diff.second;
		}
		const auto summary = nlohmann::json::parse(slurp(with_gate / "summary.json"));
		EXPECT_GE(summary["estimator_events"].value("gate_slides", 0), 2) << "seed " << seed;
		// The health check reads all of P: no reset may tell the two runs apart.
		const auto other = nlohmann::json::parse(slurp(without / "summary.json"));
		EXPECT_EQ(summary["estimator_events"].value("filter_resets", 0),
		          other["estimator_events"].value("filter_resets", 0))
		    << "seed " << seed;
		const double nees = horizontalNees(r, with_gate), nees_without = horizontalNees(r, without);
		// Consistent: about 2 for the two components; the 99 % point of chi2(2) is 9.2.
		EXPECT_LT(nees, 9.2) << "seed " << seed;
		EXPECT_GT(nees_without, 5 * nees) << "seed " << seed;
		EXPECT_GT(a.numbers("var_y").back(), 4 * b.numbers("var_y").back()) << "seed " << seed;
	}
}

TEST(Consistency, OverTwentySeedsTheDefaultIsNeverOverconfidentAndInsideTheBandWithCoarseEncoders)
{
#ifdef SKIDLOC_SANITIZED
	GTEST_SKIP() << "a statistic over 100 runs: the normal build's; the sanitizers run the same "
	                "sim, replay and eval code in the other tests";
#else
	// Bar-Shalom's N-run test of the (x, y, yaw) covariance in states.csv (`skidloc eval
	// --runs`): the mean over time of the 20 runs' mean NEES against [chi2_60(0.025)/20,
	// chi2_60(0.975)/20] = [2.02, 4.16]. Never above it (overconfident) on a slide (kin_strip),
	// the sliding dynamics, the kinematic ICR model and a wrong wheel radius; inside it with
	// coarse encoders, the one scenario inside on both seed sets measured (201-210 and these;
	// kin_strip and mm_geometry are inside here, below on 201-210: docs/results.md, "The
	// covariance over 20 seeds"). Seeds 321-340 were not used to choose any parameter.
	const std::map<std::string, bool> needs_lower_bound = {{"kin_strip", false},
	                                                       {"mm_encoders", true},
	                                                       {"mm_geometry", false},
	                                                       {"random_mixed", false},
	                                                       {"kin_random", false}};
	for (const auto& [sc, inside] : needs_lower_bound)
	{
		std::string outs;
		for (int seed = 321; seed <= 340; ++seed)
		{
			// simulate() caches the run: no other test may use these seeds' rawlogs, which go
			// here (eval reads X.gt.tum and X.truth.csv beside them, and not estimates.rawlog).
			const SimRun r = simulate(sc, seed, false);
			const auto out = replay(r, kImuSettings[0]);
			outs += " " + quote(out.string());
			fs::remove(r.base + ".rawlog");
			fs::remove(out / "estimates.rawlog");
		}
		const auto res = run(quote(SKIDLOC_EXE) + " eval --json --runs" + outs);
		ASSERT_EQ(res.exit_code, 0) << res.output;
		const auto j = nlohmann::json::parse(res.output.substr(0, res.output.rfind('}') + 1));
		const auto& t = j["summary"]["nees_test"];
		ASSERT_TRUE(t.is_object()) << sc << ": " << j["summary"].dump();
		ASSERT_EQ(t["runs"], 20) << sc;
		const double nees = t["mean"], low = t["band"][0], high = t["band"][1];
		EXPECT_NEAR(low, 2.024, 1e-3);
		EXPECT_NEAR(high, 4.165, 1e-3);
		EXPECT_LE(nees, high) << sc << ": overconfident";
		if (inside)
		{
			EXPECT_GE(nees, low) << sc << ": too cautious";
		}
	}
#endif
}

namespace
{
/** The ATE RMSE of out/trajectory.tum against X.gt.tum in 3-D, as `skidloc eval` gives it. */
double ate3d(const SimRun& r, const fs::path& out)
{
	return ateRmse(SKIDLOC_EXE, r.base + ".gt.tum", out / "trajectory.tum");
}

const Setting kLearnPitch{"default, imu_pitch_std 0.035", ""};
fs::path replayLearningPitch(const SimRun& r)
{
	return replay(r, kLearnPitch, "imu_pitch_std: 0.0 ", "imu_pitch_std: 0.035 ");
}
}  // namespace

TEST(ImuMounting, APitchedImuIsLearnedAndTheAltitudeHolds)
{
	// mm_imu's IMU is pitched by -2 degrees against the body, which robot.yaml does not say.
	// Taken as level, v_Bz = 0 (5) holds the IMU's own z velocity at 0: the filter climbs at
	// 2 % of the forward speed (seeds 301-304: ATE 0.441 m in 3-D, 0.133 m of it horizontal).
	// Learned (imu_pitch_std), β ends within a degree of the truth and the altitude holds
	// (measured on 301-304: 0.134 m in 3-D, 0.131 m horizontal).
	for (int seed : {311, 312})
	{
		const SimRun r = simulate("mm_imu", seed, false);
		const auto level = replay(r, kImuSettings[0]);
		const auto learned = replayLearningPitch(r);
		const auto cal = nlohmann::json::parse(slurp(learned / "summary.json"))["calibration"];
		ASSERT_TRUE(cal.contains("imu_pitch_deg")) << cal.dump();
		EXPECT_NEAR(cal["imu_pitch_deg"].get<double>(), -2.0, 0.75) << seed;
		EXPECT_LT(cal["imu_pitch_std_deg"].get<double>(), 0.5) << seed;
		EXPECT_FALSE(nlohmann::json::parse(slurp(level / "summary.json"))["calibration"].contains(
		    "imu_pitch_deg"));
		EXPECT_LT(ate3d(r, learned), 0.5 * ate3d(r, level)) << seed;
		EXPECT_LT(errorsOf(r, learned).ate(), 1.1 * errorsOf(r, level).ate()) << seed;
	}
}

TEST(ImuMounting, ALevelImuCostsLittleAndDrivingStraightNothing)
{
	// Where the IMU is level, β is learned to within its σ (0.2-0.3 degrees: the
	// accelerometer's bias and β are both fixed to the body), which leaves the horizontal
	// position as it was and lets the altitude drift by about 1 mm/s. Driving straight β is
	// not learned (it is told apart from the tilt only by turning): the run is the default's.
	const SimRun r = simulate("figure8", 311, false);
	const auto level = replay(r, kImuSettings[0]);
	const auto learned = replayLearningPitch(r);
	const auto cal = nlohmann::json::parse(slurp(learned / "summary.json"))["calibration"];
	EXPECT_NEAR(cal["imu_pitch_deg"].get<double>(), 0.0, 0.75);
	EXPECT_LT(errorsOf(r, learned).ate(), 1.05 * errorsOf(r, level).ate());
	EXPECT_LT(ate3d(r, learned), ate3d(r, level) + 0.03);

	const SimRun s = simulate("straight", 311, false);
	const auto straight = replayLearningPitch(s);
	EXPECT_EQ(slurp(straight / "trajectory.tum"),
	          slurp(replay(s, kImuSettings[0]) / "trajectory.tum"));
	const auto cs = nlohmann::json::parse(slurp(straight / "summary.json"))["calibration"];
	EXPECT_EQ(cs["imu_pitch_deg"].get<double>(), 0.0);
	EXPECT_NEAR(cs["imu_pitch_std_deg"].get<double>(), 0.035 * 180 / M_PI, 1e-3);
}

TEST(CoarseEncoders, TheStepIsFoundAndTheSpeedsAreTakenOverTheWindowItNeeds)
{
	// mm_encoders: 500-line encoders whose firmware reports robot.yaml's 19150 ticks per
	// revolution (steps of 38.3), 5 % of the readings lost. One reading's rounding is 2.8 cm/s
	// per side; the filter took it for slip and the monitor for slides (seeds 301-306: ATE
	// 0.38 m against 0.11 m with exact encoders, 26 alerts for 6 slides). Held-out seeds.
	for (int seed : {311, 312})
	{
		const SimRun r = simulate("mm_encoders", seed, false);
		const auto out = replay(r, kImuSettings[0]);
		const auto summary = nlohmann::json::parse(slurp(out / "summary.json"));
		ASSERT_TRUE(summary.contains("wheel_speeds")) << summary.dump();
		EXPECT_NEAR(summary["wheel_speeds"]["encoder_step_ticks"].get<double>(), 19150.0 / 500,
		            0.5);
		// r q (2π/N) / (√6 · 5 mm/s) = 0.110 s
		EXPECT_NEAR(summary["wheel_speeds"]["window"].get<double>(), 0.110, 0.003);
		// Found within the first seconds: most readings are differentiated over the window.
		EXPECT_GT(summary["wheel_speeds"]["readings_windowed"].get<double>(),
		          0.8 * summary["samples"]["wheel_speeds"].get<double>());
		ASSERT_TRUE(summary.contains("warnings"));
		EXPECT_NE(
		    summary["warnings"].dump().find("wheel encoders: the tick counts move in steps of 38."),
		    std::string::npos)
		    << summary["warnings"].dump();
		const double windowed = errorsOf(r, out).ate();
		const double one_reading =
		    errorsOf(r, replay(r, {"default, one reading", ""}, "quantisation_std: 0.005",
		                       "quantisation_std: 1.0"))
		        .ate();
		EXPECT_LT(windowed, 0.6 * one_reading) << "seed " << seed;
		// The same drive with exact encoders (the mismatch block removed).
		const SimRun exact_encoders = simulate("mm_encoders", seed, false, "_exact_encoders",
		                                       [](std::string text)
		                                       {
			                                       const auto at = text.find("\nmismatch:");
			                                       const auto end = text.find("\nterrain:");
			                                       EXPECT_NE(at, std::string::npos);
			                                       EXPECT_NE(end, std::string::npos);
			                                       return text.erase(at, end - at);
		                                       });
		const auto clean = replay(exact_encoders, kImuSettings[0]);
		EXPECT_FALSE(nlohmann::json::parse(slurp(clean / "summary.json")).contains("wheel_speeds"));
		EXPECT_LT(windowed, 1.5 * errorsOf(exact_encoders, clean).ate()) << "seed " << seed;
	}
}

TEST(CoarseEncoders, EncodersThatResolveRobotYamlsTicksAreTakenAsTheyAre)
{
	// No step on any committed scenario but mm_encoders (both robots, seeds 301-303 and
	// 311-312 were checked by hand, docs/results.md): summary.json has no "wheel_speeds",
	// which it has as soon as one reading's speed was taken over more than its interval.
	for (const std::string sc : {"figure8", "mm_nostill", "kin_random", "random_mixed"})
	{
		const SimRun r = simulate(sc, 311, false);
		const auto summary =
		    nlohmann::json::parse(slurp(replay(r, kImuSettings[0]) / "summary.json"));
		EXPECT_FALSE(summary.contains("wheel_speeds")) << sc << ": " << summary.dump();
	}
}

TEST(BadInput, ARobotFileThatContradictsTheDataIsReportedWithTheMeasuredNumbers)
{
	// The committed figure-eight with a robot.yaml whose track is twice the real one and
	// whose IMU sits 10 cm further forward than the rawlog's sensorPose says: one warning
	// each, naming what was measured and what is used; the matching robot.yaml gives none.
	const auto dir = freshDir("robust_bad_robot");
	std::string robot = slurp(kSrc + "/config/robot.yaml");
	const auto at = robot.find("track_width: 0.40");
	ASSERT_NE(at, std::string::npos);
	robot.replace(at, 17, "track_width: 0.80");
	const auto imu = robot.find("  x: 0.0\n");
	ASSERT_NE(imu, std::string::npos);
	robot.replace(imu, 9, "  x: 0.10\n");
	std::ofstream(dir / "robot.yaml") << robot;
	std::ofstream(dir / "pipeline.yaml") << "robot: robot.yaml\n";
	const auto replayWith = [&](const std::string& cfg, const std::string& name)
	{
		const auto r = run(quote(SKIDLOC_EXE) + " replay --quiet --no-map --rawlog " +
		                   quote(kSrc + "/rawlogs/figure8.rawlog") + " --out " +
		                   quote((dir / name).string()) + cfg);
		EXPECT_EQ(r.exit_code, 0) << r.output;
		return std::make_pair(r, nlohmann::json::parse(slurp(dir / name / "summary.json")));
	};
	const auto [bad, bad_summary] =
	    replayWith(" --config " + quote((dir / "pipeline.yaml").string()), "bad");
	ASSERT_TRUE(bad_summary.contains("warnings"));
	const std::string w = bad_summary["warnings"].dump();
	EXPECT_NE(w.find("IMU mounting: robot.yaml puts the IMU at (0.100, 0.000, 0.200) m"),
	          std::string::npos)
	    << w;
	EXPECT_NE(w.find("the wheels imply 0.5"), std::string::npos) << w;
	EXPECT_NEAR(bad_summary["wheel_to_gyro_yaw_rate"].get<double>(), 0.53, 0.05);
	EXPECT_NE(bad.err.find("skidloc: warning: robot geometry"), std::string::npos) << bad.err;
	const auto [good, good_summary] = replayWith("", "good");
	EXPECT_FALSE(good_summary.contains("warnings")) << good_summary.dump();
	EXPECT_NEAR(good_summary["wheel_to_gyro_yaw_rate"].get<double>(), 1.06, 0.05);
}
