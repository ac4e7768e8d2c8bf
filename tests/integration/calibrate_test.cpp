// Self-calibration (issue 16): `skidloc calibrate` and the online calibration of the default
// filter, on simulated runs with seeds not used to choose any parameter, starting from the
// paper's Ŝ(γ) (a robot.yaml without `s_model`).

#include "../common/test_utils.h"

#include <skidloc/io/csv_table.h>
#include <skidloc/io/robot_config.h>
#include <skidloc/kinematics/s_model.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <tuple>

using namespace skidloc;
using namespace skidloc::test;
namespace fs = std::filesystem;
using json = nlohmann::json;

namespace
{
const std::string kSrc = SKIDLOC_SOURCE_DIR;
const std::string kExe = quote(SKIDLOC_EXE);

/** robot.yaml without its `s_model` block: what a new robot has. */
fs::path withoutSModel(const std::string& robot, const fs::path& dir)
{
	std::istringstream in(slurp(robot));
	std::ostringstream out;
	bool skip = false;
	for (std::string line; std::getline(in, line);)
	{
		if (line.rfind("s_model:", 0) == 0)
		{
			skip = true;
			continue;
		}
		if (skip && !line.empty() && line[0] != ' ' && line[0] != '#') skip = false;
		if (!skip) out << line << "\n";
	}
	const auto p = dir / (fs::path(robot).stem().string() + ".nofit.yaml");
	std::ofstream(p) << out.str();
	return p;
}

std::string simulate(const std::string& scenario, int seed, const std::string& robot,
                     const fs::path& dir)
{
	const auto out = (dir / (scenario + ".rawlog")).string();
	const auto r = run(kExe + " sim --quiet --scenario " + scenario + " --seed " +
	                   std::to_string(seed) + " --robot " + quote(robot) + " --out " + quote(out));
	EXPECT_EQ(r.exit_code, 0) << r.output;
	return out;
}

double ate(const std::string& rawlog, const fs::path& out)
{
	return ateRmse(SKIDLOC_EXE, rawlog.substr(0, rawlog.size() - 7) + ".gt.tum",
	               out / "trajectory.tum");
}

/** Ŝ(γ) of eq. (10) [m]. */
double sAt(const kinematics::SModel& m, double g)
{
	return m(g);
}

/** `robot` with the line starting `from` replaced by `to`, written to `out`. */
fs::path withLine(const fs::path& robot, const std::string& from, const std::string& to,
                  const fs::path& out)
{
	std::string text = slurp(robot);
	const auto at = text.find(from);
	EXPECT_NE(at, std::string::npos) << from;
	if (at != std::string::npos) text.replace(at, from.size(), to);
	std::ofstream(out) << text;
	return out;
}

/** `skidloc calibrate --json` (and `extra` options), expecting exit 0: the parsed JSON. */
json calibrate(const std::string& rawlog, const fs::path& robot, const fs::path& out,
               std::string* err = nullptr, const std::string& extra = "")
{
	const auto r = run(kExe + " calibrate --json --rawlog " + quote(rawlog) + " --robot " +
	                   quote(robot.string()) + " --out " + quote(out.string()) + extra);
	EXPECT_EQ(r.exit_code, 0) << r.output;
	if (err) *err = r.err;
	return json::parse(r.output.substr(0, r.output.rfind('}') + 1));
}
}  // namespace

