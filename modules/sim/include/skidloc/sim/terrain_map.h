#pragma once
// Ground materials by region: polygons in the ground plane, each with its own friction.

#include <skidloc/dynamics/friction.h>

#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

namespace skidloc::sim
{
struct TerrainRegion
{
	std::string material;
	std::vector<Eigen::Vector2d> polygon;  ///< vertices [m], closed: last == first
};

class TerrainMap
{
public:
	/** Built-in materials (concrete, sand, grass, gravel); see docs/simulator.md. */
	static std::map<std::string, dynamics::TerrainMaterial> builtinMaterials();

	TerrainMap();
	void setMaterial(const dynamics::TerrainMaterial& m) { materials_[m.name] = m; }
	/** Throws std::invalid_argument if the material is unknown. */
	void setDefault(const std::string& material);
	/** Throws std::invalid_argument for an unknown material, a polygon that is not closed or
	 *  has fewer than 3 distinct vertices, or one that overlaps an existing region. */
	void addRegion(const TerrainRegion& r);

	const dynamics::TerrainMaterial& materialAt(const Eigen::Vector2d& p) const;
	const std::map<std::string, dynamics::TerrainMaterial>& materials() const { return materials_; }
	const std::vector<TerrainRegion>& regions() const { return regions_; }

private:
	std::map<std::string, dynamics::TerrainMaterial> materials_;
	std::string default_ = "concrete";
	std::vector<TerrainRegion> regions_;
};

/** Point-in-polygon (even–odd rule) for a closed polygon. */
bool insidePolygon(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& p);
/** True if the polygons' interiors intersect (crossing edges or one inside the other). */
bool polygonsOverlap(const std::vector<Eigen::Vector2d>& a, const std::vector<Eigen::Vector2d>& b);

}  // namespace skidloc::sim
