// OccupancyMapper: transforms, pose interpolation, box worlds, files, bad input.

#include "../../common/test_utils.h"

#include <skidloc/io/errors.h>
#include <skidloc/mapping/map_quality.h>
#include <skidloc/mapping/occupancy_mapper.h>
#include <skidloc/mapping/pose_history.h>
#include <skidloc/mapping/range_points.h>

#include <mrpt/maps/CSimplePointsMap.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CObservationPointCloud.h>
#include <mrpt/poses/CPose3D.h>

#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <cmath>
#include <fstream>

namespace
{
namespace fs = std::filesystem;
using skidloc::mapping::MappingConfig;
using skidloc::mapping::OccupancyMapper;
using skidloc::mapping::PoseHistory;
using skidloc::mapping::StampedPose;

constexpr double kT0 = 1700000000.0;

StampedPose pose(double t, double x, double y, double yaw)
{
	StampedPose p;
	p.t = t;
	p.position = {x, y, 0};
	p.orientation = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ());
	return p;
}

mrpt::obs::CObservationPointCloud::Ptr cloud(double t, const std::vector<Eigen::Vector3f>& pts,
                                             const mrpt::poses::CPose3D& sensor)
{
	auto o = mrpt::obs::CObservationPointCloud::Create();
	o->timestamp = mrpt::Clock::fromDouble(t);
	o->sensorLabel = "lidar";
	o->sensorPose = sensor;
	auto m = mrpt::maps::CSimplePointsMap::Create();
	for (const auto& p : pts) m->insertPoint(p.x(), p.y(), p.z());
	o->pointcloud = m;
	return o;
}

std::unique_ptr<octomap::OcTree> readMap(const fs::path& p)
{
	auto t = std::make_unique<octomap::OcTree>(0.1);
	EXPECT_TRUE(t->readBinary(p.string())) << p;
	return t;
}

bool occupiedAt(const octomap::OcTree& t, const Eigen::Vector3d& p)
{
	const auto* n = t.search(p.x(), p.y(), p.z());
	return n && t.isNodeOccupied(n);
}

TEST(PoseHistory, InterpolatesPositionAndSlerpsYaw)
{
	PoseHistory h;
	h.push(pose(10.0, 0, 0, 0.0));
	h.push(pose(10.2, 1, 2, 0.4));
	EXPECT_FALSE(h.push(pose(10.2, 5, 5, 0)));  // not after the last: ignored
	const auto m = h.at(10.05);
	ASSERT_TRUE(m);
	EXPECT_NEAR(m->position.x(), 0.25, 1e-12);
	EXPECT_NEAR(m->position.y(), 0.5, 1e-12);
	const Eigen::Vector3d ypr = m->orientation.toRotationMatrix().eulerAngles(2, 1, 0);
	EXPECT_NEAR(ypr[0], 0.1, 1e-9);
	EXPECT_TRUE(h.at(10.2));
	EXPECT_FALSE(h.at(9.99));   // before the trajectory
	EXPECT_FALSE(h.at(10.21));  // after it
}

TEST(PoseHistory, ForgetsPosesOlderThanItsHorizon)
{
	PoseHistory h(1.0);
	for (int i = 0; i <= 30; ++i) h.push(pose(i * 0.1, i, 0, 0));
	EXPECT_NEAR(h.first(), 2.0, 1e-9);
	EXPECT_FALSE(h.at(1.5));
	EXPECT_TRUE(h.at(2.5));
}

class MapperTest : public ::testing::Test
{
protected:
	fs::path dir =
	    skidloc::test::freshDir(::testing::UnitTest::GetInstance()->current_test_info()->name());
	MappingConfig cfg;
};