TEST(Calibrate, LearnsTheLawOfANewRobotFromThePapersCoefficients)
{
	const auto dir = freshDir("calibrate_figure8");
	const auto robot = kSrc + "/config/robot.yaml";
	const auto prior = withoutSModel(robot, dir);
	const auto rawlog = simulate("figure8", 405, robot, dir);
	const auto out = dir / "robot.calibrated.yaml";
	const auto j =
	    calibrate(rawlog, prior, out, nullptr, " --plot " + quote((dir / "cal.png").string()));
	EXPECT_TRUE(j["s1"]["observable"].get<bool>()) << j.dump(2);
	EXPECT_GT(j["s1"]["samples"].get<int>(), 1000);
	EXPECT_LT(j["s1"]["std"].get<double>(), 0.5 * j["s1"]["prior_std"].get<double>());
	EXPECT_GT(fs::file_size(dir / "cal.png"), 10000u);

	// The written robot.yaml loads as it is and holds the learned law, with its comment block.
	const auto cal = io::RobotConfig::load(out.string());
	const auto truth = io::RobotConfig::load(robot);
	const auto paper = io::RobotConfig::load(prior.string());
	ASSERT_TRUE(cal.s_model_fitted);
	EXPECT_NE(slurp(out).find("# Calibrated by `skidloc calibrate` from"), std::string::npos);
	// Where this drive turns (its median |γ|), the learned S is at least twice as close to the
	// robot's as the paper's law is.
	const double g = j["gamma_median"].get<double>();
	ASSERT_GT(g, 0.05);
	const double s_true = sAt(truth.s_model, g), s_cal = sAt(cal.s_model, g),
	             s_paper = sAt(paper.s_model, g);
	EXPECT_LT(std::abs(s_cal - s_true), 0.5 * std::abs(s_paper - s_true))
	    << "gamma " << g << ": S " << s_cal << " m, truth " << s_true << " m, paper " << s_paper;

	// Replayed with the calibrated robot.yaml and no online learning, the run is within a
	// factor of 2 of the one with the truth-fitted law, and far better than the paper's.
	const auto cfg = dir / "off.yaml";
	{
		std::string text = slurp(kSrc + "/config/skidloc.yaml");
		const std::string key = "online_calibration: auto";
		const auto at = text.find(key);
		ASSERT_NE(at, std::string::npos);
		text.replace(at, key.size(), "online_calibration: false");
		const auto rb = text.find("robot: robot.yaml");
		ASSERT_NE(rb, std::string::npos);
		text.replace(rb, 17, "robot: " + kSrc + "/config/robot.yaml");
		std::ofstream(cfg) << text;
	}
	const auto replayed = [&](const std::string& robot_file, const std::string& name)
	{
		const auto o = dir / name;
		const auto rr = run(kExe + " replay --quiet --no-map --rawlog " + quote(rawlog) +
		                    " --config " + quote(cfg.string()) + " --robot " + quote(robot_file) +
		                    " --out " + quote(o.string()));
		EXPECT_EQ(rr.exit_code, 0) << rr.output;
		return ate(rawlog, o);
	};
	const double a_cal = replayed(out.string(), "cal"), a_true = replayed(robot, "true"),
	             a_paper = replayed(prior.string(), "paper");
	EXPECT_LT(a_cal, 2.0 * a_true) << a_cal << " m against " << a_true << " m";
	EXPECT_LT(a_cal, 0.3 * a_paper) << a_cal << " m against " << a_paper << " m";
}

