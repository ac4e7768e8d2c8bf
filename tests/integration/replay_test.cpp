// `skidloc replay` end to end: the real executable on MRPT's SENA dataset, on rawlogs written
// here, and on each kind of bad input.

#include "../common/test_utils.h"

#include <skidloc/io/robot_config.h>
#include <skidloc/io/tum_writer.h>
#include <skidloc/kinematics/skid_steer_motion.h>
#include <skidloc/mrpt/CActionSkidSteerMovement.h>
#include <skidloc/mrpt/register.h>

#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CActionRobotMovement2D.h>
#include <mrpt/obs/CObservationComment.h>
#include <mrpt/obs/CObservationIMU.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/obs/CRawlog.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/poses/CPose2D.h>
#include <mrpt/serialization/CArchive.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

using namespace skidloc::test;
using nlohmann::json;
namespace fs = std::filesystem;

namespace
{
const std::string kSena =
    "/usr/share/mrpt/datasets/2006-01ENE-21-SENA_Telecom Faculty_one_loop_only.rawlog";
const std::string kRobot = std::string(SKIDLOC_SOURCE_DIR) + "/config/robot.yaml";

/** These tests are about the replay machinery on wheel-only data: they use WheelOdometry
 *  unless they choose an estimator themselves (the default config's EKF would fall back to it,
 *  with a warning). */
CommandResult replay(const std::string& rawlog, const fs::path& out, std::string extra = "")
{
	if (extra.find("--estimator") == std::string::npos &&
	    extra.find("--config") == std::string::npos)
		extra += " --estimator skidloc::WheelOdometry";
	return run(quote(SKIDLOC_EXE) + " replay --quiet --rawlog " + quote(rawlog) + " --out " +
	           quote(out.string()) + " " + extra);
}

json summaryOf(const fs::path& out)
{
	return json::parse(slurp(out / "summary.json"));
}

/** Lines on stderr (the error contract: exactly one). */
int lines(const std::string& s)
{
	return static_cast<int>(std::count(s.begin(), s.end(), '\n'));
}

/** Constant 80/40 rpm drive as absolute encoder ticks, observations-only format. */
std::vector<mrpt::serialization::CSerializable::Ptr> encoderDrive(
    const skidloc::io::RobotConfig& robot, double seconds, double rate_hz)
{
	const double wl = 80 * 2 * M_PI / 60, wr = 40 * 2 * M_PI / 60;
	std::vector<mrpt::serialization::CSerializable::Ptr> objs;
	const int n = static_cast<int>(seconds * rate_hz);
	for (int k = 0; k <= n; ++k)
	{
		const double t = 1.7e9 + k / rate_hz;
		auto o = mrpt::obs::CObservationOdometry::Create();
		o->timestamp = mrpt::Clock::fromDouble(t);
		o->sensorLabel = "wheels";
		o->hasEncodersInfo = true;
		const double rev_l = wl * (k / rate_hz) / (2 * M_PI),
		             rev_r = wr * (k / rate_hz) / (2 * M_PI);
		o->encoderLeftTicks =
		    static_cast<int32_t>(std::lround(rev_l * robot.encoder_ticks_per_rev));
		o->encoderRightTicks =
		    static_cast<int32_t>(std::lround(rev_r * robot.encoder_ticks_per_rev));
		objs.push_back(o);
	}
	return objs;
}

std::vector<mrpt::serialization::CSerializable::Ptr> actionDrive(
    const skidloc::io::RobotConfig& robot, double seconds, double rate_hz)
{
	const double wl = 80 * 2 * M_PI / 60, wr = 40 * 2 * M_PI / 60;
	std::vector<mrpt::serialization::CSerializable::Ptr> objs;
	const int n = static_cast<int>(seconds * rate_hz);
	for (int k = 1; k <= n; ++k)
	{
		auto a = skidloc::CActionSkidSteerMovement::Create();
		a->timestamp = mrpt::Clock::fromDouble(1.7e9 + k / rate_hz);
		a->dt = 1 / rate_hz;
		a->omega_left = wl;
		a->omega_right = wr;
		a->geometry = robot.geometry();
		auto acts = mrpt::obs::CActionCollection::Create();
		acts->insert(*a);
		auto sf = mrpt::obs::CSensoryFrame::Create();
		auto c = mrpt::obs::CObservationComment::Create();
		c->timestamp = a->timestamp;
		c->text = "frame " + std::to_string(k);
		sf->insert(c);
		objs.push_back(acts);
		objs.push_back(sf);
	}
	return objs;
}

/** Where the skid-steer model puts the robot after `seconds` at 80/40 rpm. */
Eigen::Vector3d expectedPose(const skidloc::io::RobotConfig& robot, double seconds)
{
	const double wl = 80 * 2 * M_PI / 60, wr = 40 * 2 * M_PI / 60;
	return skidloc::kinematics::skidSteerIncrement(robot.geometry(), {wl, wr, 0, 0}, seconds, {})
	    .delta;
}

class Replay : public ::testing::Test
{
protected:
	void SetUp() override { skidloc::registerAllClasses_skidloc_mrpt(); }
	skidloc::io::RobotConfig robot_ = skidloc::io::RobotConfig::load(kRobot);
};
}  // namespace

