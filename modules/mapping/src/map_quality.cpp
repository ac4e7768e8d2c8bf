#include <skidloc/io/input_file.h>
#include <skidloc/io/stderr_capture.h>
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
	io::requireRegularFile(map_file, "OctoMap map");
	io::StderrCapture said;  // OctoMap's own error messages: part of the one-line error
	const auto why = [&]
	{
		std::string t = said.text();
		while (!t.empty() && (t.back() == '\n' || t.back() == ' ')) t.pop_back();
		if (const auto p = t.rfind('\n'); p != std::string::npos) t = t.substr(p + 1);
		if (t.rfind("ERROR: ", 0) == 0) t = t.substr(7);
		return t.empty() ? std::string() : ": " + t;
	};
	if (isBinaryMap(map_file))
	{
		tree = std::make_unique<octomap::OcTree>(0.1);
		if (!tree->readBinary(map_file))
			throw std::runtime_error("cannot read OctoMap binary map '" + map_file + "'" + why());
	}
	else
	{
		std::unique_ptr<octomap::AbstractOcTree> t(octomap::AbstractOcTree::read(map_file));
		tree.reset(dynamic_cast<octomap::OcTree*>(t.get()));
		if (!tree) throw std::runtime_error("cannot read OctoMap map '" + map_file + "'" + why());
		t.release();
	}
	said.text();  // stderr back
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
