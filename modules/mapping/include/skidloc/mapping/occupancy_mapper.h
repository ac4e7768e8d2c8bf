#pragma once
// The mapping stage of the pipeline: every range observation is inserted into an OctoMap at
// the pose of the robot at the observation's timestamp, on a thread of its own behind a
// bounded queue, so that mapping never stalls estimation. Writes, in the output folder:
//  - map.ot (full probabilities) and map.bt (maximum likelihood), at finish(), renamed into
//    place by commit();
//  - snapshots/map_<t>.bt every snapshot_period seconds of data, if configured;
//  - occupancy.csv: per inserted scan, the occupied voxels in a box around the robot and
//    the distance to the nearest one;
// every file under a temporary name renamed when complete.
// OctoMap's headers stay inside this module: this interface does not include them.

#include <skidloc/mapping/mapping_config.h>
#include <skidloc/mapping/pose_history.h>

#include <mrpt/obs/CObservation.h>

#include <nlohmann/json.hpp>

#include <atomic>
#include <memory>
#include <string>

namespace skidloc::mapping
{
class OccupancyMapper
{
public:
	/** What to do with a scan when the mapping thread is behind: wait (replay, where the
	 *  result must not depend on speed) or drop it and count (live). */
	enum class WhenBehind
	{
		Wait,
		Drop
	};

	/** Throws std::runtime_error naming occupancy.csv when `out_dir` is not writable. */
	OccupancyMapper(const MappingConfig& c, const std::string& out_dir, WhenBehind when_behind);
	~OccupancyMapper();
	OccupancyMapper(const OccupancyMapper&) = delete;
	OccupancyMapper& operator=(const OccupancyMapper&) = delete;

	/** Every scan at the identity pose (data without a motion source). */
	void useStaticPose();
	/** Poses from a trajectory given up front (e.g. ground truth) instead of onPose(). */
	void usePoses(PoseHistory poses);

	/** A range observation of a configured sensor; other observations are ignored (false). It
	 *  waits until the trajectory reaches its timestamp. */
	bool observe(const mrpt::obs::CObservation::Ptr& o);
	/** The estimate of the body pose at one instant, in time order. */
	void onPose(const StampedPose& p);

	/** Inserts what is still waiting (or counts it as outside the trajectory), stops the
	 *  thread and writes map.ot, map.bt and occupancy.csv under temporary names. Throws
	 *  std::runtime_error naming a file that cannot be written. */
	void finish();
	/** Renames the files finish() wrote onto their final names (with the run's other
	 *  outputs); the files already there are left as they were until then. */
	void commit();
	/** Once `*stop` is true, the scans still waiting are dropped (counted as interrupted). */
	void stopOn(const std::atomic<bool>* stop);

	/** Map and insertion statistics for summary.json (after finish()). */
	nlohmann::json summary() const;
	/** One line per kind of skipped input, said once. */
	std::vector<std::string> warnings() const;

	static const char* occupancyCsvHeader();

private:
	class Impl;
	std::unique_ptr<Impl> impl_;
};

}  // namespace skidloc::mapping