TEST(Calibrate, OnlineFromThePapersCoefficientsFindsAConstantIcrOffset)
{
	// The kinematic ICR model (a constant ICR offset, no Ŝ(γ) law) and a robot.yaml without
	// s_model: the default replay learns S online. A figure-eight covers a narrow band of |γ|,
	// so only S in that band is observable; starting from the paper's steep law tilted it
	// 13-29 % high on these seeds, the flat start (docs/equations.md, "Online calibration")
	// ends within 3-13 %. Seeds 241-243 were not used to choose it (211 was).
	const auto dir = freshDir("calibrate_kinematic");
	const auto prior = withoutSModel(kSrc + "/config/robot.yaml", dir);
	std::vector<double> errors;
	for (int seed : {241, 242, 243})
	{
		const auto rawlog = simulate("kin_figure8", seed, kSrc + "/config/robot.yaml", dir);
		const auto o = dir / ("out" + std::to_string(seed));
		const auto r = run(kExe + " replay --quiet --no-map --rawlog " + quote(rawlog) +
		                   " --robot " + quote(prior.string()) + " --out " + quote(o.string()));
		ASSERT_EQ(r.exit_code, 0) << r.output;
		// The data's S: least squares of v_Gy = −S ψ̇ (3) over the truth's turning samples.
		const auto truth = io::CsvTable::read(rawlog.substr(0, rawlog.size() - 7) + ".truth.csv");
		const auto w = truth.numbers("yaw_rate"), vy = truth.numbers("v_y"),
		           g = truth.numbers("gamma");
		double num = 0, den = 0;
		std::vector<double> gammas;
		for (std::size_t i = 0; i < w.size(); ++i)
			if (std::abs(w[i]) > 0.3)
				num -= vy[i] * w[i], den += w[i] * w[i], gammas.push_back(std::abs(g[i]));
		ASSERT_GT(gammas.size(), 1000u);
		std::nth_element(gammas.begin(), gammas.begin() + gammas.size() / 2, gammas.end());
		const double s_true = num / den, g_median = gammas[gammas.size() / 2];
		const auto c = json::parse(slurp(o / "summary.json"))["calibration"];
		const double s_cal =
		    kinematics::SAnchors{c["s0"].get<double>(), c["s1"].get<double>()}(g_median);
		errors.push_back(std::abs(s_cal / s_true - 1));
		EXPECT_LT(errors.back(), 0.2) << "seed " << seed << ": S " << s_cal << " m, the data's "
		                              << s_true << " m at |gamma| " << g_median;
	}
	std::sort(errors.begin(), errors.end());
	EXPECT_LT(errors[1], 0.1) << "median relative S error over the seeds";

	// `calibrate` on the last seed's drive: the priors are where the filter starts (flat at the
	// paper's S(±1)), and the comment block says of each anchor why it has its value. One
	// sharpness of turn: S1 alone is not observable, S1 > S0 takes the constant-S fallback.
	const auto out = dir / "kin.calibrated.yaml";
	std::string err;
	const auto j = calibrate((dir / "kin_figure8.rawlog").string(), prior, out, &err);
	const double start = io::RobotConfig::load(prior.string()).s_model(1.0);
	EXPECT_NEAR(start, 0.0746, 1e-4);
	EXPECT_DOUBLE_EQ(j["s0"]["prior"].get<double>(), start);
	EXPECT_DOUBLE_EQ(j["s1"]["prior"].get<double>(), start);
	EXPECT_TRUE(j["s0"]["observable"].get<bool>());
	EXPECT_FALSE(j["s1"]["observable"].get<bool>());
	ASSERT_NE(err.find("came out above"), std::string::npos) << err;
	const std::string text = slurp(out);
	const auto at = text.find("#   S_hat(1)");
	ASSERT_NE(at, std::string::npos);
	const auto line = text.substr(at, text.find('\n', at) - at);
	EXPECT_NE(line.find("set by the warning below"), std::string::npos) << line;
	EXPECT_EQ(line.find("prior kept"), std::string::npos) << line;
}

TEST(Calibrate, RecoversTheSecondRobotsLawAndTheFileReproducesIt)
{
	// The jackal-like robot: S about 1.7 cm where the paper's law says 19 cm at |γ| = 0.3.
	const auto dir = freshDir("calibrate_jackal");
	const auto robot = kSrc + "/config/robots/jackal_like.yaml";
	const auto prior = withoutSModel(robot, dir);
	const auto rawlog = simulate("figure8", 406, robot, dir);
	const auto out = dir / "jackal.calibrated.yaml";
	const auto j = calibrate(rawlog, prior, out);
	const double g = j["gamma_median"].get<double>();
	const auto truth = io::RobotConfig::load(robot), paper = io::RobotConfig::load(prior.string());
	const auto cal = io::RobotConfig::load(out.string());
	// The stated tolerance (docs/results.md, "Self-calibration"): within 40 % of the truth at
	// the data's median |γ| (measured: 26 % median, 26 % p90 on seeds 211-215), where the
	// paper's law is 10 times too large.
	const double s_true = truth.s_model(g), s_cal = cal.s_model(g);
	EXPECT_NEAR(s_cal, s_true, 0.4 * s_true) << "gamma " << g;
	EXPECT_GT(paper.s_model(g), 5 * s_true);
	// The written file is the run's result: its law through the reported anchors, its wheel
	// radius scaled by the reported factor.
	EXPECT_NEAR(cal.s_model(0.0), j["s0"]["value"].get<double>(), 1e-5);
	EXPECT_NEAR(cal.s_model(1.0), j["s1"]["value"].get<double>(), 1e-5);
	EXPECT_NEAR(cal.wheel_radius, truth.wheel_radius * j["wheel_scale"]["value"].get<double>(),
	            1e-6);
	EXPECT_NEAR(cal.s_model.a1, j["s_model"]["a1"].get<double>(), 1e-9);
	EXPECT_NEAR(cal.s_model.a2, j["s_model"]["a2"].get<double>(), 1e-6);
	EXPECT_NEAR(cal.s_model.a3, j["s_model"]["a3"].get<double>(), 1e-6);
}