TEST_F(Replay, SenaDatasetMatchesMrptOdometryComposition)
{
	ASSERT_TRUE(fs::exists(kSena)) << "install Debian's mrpt-common";
	const auto out = freshDir("sena");
	const auto r = replay(kSena, out);
	ASSERT_EQ(r.exit_code, 0) << r.output;
	const json s = summaryOf(out);
	EXPECT_EQ(s["status"], "ok");
	EXPECT_EQ(s["objects_read"], 449);  // rawlog-edit --info: 449 objects
	EXPECT_EQ(s["samples"]["odometry_increments"], 224);
	EXPECT_EQ(s["poses_written"], 224);
	EXPECT_NEAR(s["duration"].get<double>(), 59.07, 0.01);

	// Independent reference: compose every CActionRobotMovement2D with MRPT's CPose2D.
	mrpt::io::CFileGZInputStream f(kSena);
	auto arch = mrpt::serialization::archiveFrom(f);
	mrpt::obs::CActionCollection::Ptr acts;
	mrpt::obs::CSensoryFrame::Ptr sf;
	mrpt::obs::CObservation::Ptr obs;
	size_t entry = 0;
	mrpt::poses::CPose2D ref;
	while (mrpt::obs::CRawlog::getActionObservationPairOrObservation(arch, acts, sf, obs, entry))
		if (acts)
			if (auto m = acts->getBestMovementEstimation()) ref = ref + m->poseChange->getMeanVal();
	const auto traj = skidloc::io::readTum((out / "trajectory.tum").string());
	ASSERT_EQ(traj.size(), 224u);
	EXPECT_NEAR(traj.back().position.x(), ref.x(), 1e-5);
	EXPECT_NEAR(traj.back().position.y(), ref.y(), 1e-5);
	EXPECT_GT(std::hypot(ref.x(), ref.y()), 1.0) << "the robot really moved";
	for (size_t i = 1; i < traj.size(); ++i) EXPECT_GE(traj[i].t, traj[i - 1].t);
}

TEST_F(Replay, EncoderTicksObservationsOnlyFormat)
{
	const auto dir = freshDir("encoders");
	for (bool gz : {false, true})
	{
		const std::string file = (dir / (gz ? "enc.rawlog.gz" : "enc.rawlog")).string();
		writeRawlog(file, encoderDrive(robot_, 10.0, 50.0), gz);
		const auto out = dir / (gz ? "out_gz" : "out");
		const auto r = replay(file, out);
		ASSERT_EQ(r.exit_code, 0) << r.output;
		const json s = summaryOf(out);
		EXPECT_EQ(s["samples"]["wheel_speeds"], 500);
		const auto traj = skidloc::io::readTum((out / "trajectory.tum").string());
		ASSERT_EQ(traj.size(), 500u);
		const Eigen::Vector3d e = expectedPose(robot_, 10.0);
		// Tick quantisation (500 ticks/rev) limits agreement to about a centimetre.
		EXPECT_NEAR(traj.back().position.x(), e.x(), 0.02);
		EXPECT_NEAR(traj.back().position.y(), e.y(), 0.02);
	}
}

