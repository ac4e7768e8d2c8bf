// MRPT's own apps on skidloc's odometry (issue 19): replay --mrpt-odometry writes an
// actions/sensory-frames rawlog whose increments are skidloc's trajectory, with the filter's
// covariance; icp-slam runs headless on it.

#include "../common/test_utils.h"

#include <skidloc/io/rawlog_reader.h>
#include <skidloc/mrpt/CObservationSkidSteerState.h>

#include <mrpt/maps/CSimpleMap.h>
#include <mrpt/math/wrap2pi.h>
#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CActionRobotMovement2D.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/poses/CPose3DPDF.h>
#include <mrpt/poses/CPosePDFGaussian.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

using namespace skidloc;
using namespace skidloc::test;
namespace fs = std::filesystem;
using json = nlohmann::json;

namespace
{
const std::string kSrc = SKIDLOC_SOURCE_DIR;
const std::string kExe = quote(SKIDLOC_EXE);

struct Frame
{
	double t;
	mrpt::poses::CPosePDFGaussian change;
	std::size_t observations, actions;
};

std::vector<Frame> readFrames(const std::string& file)
{
	std::vector<Frame> frames;
	io::RawlogReader in(file);
	bool expect_action = true;
	while (auto obj = in.next())
	{
		if (auto acts = std::dynamic_pointer_cast<mrpt::obs::CActionCollection>(obj))
		{
			EXPECT_TRUE(expect_action) << "two action collections in a row";
			auto a = acts->getBestMovementEstimation();
			EXPECT_TRUE(a);
			Frame f{mrpt::Clock::toDouble(a->timestamp), {}, 0, acts->size()};
			a->poseChange->getMean(f.change.mean);
			const auto g =
			    std::dynamic_pointer_cast<mrpt::poses::CPosePDFGaussian>(a->poseChange.get_ptr());
			EXPECT_TRUE(g) << "a Gaussian pose change";
			if (g) f.change.cov = g->cov;
			frames.push_back(f);
			expect_action = false;
		}
		else if (auto sf = std::dynamic_pointer_cast<mrpt::obs::CSensoryFrame>(obj))
		{
			EXPECT_FALSE(expect_action) << "a sensory frame without its action";
			if (!frames.empty()) frames.back().observations = sf->size();
			expect_action = true;
		}
		else
			ADD_FAILURE() << "not an actions/sensory-frames object: "
			              << obj->GetRuntimeClass()->className;
	}
	return frames;
}

/** The estimates of a run: time → planar pose and (x, y, yaw) covariance. */
struct Estimate
{
	mrpt::poses::CPose2D pose;
	Eigen::Matrix3d cov;
};
std::map<double, Estimate> readEstimates(const std::string& estimates_rawlog)
{
	std::map<double, Estimate> m;
	io::RawlogReader in(estimates_rawlog);
	while (auto obj = in.next())
		if (auto s = std::dynamic_pointer_cast<CObservationSkidSteerState>(obj))
		{
			Estimate e{{s->position.x, s->position.y, s->yaw}, {}};
			const int k[3] = {0, 1, 5};
			for (int i = 0; i < 3; ++i)
				for (int j = 0; j < 3; ++j) e.cov(i, j) = s->covariance(k[i], k[j]);
			m.emplace(mrpt::Clock::toDouble(s->timestamp), e);
		}
	return m;
}

fs::path replayWithOdometry(const std::string& rawlog, const std::string& name,
                            const std::string& extra = "")
{
	const auto dir = freshDir(name);
	const auto r = run(kExe + " replay --quiet --no-map " + extra + " --rawlog " + quote(rawlog) +
	                   " --out " + quote((dir / "run").string()) + " --mrpt-odometry " +
	                   quote((dir / "odometry.rawlog").string()));
	EXPECT_EQ(r.exit_code, 0) << r.output;
	return dir;
}
}  // namespace