namespace
{
/** What wheel odometry's yaw rate needs, W_e/r: least squares of ω_R − ω_L = (W_e/r) ψ̇ over
 *  the truth's turning samples (|ψ̇| > 0.3 rad/s). */
double trueTrackGain(const std::string& rawlog)
{
	const auto truth = io::CsvTable::read(rawlog.substr(0, rawlog.size() - 7) + ".truth.csv");
	const auto w = truth.numbers("yaw_rate"), l = truth.numbers("omega_l"),
	           r = truth.numbers("omega_r");
	double num = 0, den = 0;
	for (std::size_t i = 0; i < w.size(); ++i)
		if (std::abs(w[i]) > 0.3) num += (r[i] - l[i]) * w[i], den += w[i] * w[i];
	return num / den;
}
}  // namespace

TEST(Calibrate, LearnsTheEffectiveTrackWidthThatWheelOdometryNeeds)
{
	// A skid-steered robot turns slower than its wheel spacing says: W_e is 1.06 W on the
	// tyre-force model's figure8 and about 1.3 W on the kinematic ICR model's (tracks' ICRs at
	// 1.3 W/2, growing with the turn). calibrate learns it from the gyro and the wheels within
	// 3 % of the truth's least squares (measured: −1.2 % and −0.8 %, σ 3.1 % and 2.9 %), and
	// wheel odometry with the written file drifts far less (measured: ATE 1.04 → 0.046 m and
	// 3.38 → 0.28 m). Seeds 244 and 245 were not looked at before this test.
	const auto dir = freshDir("calibrate_track");
	const auto robot = kSrc + "/config/robot.yaml";
	const auto yaml = io::RobotConfig::load(robot);
	for (const auto& [scenario, seed, ratio] :
	     {std::tuple{"figure8", 244, 1.06}, std::tuple{"kin_figure8", 245, 1.35}})
	{
		const auto sub = dir / scenario;
		fs::create_directories(sub);
		const auto rawlog = simulate(scenario, seed, robot, sub);
		// The simulated wheels are robot.yaml's: W_e = r × the gain.
		const double gain = trueTrackGain(rawlog), truth = gain * yaml.wheel_radius;
		EXPECT_NEAR(truth / yaml.track_width, ratio, 0.1) << scenario;
		const auto out = sub / "calibrated.yaml";
		const auto j = calibrate(rawlog, robot, out);
		const auto& t = j["effective_track_width"];
		ASSERT_TRUE(t["observable"].get<bool>()) << scenario;
		EXPECT_NEAR(t["value"].get<double>(), truth, 0.03 * truth) << scenario;
		EXPECT_LT(t["std"].get<double>(), 0.05 * truth) << scenario;
		// Its σ says how far it may be.
		EXPECT_LT(std::abs(t["value"].get<double>() - truth), 3 * t["std"].get<double>())
		    << scenario;
		// What the written file gives wheel odometry: its W_e over its (scaled) radius.
		const auto cal = io::RobotConfig::load(out.string());
		EXPECT_NEAR(cal.effective_track_width, t["value"].get<double>(), 1e-6) << scenario;
		EXPECT_NEAR(cal.effective_track_width / cal.wheel_radius, gain, 0.03 * gain) << scenario;
		// Wheel odometry's heading with the calibrated file against robot.yaml's.
		const auto odometry = [&](const fs::path& robot_file, const std::string& name)
		{
			const auto o = sub / name;
			const auto r = run(kExe + " replay --quiet --no-map --rawlog " + quote(rawlog) +
			                   " --robot " + quote(robot_file.string()) +
			                   " --estimator skidloc::WheelOdometry --out " + quote(o.string()));
			EXPECT_EQ(r.exit_code, 0) << r.output;
			return ate(rawlog, o);
		};
		const double before = odometry(robot, "odo_plain"), after = odometry(out, "odo_cal");
		EXPECT_LT(after, 0.25 * before)
		    << scenario << ": wheel odometry's ATE " << after << " m with the calibrated file, "
		    << before << " m with robot.yaml";
	}
}

