#pragma once
// An odometry rawlog for MRPT's own apps (icp-slam, pf-localization, rbpf-slam): an
// actions/sensory-frames rawlog whose actions are skidloc's pose increments, each followed by
// the range observations of that instant (issue 19).

#include <skidloc/pipeline/source.h>

#include <atomic>
#include <cstddef>
#include <memory>
#include <string>

namespace skidloc::pipeline
{
struct MrptOdometryStats
{
	std::size_t frames = 0;        ///< action/sensory-frame pairs written
	std::size_t observations = 0;  ///< range observations in them (0: nothing to map with)
	std::size_t states = 0;        ///< estimates read
};

/** Reads a run's estimates.rawlog (the input objects interleaved with
 *  CObservationSkidSteerState) and writes `out` (atomically, plain rawlog): per range
 *  observation time, a CActionCollection holding one CActionRobotMovement2D, the estimated
 *  planar pose change of B since the previous frame (the pose at the observation's time,
 *  interpolated between the two estimates around it) with its covariance, then a
 *  CSensoryFrame with the observations of that time. The covariance is the growth of the
 *  filter's (x, y, yaw) covariance over the frame, rotated into the previous frame's body
 *  axes (docs/equations.md, "Odometry for MRPT's apps"). Observations-only or
 *  actions/sensory-frames input alike (frames are built by time). A run without range
 *  observations gives the odometry alone, a frame every 0.2 s with empty sensory frames
 *  (`observations` = 0). Throws std::runtime_error naming the file on bad input. */
MrptOdometryStats writeMrptOdometry(const std::string& estimates_rawlog, const std::string& out);

/** The range observations of a run's estimates.rawlog as an MRPT simple map (keyframes: a
 *  pose and a sensory frame per observation time), what MRPT's apps build their maps from
 *  (pf-localization's `map_file`): at the poses of `poses_tum` (e.g. the ground truth, as
 *  replay's --map-poses) or, when empty, at the run's estimates, interpolated at each
 *  observation time; observations outside the poses' time span are left out. Written
 *  atomically (gzip-compressed, MRPT's format). Throws std::runtime_error naming the file. */
MrptOdometryStats writeMrptSimpleMap(const std::string& estimates_rawlog,
                                     const std::string& poses_tum, const std::string& out);

/** What `replay --mrpt-odometry`/`--mrpt-simplemap` write ("": not that one). */
struct MrptAppsOutputs
{
	std::string rawlog;     ///< the run's input, for errors
	std::string odometry;   ///< writeMrptOdometry()'s file
	std::string simplemap;  ///< writeMrptSimpleMap()'s file
	std::string map_poses;  ///< the simple map's poses (TUM); "": the estimates
	/** The run's stop: stopped before there are 2 poses to map with, no map is made (and no
	 *  error raised). */
	const std::atomic<bool>* stop = nullptr;
};

/** The files of writeMrptOdometry() and writeMrptSimpleMap() made as the run goes, from the
 *  estimates and input objects it is handed (the same bytes as from the run's
 *  estimates.rawlog, which it does not need): a stage of code (PipelineOptions::stages).
 *  They are made when the data ends (finish(): an error there, e.g. too few poses, is the
 *  run's error, in its summary.json) and renamed onto their names with the run's other
 *  outputs, also after a stop or another stage's error (from the data up to then). Without
 *  estimates nothing is made: written() says so. summary.json names it `mrpt_apps`. */
class MrptAppsStage : public Stage, public Sink
{
public:
	explicit MrptAppsStage(const MrptAppsOutputs& o);
	~MrptAppsStage() override;
	std::string name() const override { return "mrpt_apps"; }
	void onInput(const mrpt::serialization::CSerializable::Ptr& obj, const RawBytes&) override;
	void onEstimate(const estimation::EstimatorState& st, const EstimateNotes&) override;
	void finish() override;
	void commit() override;
	MrptOdometryStats odometryStats() const;
	MrptOdometryStats simplemapStats() const;
	/** Every file asked for was made (false: no estimates, or stopped before 2 poses). */
	bool written() const;

private:
	class Impl;
	std::unique_ptr<Impl> impl_;
	bool simplemap_made_ = false, odometry_made_ = false;
};
}  // namespace skidloc::pipeline