TEST_F(MapperTest, RotatedOffsetSensorOnAMovingRobot)
{
	// Sensor 0.5 m ahead, 0.2 m left, 0.4 m up, turned 90° left; the robot moves from (2, 1)
	// at yaw 0 to (3, 1) at yaw 60° over 1 s. A point 3 m ahead of the sensor, seen at t0+0.5
	// (robot at (2.5, 1), yaw 30°), lies at robot·sensor·point.
	OccupancyMapper m(cfg, dir.string(), OccupancyMapper::WhenBehind::Wait);
	const mrpt::poses::CPose3D sensor(0.5, 0.2, 0.4, M_PI / 2, 0, 0);
	m.observe(cloud(kT0 + 0.5, {{3.0f, 0.0f, 0.0f}}, sensor));
	m.onPose(pose(kT0, 2, 1, 0));
	m.onPose(pose(kT0 + 1, 3, 1, M_PI / 3));
	m.finish();
	m.commit();

	const mrpt::poses::CPose3D robot(2.5, 1, 0, M_PI / 6, 0, 0);
	const auto w = robot + sensor + mrpt::poses::CPose3D(3, 0, 0, 0, 0, 0);
	const auto t = readMap(dir / "map.bt");
	EXPECT_TRUE(occupiedAt(*t, {w.x(), w.y(), w.z()}));
	const auto o = robot + sensor;  // the ray from the sensor to the point is free
	const Eigen::Vector3d mid =
	    (Eigen::Vector3d(o.x(), o.y(), o.z()) + Eigen::Vector3d(w.x(), w.y(), w.z())) / 2;
	const auto* n = t->search(mid.x(), mid.y(), mid.z());
	ASSERT_NE(n, nullptr);
	EXPECT_FALSE(t->isNodeOccupied(n));
	EXPECT_EQ(m.summary()["observations_inserted"], 1);
}

TEST_F(MapperTest, BoxWorldRecoversItsOccupiedVoxels)
{
	// A 1 m cube obstacle at x ∈ [2, 3], y ∈ [-0.5, 0.5], z ∈ [0, 1], seen from four robot
	// poses around it by a sensor sweeping its faces densely.
	cfg.resolution = 0.1;
	OccupancyMapper m(cfg, dir.string(), OccupancyMapper::WhenBehind::Wait);
	m.useStaticPose();
	const Eigen::Vector3d lo(2, -0.5, 0), hi(3, 0.5, 1);
	const auto inBox = [&](const Eigen::Vector3d& p)
	{ return (p.array() >= lo.array() - 1e-9).all() && (p.array() <= hi.array() + 1e-9).all(); };
	const Eigen::Vector3d centre = (lo + hi) / 2;
	int k = 0;
	for (const Eigen::Vector3d& s :
	     {Eigen::Vector3d(0, 0, 0.5), Eigen::Vector3d(5, 0, 0.5), Eigen::Vector3d(2.5, -2.5, 0.5),
	      Eigen::Vector3d(2.5, 2.5, 0.5)})
	{
		std::vector<Eigen::Vector3f> pts;
		for (double u = -0.6; u <= 0.6; u += 0.01)
			for (double v = -0.55; v <= 0.55; v += 0.01)
			{
				// March from s toward a point on the face plane until inside the box.
				Eigen::Vector3d d = centre - s + Eigen::Vector3d(0, 0, v);
				d += (std::abs(d.x()) > std::abs(d.y()) ? Eigen::Vector3d(0, u, 0)
				                                        : Eigen::Vector3d(u, 0, 0));
				d.normalize();
				for (double r = 0; r < 4; r += 0.001)
					if (inBox(s + r * d))
					{
						pts.push_back((r * d).cast<float>());
						break;
					}
			}
		m.observe(cloud(kT0 + k++, pts, mrpt::poses::CPose3D(s.x(), s.y(), s.z(), 0, 0, 0)));
	}
	m.finish();
	m.commit();
	const auto q = skidloc::mapping::evaluateMap(
	    (dir / "map.bt").string(), [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b)
	    { return (a.array() <= hi.array()).all() && (b.array() >= lo.array()).all(); });
	EXPECT_GT(q.occupied, 300u);             // four faces of 10 x 10 voxels, and their rims
	EXPECT_EQ(q.true_positive, q.occupied);  // nothing off the box
	EXPECT_GT(q.recall, 0.95);
}