TEST(Calibrate, AWheelRadiusFarFromTheDataIsMeasuredAndWarned)
{
	const auto dir = freshDir("calibrate_far");
	const auto robot = kSrc + "/config/robot.yaml";
	const auto rawlog = simulate("figure8", 407, robot, dir);
	// robot.yaml says 25 % larger wheels than the ones that drove.
	const auto wrong = withLine(withoutSModel(robot, dir), "wheel_radius: 0.1075",
	                            "wheel_radius: 0.1344", dir / "wrong.yaml");
	std::string err;
	const auto j = calibrate(rawlog, wrong, dir / "out.yaml", &err);
	EXPECT_NE(err.find("effective radius is"), std::string::npos) << err;
	EXPECT_TRUE(j["wheel_scale"]["observable"].get<bool>());
	// The learned scale says how far: about 0.1075 / 0.1344 = 0.80.
	EXPECT_NEAR(j["wheel_scale"]["value"].get<double>(), 0.8, 0.05);
}

TEST(Calibrate, ATrackWidthFarFromTheDataIsMeasuredAndWarned)
{
	// robot.yaml says the wheels are twice as far apart as on the robot that drove: the
	// learned W_e is the data's (1.06 × 0.40 m), 0.53 of the file's track width, and said so.
	const auto dir = freshDir("calibrate_far_track");
	const auto robot = kSrc + "/config/robot.yaml";
	const auto rawlog = simulate("figure8", 408, robot, dir);
	const auto wrong =
	    withLine(robot, "track_width: 0.40", "track_width: 0.80", dir / "wrong.yaml");
	std::string err;
	const auto j = calibrate(rawlog, wrong, dir / "out.yaml", &err);
	EXPECT_NE(err.find("effective track width is 0.5"), std::string::npos) << err;
	ASSERT_TRUE(j["effective_track_width"]["observable"].get<bool>());
	EXPECT_NEAR(j["effective_track_width"]["value"].get<double>(), 1.06 * 0.40, 0.02);
	EXPECT_NEAR(io::RobotConfig::load((dir / "out.yaml").string()).effective_track_width,
	            j["effective_track_width"]["value"].get<double>(), 1e-6);
	// Two and a half times: 0.42 of the file's W is less than effective_track_width may be
	// (W/2). Not written, said so, and the file still loads.
	const auto wider =
	    withLine(robot, "track_width: 0.40", "track_width: 1.00", dir / "wider.yaml");
	const auto j2 = calibrate(rawlog, wider, dir / "out2.yaml", &err);
	EXPECT_NE(err.find("not written"), std::string::npos) << err;
	EXPECT_FALSE(j2["effective_track_width"]["observable"].get<bool>());
	EXPECT_EQ(io::RobotConfig::load((dir / "out2.yaml").string()).effective_track_width, 0.0);
}

