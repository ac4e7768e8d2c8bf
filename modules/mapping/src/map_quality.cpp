#include <skidloc/mapping/map_quality.h>

#include <octomap/OcTree.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>

namespace skidloc::mapping
{
namespace
{
bool isBinaryMap(const std::string& path)
{
	return path.size() >= 3 && path.compare(path.size() - 3, 3, ".bt") == 0;
}
}  // namespace

MapQuality evaluateMap(
    const std::string& map_file,
    const std::function<bool(const Eigen::Vector3d&, const Eigen::Vector3d&)>& overlaps,
    double tolerance)
{
	// OctoMap's readers report on std::cerr ("Reading binary octree type ..."): silenced here.
	struct QuietCerr
	{
		std::streambuf* saved = std::cerr.rdbuf(nullptr);
		~QuietCerr() { std::cerr.rdbuf(saved); }
	} quiet;
	std::unique_ptr<octomap::OcTree> tree;
	if (isBinaryMap(map_file))
	{
		tree = std::make_unique<octomap::OcTree>(0.1);
		if (!std::filesystem::is_regular_file(map_file) || !tree->readBinary(map_file))
			throw std::runtime_error("cannot read OctoMap binary map '" + map_file + "'");
	}
	else
	{
		std::unique_ptr<octomap::AbstractOcTree> t(std::filesystem::is_regular_file(map_file)
		                                               ? octomap::AbstractOcTree::read(map_file)
		                                               : nullptr);
		tree.reset(dynamic_cast<octomap::OcTree*>(t.get()));
		if (!tree) throw std::runtime_error("cannot read OctoMap map '" + map_file + "'");
		t.release();
	}
	MapQuality q;
	const double r = q.resolution = tree->getResolution();
	const double tol = q.tolerance = tolerance < 0 ? r / 2 : tolerance;
	const Eigen::Vector3d grow = Eigen::Vector3d::Constant(tol);
	const Eigen::Vector3d shrink = Eigen::Vector3d::Constant(1e-6 * r);  // the interior
	for (auto it = tree->begin_leafs(), end = tree->end_leafs(); it != end; ++it)
	{
		const bool occupied = tree->isNodeOccupied(*it);
		// A pruned leaf stands for n³ voxels of the map's resolution: each is tested.
		const int n = static_cast<int>(std::lround(it.getSize() / r));
		const auto c = it.getCoordinate();
		const Eigen::Vector3d corner =
		    Eigen::Vector3d(c.x(), c.y(), c.z()) - Eigen::Vector3d::Constant(it.getSize() / 2);
		for (int i = 0; i < n; ++i)
			for (int j = 0; j < n; ++j)
				for (int k = 0; k < n; ++k)
				{
					const Eigen::Vector3d lo = corner + r * Eigen::Vector3d(i, j, k);
					const Eigen::Vector3d hi = lo + Eigen::Vector3d::Constant(r);
					const bool solid = overlaps(lo + shrink, hi - shrink);
					q.solid += solid;
					q.solid_occupied += solid && occupied;
					if (!occupied) continue;
					++q.occupied;
					q.true_positive += overlaps(lo - grow, hi + grow);
				}
	}
	q.precision = q.occupied ? double(q.true_positive) / q.occupied : 0.0;
	q.recall = q.solid ? double(q.solid_occupied) / q.solid : 0.0;
	return q;
}

}  // namespace skidloc::mapping