TEST(MrptOdometry, OneActionPerFrameThatRawlogEditReads)
{
	const auto dir = replayWithOdometry(kSrc + "/rawlogs/figure8.rawlog", "mrpt_odo_format");
	const auto frames = readFrames((dir / "odometry.rawlog").string());
	// figure8: the 3-D LiDAR at 1 Hz (32 scans) and the 2-D one at 5 Hz (156); one frame per
	// instant, so whole seconds hold both.
	ASSERT_GT(frames.size(), 150u);
	for (const auto& f : frames)
	{
		EXPECT_EQ(f.actions, 1u);
		EXPECT_GE(f.observations, 1u);
	}
	const auto r = run(quote(SKIDLOC_RAWLOG_EDIT) + " -i " +
	                   quote((dir / "odometry.rawlog").string()) + " --info");
	EXPECT_NE(r.output.find("Actions/SensoryFrame format       : Yes"), std::string::npos)
	    << r.output;
	EXPECT_NE(
	    r.output.find("Overall number of objects         : " + std::to_string(2 * frames.size())),
	    std::string::npos)
	    << r.output;
	EXPECT_NE(r.output.find("lidar2d"), std::string::npos) << r.output;
}

TEST(MrptOdometry, IncrementsComposeToTheTrajectoryWithTheFiltersCovariance)
{
	const auto dir = replayWithOdometry(kSrc + "/rawlogs/circle_sand.rawlog", "mrpt_odo_compose");
	const auto frames = readFrames((dir / "odometry.rawlog").string());
	const auto est = readEstimates((dir / "run" / "estimates.rawlog").string());
	ASSERT_FALSE(frames.empty());
	ASSERT_FALSE(est.empty());
	mrpt::poses::CPose2D p = est.begin()->second.pose;
	Estimate prev = est.begin()->second;
	std::size_t checked_cov = 0;
	double worst = 0;
	for (const auto& f : frames)
	{
		p = p + f.change.mean;
		// Frames are at scan times, which are IMU sample times here: an estimate is there.
		const auto it = est.find(f.t);
		ASSERT_NE(it, est.end()) << "no estimate at " << f.t;
		const auto& e = it->second;
		worst = std::max(worst, std::hypot(p.x() - e.pose.x(), p.y() - e.pose.y()));
		EXPECT_NEAR(mrpt::math::wrapToPi(p.phi() - e.pose.phi()), 0.0, 1e-6);
		// The covariance: the filter's growth over the frame in the previous frame's axes.
		const double c = std::cos(prev.pose.phi()), s = std::sin(prev.pose.phi());
		Eigen::Matrix3d J = Eigen::Matrix3d::Identity();
		J.topLeftCorner<2, 2>() << c, s, -s, c;
		const Eigen::Matrix3d want = J * (e.cov - prev.cov) * J.transpose();
		if (Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(want).eigenvalues().minCoeff() > 1e-8)
		{
			for (int i = 0; i < 3; ++i)
				for (int j = 0; j < 3; ++j)
					EXPECT_NEAR(f.change.cov(i, j), want(i, j), 1e-9 + 1e-6 * std::abs(want(i, j)));
			++checked_cov;
		}
		// Always a valid Gaussian for apps that sample it.
		EXPECT_GT(
		    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(Eigen::Matrix3d(f.change.cov.asEigen()))
		        .eigenvalues()
		        .minCoeff(),
		    0.0);
		prev = e;
	}
	EXPECT_LT(worst, 1e-3) << "composed increments against the trajectory [m]";
	EXPECT_GT(checked_cov, frames.size() / 2);
}

TEST(MrptOdometry, WithoutRangeObservationsTheOdometryAloneAndAWarning)
{
	const auto dir = freshDir("mrpt_odo_norange");
	// The calibration scenario has no LiDAR.
	ASSERT_EQ(run(kExe + " sim --quiet --scenario calibration --seed 3 --out " +
	              quote((dir / "x.rawlog").string()))
	              .exit_code,
	          0);
	const auto r =
	    run(kExe + " replay --quiet --no-map --rawlog " + quote((dir / "x.rawlog").string()) +
	        " --out " + quote((dir / "run").string()) + " --mrpt-odometry " +
	        quote((dir / "odometry.rawlog").string()));
	ASSERT_EQ(r.exit_code, 0) << r.output;
	EXPECT_NE(r.err.find("has no range observations"), std::string::npos) << r.err;
	const auto frames = readFrames((dir / "odometry.rawlog").string());
	const auto est = readEstimates((dir / "run" / "estimates.rawlog").string());
	ASSERT_FALSE(est.empty());
	// A frame every 0.2 s over the estimates (60 s less the static alignment).
	const double span = est.rbegin()->first - est.begin()->first;
	EXPECT_GT(span, 55.0);
	EXPECT_NEAR(static_cast<double>(frames.size()), span / 0.2 + 1, 2.0);
	for (const auto& f : frames) EXPECT_EQ(f.observations, 0u);
}

