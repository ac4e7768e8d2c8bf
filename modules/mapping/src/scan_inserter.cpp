#include <skidloc/mapping/scan_inserter.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <thread>

namespace skidloc::mapping
{
namespace
{
using octomap::OcTree;
using octomap::OcTreeKey;
using octomap::OcTreeNode;

constexpr unsigned kTreeDepth = 16;                            // octomap::OcTree's fixed depth
constexpr std::size_t kMaxBitmapCells = std::size_t(1) << 28;  // 32 MB of bits
constexpr std::size_t kMinPointsPerThread = 2048;              // smaller scans stay on one thread

std::uint64_t spreadBits(std::uint64_t v)  // 16 bits → every third bit of 48
{
	v &= 0xffff;
	v = (v | (v << 16)) & 0x0000ff0000ffULL;
	v = (v | (v << 8)) & 0x00f00f00f00fULL;
	v = (v | (v << 4)) & 0x0c30c30c30c3ULL;
	v = (v | (v << 2)) & 0x249249249249ULL;
	return v;
}

/** LSD radix sort, 8 bits a pass, skipping the passes where every value has the same digit. */
void radixSort(std::vector<std::uint64_t>& v, std::vector<std::uint64_t>& tmp, unsigned bits)
{
	tmp.resize(v.size());
	for (unsigned shift = 0; shift < bits; shift += 8)
	{
		std::array<std::size_t, 256> count{};
		for (auto x : v) ++count[(x >> shift) & 0xff];
		if (std::find(count.begin(), count.end(), v.size()) != count.end()) continue;
		std::size_t sum = 0;
		for (auto& c : count) sum += std::exchange(c, sum);
		for (auto x : v) tmp[count[(x >> shift) & 0xff]++] = x;
		v.swap(tmp);
	}
}

/** Applies sorted, unique codes under `node` (at `depth`) by a single descent: what
 *  OccupancyOcTreeBase::updateNode() does once per code, pruning included (no lazy
 *  evaluation): on the way back up, every node visited is pruned if its children became
 *  equal, or takes the maximum of its children. */
void descend(OcTree& tree, OcTreeNode* node, bool just_created, unsigned depth,
             const std::uint64_t* b, const std::uint64_t* e, float hit, float miss)
{
	if (depth == kTreeDepth)  // a leaf: the codes are unique, so exactly one
	{
		tree.updateNodeLogOdds(node, (*b & 1) ? hit : miss);
		return;
	}
	if (!just_created && !tree.nodeHasChildren(node))
	{
		// A pruned node. updateNode() leaves it alone when it already sits at the clamping
		// threshold the update pushes toward, and expands it otherwise.
		const float v = node->getLogOdds();
		const bool changes = std::any_of(b, e,
		                                 [&](std::uint64_t c) {
			                                 return (c & 1) ? v < tree.getClampingThresMaxLog()
			                                                : v > tree.getClampingThresMinLog();
		                                 });
		if (!changes) return;
		tree.expandNode(node);
	}
	const unsigned shift = 1 + 3 * (kTreeDepth - 1 - depth);
	for (const std::uint64_t* p = b; p != e;)
	{
		const unsigned child = (*p >> shift) & 7;
		const std::uint64_t* q = p + 1;
		while (q != e && ((*q >> shift) & 7) == child) ++q;
		const bool created = !tree.nodeChildExists(node, child);
		OcTreeNode* c =
		    created ? tree.createNodeChild(node, child) : tree.getNodeChild(node, child);
		descend(tree, c, created, depth + 1, p, q, hit, miss);
		p = q;
	}
	if (!tree.pruneNode(node)) node->updateOccupancyChildren();
}
}  // namespace

std::uint64_t mortonCode(const OcTreeKey& k)
{
	return spreadBits(k[0]) | (spreadBits(k[1]) << 1) | (spreadBits(k[2]) << 2);
}

ScanInserter::ScanInserter(unsigned threads) : threads_(std::max(1u, threads))
{
	workers_.resize(threads_);
}

bool ScanInserter::firstVisit(const OcTreeKey& k, unsigned worker)
{
	// Outside the bitmap: kept, and the duplicates removed after sorting. (A ray may step one
	// voxel past its end's box when it misses the end voxel by rounding; the window is padded.)
	if (!use_bitmap_ || !window_.contains(k)) return true;
	const std::size_t cell = window_.index(k);
	std::atomic<std::uint64_t>& w = bitmap_[cell >> 6];
	const std::uint64_t bit = std::uint64_t(1) << (cell & 63);
	if (w.load(std::memory_order_relaxed) & bit) return false;  // the common case near the sensor
	const std::uint64_t before = w.fetch_or(bit, std::memory_order_relaxed);
	if (before == 0) workers_[worker].touched.push_back(cell >> 6);
	return !(before & bit);
}

void ScanInserter::prepareBitmap()
{
	use_bitmap_ = window_.cells() <= kMaxBitmapCells;
	if (!use_bitmap_) return;
	const std::size_t words = (window_.cells() + 63) / 64;
	if (words > bitmap_words_)
	{
		bitmap_.reset(new std::atomic<std::uint64_t>[words]);
		for (std::size_t i = 0; i < words; ++i) bitmap_[i].store(0, std::memory_order_relaxed);
		bitmap_words_ = words;
	}
}

void ScanInserter::clearBitmap()
{
	for (auto& wk : workers_)
	{
		for (auto w : wk.touched) bitmap_[w].store(0, std::memory_order_relaxed);
		wk.touched.clear();
	}
}

void ScanInserter::traceRay(const OcTree& tree, const octomap::point3d& origin,
                            const octomap::point3d& end, Worker& w)
{
	// The arithmetic below is OcTreeBaseImpl::computeRayKeys()'s (OctoMap 1.9, after Amanatides
	// & Woo), operation for operation and type for type, so that the voxels are the same; only
	// the keys are not stored in a KeyRay but looked up in the bitmap as they come, with the
	// bitmap index stepped along with the key.
	OcTreeKey key_origin, key_end;
	if (!tree.coordToKeyChecked(origin, key_origin) || !tree.coordToKeyChecked(end, key_end))
		return;
	if (key_origin == key_end) return;

	OcTreeKey current_key = key_origin;
	int local[3] = {current_key[0] - window_.x0, current_key[1] - window_.y0,
	                current_key[2] - window_.z0};
	const int size[3] = {window_.nx, window_.ny, window_.nz};
	const long stride[3] = {1, long(window_.nx), long(window_.nx) * window_.ny};
	long cell = local[0] + local[1] * stride[1] + local[2] * stride[2];
	const auto visit = [&]()
	{
		const bool inside = use_bitmap_ && unsigned(local[0]) < unsigned(size[0]) &&
		                    unsigned(local[1]) < unsigned(size[1]) &&
		                    unsigned(local[2]) < unsigned(size[2]);
		if (inside)
		{
			std::atomic<std::uint64_t>& word = bitmap_[std::size_t(cell) >> 6];
			const std::uint64_t bit = std::uint64_t(1) << (cell & 63);
			if (word.load(std::memory_order_relaxed) & bit) return;
			const std::uint64_t before = word.fetch_or(bit, std::memory_order_relaxed);
			if (before == 0) w.touched.push_back(std::size_t(cell) >> 6);
			if (before & bit) return;
		}
		w.found.push_back(mortonCode(current_key) << 1);  // outside: duplicates go when sorted
	};
	visit();

	octomap::point3d direction = (end - origin);
	float length = (float)direction.norm();
	direction /= length;
	int step[3];
	double tMax[3];
	double tDelta[3];
	const double resolution = tree.getResolution();
	for (unsigned int i = 0; i < 3; ++i)
	{
		step[i] = direction(i) > 0.0 ? 1 : (direction(i) < 0.0 ? -1 : 0);
		if (step[i] != 0)
		{
			double voxelBorder = tree.keyToCoord(current_key[i]);
			voxelBorder += (float)(step[i] * resolution * 0.5);
			tMax[i] = (voxelBorder - origin(i)) / direction(i);
			tDelta[i] = resolution / std::fabs(direction(i));
		}
		else
		{
			tMax[i] = std::numeric_limits<double>::max();
			tDelta[i] = std::numeric_limits<double>::max();
		}
	}
	for (;;)
	{
		unsigned int dim;
		if (tMax[0] < tMax[1])
			dim = tMax[0] < tMax[2] ? 0 : 2;
		else
			dim = tMax[1] < tMax[2] ? 1 : 2;
		current_key[dim] += step[dim];
		tMax[dim] += tDelta[dim];
		local[dim] += step[dim];
		cell += step[dim] * stride[dim];
		if (current_key == key_end) return;
		const double dist_from_origin = std::min(std::min(tMax[0], tMax[1]), tMax[2]);
		if (dist_from_origin > length) return;  // missed the end voxel by rounding: stop
		visit();
	}
}

void ScanInserter::trace(const OcTree& tree, const octomap::point3d& origin, std::size_t begin,
                         std::size_t end, unsigned worker)
{
	for (std::size_t i = begin; i < end; ++i) traceRay(tree, origin, ends_[i], workers_[worker]);
}

namespace
{
/** Creates the tree's root through OctoMap itself, with a neutral update of the voxel whose
 *  Morton code is `m`. */
void createRoot(OcTree& tree, std::uint64_t m)
{
	OcTreeKey k;
	for (int a = 0; a < 3; ++a)
	{
		k[a] = 0;
		for (unsigned b = 0; b < kTreeDepth; ++b) k[a] |= ((m >> (3 * b + a)) & 1) << b;
	}
	tree.updateNode(k, 0.0f, true);
}
}  // namespace

void ScanInserter::collectRays(const OcTree& tree, const octomap::Pointcloud& scan,
                               const octomap::point3d& origin, const OcTreeKey& ko,
                               double max_range, Stats& st)
{
	ends_.clear();
	hit_.clear();
	std::array<int, 3> lo{ko[0], ko[1], ko[2]}, hi = lo;
	for (const auto& p : scan)
	{
		octomap::point3d end = p;
		bool hit = true;
		if (max_range >= 0 && (p - origin).norm() > max_range)
		{
			end = origin + (p - origin).normalized() * float(max_range);
			hit = false;
		}
		OcTreeKey k;
		if (!tree.coordToKeyChecked(end, k)) continue;
		for (int a = 0; a < 3; ++a)
			lo[a] = std::min<int>(lo[a], k[a]), hi[a] = std::max<int>(hi[a], k[a]);
		ends_.push_back(end);
		hit_.push_back(hit);
		st.max_range_rays += !hit;
	}
	st.rays = ends_.size();
	constexpr int pad = 2;
	window_ = {lo[0] - pad,
	           lo[1] - pad,
	           lo[2] - pad,
	           hi[0] - lo[0] + 1 + 2 * pad,
	           hi[1] - lo[1] + 1 + 2 * pad,
	           hi[2] - lo[2] + 1 + 2 * pad};
}

ScanInserter::Stats ScanInserter::insert(OcTree& tree, const octomap::Pointcloud& scan,
                                         const octomap::point3d& origin, double max_range)
{
	Stats st;
	OcTreeKey ko;
	if (!tree.coordToKeyChecked(origin, ko)) return st;

	collectRays(tree, scan, origin, ko, max_range, st);
	prepareBitmap();
	for (auto& w : workers_) w.found.clear();

	// Endpoints first, so that a voxel both crossed and hit counts as occupied (OctoMap's rule).
	for (std::size_t i = 0; i < ends_.size(); ++i)
		if (hit_[i])
		{
			const OcTreeKey k = tree.coordToKey(ends_[i]);
			if (firstVisit(k, 0)) workers_[0].found.push_back((mortonCode(k) << 1) | 1);
		}

	// Free space, traced in parallel.
	const unsigned n = static_cast<unsigned>(std::min<std::size_t>(
	    threads_, std::max<std::size_t>(1, ends_.size() / kMinPointsPerThread)));
	std::vector<std::thread> workers;
	for (unsigned w = 1; w < n; ++w)
		workers.emplace_back(
		    [&, w] { trace(tree, origin, ends_.size() * w / n, ends_.size() * (w + 1) / n, w); });
	trace(tree, origin, 0, ends_.size() / n, 0);
	for (auto& t : workers) t.join();
	if (use_bitmap_) clearBitmap();

	// One sorted list, each voxel once: of equal voxels the last, occupied sorting after free.
	all_.clear();
	for (const auto& w : workers_) all_.insert(all_.end(), w.found.begin(), w.found.end());
	radixSort(all_, scratch_, 49);
	std::size_t out = 0;
	for (std::size_t i = 0; i < all_.size(); ++i)
		if (i + 1 == all_.size() || (all_[i + 1] >> 1) != (all_[i] >> 1)) all_[out++] = all_[i];
	all_.resize(out);
	for (auto c : all_) ++((c & 1) ? st.occupied_voxels : st.free_voxels);
	if (all_.empty()) return st;

	if (!tree.getRoot()) createRoot(tree, all_.front() >> 1);
	descend(tree, tree.getRoot(), false, 0, all_.data(), all_.data() + all_.size(),
	        tree.getProbHitLog(), tree.getProbMissLog());
	return st;
}

}  // namespace skidloc::mapping
