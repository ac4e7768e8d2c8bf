// `skidloc sim`, `skidloc stability` and `skidloc fit` end to end, and the committed datasets.

#include "../common/test_utils.h"

#include <skidloc/io/csv_table.h>
#include <skidloc/io/rawlog_reader.h>
#include <skidloc/io/robot_config.h>
#include <skidloc/mrpt/register.h>

#include <mrpt/obs/CObservationIMU.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/obs/CObservationPointCloud.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <map>

using namespace skidloc::test;
using nlohmann::json;
namespace fs = std::filesystem;

namespace
{
const std::string kSrc = SKIDLOC_SOURCE_DIR;
const std::vector<std::string> kDatasets = {"figure8",   "circle_sand",  "straight",
                                            "spiral",    "random_mixed", "kin_figure8",
                                            "kin_strip", "mm_geometry",  "mm_nostill"};
const std::vector<std::string> kSuffixes = {".rawlog", ".gt.tum", ".truth.csv", ".slides.json"};

CommandResult sim(const std::string& scenario, const fs::path& out, int seed = 1)
{
	return run(quote(SKIDLOC_EXE) + " sim --quiet --scenario " + quote(scenario) + " --seed " +
	           std::to_string(seed) + " --out " + quote(out.string()));
}

std::string base(const fs::path& rawlog)
{
	return rawlog.string().substr(0, rawlog.string().size() - 7);
}

json slidesOf(const fs::path& rawlog)
{
	return json::parse(slurp(base(rawlog) + ".slides.json"));
}

/** A steady turn on concrete, for the stability threshold. */
fs::path steadyTurn(const fs::path& dir, double left_rpm, double right_rpm)
{
	const auto f = dir / ("turn_" + std::to_string(int(right_rpm)) + ".yaml");
	std::ofstream(f) << "duration: 12.0\ncommands:\n  - {t: 0.0, left_rpm: 0, right_rpm: 0}\n"
	                 << "  - {t: 1.0, left_rpm: " << left_rpm << ", right_rpm: " << right_rpm
	                 << "}\n"
	                 << "sensors: {lidar: {enabled: false}}\n";
	return f;
}
}  // namespace

TEST(Sim, SameSeedSameBytesOtherSeedOtherNoise)
{
	const auto dir = freshDir("sim_det");
	ASSERT_EQ(sim("figure8", dir / "a.rawlog", 3).exit_code, 0);
	ASSERT_EQ(sim("figure8", dir / "b.rawlog", 3).exit_code, 0);
	ASSERT_EQ(sim("figure8", dir / "c.rawlog", 4).exit_code, 0);
	for (const auto& s : kSuffixes)
		EXPECT_EQ(slurp(base(dir / "a.rawlog") + s), slurp(base(dir / "b.rawlog") + s)) << s;
	EXPECT_NE(slurp(dir / "a.rawlog"), slurp(dir / "c.rawlog"));
	// The motion is the same (noise only enters the sensors).
	EXPECT_EQ(slurp(base(dir / "a.rawlog") + ".gt.tum").substr(200),
	          slurp(base(dir / "c.rawlog") + ".gt.tum").substr(200));
}

TEST(Sim, CommittedDatasetsRegenerateIdentically)
{
	const auto dir = freshDir("sim_regen");
	for (const auto& d : kDatasets)
	{
		ASSERT_EQ(sim(d, dir / (d + ".rawlog")).exit_code, 0) << d;
		for (const auto& s : kSuffixes)
			EXPECT_TRUE(slurp(dir / (d + s)) == slurp(fs::path(kSrc) / "rawlogs" / (d + s)))
			    << "rawlogs/" << d << s << " differs from `skidloc sim --scenario " << d
			    << " --seed 1`: run scripts/make_rawlogs.sh and commit";
	}
}

