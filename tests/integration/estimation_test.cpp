// The estimators end to end on the committed datasets: accuracy guards per scheme, the
// estimates rawlog read by MRPT's rawlog-edit, states.csv, fallback without an IMU, time
// ordering, and `skidloc eval`.

#include "../common/test_utils.h"

#include <skidloc/io/csv_table.h>
#include <skidloc/io/rawlog_reader.h>
#include <skidloc/io/tum_writer.h>
#include <skidloc/mrpt/CObservationSkidSteerState.h>
#include <skidloc/mrpt/register.h>

#include <mrpt/io/CMemoryStream.h>
#include <mrpt/serialization/CArchive.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <random>

using namespace skidloc::test;
using nlohmann::json;
namespace fs = std::filesystem;

namespace
{
const std::string kSrc = SKIDLOC_SOURCE_DIR;
const std::string kFig8 = kSrc + "/rawlogs/figure8";

fs::path config(const fs::path& dir, int scheme, bool biases)
{
	const auto f = dir / ("ekf_" + std::to_string(scheme) + (biases ? "_15" : "_9") + ".yaml");
	std::ofstream(f) << "robot: " << kSrc
	                 << "/config/robot.yaml\nestimator:\n  class_name: skidloc::SlipAwareEKF\n"
	                 << "  params: {scheme: " << scheme
	                 << ", estimate_biases: " << (biases ? "true" : "false")
	                 << ", vy_huber: " << (biases ? 1 : 0) << "}\n";  // as scripts/results.sh
	return f;
}

CommandResult replay(const std::string& rawlog, const fs::path& out, const std::string& extra)
{
	return run(quote(SKIDLOC_EXE) + " replay --quiet --rawlog " + quote(rawlog) + " --out " +
	           quote(out.string()) + " " + extra);
}

json evalJson(const std::string& gt, const fs::path& est, const std::string& extra = "")
{
	const auto r = run(quote(SKIDLOC_EXE) + " eval --json --gt " + quote(gt) + " --est " +
	                   quote(est.string()) + " " + extra);
	EXPECT_EQ(r.exit_code, 0) << r.output;
	return json::parse(r.output.substr(0, r.output.rfind('}') + 1));
}

double ateOf(const std::string& rawlog_base, const fs::path& out)
{
	return ateRmse(SKIDLOC_EXE, rawlog_base + ".gt.tum", out / "trajectory.tum");
}
}  // namespace

TEST(Estimation, SchemeAccuracyOnFigure8StaysWithinItsGuard)
{
	// Regression guards: measured ATE RMSE (2026-12-13, after the simulator's IMU reports
	// interval means) in the comments, bounds ~25 % above.
	const auto dir = freshDir("est_schemes");
	const std::vector<std::tuple<int, bool, double>> cases = {
	    {1, false, 0.27},  // measured 0.212 m
	    {2, false, 0.26},  // measured 0.206 m
	    {3, false, 0.05},  // measured 0.038 m
	    {3, true, 0.025},  // measured 0.020 m (15 states)
	};
	std::map<int, double> ate9;
	for (const auto& [scheme, biases, bound] : cases)
	{
		const auto out = dir / ("s" + std::to_string(scheme) + (biases ? "b" : ""));
		const auto r = replay(kFig8 + ".rawlog", out,
		                      "--config " + quote(config(dir, scheme, biases).string()));
		ASSERT_EQ(r.exit_code, 0) << r.output;
		const double ate = ateOf(kFig8, out);
		EXPECT_LT(ate, bound) << "scheme " << scheme << (biases ? " (15 states)" : "");
		if (!biases) ate9[scheme] = ate;
	}
	EXPECT_LT(ate9[3], ate9[1]) << "the paper's Fig. 4(a): scheme 3 beats scheme 1";
	// And every IMU estimator beats dead reckoning by the wheels on this run (1.04 m).
	const auto wo = dir / "wheel";
	ASSERT_EQ(replay(kFig8 + ".rawlog", wo, "--estimator skidloc::WheelOdometry").exit_code, 0);
	EXPECT_GT(ateOf(kFig8, wo), ate9[1]);
}