TEST(Calibrate, StraightDrivingKeepsThePriorAndSaysSo)
{
	const auto dir = freshDir("calibrate_straight");
	const auto robot = kSrc + "/config/robot.yaml";
	const auto prior = withoutSModel(robot, dir);
	const auto rawlog = simulate("straight", 402, robot, dir);
	const auto out = dir / "robot.calibrated.yaml";
	std::string err;
	const auto j = calibrate(rawlog, prior, out, &err);
	EXPECT_NE(err.find("nothing observable"), std::string::npos) << err;
	for (const char* k : {"s0", "s1", "wheel_scale", "effective_track_width"})
	{
		EXPECT_FALSE(j[k]["observable"].get<bool>()) << k;
		EXPECT_DOUBLE_EQ(j[k]["value"].get<double>(), j[k]["prior"].get<double>()) << k;
	}
	// The prior robot.yaml had no s_model, and nothing was learned: neither has the output.
	EXPECT_FALSE(io::RobotConfig::load(out.string()).s_model_fitted);
	EXPECT_EQ(io::RobotConfig::load(out.string()).effective_track_width, 0.0);
}

TEST(Calibrate, OnlineCalibrationIsNeverWorseThanNoneDrivingStraight)
{
	// Driving straight the robot parameters are not observable: with online calibration
	// (the default) the estimate is the one without, sample for sample.
	const auto dir = freshDir("calibrate_online_straight");
	const auto robot = kSrc + "/config/robot.yaml";
	const auto rawlog = simulate("straight", 403, robot, dir);
	std::string text = slurp(kSrc + "/config/skidloc.yaml");
	const std::string key = "online_calibration: auto";
	const auto at = text.find(key);
	ASSERT_NE(at, std::string::npos);
	text.replace(at, key.size(), "online_calibration: false");
	text.replace(text.find("robot: robot.yaml"), 17, "robot: " + robot);
	const auto cfg = dir / "off.yaml";
	std::ofstream(cfg) << text;
	ASSERT_EQ(run(kExe + " replay --quiet --no-map --rawlog " + quote(rawlog) + " --out " +
	              quote((dir / "on").string()))
	              .exit_code,
	          0);
	ASSERT_EQ(run(kExe + " replay --quiet --no-map --rawlog " + quote(rawlog) + " --config " +
	              quote(cfg.string()) + " --out " + quote((dir / "off").string()))
	              .exit_code,
	          0);
	EXPECT_EQ(slurp(dir / "on" / "trajectory.tum"), slurp(dir / "off" / "trajectory.tum"));
	const auto s = json::parse(slurp(dir / "on" / "summary.json"));
	ASSERT_TRUE(s.contains("calibration")) << s.dump(2);
	EXPECT_DOUBLE_EQ(s["calibration"]["wheel_scale"].get<double>(), 1.0);
	EXPECT_NEAR(s["calibration"]["wheel_scale_std"].get<double>(), 0.05, 0.001);
}

TEST(Calibrate, StatesCsvAndSummaryCarryTheEstimates)
{
	const auto dir = freshDir("calibrate_outputs");
	const auto r = run(kExe + " replay --quiet --no-map --rawlog " +
	                   quote(kSrc + "/rawlogs/figure8.rawlog") + " --out " + quote(dir.string()));
	ASSERT_EQ(r.exit_code, 0) << r.output;
	const auto t = io::CsvTable::read((dir / "states.csv").string());
	const auto s = json::parse(slurp(dir / "summary.json"));
	for (const char* k : {"s0", "s1", "wheel_scale", "effective_track_width"})
	{
		const auto col = t.numbers(k), sd = t.numbers(std::string(k) + "_std");
		ASSERT_FALSE(col.empty()) << k;
		EXPECT_NEAR(s["calibration"][k].get<double>(), col.back(), 1e-4 * col.back()) << k;
		EXPECT_NEAR(s["calibration"][std::string(k) + "_std"].get<double>(), sd.back(), 1e-5) << k;
	}
	// The wheel scale learns while turning: its σ has shrunk from the prior's 5 %.
	EXPECT_LT(s["calibration"]["wheel_scale_std"].get<double>(), 0.04);
	EXPECT_GT(s["estimator_events"]["calibration_wheel_samples"].get<int>(), 1000);
}

