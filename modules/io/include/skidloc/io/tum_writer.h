#pragma once
// Trajectories in the TUM format (`t x y z qx qy qz qw`, seconds and metres), as read by evo.

#include <skidloc/io/atomic_file.h>

#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace skidloc::io
{
struct StampedPose
{
	double t = 0;                                        ///< [s] since the epoch
	Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< [m]
	Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
};

/** Streams poses into `path` (atomically: visible on commit()). */
class TumWriter
{
public:
	explicit TumWriter(const std::string& path);
	void write(const StampedPose& p);
	void commit() { file_.commit(); }
	std::size_t count() const { return count_; }

private:
	AtomicFile file_;
	std::size_t count_ = 0;
};

/** Reads a TUM file; '#' lines and blank lines are skipped. Throws InputError naming the
 *  file and line on a malformed row. */
std::vector<StampedPose> readTum(const std::string& path);

}  // namespace skidloc::io