TEST_F(MapperTest, WritesFilesOctomapToolsRead)
{
	cfg.snapshot_period = 1.0;
	{
		OccupancyMapper m(cfg, dir.string(), OccupancyMapper::WhenBehind::Wait);
		for (int k = 0; k < 4; ++k)
		{
			m.onPose(pose(kT0 + k, 0.1 * k, 0, 0));
			m.observe(cloud(kT0 + k, {{2, 0, 0}, {2, 1, 0.5f}, {0, 2, 0.2f}}, {}));
		}
		m.onPose(pose(kT0 + 10, 1, 0, 0));
		m.finish();
		m.commit();
		EXPECT_EQ(m.summary()["snapshots"], 3);
	}
	for (const char* f : {"map.bt", "map.ot"})
	{
		const auto out = dir / (std::string(f) + ".converted.ot");
		const auto r =
		    skidloc::test::run("convert_octree " + (dir / f).string() + " " + out.string());
		EXPECT_EQ(r.exit_code, 0) << r.output;
		EXPECT_TRUE(fs::exists(out)) << f;
	}
	std::ifstream csv(dir / "occupancy.csv");
	std::string header, row;
	std::getline(csv, header);
	EXPECT_EQ(header, OccupancyMapper::occupancyCsvHeader());
	int rows = 0;
	while (std::getline(csv, row)) ++rows;
	EXPECT_EQ(rows, 4);
	EXPECT_EQ(std::distance(fs::directory_iterator(dir / "snapshots"), fs::directory_iterator{}),
	          3);
	for (const auto& e : fs::directory_iterator(dir))
		EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
}

TEST_F(MapperTest, UnwritableMapFailsNamingItAndKeepsTheOldFile)
{
	{
		OccupancyMapper m(cfg, dir.string(), OccupancyMapper::WhenBehind::Wait);
		m.useStaticPose();
		m.observe(cloud(kT0, {{2, 0, 0}}, {}));
		m.finish();
		m.commit();
	}
	const auto before = skidloc::test::slurp(dir / "map.ot");
	fs::remove(dir / "map.bt");
	fs::create_directory(dir / "map.bt");  // a directory: the rename onto it fails
	fs::create_directory(dir / "map.bt" / "x");
	OccupancyMapper m(cfg, dir.string(), OccupancyMapper::WhenBehind::Wait);
	m.useStaticPose();
	m.observe(cloud(kT0, {{3, 0, 0}}, {}));
	try
	{
		m.finish();
		m.commit();
		FAIL() << "no error";
	}
	catch (const std::exception& e)
	{
		EXPECT_NE(std::string(e.what()).find("map.bt"), std::string::npos) << e.what();
	}
	EXPECT_NE(skidloc::test::slurp(dir / "map.ot"), before);  // written before map.bt: complete
	for (const auto& e : fs::directory_iterator(dir))
		EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
}

TEST_F(MapperTest, BadPointsAndTimesAreCountedNotInserted)
{
	OccupancyMapper m(cfg, dir.string(), OccupancyMapper::WhenBehind::Wait);
	const float nan = std::numeric_limits<float>::quiet_NaN();
	const float inf = std::numeric_limits<float>::infinity();
	m.observe(cloud(kT0 - 5, {{1, 0, 0}}, {}));  // before the trajectory
	m.onPose(pose(kT0, 0, 0, 0));
	m.observe(cloud(kT0 + 0.5, {{1, 0, 0}, {nan, 0, 0}, {0, inf, 0}, {0, 50, 0}}, {}));
	auto bad = cloud(kT0 + 0.6, {{1, 1, 0}}, {});
	bad->sensorPose = mrpt::poses::CPose3D(nan, 0, 0, 0, 0, 0);
	m.observe(bad);
	m.onPose(pose(kT0 + 1, 0, 0, 0));
	m.observe(cloud(kT0 + 7, {{1, 0, 0}}, {}));  // after it
	m.finish();
	m.commit();
	const auto s = m.summary();
	EXPECT_EQ(s["observations"], 4);
	EXPECT_EQ(s["observations_inserted"], 1);
	EXPECT_EQ(s["observations_skipped"]["outside_trajectory"], 2);
	EXPECT_EQ(s["observations_skipped"]["bad_sensor_pose"], 1);
	EXPECT_EQ(s["points_skipped"]["non_finite"], 2);
	EXPECT_EQ(s["points_inserted"], 2);
	EXPECT_EQ(s["max_range_rays"], 1);  // 50 m > 30 m: free space only
	const auto w = m.warnings();
	EXPECT_EQ(w.size(), 3u);  // outside the trajectory, bad pose, NaN points: one line each
}