TEST(Calibrate, BadInputIsOneLineNamingIt)
{
	const auto dir = freshDir("calibrate_bad");
	const auto out = dir / "robot.calibrated.yaml";
	// No IMU (an MRPT dataset with odometry and laser only).
	const auto r = run(
	    kExe + " calibrate --rawlog " +
	    quote("/usr/share/mrpt/datasets/2006-01ENE-21-SENA_Telecom Faculty_one_loop_only.rawlog") +
	    " --out " + quote(out.string()));
	EXPECT_NE(r.exit_code, 0);
	EXPECT_NE(r.err.find("no IMU data"), std::string::npos) << r.err;
	EXPECT_NE(r.err.find("one_loop_only.rawlog"), std::string::npos) << r.err;
	EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
	// A missing rawlog.
	const auto r2 = run(kExe + " calibrate --rawlog " + quote((dir / "none.rawlog").string()) +
	                    " --out " + quote(out.string()));
	EXPECT_NE(r2.exit_code, 0);
	EXPECT_NE(r2.err.find("none.rawlog"), std::string::npos) << r2.err;
	// Nothing under the final name, and no scratch folders left.
	EXPECT_FALSE(fs::exists(out));
	std::size_t entries = 0;
	for (const auto& e : fs::directory_iterator(dir)) ++entries, (void)e;
	EXPECT_EQ(entries, 0u);
}

TEST(Calibrate, LowRatesAreJudgedByTheSigmaTheyReachNotTheirSampleCount)
{
	// The paper's figure-eight with a 20 Hz IMU and 8 Hz wheels, as a Warthog logs them: six
	// times fewer samples carry about the same information, and the effective track width is
	// learned as well as at 125/50 Hz.
	const auto dir = freshDir("calibrate_low_rates");
	const auto robot = kSrc + "/config/robot.yaml";
	std::string sc = slurp(kSrc + "/config/scenarios/figure8.yaml");
	for (const auto& [from, to] :
	     {std::pair<std::string, std::string>{"imu: {rate: 125}", "imu: {rate: 20}"},
	      {"wheels: {rate: 50}", "wheels: {rate: 8}"},
	      {"lidar: {rate: 1,", "lidar: {enabled: false, rate: 1,"},
	      {"lidar2d: {enabled: true,", "lidar2d: {enabled: false,"}})
	{
		const auto at = sc.find(from);
		ASSERT_NE(at, std::string::npos) << from;
		sc.replace(at, from.size(), to);
	}
	std::ofstream(dir / "figure8_low.yaml") << sc;
	const auto low = simulate((dir / "figure8_low.yaml").string(), 411, robot, dir);
	const auto high = simulate("figure8", 411, robot, dir);
	const auto jl = calibrate(low, robot, dir / "low.yaml");
	const auto jh = calibrate(high, robot, dir / "high.yaml");
	const auto& wl = jl["effective_track_width"];
	const auto& wh = jh["effective_track_width"];
	ASSERT_TRUE(wl["observable"].get<bool>()) << jl.dump(2);
	EXPECT_LT(wl["samples"].get<int>(), wh["samples"].get<int>() / 4);
	EXPECT_NEAR(wl["value"].get<double>(), wh["value"].get<double>(), 0.01);
	EXPECT_LT(wl["std"].get<double>(), 1.3 * wh["std"].get<double>());
	EXPECT_TRUE(jl["wheel_scale"]["observable"].get<bool>());
	// and the file says why what was kept was kept
	const auto text = slurp(dir / "low.yaml");
	if (!jl["s1"]["observable"].get<bool>())
	{
		EXPECT_NE(text.find("observable needs below 50 %"), std::string::npos) << text;
	}
}

