#include <skidloc/io/atomic_file.h>
#include <skidloc/io/channel.h>
#include <skidloc/io/number_format.h>
#include <skidloc/mapping/map_outputs.h>
#include <skidloc/mapping/occupancy_mapper.h>
#include <skidloc/mapping/range_points.h>
#include <skidloc/mapping/scan_inserter.h>

#include <mrpt/system/datetime.h>

#include <octomap/OcTree.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <iostream>

namespace skidloc::mapping
{
namespace
{
namespace fs = std::filesystem;

struct Job
{
	mrpt::obs::CObservation::Ptr obs;
	StampedPose pose;  ///< of B at the observation's time
};

/** What a tree node takes on the heap, children arrays and allocator overhead included, on
 *  average (tree size × this bounds the map's memory without walking the tree). */
constexpr std::size_t kBytesPerNode = 48;

}  // namespace

class OccupancyMapper::Impl
{
public:
	Impl(const MappingConfig& c, const std::string& out_dir, WhenBehind wb)
	    : cfg_(c),
	      dir_(out_dir),
	      when_behind_(wb),
	      tree_(c.resolution),
	      inserter_(c.threads),
	      csv_(out_dir + "/occupancy.csv"),
	      worker_("skidloc-map", c.queue_size,
	              wb == WhenBehind::Drop ? io::WhenFull::Drop : io::WhenFull::Wait,
	              [this](Job& j) { handle(j); })
	{
		tree_.setProbHit(c.prob_hit);
		tree_.setProbMiss(c.prob_miss);
		tree_.setClampingThresMin(c.clamping_min);
		tree_.setClampingThresMax(c.clamping_max);
		tree_.setOccupancyThres(c.occupancy_threshold);
		csv_.stream() << occupancyCsvHeader() << '\n';
	}

	void useStaticPose() { static_pose_ = true; }
	void usePoses(PoseHistory p)
	{
		poses_ = std::move(p);
		external_poses_ = true;
	}

	bool observe(const mrpt::obs::CObservation::Ptr& o)
	{
		if (!o || !isRangeObservation(*o)) return false;
		if (!cfg_.sensor_labels.empty() &&
		    std::find(cfg_.sensor_labels.begin(), cfg_.sensor_labels.end(), o->sensorLabel) ==
		        cfg_.sensor_labels.end())
		{
			++skipped_.other_sensor_label;
			return false;
		}
		++observations_;
		if (o->timestamp == INVALID_TIMESTAMP && !static_pose_)
		{
			++skipped_.no_timestamp;
			return true;
		}
		if (static_pose_)
		{
			StampedPose identity;  // io::StampedPose initialises to the identity
			identity.t = mrpt::Clock::toDouble(o->timestamp);
			enqueue({o, identity});
		}
		else
		{
			pending_.push_back(o);
			release(external_poses_ || finishing_);
			// Scans wait for the trajectory to reach their time; without one (no motion
			// source) or far behind, the oldest are dropped, not kept for the whole run.
			while (pending_.size() > cfg_.queue_size)
			{
				pending_.pop_front();
				++skipped_.outside_trajectory;
			}
		}
		return true;
	}

	void onPose(const StampedPose& p)
	{
		if (external_poses_ || static_pose_) return;
		poses_.push(p);
		release(false);
	}

	void finish()
	{
		finishing_ = true;
		release(true);
		worker_.finish();  // rethrows what the mapping thread threw; its counters are ours now
		skipped_ += worker_skipped_;
		skipped_.dropped_behind += worker_.dropped();
		csv_.close();
		// OctoMap cannot read a tree without nodes back (convert_octree: "Could not detect
		// binary OcTree format"): an empty map is not written, and said so.
		empty_ = tree_.size() == 0;
		if (!empty_)
		{
			maps_.push_back(writeTree(tree_, dir_ + "/map.ot"));  // .ot first: nothing prunes
			maps_.push_back(writeTree(tree_, dir_ + "/map.bt"));  // the tree in between
		}
		finished_ = true;
	}

	void commit()
	{
		if (!finished_) return;
		const auto maps = std::move(maps_);  // on an error, their temporaries go with them
		maps_.clear();
		csv_.commit();
		for (auto& f : maps) f->commit();
		if (empty_)  // no map of an earlier run in this folder beside this run's outputs
			for (const char* f : {"/map.ot", "/map.bt"}) std::filesystem::remove(dir_ + f);
	}