TEST(Estimation, NoiseFreeDataErrorStaysWithinTheModelMismatchBound)
{
	// Without sensor noise the remaining error of scheme 3 comes from the mismatch between
	// Ŝ(γ) and the true S (0.75 cm RMS on this drive, figure8 truth): a lateral velocity
	// error |S − Ŝ||ψ̇| of about 0.8 cm/s, whose sign flips with the turn direction. Over the
	// 28 s drive that integrates to well under 0.2 m; measured 0.013 m (0.047 m while the
	// simulated IMU sampled the acceleration at the instant). Bound: 0.03 m.
	const auto dir = freshDir("est_noisefree");
	const auto scn = dir / "nf.yaml";
	std::string text = slurp(kSrc + "/config/scenarios/figure8.yaml");
	text = text.substr(0, text.find("world:"));
	std::ofstream(scn)
	    << text
	    << "sensors:\n  imu: {accel_noise_density: 0, gyro_noise_density: 0, accel_bias_sigma: 0, "
	       "gyro_bias_sigma: 0, accel_bias_walk: 0, gyro_bias_walk: 0}\n  lidar: {enabled: false}\n"
	       "  ground_truth: {resolution: 0}\n";
	ASSERT_EQ(run(quote(SKIDLOC_EXE) + " sim --quiet --scenario " + quote(scn.string()) +
	              " --out " + quote((dir / "nf.rawlog").string()))
	              .exit_code,
	          0);
	ASSERT_EQ(replay((dir / "nf.rawlog").string(), dir / "out",
	                 "--config " + quote(config(dir, 3, false).string()))
	              .exit_code,
	          0);
	EXPECT_LT(ateOf((dir / "nf").string(), dir / "out"), 0.03);
}

TEST(Estimation, StatesCsvAndEstimatesRawlog)
{
	skidloc::registerAllClasses_skidloc_mrpt();
	const auto out = freshDir("est_outputs");
	ASSERT_EQ(replay(kFig8 + ".rawlog", out, "").exit_code, 0);  // the default config
	const auto s = json::parse(slurp(out / "summary.json"));
	EXPECT_EQ(s["estimator"], "skidloc::SlipAwareEKF");
	const std::size_t poses = s["poses_written"];
	EXPECT_EQ(poses, 3876u);  // one estimate per IMU sample

	const auto t = skidloc::io::CsvTable::read((out / "states.csv").string());
	EXPECT_EQ(t.rows(), poses);
	for (const char* c : {"x", "y", "yaw", "v_x", "var_x", "var_yaw"})
		for (double v : t.numbers(c)) ASSERT_TRUE(std::isfinite(v)) << c;
	for (double v : t.numbers("var_x")) ASSERT_GE(v, 0);
	for (const char* c : {"slip_l", "slip_r", "gamma", "s_hat", "s_measured", "innovation_x",
	                      "innovation_y", "innovation_z"})
		EXPECT_NO_THROW(t.column(c));

	// estimates.rawlog: every input object plus one state observation per estimate.
	skidloc::io::RawlogReader reader((out / "estimates.rawlog").string());
	std::size_t states = 0, n = 0;
	skidloc::CObservationSkidSteerState::Ptr last;
	double latest_input = -INFINITY;  // interleaved: a state follows the sample it estimates
	while (auto obj = reader.next())
	{
		++n;
		if (auto st = std::dynamic_pointer_cast<skidloc::CObservationSkidSteerState>(obj))
		{
			++states, last = st;
			ASSERT_LE(mrpt::Clock::toDouble(st->timestamp), latest_input) << "state " << states;
		}
		else if (auto o = std::dynamic_pointer_cast<mrpt::obs::CObservation>(obj))
			latest_input = std::max(latest_input, mrpt::Clock::toDouble(o->timestamp));
	}
	EXPECT_EQ(states, poses);
	EXPECT_EQ(n, s["objects_read"].get<std::size_t>() + poses);
	ASSERT_TRUE(last);
	EXPECT_NEAR(last->position.x, s["final_pose"]["x"].get<double>(), 1e-9);

	// MRPT's own rawlog-edit with our plugin lists and exports them.
	const std::string lib = std::string(SKIDLOC_BINARY_DIR) + "/lib/libskidloc_mrpt.so";
	const auto info = run(quote(SKIDLOC_RAWLOG_EDIT) + " --plugins " + quote(lib) + " -i " +
	                      quote((out / "estimates.rawlog").string()) + " --info");
	EXPECT_NE(info.output.find("Overall number of objects         : " + std::to_string(n)),
	          std::string::npos)
	    << info.output;
	EXPECT_NE(info.output.find("skidloc_state"), std::string::npos) << info.output;
	const auto exp = run("cd " + quote(out.string()) + " && " + quote(SKIDLOC_RAWLOG_EDIT) +
	                     " --plugins " + quote(lib) + " -i estimates.rawlog --export-txt");
	std::size_t rows = 0;
	for (const auto& e : fs::directory_iterator(out))
		if (e.path().filename().string().find("skidloc_state") != std::string::npos)
		{
			std::ifstream f(e.path());
			for (std::string l; std::getline(f, l);)
				if (!l.empty() && l[0] != '%' && l[0] != '#') ++rows;
		}
	EXPECT_EQ(rows, poses) << exp.output;
}