TEST(Calibrate, LearnsTheWarthogsEffectiveTrackWidthFromARealDrive)
{
	const fs::path run_dir =
	    fs::path(kSrc) / ".." / "shared" / "realdata" / "warthog" / "grass_2024_7_29_14h46s15";
	if (!fs::exists(run_dir / "imu.csv"))
		GTEST_SKIP() << "no real data at " << run_dir << " (a clone without ../shared/realdata)";
	const auto dir = freshDir("calibrate_warthog");
	const auto robot = kSrc + "/config/robots/warthog.yaml";
	const auto rawlog = (dir / "drive.rawlog").string();
	ASSERT_EQ(
	    run(kExe + " import --quiet --dir " + quote(run_dir.string()) + " --out " + quote(rawlog))
	        .exit_code,
	    0);
	const auto g =
	    run(kExe + " geometry --json --rawlog " + quote(rawlog) + " --robot " + quote(robot));
	ASSERT_EQ(g.exit_code, 0) << g.output;
	const double gyro = json::parse(g.output)["effective_track_width_gyro"]["value"].get<double>();
	std::string err;
	const auto j = calibrate(rawlog, robot, dir / "cal.yaml", &err);
	// 20 Hz IMU, wheel speeds changing at 8 Hz, heavy skid: W_e is about 1.7 W, and learned
	ASSERT_TRUE(j["effective_track_width"]["observable"].get<bool>()) << err;
	EXPECT_NEAR(j["effective_track_width"]["value"].get<double>() / gyro, 1.0, 0.10);
	EXPECT_NEAR(j["wheel_scale"]["value"].get<double>(), 1.0, 0.1);
	const auto cal = io::RobotConfig::load((dir / "cal.yaml").string());
	EXPECT_NEAR(cal.effective_track_width, j["effective_track_width"]["value"].get<double>(), 1e-6);
}

TEST(Geometry, TheReferencesLatencyIsTakenOutBeforeItsWindows)
{
	// figure8's reference with its stamps 0.3 s after the motion (a lidar-ICP reference's
	// latency): `geometry` moves them back by what aligns its yaw rate with the gyro's, and W_e
	// and r_e from the reference are those of the reference without the latency.
	const auto dir = freshDir("geometry_latency");
	const std::string base = kSrc + "/rawlogs/figure8";
	{
		std::ifstream in(base + ".gt.tum");
		std::ofstream out(dir / "late.gt.tum");
		out.precision(15);
		for (std::string line; std::getline(in, line);)
		{
			if (line.empty() || line[0] == '#') continue;
			std::istringstream s(line);
			double t = 0;
			std::string rest;
			s >> t;
			std::getline(s, rest);
			out << t + 0.3 << rest << '\n';
		}
	}
	const auto geometry = [&](const std::string& gt)
	{
		const auto r = run(kExe + " geometry --json --rawlog " + quote(base + ".rawlog") +
		                   " --gt " + quote(gt));
		EXPECT_EQ(r.exit_code, 0) << r.output;
		return json::parse(r.output.substr(0, r.output.rfind('}') + 1));
	};
	const auto original = geometry(base + ".gt.tum"),
	           late = geometry((dir / "late.gt.tum").string());
	EXPECT_EQ(late["reference_time_offset_source"], "estimated");
	EXPECT_NEAR(late["reference_time_offset"].get<double>(),
	            original["reference_time_offset"].get<double>() - 0.3, 0.03)
	    << late.dump(2);
	EXPECT_NEAR(original["reference_time_offset"].get<double>(), 0.0, 0.03) << original.dump(2);
	// (with the stamps as they are, W_e moves by 0.3 % and no straight window is left for r_e)
	for (const char* k : {"effective_track_width_reference", "effective_wheel_radius_reference"})
	{
		ASSERT_GT(late[k]["windows"].get<int>(), 0) << k << late.dump(2);
		EXPECT_NEAR(late[k]["value"].get<double>(), original[k]["value"].get<double>(),
		            0.001 * original[k]["value"].get<double>())
		    << k;
	}
}
