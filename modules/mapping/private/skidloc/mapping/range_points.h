#pragma once
// The points of one range observation in the robot frame B, and where the sensor sits in B.
// Handles the MRPT range types and their defaults:
//  - CObservationPointCloud: points in the sensor frame, composed with sensorPose;
//  - CObservationVelodyneScan: generatePointCloud() first when point_cloud is empty (points in
//    the sensor frame), then sensorPose;
//  - CObservation3DRangeScan: unprojected with takeIntoAccountSensorPoseOnRobot (by default
//    MRPT would leave them in the sensor frame); one with only a 3-D point list uses it;
//  - CObservation2DRangeScan: every valid range (minDistBetweenLaserPoints set to 0: MRPT's
//    default 2 cm would drop points), in the scan's plane through sensorPose.

#include <mrpt/obs/CObservation.h>

#include <Eigen/Core>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace skidloc::mapping
{
struct RangePoints
{
	std::vector<Eigen::Vector3f> points;               ///< finite points in B [m]
	Eigen::Vector3d origin = Eigen::Vector3d::Zero();  ///< sensor origin in B [m]
	std::size_t non_finite = 0;                        ///< points dropped: NaN or infinite
};

/** A range observation whose sensor pose is not finite: the scan is skipped and counted. */
struct BadSensorPose : std::runtime_error
{
	using std::runtime_error::runtime_error;
};

/** True for the four range observation types above. */
bool isRangeObservation(const mrpt::obs::CObservation& o);

/** The points of `o`, every `decimation`-th one; std::nullopt if `o` is not a range type.
 *  Throws BadSensorPose when the sensor pose is not finite. */
std::optional<RangePoints> extractRangePoints(const mrpt::obs::CObservation& o, int decimation);

}  // namespace skidloc::mapping
