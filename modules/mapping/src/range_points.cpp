#include <skidloc/mapping/range_points.h>

#include <skidloc/io/class_cast.h>

#include <mrpt/maps/CSimplePointsMap.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CObservation3DRangeScan.h>
#include <mrpt/obs/CObservationPointCloud.h>
#include <mrpt/obs/CObservationVelodyneScan.h>
#include <mrpt/poses/CPose3D.h>

#include <cmath>
#include <stdexcept>

namespace skidloc::mapping
{
namespace
{
using mrpt::obs::CObservation2DRangeScan;
using mrpt::obs::CObservation3DRangeScan;
using mrpt::obs::CObservationPointCloud;
using mrpt::obs::CObservationVelodyneScan;

/** Appends every `decimation`-th point of xs/ys/zs, transformed by `T` (identity if null). */
template <class Vec>
void appendPoints(RangePoints& out, const Vec& xs, const Vec& ys, const Vec& zs, int decimation,
                  const mrpt::poses::CPose3D* T)
{
	out.points.reserve(out.points.size() + xs.size() / decimation + 1);
	for (std::size_t i = 0; i < xs.size(); i += decimation)
	{
		double x = xs[i], y = ys[i], z = zs[i];
		if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
		{
			++out.non_finite;
			continue;
		}
		if (T) T->composePoint(x, y, z, x, y, z);
		out.points.emplace_back(float(x), float(y), float(z));
	}
}

bool finitePose(const mrpt::poses::CPose3D& p)
{
	return std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z()) &&
	       std::isfinite(p.yaw()) && std::isfinite(p.pitch()) && std::isfinite(p.roll());
}

mrpt::maps::CSimplePointsMap pointsMapKeepingAll()
{
	mrpt::maps::CSimplePointsMap m;
	m.insertionOptions.minDistBetweenLaserPoints = 0;  // MRPT's default (2 cm) drops points
	m.insertionOptions.addToExistingPointsMap = false;
	return m;
}
}  // namespace

bool isRangeObservation(const mrpt::obs::CObservation& o)
{
	return io::classCast<CObservationPointCloud>(o) || io::classCast<CObservationVelodyneScan>(o) ||
	       io::classCast<CObservation3DRangeScan>(o) || io::classCast<CObservation2DRangeScan>(o);
}

std::optional<RangePoints> extractRangePoints(const mrpt::obs::CObservation& o, int decimation)
{
	if (!isRangeObservation(o)) return std::nullopt;
	mrpt::poses::CPose3D sensor;
	o.getSensorPose(sensor);
	if (!finitePose(sensor))
		throw BadSensorPose("observation '" + o.sensorLabel + "' has a non-finite sensor pose");

	RangePoints out;
	out.origin = Eigen::Vector3d(sensor.x(), sensor.y(), sensor.z());
	if (const auto* pc = io::classCast<CObservationPointCloud>(o))
	{
		if (!pc->pointcloud) return out;  // an empty cloud: nothing to insert
		const auto& m = *pc->pointcloud;
		appendPoints(out, m.getPointsBufferRef_x(), m.getPointsBufferRef_y(),
		             m.getPointsBufferRef_z(), decimation, &sensor);
	}
	else if (const auto* v = io::classCast<CObservationVelodyneScan>(o))
	{
		const CObservationVelodyneScan* scan = v;
		CObservationVelodyneScan generated;
		if (v->point_cloud.size() == 0)  // raw packets only: decode them (a copy: o is const)
		{
			generated = *v;
			generated.generatePointCloud();
			scan = &generated;
		}
		const auto& p = scan->point_cloud;
		appendPoints(out, p.x, p.y, p.z, decimation, &sensor);
	}
	else if (const auto* r3 = io::classCast<CObservation3DRangeScan>(o))
	{
		auto m = pointsMapKeepingAll();
		if (r3->hasRangeImage)
		{
			CObservation3DRangeScan copy = *r3;  // unprojectInto() may load external images
			mrpt::obs::T3DPointsProjectionParams pp;
			pp.takeIntoAccountSensorPoseOnRobot = true;
			copy.unprojectInto(m, pp);
			appendPoints(out, m.getPointsBufferRef_x(), m.getPointsBufferRef_y(),
			             m.getPointsBufferRef_z(), decimation, nullptr);
		}
		else if (r3->hasPoints3D)  // already a point list, in the sensor frame
			appendPoints(out, r3->points3D_x, r3->points3D_y, r3->points3D_z, decimation, &sensor);
	}
	else if (const auto* r2 = io::classCast<CObservation2DRangeScan>(o))
	{
		auto m = pointsMapKeepingAll();
		m.loadFromRangeScan(*r2);  // valid ranges only, composed with sensorPose
		appendPoints(out, m.getPointsBufferRef_x(), m.getPointsBufferRef_y(),
		             m.getPointsBufferRef_z(), decimation, nullptr);
	}
	return out;
}

}  // namespace skidloc::mapping