TEST(Sim, RawlogHoldsEveryObservationAndMrptReadsThemAll)
{
	skidloc::registerAllClasses_skidloc_mrpt();
	const std::string file = kSrc + "/rawlogs/figure8.rawlog";
	skidloc::io::RawlogReader reader(file);
	std::size_t imu = 0, odo = 0, scans = 0, n = 0;
	double prev_t = 0;
	while (auto obj = reader.next())
	{
		++n;
		if (auto i = std::dynamic_pointer_cast<mrpt::obs::CObservationIMU>(obj))
		{
			++imu;
			EXPECT_NEAR(i->get(mrpt::obs::IMU_Z_ACC), 9.81, 0.5);  // gravity included
		}
		if (std::dynamic_pointer_cast<mrpt::obs::CObservationOdometry>(obj)) ++odo;
		if (auto p = std::dynamic_pointer_cast<mrpt::obs::CObservationPointCloud>(obj))
		{
			++scans;
			EXPECT_GT(p->pointcloud->size(), 1000u);
			EXPECT_NEAR(p->sensorPose.z(), 0.40, 1e-9);
		}
		const auto o = std::dynamic_pointer_cast<mrpt::obs::CObservation>(obj);
		ASSERT_TRUE(o);
		EXPECT_GE(mrpt::Clock::toDouble(o->timestamp), prev_t) << "time-ordered";
		prev_t = mrpt::Clock::toDouble(o->timestamp);
	}
	EXPECT_NEAR(imu / 31.0, 125.0, 1.0);  // 125 Hz over 31 s
	EXPECT_NEAR(odo / 31.0, 50.0, 1.0);
	EXPECT_EQ(scans, 32u);

	// MRPT's own tool: exit code 0 even on failure, so check what it printed.
	const auto r = run(quote(SKIDLOC_RAWLOG_EDIT) + " -i " + quote(file) + " --info");
	EXPECT_NE(r.output.find("Overall number of objects         : " + std::to_string(n)),
	          std::string::npos)
	    << r.output;
	EXPECT_NE(r.output.find("Observations format               : Yes"), std::string::npos)
	    << r.output;
	for (const char* label : {"imu", "wheels", "lidar"})
		EXPECT_NE(r.output.find(label), std::string::npos);
}

TEST(Sim, Figure8KinematicsAgreeWithTheModel)
{
	const auto robot = skidloc::io::RobotConfig::load(kSrc + "/config/robot.yaml");
	const auto t = skidloc::io::CsvTable::read(kSrc + "/rawlogs/figure8.truth.csv");
	const auto wl = t.numbers("omega_l"), wr = t.numbers("omega_r"), ll = t.numbers("slip_l"),
	           lr = t.numbers("slip_r"), vx = t.numbers("v_x"), w = t.numbers("yaw_rate"),
	           S = t.numbers("S"), g = t.numbers("gamma"), sliding = t.numbers("sliding");
	const double r = robot.wheel_radius, W = robot.track_width;
	double sum2 = 0, radius_gap = 0;
	std::size_t n = 0, turns = 0;
	for (std::size_t i = 0; i < wl.size(); ++i)
	{
		EXPECT_EQ(sliding[i], 0) << "figure8 never slides";
		if (std::min(std::abs(r * wl[i]), std::abs(r * wr[i])) < 0.1) continue;  // start/stop
		// Rigid body: the wheel-centre speeds r ω (1 − λ) of both sides give v_Gx of (6)
		// (unclipped) and ψ̇; to the CSV's rounding.
		EXPECT_NEAR(0.5 * r * ((1 - ll[i]) * wl[i] + (1 - lr[i]) * wr[i]), vx[i], 2e-5);
		EXPECT_NEAR(r * ((1 - lr[i]) * wr[i] - (1 - ll[i]) * wl[i]) / W, w[i], 5e-5);
		if (std::abs(g[i]) < 0.2 || !std::isfinite(S[i])) continue;
		// Turning radius against the no-slip prediction of the wheel speeds: skidding makes
		// the turn wider, by a few percent on concrete.
		const double R = vx[i] / w[i], R0 = 0.5 * W * (wl[i] + wr[i]) / (wr[i] - wl[i]);
		radius_gap = std::max(radius_gap, std::abs(R / R0 - 1));
		EXPECT_GT(std::abs(R), std::abs(R0));
		// S against (10) with the coefficients fitted to the calibration run.
		const double e = S[i] - robot.s_model(g[i]);
		sum2 += e * e;
		++n;
		++turns;
	}
	ASSERT_GT(turns, 1000u);
	EXPECT_LT(radius_gap, 0.10);
	// Calibration RMS residual is 0.41 cm; figure8 also holds the ramps between turns, where
	// S lags γ: 1 cm RMS (measured 0.75 cm).
	EXPECT_LT(std::sqrt(sum2 / n), 0.01);
}