	void stopOn(const std::atomic<bool>* stop) { stop_flag_ = stop; }

	nlohmann::json summary() const
	{
		using nlohmann::json;
		json s;
		s["resolution"] = cfg_.resolution;
		s["insertion"] = cfg_.fast_insertion ? "fast" : "octomap";
		s["observations"] = observations_;
		s["observations_inserted"] = inserted_;
		json sk = json::object();
		std::size_t total = 0;
		skipped_.forEach(
		    [&](const char* k, std::size_t v, const char*)
		    {
			    if (v) sk[k] = v, total += v;
		    });
		s["observations_skipped"] = sk;
		s["observations_skipped_total"] = total;
		s["points_inserted"] = points_;
		s["points_skipped"] = {{"non_finite", non_finite_}, {"z_limits", z_limited_}};
		s["max_range_rays"] = max_range_rays_;
		addTreeSummary(tree_, cfg_.resolution, s);
		s["insertion_seconds"] = busy_seconds_;
		s["points_per_second"] = busy_seconds_ > 0 ? json(points_ / busy_seconds_) : json(nullptr);
		s["snapshots"] = snapshots_;
		if (finished_)
			s["files"] = empty_ ? json{"occupancy.csv"} : json{"map.ot", "map.bt", "occupancy.csv"};
		return s;
	}

	std::vector<std::string> warnings() const
	{
		std::vector<std::string> w;
		skipped_.forEach(
		    [&](const char*, std::size_t v, const char* what)
		    {
			    if (v && what) w.push_back("mapping: skipped " + std::to_string(v) + " " + what);
		    });
		if (non_finite_)
			w.push_back("mapping: skipped " + std::to_string(non_finite_) +
			            " NaN or infinite points");
		if (empty_)
			w.push_back(
			    "mapping: nothing was mapped (no range observation inserted): no map.ot "
			    "or map.bt written, as OctoMap cannot read an empty tree");
		return w;
	}

private:
	const MappingConfig cfg_;
	const std::string dir_;
	const WhenBehind when_behind_;
	octomap::OcTree tree_;
	ScanInserter inserter_;
	io::AtomicFile csv_;
	std::vector<std::unique_ptr<io::AtomicFile>> maps_;  ///< written, to be renamed by commit()
	const std::atomic<bool>* stop_flag_ = nullptr;       ///< set: queued scans are dropped
	std::string line_;

	// Producer side (the pipeline's thread).
	PoseHistory poses_;
	bool static_pose_ = false, external_poses_ = false, finishing_ = false, finished_ = false;
	bool empty_ = false;                                ///< finished with no node: no map files
	std::deque<mrpt::obs::CObservation::Ptr> pending_;  ///< waiting for the trajectory
	std::size_t observations_ = 0;
	SkipCounts skipped_;  ///< the pipeline thread's; after finish(), all

	// Worker side: read by the pipeline's thread only after finish() joined the worker.
	std::size_t inserted_ = 0, points_ = 0, non_finite_ = 0, z_limited_ = 0, max_range_rays_ = 0;
	std::size_t snapshots_ = 0;
	double busy_seconds_ = 0, next_snapshot_ = NAN;
	octomap::Pointcloud cloud_;
	SkipCounts worker_skipped_;

	/** The mapping thread, behind a bounded channel (last: stopped before the rest goes). */
	io::ChannelWorker<Job> worker_;

	/** Sends the waiting observations whose time the trajectory has reached; with `all`, the
	 *  others are outside it. */
	void release(bool all)
	{
		for (auto it = pending_.begin(); it != pending_.end();)
		{
			const double t = mrpt::Clock::toDouble((*it)->timestamp);
			if (!poses_.empty() && t <= poses_.last())
			{
				if (auto p = poses_.at(t))
					enqueue({*it, *p});
				else
					++skipped_.outside_trajectory;  // before the first pose
				it = pending_.erase(it);
			}
			else if (all)
			{
				++skipped_.outside_trajectory;
				it = pending_.erase(it);
			}
			else
				++it;
		}
	}

	bool stopping() const { return stop_flag_ && stop_flag_->load(); }

	void enqueue(Job j)
	{
		if (stopping())
		{
			++skipped_.interrupted;
			return;
		}
		// Dropped when behind (live) is counted by the channel; refused after a mapping
		// error, which finish() throws.
		worker_.push(std::move(j));
	}

