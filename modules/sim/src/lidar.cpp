#include <skidloc/sim/lidar.h>
#include <skidloc/sim/simulator.h>

#include <mrpt/maps/CSimplePointsMap.h>
#include <mrpt/poses/CPose3D.h>
#include <mrpt/system/datetime.h>

#include <Eigen/Geometry>
#include <cmath>

namespace skidloc::sim
{
LidarSimulator::LidarSimulator(const LidarModel& m, const World& w, unsigned long seed)
    : m_(m), world_(w), rng_(seed * 2654435761UL + 17), noise_(0.0, m.range_noise)
{
	const int n_az = static_cast<int>(std::round(360.0 / m_.horizontal_resolution_deg));
	for (int a = 0; a < n_az; ++a)
	{
		const double az = a * m_.horizontal_resolution_deg * M_PI / 180.0;
		for (int b = 0; b < m_.beams; ++b)
		{
			const double el = (m_.beams == 1 ? m_.vertical_min_deg
			                                 : m_.vertical_min_deg +
			                                       b * (m_.vertical_max_deg - m_.vertical_min_deg) /
			                                           (m_.beams - 1)) *
			                  M_PI / 180.0;
			dirs_.emplace_back(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az),
			                   std::sin(el));
		}
	}
}

mrpt::obs::CObservationPointCloud::Ptr LidarSimulator::scan(double epoch_time,
                                                            const dynamics::PlanarState& s)
{
	// Sensor pose in the world: robot pose (planar) composed with the mount.
	const double yaw = s.yaw + m_.mount_yaw;
	const Eigen::Matrix3d R = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
	const double c = std::cos(s.yaw), sn = std::sin(s.yaw);
	const Eigen::Vector3d origin(s.x + c * m_.mount_xyz.x() - sn * m_.mount_xyz.y(),
	                             s.y + sn * m_.mount_xyz.x() + c * m_.mount_xyz.y(),
	                             m_.mount_xyz.z());

	auto pts = mrpt::maps::CSimplePointsMap::Create();
	pts->reserve(dirs_.size());
	for (const auto& d : dirs_)
	{
		const double range = world_.raycast(origin, R * d, m_.max_range);
		if (range <= 0) continue;
		const double noisy = range + noise_(rng_);
		pts->insertPoint(static_cast<float>(noisy * d.x()), static_cast<float>(noisy * d.y()),
		                 static_cast<float>(noisy * d.z()));
	}
	auto obs = mrpt::obs::CObservationPointCloud::Create();
	obs->timestamp = mrpt::Clock::fromDouble(epoch_time);
	obs->sensorLabel = "lidar";
	obs->sensorPose = mrpt::poses::CPose3D(m_.mount_xyz.x(), m_.mount_xyz.y(), m_.mount_xyz.z(),
	                                       m_.mount_yaw, 0, 0);
	obs->pointcloud = pts;
	return obs;
}

Lidar2DSimulator::Lidar2DSimulator(const Lidar2DModel& m, const World& w, unsigned long seed)
    : m_(m), world_(w), rng_(seed * 2654435761UL + 29), noise_(0.0, m.range_noise)
{
}

mrpt::obs::CObservation2DRangeScan::Ptr Lidar2DSimulator::scan(double epoch_time,
                                                               const dynamics::PlanarState& s)
{
	const double c = std::cos(s.yaw), sn = std::sin(s.yaw);
	const Eigen::Vector3d origin(s.x + c * m_.mount_xyz.x() - sn * m_.mount_xyz.y(),
	                             s.y + sn * m_.mount_xyz.x() + c * m_.mount_xyz.y(),
	                             m_.mount_xyz.z());
	auto obs = mrpt::obs::CObservation2DRangeScan::Create();
	obs->timestamp = mrpt::Clock::fromDouble(epoch_time);
	obs->sensorLabel = "lidar2d";
	obs->sensorPose =
	    mrpt::poses::CPose3D(m_.mount_xyz.x(), m_.mount_xyz.y(), m_.mount_xyz.z(), 0, 0, 0);
	obs->aperture = static_cast<float>(m_.fov_deg * M_PI / 180.0);
	obs->rightToLeft = true;
	obs->maxRange = static_cast<float>(m_.max_range);
	obs->stdError = static_cast<float>(m_.range_noise);
	obs->resizeScan(static_cast<std::size_t>(m_.beams));
	// MRPT's convention: beam i at −aperture/2 + i·aperture/(n − 1) from the sensor's x axis.
	const double a = obs->aperture, n = m_.beams;
	for (int i = 0; i < m_.beams; ++i)
	{
		const double az = s.yaw - a / 2 + (n > 1 ? i * a / (n - 1) : 0.0);
		const double r = world_.raycast(origin, {std::cos(az), std::sin(az), 0.0}, m_.max_range);
		const bool valid = r > 0;
		obs->setScanRange(i, valid ? static_cast<float>(std::max(0.0, r + noise_(rng_))) : 0.0f);
		obs->setScanRangeValidity(i, valid);
	}
	return obs;
}

}  // namespace skidloc::sim