TEST(MrptOdometry, APipelineWithoutTheEstimateFilesGivesTheSameOdometry)
{
	// The odometry rawlog is made from the estimates as the run hands them over, not from
	// estimates.rawlog: a `pipeline:` list without the stage that writes that file gives the
	// same bytes (it was an error while the file was read back).
	const auto dir = freshDir("mrpt_odo_nofiles");
	const std::string rawlog = kSrc + "/rawlogs/circle_sand.rawlog";
	std::string odometry[2];
	for (int files = 0; files < 2; ++files)
	{
		const auto sub = dir / (files ? "with" : "without");
		fs::create_directories(sub);
		std::ofstream(sub / "c.yaml")
		    << "robot: " << kSrc << "/config/robot.yaml\n"
		    << "pipeline: [{class_name: skidloc::SlideMonitorStage}"
		    << (files ? ", {class_name: skidloc::EstimateFilesStage}" : "") << "]\n";
		const auto r =
		    run(kExe + " replay --quiet --no-map --rawlog " + quote(rawlog) + " --config " +
		        quote((sub / "c.yaml").string()) + " --out " + quote((sub / "run").string()) +
		        " --mrpt-odometry " + quote((sub / "odometry.rawlog").string()));
		ASSERT_EQ(r.exit_code, 0) << r.output;
		EXPECT_EQ(fs::exists(sub / "run" / "estimates.rawlog"), files == 1);
		EXPECT_GT(readFrames((sub / "odometry.rawlog").string()).size(), 100u);
		odometry[files] = slurp(sub / "odometry.rawlog");
	}
	EXPECT_TRUE(odometry[0] == odometry[1])
	    << odometry[0].size() << " bytes without the estimate files, " << odometry[1].size()
	    << " with them";
}

TEST(MrptOdometry, AMapThatCannotBeMadeIsTheRunsErrorInItsSummary)
{
	// The files are made when the data ends, inside the run: a --map-poses trajectory of one
	// pose is the run's one-line error, in its summary.json (written, status "error"), and
	// no simple map is left under its name.
	const auto dir = freshDir("mrpt_simplemap_one_pose");
	const std::string base = kSrc + "/rawlogs/figure8";
	{
		std::ifstream gt(base + ".gt.tum");
		std::ofstream one(dir / "one.tum");
		for (std::string line; std::getline(gt, line);)
			if (!line.empty() && line[0] != '#')
			{
				one << line << "\n";
				break;
			}
	}
	const auto r = run(kExe + " replay --quiet --no-map --rawlog " + quote(base + ".rawlog") +
	                   " --map-poses " + quote((dir / "one.tum").string()) + " --out " +
	                   quote((dir / "run").string()) + " --mrpt-simplemap " +
	                   quote((dir / "x.simplemap").string()));
	EXPECT_EQ(r.exit_code, 1) << r.output;
	const std::string what = (dir / "one.tum").string() + ": fewer than 2 poses to map with";
	EXPECT_NE(r.err.find(what), std::string::npos) << r.err;
	EXPECT_FALSE(fs::exists(dir / "x.simplemap"));
	const auto s = nlohmann::json::parse(slurp(dir / "run" / "summary.json"));
	EXPECT_EQ(s["status"], "error");
	EXPECT_NE(s["error"].get<std::string>().find(what), std::string::npos) << s["error"];
	EXPECT_TRUE(fs::exists(dir / "run" / "trajectory.tum"));  // the other outputs are kept
}