	/** On the mapping thread. A non-finite sensor pose skips the scan; other errors stop it. */
	void handle(Job& j)
	{
		if (stopping())
		{
			++worker_skipped_.interrupted;  // Ctrl-C: the map as it is, now
			return;
		}
		try
		{
			insert(j);
		}
		catch (const BadSensorPose&)
		{
			++worker_skipped_.bad_sensor_pose;
		}
	}

	void insert(const Job& j)
	{
		const auto t0 = std::chrono::steady_clock::now();
		auto pts = extractRangePoints(*j.obs, cfg_.decimation);
		if (!pts) return;
		non_finite_ += pts->non_finite;
		const Eigen::Matrix3f R = j.pose.orientation.toRotationMatrix().cast<float>();
		const Eigen::Vector3f T = j.pose.position.cast<float>();
		cloud_.clear();
		cloud_.reserve(pts->points.size());
		for (const auto& p : pts->points)
		{
			const Eigen::Vector3f w = R * p + T;
			if (w.z() < cfg_.z_min || w.z() > cfg_.z_max)
			{
				++z_limited_;
				continue;
			}
			cloud_.push_back(w.x(), w.y(), w.z());
		}
		const Eigen::Vector3d o = j.pose.orientation * pts->origin + j.pose.position;
		const octomap::point3d origin(float(o.x()), float(o.y()), float(o.z()));
		octomap::OcTreeKey k;
		if (!tree_.coordToKeyChecked(origin, k))
		{
			++worker_skipped_.outside_tree;
			return;
		}
		if (tree_.size() * kBytesPerNode > cfg_.max_memory_mb << 20)
		{
			++worker_skipped_.map_memory_limit;
			return;
		}
		if (cfg_.fast_insertion)
			max_range_rays_ +=
			    inserter_.insert(tree_, cloud_, origin, cfg_.max_range).max_range_rays;
		else
			tree_.insertPointCloud(cloud_, origin, cfg_.max_range, /*lazy_eval=*/false);
		++inserted_;
		points_ += cloud_.size();
		busy_seconds_ +=
		    std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
		logOccupancy(j.pose, cloud_.size());
		snapshot(j.pose.t);
	}

	void logOccupancy(const StampedPose& p, std::size_t points)
	{
		appendOccupancyLine(tree_, cfg_, p, points, line_);
		csv_.stream() << line_;
	}

	void snapshot(double t)
	{
		if (cfg_.snapshot_period <= 0) return;
		if (std::isnan(next_snapshot_)) next_snapshot_ = t + cfg_.snapshot_period;
		if (t < next_snapshot_) return;
		next_snapshot_ +=
		    cfg_.snapshot_period * std::floor((t - next_snapshot_) / cfg_.snapshot_period + 1);
		fs::create_directories(dir_ + "/snapshots");
		char name[64];
		std::snprintf(name, sizeof name, "/snapshots/map_%.3f.bt", t);
		writeTree(tree_, dir_ + name)->commit();
		++snapshots_;
	}
};

OccupancyMapper::OccupancyMapper(const MappingConfig& c, const std::string& out_dir, WhenBehind wb)
    : impl_(std::make_unique<Impl>(c, out_dir, wb))
{
}
OccupancyMapper::~OccupancyMapper() = default;
void OccupancyMapper::useStaticPose()
{
	impl_->useStaticPose();
}
void OccupancyMapper::usePoses(PoseHistory p)
{
	impl_->usePoses(std::move(p));
}
bool OccupancyMapper::observe(const mrpt::obs::CObservation::Ptr& o)
{
	return impl_->observe(o);
}
void OccupancyMapper::onPose(const StampedPose& p)
{
	impl_->onPose(p);
}
void OccupancyMapper::finish()
{
	impl_->finish();
}
void OccupancyMapper::commit()
{
	impl_->commit();
}
void OccupancyMapper::stopOn(const std::atomic<bool>* stop)
{
	impl_->stopOn(stop);
}
nlohmann::json OccupancyMapper::summary() const
{
	return impl_->summary();
}
std::vector<std::string> OccupancyMapper::warnings() const
{
	return impl_->warnings();
}

const char* OccupancyMapper::occupancyCsvHeader()
{
	return "t,x,y,z,points,occupied_voxels_in_box,nearest_occupied";
}

}  // namespace skidloc::mapping