TEST_F(MapperTest, LiveModeDropsWhatItCannotKeepUpWithAndCountsIt)
{
	cfg.queue_size = 1;
	OccupancyMapper m(cfg, dir.string(), OccupancyMapper::WhenBehind::Drop);
	m.useStaticPose();
	std::vector<Eigen::Vector3f> pts;
	for (int i = 0; i < 20000; ++i)
		pts.emplace_back(20 * std::cos(i * 0.001f), 20 * std::sin(i * 0.001f), 0.001f * (i % 2000));
	const int n = 40;
	std::vector<mrpt::obs::CObservation::Ptr> scans;
	for (int k = 0; k < n; ++k) scans.push_back(cloud(kT0 + k, pts, {}));
	for (const auto& s : scans) m.observe(s);
	m.finish();
	m.commit();
	const auto s = m.summary();
	const int inserted = s["observations_inserted"],
	          dropped = s["observations_skipped"].value("dropped_behind", 0);
	EXPECT_EQ(inserted + dropped, n);
	EXPECT_GT(dropped, 0);  // 40 scans of 20,000 points offered in microseconds
}

TEST(MappingConfig, RejectsNonsense)
{
	const auto load = [](const std::string& text)
	{
		skidloc::io::YamlSection y(mrpt::containers::yaml::FromText(text), "m.yaml", "mapping");
		return MappingConfig::fromYaml(y);
	};
	EXPECT_NO_THROW(load("resolution: 0.2\nmax_range: 10"));
	for (const char* bad :
	     {"resolution: 0", "resolution: -0.1", "prob_hit: 0.4", "prob_miss: 0.6",
	      "z_min: 1\nz_max: 0", "decimation: 0", "snapshot_period: -1", "resolutoin: 0.1"})
	{
		try
		{
			load(bad);
			ADD_FAILURE() << "accepted: " << bad;
		}
		catch (const std::exception& e)
		{
			EXPECT_NE(std::string(e.what()).find("m.yaml"), std::string::npos) << e.what();
		}
	}
}

TEST(RangePoints, TwoDScanKeepsEveryValidRangeInTheSensorPlane)
{
	mrpt::obs::CObservation2DRangeScan s;
	s.aperture = M_PI;
	s.rightToLeft = true;
	s.sensorPose = mrpt::poses::CPose3D(0.1, 0, 0.3, 0, 0, 0);
	s.resizeScan(181);
	for (int i = 0; i < 181; ++i)
		s.setScanRange(i, 0.01f * (i + 1)), s.setScanRangeValidity(i, i != 90);
	const auto p = skidloc::mapping::extractRangePoints(s, 1);
	ASSERT_TRUE(p);
	EXPECT_EQ(p->points.size(), 180u);  // every valid one, even 1 cm apart (MRPT would drop them)
	for (const auto& q : p->points) EXPECT_NEAR(q.z(), 0.3, 1e-6);
	EXPECT_NEAR(p->origin.z(), 0.3, 1e-12);
	// First beam: rightmost (−90°), range 1 cm, from the sensor 10 cm ahead.
	EXPECT_NEAR(p->points.front().x(), 0.1, 1e-5);
	EXPECT_NEAR(p->points.front().y(), -0.01, 1e-5);
}
}  // namespace
