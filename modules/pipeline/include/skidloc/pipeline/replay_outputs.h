#pragma once
// What a run writes for each estimate: trajectory.tum, states.csv and estimates.rawlog (the
// input objects interleaved with CObservationSkidSteerState), all written atomically.

#include <skidloc/estimation/estimator_state.h>
#include <skidloc/io/atomic_file.h>
#include <skidloc/io/tum_writer.h>
#include <skidloc/mrpt/CObservationSkidSteerState.h>

#include <mrpt/io/CFileOutputStream.h>
#include <mrpt/serialization/CArchive.h>
#include <mrpt/serialization/CSerializable.h>

#include <memory>
#include <string>

namespace skidloc::pipeline
{
/** The pose of B in the world of an estimate (euler: roll, pitch, yaw, Z-Y-X). */
io::StampedPose bodyPose(const estimation::EstimatorState& st);

class ReplayOutputs
{
public:
	/** Opens the three files in `dir` (which must exist). `with_rawlog` false skips
	 *  estimates.rawlog. Throws std::runtime_error naming an unwritable file. */
	ReplayOutputs(const std::string& dir, bool with_rawlog);

	/** An input object, copied to estimates.rawlog. */
	void input(const mrpt::serialization::CSerializable& obj);
	/** One estimate: a TUM pose, a states.csv row, a state observation. */
	void estimate(const estimation::EstimatorState& st, bool slide);
	std::size_t estimates() const { return tum_.count(); }

	/** Flushes and renames all files onto their final names. */
	void commit();

	static const char* statesCsvHeader();

private:
	io::TumWriter tum_;
	io::AtomicFile csv_;
	std::unique_ptr<io::AtomicPath> rawlog_path_;
	std::unique_ptr<mrpt::io::CFileOutputStream> rawlog_;
	std::unique_ptr<mrpt::serialization::CArchive> archive_;
	std::string line_;                      ///< reused: no allocation per estimate
	CObservationSkidSteerState state_obs_;  ///< reused likewise
};
}  // namespace skidloc::pipeline