TEST(Sim, ImuReadingsIntegrateToTheTrueMotion)
{
	// A noise-free IMU on a start from rest (straight, 0.5-1.5 s), then a turn. Each sample
	// is the mean over the interval since the previous one, so the samples sum to the true
	// change of v_x and of the yaw. (The acceleration at the sample instant did not: at the
	// start the tyre forces are stiff and it read 1.5 m/s² where the robot gained 0.67 m/s
	// per second, 0.16 m/s too much over the start.)
	const auto dir = freshDir("sim_imu");
	const auto f = dir / "start_then_turn.yaml";
	std::ofstream(f)
	    << "duration: 4.0\ncommands:\n  - {t: 0.0, left_rpm: 0, right_rpm: 0}\n"
	    << "  - {t: 0.5, left_rpm: 0, right_rpm: 0}\n"
	    << "  - {t: 1.5, left_rpm: 60, right_rpm: 60}\n"
	    << "  - {t: 2.5, left_rpm: 40, right_rpm: 90}\n"
	    << "sensors:\n  lidar: {enabled: false}\n"
	    << "  imu: {accel_noise_density: 0, gyro_noise_density: 0, accel_bias_sigma: 0,"
	    << " gyro_bias_sigma: 0, accel_bias_walk: 0, gyro_bias_walk: 0}\n";
	ASSERT_EQ(sim(f.string(), dir / "x.rawlog").exit_code, 0);
	skidloc::registerAllClasses_skidloc_mrpt();
	std::map<long, std::pair<double, double>> imu;  // ms → (a_x, ψ̇)
	skidloc::io::RawlogReader reader((dir / "x.rawlog").string());
	while (auto obj = reader.next())
		if (auto i = std::dynamic_pointer_cast<mrpt::obs::CObservationIMU>(obj))
			imu[std::lround((mrpt::Clock::toDouble(i->timestamp) - 1.7e9) * 1000)] = {
			    i->get(mrpt::obs::IMU_X_ACC), i->get(mrpt::obs::IMU_WZ)};
	const auto t = skidloc::io::CsvTable::read((dir / "x.truth.csv").string());
	const auto time = t.numbers("t"), vx = t.numbers("v_x"), yaw = t.numbers("yaw");
	const auto at = [&](double s)
	{
		for (std::size_t i = 0; i < time.size(); ++i)
			if (std::abs(time[i] - 1.7e9 - s) < 1e-4) return i;
		ADD_FAILURE() << "no truth row at " << s << " s";
		return std::size_t{0};
	};
	const auto sum = [&](double from, double to, bool gyro)
	{
		double total = 0;
		for (const auto& [ms, v] : imu)
			if (ms > std::lround(from * 1000) && ms <= std::lround(to * 1000))
				total += (gyro ? v.second : v.first) * 0.008;  // 125 Hz
		return total;
	};
	// Sample times are multiples of 8 ms: 0.496 s (still at rest), 1.496 s, 4 s.
	const double dv = vx[at(1.496)] - vx[at(0.496)];
	EXPECT_GT(dv, 0.3);  // it did start
	EXPECT_NEAR(sum(0.496, 1.496, false), dv, 2e-3);
	const double dyaw = yaw[at(4.0)] - yaw[at(1.496)];
	EXPECT_GT(dyaw, 0.5);  // and turn
	EXPECT_NEAR(sum(1.496, 4.0, true), dyaw, 2e-3);
}

