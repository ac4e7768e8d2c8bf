#include <skidloc/sim/terrain_map.h>

#include <stdexcept>

namespace skidloc::sim
{
std::map<std::string, dynamics::TerrainMaterial> TerrainMap::builtinMaterials()
{
	return dynamics::builtinMaterials();
}

TerrainMap::TerrainMap() : materials_(builtinMaterials()) {}

void TerrainMap::setDefault(const std::string& material)
{
	if (!materials_.count(material))
		throw std::invalid_argument("unknown terrain material '" + material + "'");
	default_ = material;
}

bool insidePolygon(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& p)
{
	bool in = false;
	for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++)
	{
		const auto &a = poly[i], &b = poly[j];
		if ((a.y() > p.y()) != (b.y() > p.y()) &&
		    p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
			in = !in;
	}
	return in;
}

namespace
{
double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b)
{
	return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
}
bool segmentsCross(const Eigen::Vector2d& p1, const Eigen::Vector2d& p2, const Eigen::Vector2d& q1,
                   const Eigen::Vector2d& q2)
{
	// Proper crossings only: touching at a vertex or along an edge is not an overlap.
	const double d1 = cross(q1, q2, p1), d2 = cross(q1, q2, p2);
	const double d3 = cross(p1, p2, q1), d4 = cross(p1, p2, q2);
	return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}
Eigen::Vector2d centroidOfVertices(const std::vector<Eigen::Vector2d>& p)
{
	Eigen::Vector2d c = Eigen::Vector2d::Zero();
	for (std::size_t i = 0; i + 1 < p.size(); ++i) c += p[i];
	return c / static_cast<double>(p.size() - 1);
}
}  // namespace

bool polygonsOverlap(const std::vector<Eigen::Vector2d>& a, const std::vector<Eigen::Vector2d>& b)
{
	for (std::size_t i = 0; i + 1 < a.size(); ++i)
		for (std::size_t j = 0; j + 1 < b.size(); ++j)
			if (segmentsCross(a[i], a[i + 1], b[j], b[j + 1])) return true;
	// No crossing edges: overlapping only if one contains the other (test a vertex and the
	// vertex centroid, which is inside a convex polygon).
	for (const auto& p : {a[0], centroidOfVertices(a)})
		if (insidePolygon(b, p)) return true;
	for (const auto& p : {b[0], centroidOfVertices(b)})
		if (insidePolygon(a, p)) return true;
	return false;
}

void TerrainMap::addRegion(const TerrainRegion& r)
{
	if (!materials_.count(r.material))
		throw std::invalid_argument("unknown terrain material '" + r.material + "'");
	if (r.polygon.size() < 4)
		throw std::invalid_argument(
		    "polygon needs at least 3 vertices plus the closing one (last == first)");
	if ((r.polygon.front() - r.polygon.back()).norm() > 1e-9)
		throw std::invalid_argument("polygon is not closed: its last vertex must repeat the first");
	for (std::size_t k = 0; k < regions_.size(); ++k)
		if (polygonsOverlap(regions_[k].polygon, r.polygon))
			throw std::invalid_argument("polygon overlaps terrain region #" + std::to_string(k) +
			                            " (" + regions_[k].material + ")");
	regions_.push_back(r);
}

const dynamics::TerrainMaterial& TerrainMap::materialAt(const Eigen::Vector2d& p) const
{
	for (const auto& r : regions_)
		if (insidePolygon(r.polygon, p)) return materials_.at(r.material);
	return materials_.at(default_);
}

}  // namespace skidloc::sim