TEST(Estimation, StateObservationSerializationRoundTrip)
{
	skidloc::registerAllClasses_skidloc_mrpt();
	skidloc::estimation::EstimatorState st;
	st.t = 1.7e9 + 1.25;
	st.position = {1, -2, 0.01};
	st.euler = {0.01, -0.02, 2.5};
	st.velocity_body = {0.6, 0.07, 0};
	st.yaw_rate = -1.05;
	st.pose_cov.setIdentity();
	st.pose_cov(0, 5) = st.pose_cov(5, 0) = 0.3;
	st.slip_l = 0.02;
	st.slip_r = -0.016;
	st.gamma = 0.33;
	st.s_hat = 0.074;
	st.s_measured = 0.071;
	st.innovation = {0.01, -0.02, 0.003};
	const auto o = skidloc::CObservationSkidSteerState::fromState(st, true);
	mrpt::io::CMemoryStream mem;
	auto arch = mrpt::serialization::archiveFrom(mem);
	arch << *o;
	mem.Seek(0);
	const auto back =
	    std::dynamic_pointer_cast<skidloc::CObservationSkidSteerState>(arch.ReadObject());
	ASSERT_TRUE(back);
	const auto b = back->toState();
	EXPECT_NEAR(b.t, st.t, 1e-6);
	EXPECT_EQ(b.position, st.position);
	EXPECT_EQ(b.euler, st.euler);
	EXPECT_EQ(b.pose_cov, st.pose_cov);
	EXPECT_EQ(b.slip_r, st.slip_r);
	EXPECT_EQ(b.s_measured, st.s_measured);
	EXPECT_EQ(b.innovation, st.innovation);
	EXPECT_TRUE(back->slide);
	EXPECT_NE(back->exportTxtDataRow().find("0.071"), std::string::npos);
}

TEST(Estimation, NoImuFallsBackWithAWarning)
{
	const auto out = freshDir("est_fallback");
	const auto r =
	    replay("/usr/share/mrpt/datasets/2006-01ENE-21-SENA_Telecom Faculty_one_loop_only.rawlog",
	           out, "--estimator skidloc::SlipAwareEKF");
	ASSERT_EQ(r.exit_code, 0) << r.output;
	EXPECT_NE(r.err.find("warning: no IMU data"), std::string::npos) << r.err;
	EXPECT_NE(r.err.find("skidloc::WheelOdometry"), std::string::npos) << r.err;
	const auto s = json::parse(slurp(out / "summary.json"));
	EXPECT_EQ(s["estimator"], "skidloc::WheelOdometry");
	EXPECT_EQ(s["estimator_requested"], "skidloc::SlipAwareEKF");
	EXPECT_EQ(s["poses_written"], 224);  // nothing lost while deciding
}

TEST(Estimation, SchemeNeedsTheSlipAwareEkf)
{
	const auto out = freshDir("est_scheme_opt");
	const auto r = replay(kFig8 + ".rawlog", out, "--estimator skidloc::WheelOdometry --scheme 2");
	EXPECT_NE(r.exit_code, 0);
	// --scheme is the estimator's parameter `scheme`: one without it says so, naming it.
	EXPECT_NE(r.err.find("estimator.params.scheme': unknown key"), std::string::npos) << r.err;
	EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
	const auto c =
	    replay(kFig8 + ".rawlog", out, "--estimator skidloc::ConventionalEKF --scheme 2");
	EXPECT_NE(c.exit_code, 0);
	EXPECT_NE(c.err.find("estimator.params.scheme': has no effect with constraints: no_slip"),
	          std::string::npos)
	    << c.err;
	EXPECT_NE(replay(kFig8 + ".rawlog", out, "--scheme 4").exit_code, 0);
}

