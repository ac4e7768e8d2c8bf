#include <skidloc/mapping/scan_inserter.h>

#include <algorithm>
#include <array>
#include <cmath>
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
	found_.resize(threads_);
	touched_.resize(threads_);
	rays_.resize(threads_);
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
	if (before == 0) touched_[worker].push_back(cell >> 6);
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
	for (auto& t : touched_)
	{
		for (auto w : t) bitmap_[w].store(0, std::memory_order_relaxed);
		t.clear();
	}
}

void ScanInserter::trace(const OcTree& tree, const octomap::point3d& origin, std::size_t begin,
                         std::size_t end, unsigned worker)
{
	auto& found = found_[worker];
	auto& ray = rays_[worker];
	for (std::size_t i = begin; i < end; ++i)
	{
		if (!tree.computeRayKeys(origin, ends_[i], ray)) continue;
		for (const OcTreeKey& k : ray)
			if (firstVisit(k, worker)) found.push_back(mortonCode(k) << 1);
	}
}

ScanInserter::Stats ScanInserter::insert(OcTree& tree, const octomap::Pointcloud& scan,
                                         const octomap::point3d& origin, double max_range)
{
	Stats st;
	OcTreeKey ko;
	if (!tree.coordToKeyChecked(origin, ko)) return st;

	// Ray ends and the window of keys they span.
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
	prepareBitmap();
	for (auto& f : found_) f.clear();

	// Endpoints first, so that a voxel both crossed and hit counts as occupied (OctoMap's rule).
	for (std::size_t i = 0; i < ends_.size(); ++i)
		if (hit_[i])
		{
			const OcTreeKey k = tree.coordToKey(ends_[i]);
			if (firstVisit(k, 0)) found_[0].push_back((mortonCode(k) << 1) | 1);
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
	for (auto& f : found_) all_.insert(all_.end(), f.begin(), f.end());
	radixSort(all_, scratch_, 49);
	std::size_t out = 0;
	for (std::size_t i = 0; i < all_.size(); ++i)
		if (i + 1 == all_.size() || (all_[i + 1] >> 1) != (all_[i] >> 1)) all_[out++] = all_[i];
	all_.resize(out);
	for (auto c : all_) ++((c & 1) ? st.occupied_voxels : st.free_voxels);
	if (all_.empty()) return st;

	if (!tree.getRoot())  // create the root through OctoMap itself, with a neutral update
	{
		const std::uint64_t m = all_.front() >> 1;
		OcTreeKey k;
		for (int a = 0; a < 3; ++a)
		{
			k[a] = 0;
			for (unsigned b = 0; b < kTreeDepth; ++b) k[a] |= ((m >> (3 * b + a)) & 1) << b;
		}
		tree.updateNode(k, 0.0f, true);
	}
	descend(tree, tree.getRoot(), false, 0, all_.data(), all_.data() + all_.size(),
	        tree.getProbHitLog(), tree.getProbMissLog());
	return st;
}

}  // namespace skidloc::mapping