TEST_F(Replay, SkidSteerActionsInActionSensoryFrameFormat)
{
	const auto dir = freshDir("actions");
	const std::string file = (dir / "act.rawlog").string();
	writeRawlog(file, actionDrive(robot_, 10.0, 20.0), true);
	const auto r = replay(file, dir / "out");
	ASSERT_EQ(r.exit_code, 0) << r.output;
	EXPECT_EQ(summaryOf(dir / "out")["samples"]["wheel_speeds"], 200);
	const auto traj = skidloc::io::readTum((dir / "out" / "trajectory.tum").string());
	const Eigen::Vector3d e = expectedPose(robot_, 10.0);
	EXPECT_NEAR(traj.back().position.x(), e.x(), 1e-5);  // no quantisation here
	EXPECT_NEAR(traj.back().position.y(), e.y(), 1e-5);
}

TEST_F(Replay, MissingRawlog)
{
	const auto out = freshDir("missing");
	const auto r = replay("/nonexistent/x.rawlog", out);
	EXPECT_NE(r.exit_code, 0);
	EXPECT_EQ(lines(r.err), 1) << r.err;
	EXPECT_NE(r.err.find("/nonexistent/x.rawlog"), std::string::npos) << r.err;
	EXPECT_NE(r.err.find("not found"), std::string::npos) << r.err;
}

TEST_F(Replay, TruncatedRawlogKeepsWhatWasProcessed)
{
	const auto dir = freshDir("truncated");
	const std::string file = (dir / "t.rawlog").string();
	writeRawlog(file, encoderDrive(robot_, 4.0, 50.0), false);
	fs::resize_file(file, fs::file_size(file) * 6 / 10 + 3);  // cut inside an object
	const auto r = replay(file, dir / "out");
	EXPECT_NE(r.exit_code, 0);
	EXPECT_EQ(lines(r.err), 1) << r.err;
	EXPECT_NE(r.err.find(": truncated rawlog: object #"), std::string::npos) << r.err;
	EXPECT_NE(r.err.find("object #"), std::string::npos) << r.err;
	const json s = summaryOf(dir / "out");
	EXPECT_EQ(s["status"], "error");
	EXPECT_GT(s["poses_written"].get<int>(), 50);
	const auto traj = skidloc::io::readTum((dir / "out" / "trajectory.tum").string());
	EXPECT_EQ(traj.size(), s["poses_written"].get<size_t>());
}

TEST_F(Replay, CorruptRawlogNamesTheObjectIndex)
{
	const auto dir = freshDir("corrupt");
	const std::string file = (dir / "c.rawlog").string();
	writeRawlog(file, encoderDrive(robot_, 2.0, 50.0), false);
	std::string bytes = slurp(file);
	// Overwrite the class name of one object in the middle: it can no longer be parsed.
	const auto pos = bytes.find("CObservationOdometry", bytes.size() / 2);
	ASSERT_NE(pos, std::string::npos);
	for (size_t i = 0; i < 20; ++i) bytes[pos + i] = '\xff';
	std::ofstream(file, std::ios::binary) << bytes;
	const auto r = replay(file, dir / "out");
	EXPECT_NE(r.exit_code, 0);
	EXPECT_EQ(lines(r.err), 1) << r.err;
	EXPECT_NE(r.err.find(file + ": object #"), std::string::npos) << r.err;
	EXPECT_EQ(summaryOf(dir / "out")["status"], "error");

	// A garbled serialization version byte (it follows the class name) inside the data.
	writeRawlog(file, encoderDrive(robot_, 2.0, 50.0), false);
	bytes = slurp(file);
	const std::string name = "mrpt::obs::CObservationOdometry";
	const auto at = bytes.find(name, bytes.size() / 2);
	ASSERT_NE(at, std::string::npos);
	bytes[at + name.size()] = '\x7e';
	std::ofstream(file, std::ios::binary) << bytes;
	const auto r2 = replay(file, dir / "out2");
	EXPECT_NE(r2.exit_code, 0);
	EXPECT_EQ(lines(r2.err), 1) << r2.err;
	EXPECT_NE(r2.err.find(file + ": corrupt rawlog at object #"), std::string::npos) << r2.err;
	const json s2 = summaryOf(dir / "out2");
	EXPECT_EQ(s2["status"], "error");
	EXPECT_GT(s2["poses_written"].get<int>(), 20) << "what came before is kept";
}