TEST(MrptOdometry, SimpleMapAtTheGroundTruthPoses)
{
	const auto dir = freshDir("mrpt_simplemap");
	const std::string base = kSrc + "/rawlogs/figure8";
	const auto r =
	    run(kExe + " replay --quiet --no-map --rawlog " + quote(base + ".rawlog") +
	        " --map-poses " + quote(base + ".gt.tum") + " --out " + quote((dir / "run").string()) +
	        " --mrpt-simplemap " + quote((dir / "gt.simplemap").string()));
	ASSERT_EQ(r.exit_code, 0) << r.output;
	mrpt::maps::CSimpleMap map;
	ASSERT_TRUE(map.loadFromFile((dir / "gt.simplemap").string()));
	// Every scan time of the ground truth's span: the 2-D LiDAR's 156 (the 3-D one's 32 are at
	// the same whole seconds).
	EXPECT_GE(map.size(), 150u);
	// A keyframe's pose is the ground truth's at its time.
	std::map<double, mrpt::poses::CPose2D> gt;
	{
		std::ifstream in(base + ".gt.tum");
		for (std::string line; std::getline(in, line);)
		{
			if (line.empty() || line[0] == '#') continue;
			std::istringstream l(line);
			double t, x, y, z, qx, qy, qz, qw;
			l >> t >> x >> y >> z >> qx >> qy >> qz >> qw;
			gt[t] = mrpt::poses::CPose2D(x, y, 2 * std::atan2(qz, qw));
		}
	}
	std::size_t checked = 0;
	for (std::size_t i = 0; i < map.size(); ++i)
	{
		const auto& [pose, sf] = map.get(i);
		ASSERT_TRUE(sf && sf->size() >= 1);
		const double t = mrpt::Clock::toDouble((*sf->begin())->timestamp);
		const auto it = gt.find(t);  // ground truth at 30 Hz: every whole second is a sample
		if (it == gt.end()) continue;
		const auto p = pose->getMeanVal();
		EXPECT_NEAR(p.x(), it->second.x(), 1e-6);
		EXPECT_NEAR(p.y(), it->second.y(), 1e-6);
		++checked;
	}
	EXPECT_GE(checked, 25u);
}

TEST(MrptOdometry, IcpSlamPfLocalizationAndRbpfSlamRunHeadlessOnItAndOnTheWheelOdometry)
{
	const auto dir = freshDir("mrpt_icp_slam");
	// pf-localization's map: the scans of another run of the same world at its ground truth.
	ASSERT_EQ(run(kExe + " sim --quiet --scenario figure8 --seed 77 --out " +
	              quote((dir / "map.rawlog").string()))
	              .exit_code,
	          0);
	const auto r =
	    run("bash " + quote(kSrc + "/scripts/mrpt_apps.sh") + " " +
	        quote(kSrc + "/rawlogs/figure8.rawlog") + " " + quote((dir / "out").string()) +
	        " --json --rbpf --pf " + quote((dir / "map.rawlog").string()));
	ASSERT_EQ(r.exit_code, 0) << r.output;
	const auto j = json::parse(r.output.substr(r.output.find('{')));
	std::map<std::string, double> ate;
	for (const auto& e : j["estimates"]) ate[e["name"]] = e["ate"]["rmse"].get<double>();
	ASSERT_EQ(ate.size(), 8u) << j.dump(2);
	// The planar apps read the planar scanner alone: figure8 also has 3-D clouds, whose
	// ground hits pull 2-D ICP back towards earlier frames (docs/results.md: MRPT's apps).
	const auto apps = dir / "out" / "corrected.lidar2d.rawlog";
	ASSERT_TRUE(fs::exists(apps));
	std::size_t scans = 0;
	{
		io::RawlogReader in(apps.string());
		while (auto obj = in.next())
			if (auto sf = std::dynamic_pointer_cast<mrpt::obs::CSensoryFrame>(obj))
				for (const auto& o : *sf)
				{
					EXPECT_EQ(o->sensorLabel, "lidar2d");
					EXPECT_TRUE(IS_CLASS(*o, mrpt::obs::CObservation2DRangeScan));
					++scans;
				}
	}
	EXPECT_GE(scans, 100u);
	// icp-slam's path exists for every frame, and with the 2-D LiDAR it is centimetre-good on
	// either odometry; the raw wheel odometry alone is not.
	EXPECT_GT(
	    fs::file_size(dir / "out" / "icp_corrected" / "LOG_ICP-SLAM" / "log_estimated_path.txt"),
	    1000u);
	EXPECT_LT(ate["icp-slam_on_skidloc"], 0.05);
	EXPECT_LT(ate["icp-slam_on_wheels"], 0.05);
	EXPECT_GT(ate["wheel_odometry"], 0.2);
	EXPECT_LT(ate["skidloc"], 0.05);
	// The particle filters move their particles with each action's PDF: skidloc's keeps them
	// in the map (docs/results.md: about 1-2 cm), the wheels' drift (their odometry is 4 % off).
	EXPECT_LT(ate["pf-localization_on_skidloc"], 0.1);
	EXPECT_LT(ate["pf-localization_on_skidloc"], 0.5 * ate["pf-localization_on_wheels"]);
	EXPECT_GT(
	    fs::file_size(dir / "out" / "rbpf_corrected" / "LOG_RBPF-SLAM" / "log_estimated_path.txt"),
	    1000u);
	EXPECT_LT(ate["rbpf-slam_on_skidloc"], 0.05);
	EXPECT_LT(ate["rbpf-slam_on_skidloc"], ate["rbpf-slam_on_wheels"]);
}

