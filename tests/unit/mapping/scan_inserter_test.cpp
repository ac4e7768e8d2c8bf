// The fast insertion builds OctoMap's own map, voxel for voxel and byte for byte.

#include <skidloc/mapping/scan_inserter.h>

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>

namespace
{
using octomap::point3d;
using octomap::Pointcloud;
using skidloc::mapping::ScanInserter;

/** A room (walls at |x|, |y| = 6 m, 2.5 m high, floor at z = 0) seen by a 16-beam sensor at
 *  `o`; rays into the open sky become far points that exceed max_range. */
Pointcloud roomScan(const point3d& o, int azimuths, std::mt19937& rng)
{
	std::normal_distribution<float> noise(0, 0.01f);
	Pointcloud pc;
	for (int a = 0; a < azimuths; ++a)
		for (int b = 0; b < 16; ++b)
		{
			const double az = 2 * M_PI * a / azimuths, el = (-15 + 2 * b) * M_PI / 180;
			const double d[3] = {std::cos(el) * std::cos(az), std::cos(el) * std::sin(az),
			                     std::sin(el)};
			double t = 30;  // open above the walls
			if (d[2] < 0) t = std::min(t, -o.z() / d[2]);
			for (int i = 0; i < 2; ++i)
				if (d[i] != 0)
				{
					const double ti = ((d[i] > 0 ? 6.0 : -6.0) - o(i)) / d[i];
					if (o.z() + ti * d[2] < 2.5) t = std::min(t, ti);
				}
			t += noise(rng);
			pc.push_back(float(o.x() + t * d[0]), float(o.y() + t * d[1]), float(o.z() + t * d[2]));
		}
	return pc;
}

/** The full .ot encoding: structure and every node's log-odds. */
std::string bytes(const octomap::OcTree& t)
{
	std::ostringstream f;
	t.write(f);
	return f.str();
}

struct Case
{
	unsigned threads;
	double max_range;
	double resolution;
};

class Equivalence : public ::testing::TestWithParam<Case>
{
};

TEST_P(Equivalence, SameTreeAsInsertPointCloud)
{
	const auto c = GetParam();
	octomap::OcTree plain(c.resolution), fast(c.resolution);
	ScanInserter ins(c.threads);
	std::mt19937 rng(7);
	std::size_t occupied = 0, free_voxels = 0, max_range_rays = 0;
	for (int k = 0; k < 8; ++k)  // enough scans for free space to saturate and be pruned
	{
		const point3d o(float(2 * std::cos(0.4 * k)), float(1.5 * std::sin(0.3 * k)), 0.45f);
		const auto scan = roomScan(o, 360, rng);
		plain.insertPointCloud(scan, o, c.max_range, /*lazy_eval=*/false);
		const auto st = ins.insert(fast, scan, o, c.max_range);
		EXPECT_EQ(st.rays, scan.size());
		occupied += st.occupied_voxels, free_voxels += st.free_voxels;
		max_range_rays += st.max_range_rays;
		ASSERT_EQ(plain.size(), fast.size()) << "after scan " << k;
	}
	EXPECT_GT(occupied, 1000u);
	EXPECT_GT(free_voxels, occupied);
	if (c.max_range > 0)
	{
		EXPECT_GT(max_range_rays, 0u);  // the sky rays
	}
	EXPECT_EQ(bytes(plain), bytes(fast));
}

INSTANTIATE_TEST_SUITE_P(ThreadsRangesResolutions, Equivalence,
                         ::testing::Values(Case{1, 20.0, 0.1}, Case{2, 20.0, 0.1},
                                           Case{2, -1.0, 0.1}, Case{2, 20.0, 0.05},
                                           Case{3, 8.0, 0.25}),
                         [](const ::testing::TestParamInfo<Case>& param_info)
                         {
	                         const Case& c = param_info.param;
	                         return "threads" + std::to_string(c.threads) + "_range" +
	                                (c.max_range < 0 ? std::string("Unlimited")
	                                                 : std::to_string(int(c.max_range))) +
	                                "_res" + std::to_string(int(c.resolution * 100)) + "cm";
                         });

TEST(ScanInserter, HugeScanWithoutBitmapStillEqual)
{
	// Points 200 m apart at 10 cm span more voxels than the bitmap covers: the sorted fallback.
	octomap::OcTree plain(0.1), fast(0.1);
	ScanInserter ins(2);
	Pointcloud pc;
	std::mt19937 rng(3);
	std::uniform_real_distribution<float> u(-100, 100);
	for (int i = 0; i < 300; ++i) pc.push_back(u(rng), u(rng), u(rng) * 0.1f);
	const point3d o(0, 0, 1);
	plain.insertPointCloud(pc, o, -1, false);
	ins.insert(fast, pc, o, -1);
	EXPECT_EQ(bytes(plain), bytes(fast));
}

TEST(ScanInserter, OccupiedWinsOverFreeWithinAScan)
{
	// The second point's ray passes through the first point's voxel: it stays occupied.
	octomap::OcTree t(0.1);
	ScanInserter ins(1);
	Pointcloud pc;
	pc.push_back(1.05f, 0.05f, 0.05f);
	pc.push_back(3.05f, 0.05f, 0.05f);
	ins.insert(t, pc, point3d(0.05f, 0.05f, 0.05f), -1);
	ASSERT_NE(t.search(1.05, 0.05, 0.05), nullptr);
	EXPECT_TRUE(t.isNodeOccupied(t.search(1.05, 0.05, 0.05)));
	EXPECT_FALSE(t.isNodeOccupied(t.search(2.05, 0.05, 0.05)));
	EXPECT_TRUE(t.isNodeOccupied(t.search(3.05, 0.05, 0.05)));
}

TEST(ScanInserter, EmptyScanAndOriginOutsideTreeChangeNothing)
{
	octomap::OcTree t(0.1);
	ScanInserter ins(2);
	EXPECT_EQ(ins.insert(t, Pointcloud(), point3d(0, 0, 0), 10).rays, 0u);
	Pointcloud pc;
	pc.push_back(1, 1, 1);
	EXPECT_EQ(ins.insert(t, pc, point3d(1e6f, 0, 0), 10).rays, 0u);  // beyond the tree's extent
	EXPECT_EQ(t.size(), 0u);
}

TEST(ScanInserter, MortonCodeOrdersByOcTreeChildIndex)
{
	// Child index at depth d is bit (15 − d) of x, y, z as bits 0, 1, 2 (OcTree's layout).
	octomap::OcTreeKey k(0x8000, 0x0000, 0x8000);
	EXPECT_EQ(skidloc::mapping::mortonCode(k) >> 45, 0b101u);
	octomap::OcTreeKey k2(0x0001, 0x0001, 0x0000);
	EXPECT_EQ(skidloc::mapping::mortonCode(k2), 0b011u);
}
}  // namespace