TEST_F(Replay, UnregisteredClassIsNamedWithPluginsHint)
{
	const auto dir = freshDir("unregistered");
	const std::string file = (dir / "u.rawlog").string();
	writeRawlog(file, actionDrive(robot_, 1.0, 20.0), false);
	std::string bytes = slurp(file);
	// Same length, a class nobody registers (MRPT also matches by the bare class name, so
	// the class part is what must differ).
	const std::string from = "skidloc::CActionSkidSteerMovement",
	                  to = "skidloc::CActionSkidSteerMovemenX";
	for (size_t p = bytes.find(from); p != std::string::npos; p = bytes.find(from, p + 1))
		bytes.replace(p, from.size(), to);
	std::ofstream(file, std::ios::binary) << bytes;
	const auto r = replay(file, dir / "out");
	EXPECT_NE(r.exit_code, 0);
	EXPECT_EQ(lines(r.err), 1) << r.err;
	EXPECT_NE(r.err.find("CActionSkidSteerMovemenX"), std::string::npos) << r.err;
	EXPECT_NE(r.err.find("--plugins"), std::string::npos) << r.err;
}

TEST_F(Replay, NoMotionSource)
{
	const auto dir = freshDir("nomotion");
	const std::string file = (dir / "imu.rawlog").string();
	std::vector<mrpt::serialization::CSerializable::Ptr> objs;
	for (int k = 0; k < 10; ++k)
	{
		auto imu = mrpt::obs::CObservationIMU::Create();
		imu->timestamp = mrpt::Clock::fromDouble(1.7e9 + k * 0.008);
		imu->set(mrpt::obs::IMU_Z_ACC, 9.81);
		objs.push_back(imu);
	}
	writeRawlog(file, objs);
	const auto r = replay(file, dir / "out");
	EXPECT_NE(r.exit_code, 0);
	EXPECT_EQ(lines(r.err), 1) << r.err;
	EXPECT_NE(r.err.find("no motion source"), std::string::npos) << r.err;
	EXPECT_EQ(summaryOf(dir / "out")["status"], "error");
}

TEST_F(Replay, NonFiniteAndBackwardSamplesAreSkippedAndCounted)
{
	const auto dir = freshDir("badsamples");
	const std::string file = (dir / "b.rawlog").string();
	auto objs = encoderDrive(robot_, 2.0, 50.0);  // 101 readings → 100 intervals
	// One NaN odometry pose, one reading stamped in the past, one repeated timestamp.
	auto nan_obs = mrpt::obs::CObservationOdometry::Create();
	nan_obs->timestamp = mrpt::Clock::fromDouble(1.7e9 + 0.5);
	nan_obs->odometry = mrpt::poses::CPose2D(std::nan(""), 0, 0);
	objs.insert(objs.begin() + 30, nan_obs);
	auto past = std::dynamic_pointer_cast<mrpt::obs::CObservationOdometry>(
	    objs[10]->duplicateGetSmartPtr());
	objs.insert(objs.begin() + 60, past);
	auto same = std::dynamic_pointer_cast<mrpt::obs::CObservationOdometry>(
	    objs[70]->duplicateGetSmartPtr());
	objs.insert(objs.begin() + 71, same);
	writeRawlog(file, objs);
	const auto r = replay(file, dir / "out");
	ASSERT_EQ(r.exit_code, 0) << r.output;
	const json s = summaryOf(dir / "out");
	EXPECT_EQ(s["skipped"]["non_finite"], 1);
	EXPECT_EQ(s["skipped"]["non_positive_interval"], 2);
	EXPECT_EQ(s["skipped_total"], 3);
	EXPECT_EQ(s["samples"]["wheel_speeds"], 100);
	const auto traj = skidloc::io::readTum((dir / "out" / "trajectory.tum").string());
	for (const auto& p : traj) EXPECT_TRUE(p.position.allFinite());
	const Eigen::Vector3d e = expectedPose(robot_, 2.0);
	EXPECT_NEAR(traj.back().position.x(), e.x(), 0.02);
}

