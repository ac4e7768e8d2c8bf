// Terrain regions and the ray-cast world of the simulator.

#include <skidloc/sim/terrain_map.h>
#include <skidloc/sim/world.h>

#include <gtest/gtest.h>

using namespace skidloc::sim;

namespace
{
std::vector<Eigen::Vector2d> square(double x0, double y0, double x1, double y1)
{
	return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}, {x0, y0}};
}
}  // namespace

TEST(TerrainMap, MaterialLookupByRegion)
{
	TerrainMap t;
	t.addRegion({"sand", square(0, 0, 1, 1)});
	EXPECT_EQ(t.materialAt({0.5, 0.5}).name, "sand");
	EXPECT_EQ(t.materialAt({1.5, 0.5}).name, "concrete");
	t.setDefault("grass");
	EXPECT_EQ(t.materialAt({-3, 2}).name, "grass");
	EXPECT_LT(t.materials().at("sand").longitudinal.muMax(),
	          t.materials().at("concrete").longitudinal.muMax());
}

TEST(TerrainMap, RejectsBadPolygons)
{
	TerrainMap t;
	t.addRegion({"sand", square(0, 0, 1, 1)});
	// Not closed.
	EXPECT_THROW(t.addRegion({"grass", {{2, 0}, {3, 0}, {3, 1}, {2, 1}}}), std::invalid_argument);
	// Overlapping (crossing edges), and containing another.
	EXPECT_THROW(t.addRegion({"grass", square(0.5, 0.5, 2, 2)}), std::invalid_argument);
	EXPECT_THROW(t.addRegion({"grass", square(-1, -1, 3, 3)}), std::invalid_argument);
	EXPECT_THROW(t.addRegion({"grass", square(0.2, 0.2, 0.4, 0.4)}), std::invalid_argument);
	// Unknown material; too few vertices.
	EXPECT_THROW(t.addRegion({"lava", square(5, 5, 6, 6)}), std::invalid_argument);
	EXPECT_THROW(t.addRegion({"grass", {{5, 5}, {6, 5}, {5, 5}}}), std::invalid_argument);
	// Sharing an edge is not an overlap.
	EXPECT_NO_THROW(t.addRegion({"grass", square(1, 0, 2, 1)}));
}

TEST(World, RaycastPlanesAndBoxes)
{
	World w;
	w.planes.push_back(Plane{});
	w.boxes.push_back(Box{{2, -1, 0}, {3, 1, 1}});
	const Eigen::Vector3d o(0, 0, 0.5);
	EXPECT_NEAR(w.raycast(o, {1, 0, 0}, 30), 2.0, 1e-12);  // the box face
	EXPECT_NEAR(w.raycast(o, Eigen::Vector3d(1, 0, -1).normalized(), 30), std::sqrt(0.5),
	            1e-12);                          // ground
	EXPECT_LT(w.raycast(o, {-1, 0, 0}, 30), 0);  // nothing behind
	EXPECT_LT(w.raycast(o, {1, 0, 0}, 1.5), 0);  // beyond max range
	EXPECT_TRUE(w.occupied({2.5, 0, 0.5}));
	EXPECT_FALSE(w.occupied({1.5, 0, 0.5}));
}