TEST(Estimation, SamplesAreHandledByTimeNotByArrivalOrder)
{
	// The same observations, with the wheel readings moved up to 30 ms earlier in the file
	// (a different sensor latency), give the same estimates.
	skidloc::registerAllClasses_skidloc_mrpt();
	const auto dir = freshDir("est_order");
	skidloc::io::RawlogReader reader(kFig8 + ".rawlog");
	std::vector<mrpt::serialization::CSerializable::Ptr> objs;
	while (auto o = reader.next()) objs.push_back(o);
	auto shuffled = objs;
	for (std::size_t i = 0; i < shuffled.size(); ++i)
	{
		const auto o = std::dynamic_pointer_cast<mrpt::obs::CObservation>(shuffled[i]);
		if (o->sensorLabel != "wheels") continue;
		std::size_t j = i;  // move it before the IMU and LiDAR samples of the last 30 ms
		while (j > 0)
		{
			const auto prev = std::dynamic_pointer_cast<mrpt::obs::CObservation>(shuffled[j - 1]);
			if (prev->sensorLabel == "wheels" ||
			    mrpt::Clock::toDouble(o->timestamp) - mrpt::Clock::toDouble(prev->timestamp) >=
			        0.03)
				break;
			--j;
		}
		std::rotate(shuffled.begin() + j, shuffled.begin() + i, shuffled.begin() + i + 1);
	}
	ASSERT_NE(shuffled, objs);
	writeRawlog((dir / "shuffled.rawlog").string(), shuffled, true);
	ASSERT_EQ(replay(kFig8 + ".rawlog", dir / "a", "").exit_code, 0);
	ASSERT_EQ(replay((dir / "shuffled.rawlog").string(), dir / "b", "").exit_code, 0);
	EXPECT_TRUE(slurp(dir / "a" / "trajectory.tum") == slurp(dir / "b" / "trajectory.tum"));
	EXPECT_EQ(json::parse(slurp(dir / "b" / "summary.json"))["skipped_total"], 0);
}

TEST(Eval, MetricsPlotsAndAlignment)
{
	const auto dir = freshDir("eval");
	const std::string gt = kFig8 + ".gt.tum";
	// Ground truth against itself: zero error.
	const auto self = evalJson(gt, gt);
	EXPECT_NEAR(self["estimates"][0]["ate"]["rmse"].get<double>(), 0.0, 1e-9);
	EXPECT_NEAR(self["estimates"][0]["path_length"].get<double>(), 19.6, 0.2);
	// A rotated and shifted copy: large error without alignment, none with SE(2) alignment.
	auto poses = skidloc::io::readTum(gt);
	const Eigen::Isometry3d T =
	    Eigen::Translation3d(1.0, -0.5, 0) * Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ());
	{
		skidloc::io::TumWriter w((dir / "moved.tum").string());
		for (auto p : poses)
		{
			p.position = T * p.position;
			p.orientation = Eigen::Quaterniond(T.linear()) * p.orientation;
			w.write(p);
		}
		w.commit();
	}
	EXPECT_GT(evalJson(gt, dir / "moved.tum")["estimates"][0]["ate"]["rmse"].get<double>(), 0.5);
	EXPECT_NEAR(
	    evalJson(gt, dir / "moved.tum", "--align se2")["estimates"][0]["ate"]["rmse"].get<double>(),
	    0.0, 1e-4);
	EXPECT_NEAR(
	    evalJson(gt, dir / "moved.tum", "--align se3")["estimates"][0]["ate"]["rmse"].get<double>(),
	    0.0, 1e-4);
	// Slips and S with the truth, and the plots.
	ASSERT_EQ(replay(kFig8 + ".rawlog", dir / "run", "").exit_code, 0);
	const auto j = evalJson(
	    gt, dir / "run" / "trajectory.tum",
	    "--truth " + quote(kFig8 + ".truth.csv") + " --plot " + quote((dir / "plots").string()));
	const auto& e = j["estimates"][0];
	EXPECT_LT(e["slip_rmse"]["left"].get<double>(), 0.1);
	EXPECT_LT(e["s_rmse"].get<double>(), 0.05);
	EXPECT_GT(e["velocity_error"]["real_rmse"].get<double>(), 0.0);
	EXPECT_TRUE(std::isfinite(e["velocity_error"]["predicted_rmse"].get<double>()));
	for (const char* png : {"xy.png", "slips.png", "s.png", "velocity_error.png"})
		EXPECT_GT(fs::file_size(dir / "plots" / png), 10000u) << png;
	// Bad input: one line naming the file.
	const auto bad = run(quote(SKIDLOC_EXE) + " eval --gt /nonexistent/gt.tum --est " + quote(gt));
	EXPECT_NE(bad.exit_code, 0);
	EXPECT_NE(bad.err.find("/nonexistent/gt.tum"), std::string::npos);
}