TEST_F(Replay, UnwritableOutputFolder)
{
	const auto dir = freshDir("unwritable");
	const std::string file = (dir / "e.rawlog").string();
	writeRawlog(file, encoderDrive(robot_, 1.0, 50.0));
	std::ofstream(dir / "a_file") << "x";
	const auto r = replay(file, dir / "a_file" / "out");
	EXPECT_NE(r.exit_code, 0);
	EXPECT_EQ(lines(r.err), 1) << r.err;
	EXPECT_NE(r.err.find("a_file/out"), std::string::npos) << r.err;
}

TEST_F(Replay, BadConfigIsOneLineNamingFileAndKey)
{
	const auto dir = freshDir("badconfig");
	const std::string file = (dir / "e.rawlog").string();
	writeRawlog(file, encoderDrive(robot_, 1.0, 50.0));
	const auto cfg = dir / "cfg.yaml";
	std::ofstream(cfg) << "robot: " << kRobot
	                   << "\nestimator:\n  class_name: skidloc::WheelOdometry\n"
	                   << "  params: {omega_rel: -1}\n";
	const auto r = replay(file, dir / "out", "--config " + quote(cfg.string()));
	EXPECT_NE(r.exit_code, 0);
	EXPECT_EQ(lines(r.err), 1) << r.err;
	EXPECT_NE(r.err.find("estimator.params.omega_rel"), std::string::npos) << r.err;
	EXPECT_NE(r.err.find(cfg.string()), std::string::npos) << r.err;

	const auto r2 = replay(file, dir / "out2", "--estimator acme::Nope");
	EXPECT_NE(r2.exit_code, 0);
	EXPECT_NE(r2.err.find("acme::Nope"), std::string::npos) << r2.err;
	EXPECT_NE(r2.err.find("--plugins"), std::string::npos) << r2.err;
}

TEST_F(Replay, PluginsOptionLoadsLibraries)
{
	const auto dir = freshDir("plugins");
	const std::string file = (dir / "e.rawlog").string();
	writeRawlog(file, encoderDrive(robot_, 1.0, 50.0));
	const auto lib = fs::path(SKIDLOC_BINARY_DIR) / "lib" / "libskidloc_mrpt.so";
	EXPECT_EQ(replay(file, dir / "ok", "--plugins " + quote(lib.string())).exit_code, 0);
	const auto r = replay(file, dir / "bad", "--plugins /nonexistent/libx.so");
	EXPECT_NE(r.exit_code, 0);
	EXPECT_EQ(lines(r.err), 1) << r.err;
	EXPECT_NE(r.err.find("/nonexistent/libx.so"), std::string::npos) << r.err;
}

TEST_F(Replay, EstimatorFromAnotherLibraryByClassName)
{
	const auto dir = freshDir("thirdparty");
	const std::string file = (dir / "e.rawlog").string();
	writeRawlog(file, encoderDrive(robot_, 2.0, 50.0));
	const auto cfg = dir / "cfg.yaml";
	std::ofstream(cfg) << "robot: " << kRobot
	                   << "\nestimator:\n  class_name: acme::ConstantVelocity\n"
	                   << "  params: {speed: 0.25}\nplugins: [" << SKIDLOC_EXAMPLE_PLUGIN << "]\n";
	const auto r = replay(file, dir / "out", "--config " + quote(cfg.string()));
	ASSERT_EQ(r.exit_code, 0) << r.output;
	EXPECT_EQ(summaryOf(dir / "out")["estimator"], "acme::ConstantVelocity");
	const auto traj = skidloc::io::readTum((dir / "out" / "trajectory.tum").string());
	ASSERT_EQ(traj.size(), 100u);
	EXPECT_NEAR(traj.back().position.x(), 0.25 * (2.0 - 0.02), 1e-6);  // its own motion

	// Without the plugin the class is unknown, and the error says how to get it.
	const auto r2 = replay(file, dir / "out2", "--estimator acme::ConstantVelocity");
	EXPECT_NE(r2.exit_code, 0);
	EXPECT_NE(r2.err.find("--plugins"), std::string::npos) << r2.err;
	// Given on the command line instead of the config.
	const auto r3 =
	    replay(file, dir / "out3",
	           "--estimator acme::ConstantVelocity --plugins " + quote(SKIDLOC_EXAMPLE_PLUGIN));
	EXPECT_EQ(r3.exit_code, 0) << r3.output;
}