TEST(MrptOdometry, TheScriptNamesAScanLabelTheDataDoesNotHave)
{
	const auto dir = freshDir("mrpt_apps_scans");
	const auto r = run("bash " + quote(kSrc + "/scripts/mrpt_apps.sh") + " " +
	                   quote(kSrc + "/rawlogs/figure8.rawlog") + " " +
	                   quote((dir / "out").string()) + " --scans lidar2d,sonar");
	EXPECT_EQ(r.exit_code, 1) << r.output;
	EXPECT_NE(r.output.find("--scans sonar:"), std::string::npos) << r.output;
	EXPECT_NE(r.output.find("it has: lidar lidar2d"), std::string::npos) << r.output;
	EXPECT_FALSE(fs::exists(dir / "out" / "icp_corrected")) << "nothing run after the error";
}

TEST(MrptOdometry, TheScriptsOneSensorOfTwoGivesFramesOfItsScansAloneAndIcpSlamRuns)
{
	// circle_sand has a 3-D cloud (`lidar`) and the planar scanner (`lidar2d`) at other times.
	// `--scans lidar` once removed lidar2d from the odometry rawlog and left its frames empty,
	// on which icp-slam asserts (issue 34): now the other sensor leaves the input first, so
	// every frame holds a scan of the chosen one, and the estimates are those of the full data.
	const auto dir = freshDir("mrpt_apps_one_of_two");
	const auto r = run("bash " + quote(kSrc + "/scripts/mrpt_apps.sh") + " " +
	                   quote(kSrc + "/rawlogs/circle_sand.rawlog") + " " +
	                   quote((dir / "out").string()) + " --scans lidar --json");
	ASSERT_EQ(r.exit_code, 0) << r.output;
	const auto j = json::parse(r.output.substr(r.output.find('{')));
	ASSERT_EQ(j["estimates"].size(), 4u) << j.dump(2);
	for (const char* kind : {"corrected", "wheels"})
	{
		const auto apps = dir / "out" / (std::string(kind) + ".lidar.rawlog");
		ASSERT_TRUE(fs::exists(apps)) << apps;
		std::size_t frames = 0;
		io::RawlogReader in(apps.string());
		while (auto obj = in.next())
			if (auto sf = std::dynamic_pointer_cast<mrpt::obs::CSensoryFrame>(obj))
			{
				++frames;
				EXPECT_GT(sf->size(), 0u) << kind << ": frame " << frames << " is empty";
				for (const auto& o : *sf) EXPECT_EQ(o->sensorLabel, "lidar");
			}
		EXPECT_GE(frames, 20u) << kind;
		EXPECT_GT(fs::file_size(dir / "out" / ("icp_" + std::string(kind)) / "LOG_ICP-SLAM" /
		                        "log_estimated_path.txt"),
		          100u);
	}
	ASSERT_EQ(run(kExe + " replay --quiet --no-map --rawlog " +
	              quote(kSrc + "/rawlogs/circle_sand.rawlog") + " --out " +
	              quote((dir / "full").string()))
	              .exit_code,
	          0);
	EXPECT_EQ(slurp(dir / "full" / "trajectory.tum"),
	          slurp(dir / "out" / "corrected" / "trajectory.tum"));
}
