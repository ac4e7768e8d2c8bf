// Google Benchmark: inserting 16-beam LiDAR scans into an OctoMap at 0.1 m, OctoMap's own
// OcTree::insertPointCloud() against skidloc::mapping::ScanInserter, on the same scans.
// The scans: a simulated 16-beam, 0.2° LiDAR at 10 Hz (28,800 rays a scan, 288,000 points/s)
// in the figure-eight yard (walls, boxes, ground), from a robot driving a figure eight.
// Run: scripts/bench_mapping.sh (see docs/results.md). `--write-graph FILE` writes the same
// scans as an OctoMap scan graph for OctoMap's graph2tree tool instead.

#include <skidloc/io/robot_config.h>
#include <skidloc/mapping/scan_inserter.h>
#include <skidloc/sim/lidar.h>
#include <skidloc/sim/scenario.h>

#include <mrpt/poses/CPose3D.h>

#include <benchmark/benchmark.h>
#include <octomap/ScanGraph.h>

#include <cmath>
#include <cstring>
#include <iostream>

using namespace skidloc;

namespace
{
constexpr double kResolution = 0.1, kMaxRange = 30.0;
constexpr int kScans = 20;  // 2 s of data

struct Scan
{
	octomap::Pointcloud local;  ///< sensor frame
	octomap::Pointcloud world;
	octomap::point3d origin;
	octomap::pose6d sensor_pose;
};

const std::vector<Scan>& scans()
{
	static const std::vector<Scan> s = []
	{
		const auto robot = io::RobotConfig::load(SKIDLOC_SOURCE_DIR "/config/robot.yaml");
		const auto scenario =
		    sim::Scenario::load(sim::Scenario::resolve("figure8"), robot);  // its world
		sim::LidarModel m;
		m.rate = 10;
		m.horizontal_resolution_deg = 0.2;
		m.max_range = kMaxRange;
		sim::LidarSimulator lidar(m, scenario.world, 1);
		std::vector<Scan> out;
		for (int k = 0; k < kScans; ++k)
		{
			// A figure eight of 4 m x 2 m lobes, one scan per 0.1 s at about 1 m/s.
			const double u = 0.15 * k;
			dynamics::PlanarState st;
			st.x = 4 * std::sin(u);
			st.y = 2 * std::sin(2 * u);
			st.yaw = std::atan2(4 * std::cos(2 * u), 4 * std::cos(u));
			const auto obs = lidar.scan(1700000000.0 + 0.1 * k, st);
			const mrpt::poses::CPose3D sensor =
			    mrpt::poses::CPose3D(st.x, st.y, 0, st.yaw, 0, 0) + obs->sensorPose;
			Scan sc;
			const auto& pc = *obs->pointcloud;
			for (std::size_t i = 0; i < pc.size(); ++i)
			{
				float x, y, z;
				pc.getPoint(i, x, y, z);
				sc.local.push_back(x, y, z);
				double wx, wy, wz;
				sensor.composePoint(x, y, z, wx, wy, wz);
				sc.world.push_back(float(wx), float(wy), float(wz));
			}
			sc.origin = octomap::point3d(float(sensor.x()), float(sensor.y()), float(sensor.z()));
			sc.sensor_pose = octomap::pose6d(sensor.x(), sensor.y(), sensor.z(), sensor.roll(),
			                                 sensor.pitch(), sensor.yaw());
			out.push_back(std::move(sc));
		}
		return out;
	}();
	return s;
}

std::size_t points()
{
	std::size_t n = 0;
	for (const auto& s : scans()) n += s.world.size();
	return n;
}

std::size_t occupiedVoxels(const octomap::OcTree& t)
{
	std::size_t n = 0;
	for (auto it = t.begin_leafs(), e = t.end_leafs(); it != e; ++it)
		if (t.isNodeOccupied(*it)) n += std::lround(std::pow(it.getSize() / kResolution, 3));
	return n;
}

std::size_t g_plain_occupied = 0;

void BM_OctoMapInsertPointCloud(benchmark::State& state)
{
	std::size_t occupied = 0;
	for (auto _ : state)
	{
		octomap::OcTree tree(kResolution);
		for (const auto& s : scans()) tree.insertPointCloud(s.world, s.origin, kMaxRange);
		state.PauseTiming();
		occupied = occupiedVoxels(tree);
		state.ResumeTiming();
	}
	g_plain_occupied = occupied;
	state.SetItemsProcessed(state.iterations() * points());
	state.counters["occupied_voxels"] = double(occupied);
	state.counters["points_per_scan"] = double(points()) / kScans;
}

void BM_ScanInserter(benchmark::State& state)
{
	std::size_t occupied = 0;
	mapping::ScanInserter ins(static_cast<unsigned>(state.range(0)));
	for (auto _ : state)
	{
		octomap::OcTree tree(kResolution);
		for (const auto& s : scans()) ins.insert(tree, s.world, s.origin, kMaxRange);
		state.PauseTiming();
		occupied = occupiedVoxels(tree);
		state.ResumeTiming();
	}
	state.SetItemsProcessed(state.iterations() * points());
	state.counters["occupied_voxels"] = double(occupied);
	if (g_plain_occupied)  // relative difference to OctoMap's own map of the same scans [%]
		state.counters["occupied_diff_percent"] =
		    100.0 * (double(occupied) - double(g_plain_occupied)) / double(g_plain_occupied);
}

BENCHMARK(BM_OctoMapInsertPointCloud)->Unit(benchmark::kMillisecond)->MinTime(2.0)->Repetitions(3);
BENCHMARK(BM_ScanInserter)
    ->Arg(1)
    ->Arg(2)
    ->ArgName("threads")
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0)
    ->Repetitions(3);

void writeGraph(const std::string& path)
{
	octomap::ScanGraph g;
	for (const auto& s : scans()) g.addNode(new octomap::Pointcloud(s.local), s.sensor_pose);
	if (!g.writeBinary(path)) throw std::runtime_error("cannot write scan graph '" + path + "'");
	std::cout << g.size() << " scans, " << points() << " points -> " << path << "\n";
}
}  // namespace

int main(int argc, char** argv)
{
	if (argc == 3 && std::strcmp(argv[1], "--write-graph") == 0)
	{
		writeGraph(argv[2]);
		return 0;
	}
	benchmark::Initialize(&argc, argv);
	benchmark::RunSpecifiedBenchmarks();
	benchmark::Shutdown();
	return 0;
}