// Issue 17: stages by class name from the config's `stages:` list; one from another library.
TEST_F(Replay, StageFromAnotherLibraryByClassName)
{
	const auto dir = freshDir("stage_plugin");
	const std::string file = (dir / "e.rawlog").string();
	writeRawlog(file, encoderDrive(robot_, 2.0, 50.0));
	const auto config = [&](const std::string& name, const std::string& stages)
	{
		const auto cfg = dir / (name + ".yaml");
		std::ofstream(cfg) << "robot: " << kRobot
		                   << "\nestimator: skidloc::WheelOdometry\nplugins: ["
		                   << SKIDLOC_EXAMPLE_STAGE << "]\nstages:\n"
		                   << stages;
		return "--config " + quote(cfg.string());
	};
	const auto r =
	    replay(file, dir / "out",
	           config("ok", "  - {class_name: acme::EstimateCounter, params: {file: n.txt}}\n"));
	ASSERT_EQ(r.exit_code, 0) << r.output;
	EXPECT_EQ(slurp(dir / "out" / "n.txt"), "100 0\n");  // every estimate, after the run
	EXPECT_EQ(summaryOf(dir / "out")["acme_counter"]["estimates"], 100);

	// A class that is not registered: one line naming the entry, the class and what exists.
	const auto bad = replay(file, dir / "out_bad",
	                        config("bad",
	                               "  - {class_name: acme::EstimateCounter}\n"
	                               "  - {class_name: acme::Nope}\n"));
	EXPECT_NE(bad.exit_code, 0);
	EXPECT_EQ(lines(bad.err), 1) << bad.err;
	EXPECT_NE(bad.err.find("stages[1].class_name"), std::string::npos) << bad.err;
	EXPECT_NE(bad.err.find("acme::Nope"), std::string::npos) << bad.err;
	EXPECT_NE(bad.err.find("acme::EstimateCounter"), std::string::npos) << bad.err;  // registered
	// A wrong parameter: the entry and the key.
	const auto key =
	    replay(file, dir / "out_key",
	           config("key", "  - {class_name: acme::EstimateCounter, params: {fle: x}}\n"));
	EXPECT_NE(key.exit_code, 0);
	EXPECT_EQ(lines(key.err), 1) << key.err;
	EXPECT_NE(key.err.find("stages[0].params.fle"), std::string::npos) << key.err;

	// A stage that throws mid-run: exit non-zero, one line naming it, the other outputs
	// committed and valid (the estimates up to there).
	const auto out = dir / "out_throw";
	const auto t =
	    replay(file, out,
	           config("throw", "  - {class_name: acme::EstimateCounter, params: {fail_at: 40}}\n"));
	EXPECT_NE(t.exit_code, 0);
	EXPECT_EQ(lines(t.err), 1) << t.err;
	EXPECT_NE(t.err.find("stage 'acme::EstimateCounter': the counter overflowed"),
	          std::string::npos)
	    << t.err;
	const auto s = summaryOf(out);
	EXPECT_EQ(s["status"], "error");
	const auto traj = skidloc::io::readTum((out / "trajectory.tum").string());
	EXPECT_GE(traj.size(), 40u);
	EXPECT_LT(traj.size(), 100u);
	EXPECT_EQ(s["poses_written"].get<std::size_t>(), traj.size());
}