TEST(Sim, CircleSandSlidesOnlyOnSandAndSSpikes)
{
	const auto s = slidesOf(kSrc + "/rawlogs/circle_sand.rawlog");
	ASSERT_GE(s["intervals"].size(), 5u);  // several laps, each crossing the patch
	for (const auto& i : s["intervals"])
		EXPECT_EQ(i["materials"], json::array({"sand"})) << i.dump();
	const auto t = skidloc::io::CsvTable::read(kSrc + "/rawlogs/circle_sand.truth.csv");
	const auto S = t.numbers("S"), sliding = t.numbers("sliding");
	const auto fl = t.column("terrain_fl"), rl = t.column("terrain_rl"),
	           fr = t.column("terrain_fr"), rr = t.column("terrain_rr");
	double s_concrete_max = 0, s_slide_max = 0;
	for (std::size_t i = 0; i < S.size(); ++i)
	{
		bool on_sand = false;
		for (auto c : {fl, rl, fr, rr}) on_sand = on_sand || t.cell(i, c) == "sand";
		if (sliding[i] != 0)
		{
			EXPECT_TRUE(on_sand) << "row " << i;
		}
		if (!std::isfinite(S[i])) continue;
		if (!on_sand && sliding[i] == 0) s_concrete_max = std::max(s_concrete_max, S[i]);
		if (sliding[i] != 0) s_slide_max = std::max(s_slide_max, S[i]);
	}
	EXPECT_LT(s_concrete_max, 0.20);      // the paper's range on concrete
	EXPECT_GT(s_slide_max, 2.5 * 0.075);  // spikes far above the typical value (Fig. 6(b))
}

TEST(Sim, TurnsTighterThanEq31SlideWiderOnesDoNot)
{
	// R_min of (31) is 0.4995 m for config/robot.yaml. 80/26 rpm: R = 0.39 m (0.8 R_min);
	// 80/40 rpm: R = 0.60 m (1.2 R_min).
	const auto dir = freshDir("sim_turns");
	ASSERT_EQ(sim(steadyTurn(dir, 80, 26).string(), dir / "tight.rawlog").exit_code, 0);
	ASSERT_EQ(sim(steadyTurn(dir, 80, 40).string(), dir / "wide.rawlog").exit_code, 0);
	EXPECT_GE(slidesOf(dir / "tight.rawlog")["intervals"].size(), 1u);
	EXPECT_EQ(slidesOf(dir / "wide.rawlog")["intervals"].size(), 0u);
	const auto st =
	    json::parse(run(quote(SKIDLOC_EXE) + " stability --json --wl 80 --wr 26").output);
	EXPECT_FALSE(st["stable"].get<bool>());
	const auto wide =
	    json::parse(run(quote(SKIDLOC_EXE) + " stability --json --wl 80 --wr 40").output);
	EXPECT_TRUE(wide["stable"].get<bool>());
	EXPECT_NEAR(wide["min_stable_turning_radius"].get<double>(), 0.4995, 1e-4);
	EXPECT_NEAR(wide["a_I"].get<double>(), 2.3974, 1e-4);
}

TEST(Sim, StabilityDerivedAndEmpirical)
{
	// The robot inputs used are in the JSON; the derived boundary and the simulator's agree on
	// concrete at 0.9 m/s (the spiral slides from 0.46 m); (31), one radius for all speeds,
	// calls the 0.55 m turn at 1.5 m/s stable, which slides.
	const auto dir = freshDir("stability");
	const auto r = run(quote(SKIDLOC_EXE) +
	                   " stability --json --empirical --terrain concrete --speeds 0.9,1.5 --plot " +
	                   quote((dir / "map.png").string()));
	ASSERT_EQ(r.exit_code, 0) << r.output;
	const auto j = json::parse(r.output);
	EXPECT_EQ(j["robot"]["mass"], 12.0);
	EXPECT_EQ(j["robot"]["yaw_inertia"], 0.5);
	EXPECT_EQ(j["robot"]["mass_centre_x"], 0.03);
	EXPECT_TRUE(j["derived"]["s_decays_in_every_turn"].get<bool>());
	const double derived = j["derived"]["min_stable_radius"]["concrete"][0].get<double>();
	const auto& e = j["empirical"]["terrains"]["concrete"];
	EXPECT_NEAR(e["min_stable_radius"][0].get<double>(), derived, 0.01);
	EXPECT_GT(derived, 0.44);
	EXPECT_LT(derived, 0.50);
	EXPECT_EQ(e["agreement"]["derived"], 1.0);
	EXPECT_LT(e["agreement"]["paper"].get<double>(), 1.0);
	EXPECT_GT(fs::file_size(dir / "map.png"), 10000u);

	for (const char* bad : {" stability --terrain ice", " stability --plot x.png",
	                        " stability --speeds 9", " stability --wl 80"})
	{
		const auto b = run(quote(SKIDLOC_EXE) + bad);
		EXPECT_NE(b.exit_code, 0) << bad;
		EXPECT_EQ(std::count(b.err.begin(), b.err.end(), '\n'), 1) << bad << b.err;
	}
}

