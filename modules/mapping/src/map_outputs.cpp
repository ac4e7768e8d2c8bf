#include <skidloc/io/atomic_file.h>
#include <skidloc/io/errors.h>
#include <skidloc/io/number_format.h>
#include <skidloc/mapping/map_outputs.h>

#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>

namespace skidloc::mapping
{
namespace
{
bool endsWith(const std::string& s, const std::string& tail)
{
	return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

/** OcTree::writeBinaryConst() without its progress text on stderr: the same header, then the
 *  tree's own binary node encoding. Const: the non-const writeBinary() would prune in place. */
void writeBinaryTree(const octomap::OcTree& tree, std::ostream& s)
{
	s << "# Octomap OcTree binary file\n"
	  << "# (feel free to add / change comments, but leave the first line as it is!)\n#\n"
	  << "id " << tree.getTreeType() << "\nsize " << tree.size() << "\nres " << tree.getResolution()
	  << "\ndata\n";
	if (tree.getRoot()) tree.writeBinaryNode(s, tree.getRoot());
}

/** The box of occupancy.csv around `p`, clipped to the tree's extent (OctoMap's box
 *  iterator dereferences a null tree when a corner lies outside it); false if empty. */
bool occupancyBox(const octomap::OcTree& tree, const MappingConfig& cfg, const StampedPose& p,
                  octomap::point3d& lo, octomap::point3d& hi)
{
	// 2^15 voxels on either side of the origin, less one for rounding.
	const double edge = (32768 - 1) * tree.getResolution();
	const double b = cfg.occupancy_box;
	const Eigen::Vector3d l = p.position + Eigen::Vector3d(-b, -b, cfg.occupancy_z_min);
	const Eigen::Vector3d h = p.position + Eigen::Vector3d(b, b, cfg.occupancy_z_max);
	for (int k = 0; k < 3; ++k)
	{
		if (!std::isfinite(l[k]) || !std::isfinite(h[k]) || h[k] < -edge || l[k] > edge)
			return false;
		lo(k) = float(std::max(l[k], -edge));
		hi(k) = float(std::min(h[k], edge));
	}
	return true;
}
}  // namespace

/** map.bt (maximum likelihood) or map.ot (full probabilities), under a temporary name. */
std::unique_ptr<io::AtomicFile> writeTree(const octomap::OcTree& tree, const std::string& path)
{
	auto f = std::make_unique<io::AtomicFile>(path, /*binary=*/true);
	bool ok = true;
	if (endsWith(path, ".bt"))
		writeBinaryTree(tree, f->stream());
	else
		ok = tree.write(f->stream());
	if (!ok || !f->stream()) throw io::OutputError("cannot write map '" + path + "'");
	f->close();
	return f;
}

void appendOccupancyLine(const octomap::OcTree& tree, const MappingConfig& cfg,
                         const StampedPose& p, std::size_t points, std::string& line)
{
	octomap::point3d lo, hi;
	std::size_t occupied = 0;
	double nearest = INFINITY;
	if (occupancyBox(tree, cfg, p, lo, hi))
		for (auto it = tree.begin_leafs_bbx(lo, hi), end = tree.end_leafs_bbx(); it != end; ++it)
		{
			if (!tree.isNodeOccupied(*it)) continue;
			occupied += std::lround(std::pow(it.getSize() / cfg.resolution, 3));
			const auto c = it.getCoordinate();
			nearest = std::min(nearest, (Eigen::Vector3d(c.x(), c.y(), c.z()) - p.position).norm());
		}
	line.clear();
	io::appendFixed(line, p.t, 6);
	for (double v : {p.position.x(), p.position.y(), p.position.z()})
		line += ',', io::appendFixed(line, v, 4);
	line += ',' + std::to_string(points) + ',' + std::to_string(occupied) + ',';
	if (std::isfinite(nearest)) io::appendFixed(line, nearest, 4);
	line += '\n';
}

void addTreeSummary(const octomap::OcTree& tree, double resolution, nlohmann::json& s)
{
	using nlohmann::json;
	std::size_t occ = 0, fr = 0;
	double occ_v = 0, free_v = 0;
	for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it)
	{
		const double v = std::pow(it.getSize(), 3);
		if (tree.isNodeOccupied(*it))
			++occ, occ_v += v;
		else
			++fr, free_v += v;
	}
	s["leaves_occupied"] = occ;
	s["leaves_free"] = fr;
	s["voxels_occupied"] = std::llround(occ_v / std::pow(resolution, 3));
	s["voxels_free"] = std::llround(free_v / std::pow(resolution, 3));
	s["volume_occupied_m3"] = occ_v;
	s["volume_free_m3"] = free_v;
	s["tree_nodes"] = tree.size();
	s["memory_bytes"] = tree.memoryUsage();
	double x0, y0, z0, x1, y1, z1;
	tree.getMetricMin(x0, y0, z0);
	tree.getMetricMax(x1, y1, z1);
	s["bbox_min"] = tree.size() ? json::array({x0, y0, z0}) : json(nullptr);
	s["bbox_max"] = tree.size() ? json::array({x1, y1, z1}) : json(nullptr);
}
}  // namespace skidloc::mapping