// Issue 34: an entry names the library of its class (`plugin:`, as mp2p_icp's pipelines do),
// relative to the config's folder; no `plugins:` list or --plugins needed.
TEST_F(Replay, AStageEntryNamesItsOwnPlugin)
{
	const auto dir = freshDir("stage_entry_plugin");
	const std::string file = (dir / "e.rawlog").string();
	writeRawlog(file, encoderDrive(robot_, 2.0, 50.0));
	const auto config = [&](const std::string& name, const std::string& plugin)
	{
		const auto cfg = dir / (name + ".yaml");
		std::ofstream(cfg) << "robot: " << kRobot
		                   << "\nestimator: skidloc::WheelOdometry\nstages:\n"
		                   << "  - {class_name: acme::EstimateCounter, plugin: " << plugin
		                   << ", params: {file: n.txt}}\n";
		return "--config " + quote(cfg.string());
	};
	const auto relative = fs::relative(fs::path(SKIDLOC_EXAMPLE_STAGE), fs::absolute(dir)).string();
	ASSERT_FALSE(fs::path(relative).is_absolute());
	const auto r = replay(file, dir / "out", config("relative", relative));
	ASSERT_EQ(r.exit_code, 0) << r.output;
	EXPECT_EQ(slurp(dir / "out" / "n.txt"), "100 0\n");
	EXPECT_EQ(summaryOf(dir / "out")["acme_counter"]["estimates"], 100);
	// A plugin that is not there: one line naming it.
	const auto missing = replay(file, dir / "out_missing", config("missing", "no_such_lib.so"));
	EXPECT_NE(missing.exit_code, 0);
	EXPECT_EQ(lines(missing.err), 1) << missing.err;
	EXPECT_NE(missing.err.find("no_such_lib.so"), std::string::npos) << missing.err;
	EXPECT_NE(missing.err.find("stages[0].plugin"), std::string::npos) << missing.err;
	EXPECT_FALSE(fs::exists(dir / "out_missing")) << "a config error: nothing written";
}

TEST(ReplaySignals, SigintStopsCleanlyWithValidOutputs)
{
	const auto dir = freshDir("sigint");
	const std::string file = (dir / "long.rawlog").string();
	// 1,000,000 readings take a few seconds to replay: long enough to interrupt.
	ASSERT_EQ(run(quote(SKIDLOC_MAKE_RAWLOG) + " " + quote(file) + " 1000000").exit_code, 0);
	const auto out = dir / "out";
	const auto r =
	    run(quote(SKIDLOC_EXE) + " replay --quiet --rawlog " + quote(file) + " --out " +
	        quote(out.string()) +
	        // Interrupt while it replays: once its outputs exist (on a loaded machine the start,
	        // before the handler is installed, can take longer than a fixed delay), plus 0.3 s.
	        " & pid=$!; for i in $(seq 100); do ls " + quote(out.string()) +
	        "/trajectory.tum.tmp-* >/dev/null 2>&1 && break; sleep 0.05; done; sleep 0.3; "
	        "kill -INT $pid; wait $pid; echo rc=$?");
	EXPECT_NE(r.output.find("rc=0"), std::string::npos) << r.output;
	const json s = summaryOf(out);
	EXPECT_EQ(s["status"], "interrupted");
	const auto poses = s["poses_written"].get<size_t>();
	EXPECT_GT(poses, 0u);
	EXPECT_LT(poses, 999999u);
	EXPECT_EQ(skidloc::io::readTum((out / "trajectory.tum").string()).size(), poses);
	for (const auto& e : fs::directory_iterator(out))
		EXPECT_EQ(e.path().string().find(".tmp-"), std::string::npos)
		    << "left behind: " << e.path();
}

TEST(Cli, HelpAndVersion)
{
	const auto v = run(quote(SKIDLOC_EXE) + " --version");
	EXPECT_EQ(v.exit_code, 0);
	EXPECT_NE(v.output.find("skidloc 0."), std::string::npos);
	const auto h = run(quote(SKIDLOC_EXE) + " replay --help");
	EXPECT_EQ(h.exit_code, 0);
	EXPECT_NE(h.output.find("--rawlog"), std::string::npos);
	for (const char* cmd : {"replay", "sim", "stability", "fit", "eval"})
	{
		const auto r = run(quote(SKIDLOC_EXE) + " " + cmd + " --help");
		EXPECT_EQ(r.exit_code, 0) << cmd;
		EXPECT_NE(r.output.find("Usage:"), std::string::npos) << cmd;
	}
	const auto none = run(quote(SKIDLOC_EXE));
	EXPECT_NE(none.exit_code, 0);
	const auto bogus = run(quote(SKIDLOC_EXE) + " frobnicate");
	EXPECT_NE(bogus.exit_code, 0);
}