TEST(Sim, BadInputLeavesNothingUnderTheOutputName)
{
	const auto dir = freshDir("sim_bad");
	const auto bad = dir / "bad.yaml";
	std::ofstream(bad) << "duration: -3\ncommands: [{t: 0, left_rpm: 0, right_rpm: 0}]\n";
	const auto r = sim(bad.string(), dir / "x.rawlog");
	EXPECT_NE(r.exit_code, 0);
	EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
	EXPECT_NE(r.err.find(bad.string() + ": key 'duration'"), std::string::npos) << r.err;
	const auto r2 = sim("no_such_scenario", dir / "y.rawlog");
	EXPECT_NE(r2.exit_code, 0);
	EXPECT_NE(r2.err.find("no_such_scenario.yaml"), std::string::npos) << r2.err;
	std::ofstream(dir / "file") << "x";
	const auto r3 = sim("straight", dir / "file" / "z.rawlog");
	EXPECT_NE(r3.exit_code, 0);
	EXPECT_EQ(std::count(r3.err.begin(), r3.err.end(), '\n'), 1) << r3.err;
	std::size_t files = 0;
	for (const auto& e : fs::directory_iterator(dir)) ++files, (void)e;
	EXPECT_EQ(files, 2u) << "only bad.yaml and file";
}

TEST(Sim, FitRecoversTheShippedCoefficientsFromTheCalibrationRun)
{
	const auto dir = freshDir("sim_fit");
	ASSERT_EQ(sim("calibration", dir / "cal.rawlog", 99).exit_code, 0);
	const auto r = run(quote(SKIDLOC_EXE) + " fit --json --truth " +
	                   quote(base(dir / "cal.rawlog") + ".truth.csv") + " --plot " +
	                   quote((dir / "fit.png").string()));
	ASSERT_EQ(r.exit_code, 0) << r.output;
	const auto j = json::parse(r.output.substr(0, r.output.rfind('}') + 1));
	const auto robot = skidloc::io::RobotConfig::load(kSrc + "/config/robot.yaml");
	EXPECT_NEAR(j["a2"].get<double>(), robot.s_model.a2, 1e-5);
	EXPECT_NEAR(j["a3"].get<double>(), robot.s_model.a3, 1e-5);
	EXPECT_LT(j["rms_residual"].get<double>(), 0.01);
	EXPECT_GT(fs::file_size(dir / "fit.png"), 10000u);
}

TEST(Sim, ReplayOfTheSimulatedFigure8)
{
	const auto dir = freshDir("sim_replay");
	const auto r = run(quote(SKIDLOC_EXE) + " replay --quiet --rawlog " +
	                   quote(kSrc + "/rawlogs/figure8.rawlog") + " --out " + quote(dir.string()));
	ASSERT_EQ(r.exit_code, 0) << r.output;
	const auto s = json::parse(slurp(dir / "summary.json"));
	EXPECT_EQ(s["samples"]["imu"], 3876);
	EXPECT_EQ(s["samples"]["wheel_speeds"], 1550);  // 1551 readings
	EXPECT_EQ(s["skipped_total"], 0);
}
