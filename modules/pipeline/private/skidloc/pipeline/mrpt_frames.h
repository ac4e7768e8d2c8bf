#pragma once
// What the files for MRPT's apps (mrpt_odometry.cpp) are made of: the planar part of the
// estimates, their interpolation, and the range observations of the input objects, from a
// run or from its estimates.rawlog.

#include <skidloc/estimation/estimator_state.h>
#include <skidloc/io/rawlog_items.h>
#include <skidloc/io/rawlog_reader.h>
#include <skidloc/mrpt/CObservationSkidSteerState.h>

#include <mrpt/math/wrap2pi.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CObservation3DRangeScan.h>
#include <mrpt/obs/CObservationPointCloud.h>
#include <mrpt/obs/CObservationRotatingScan.h>
#include <mrpt/obs/CObservationVelodyneScan.h>
#include <mrpt/poses/CPose2D.h>
#include <mrpt/system/datetime.h>

#include <Eigen/Core>

#include <algorithm>
#include <string>

namespace skidloc::pipeline::mrpt_frames
{
using mrpt::obs::CObservation;

/** The planar part of an estimate: (x, y, yaw) and its covariance. */
struct Planar
{
	double t = 0;
	mrpt::poses::CPose2D pose;
	Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
};

/** t as estimates.rawlog stores it (mrpt::Clock's 100 ns ticks): the same frames from the
 *  run and from its file. */
inline Planar planar(const estimation::EstimatorState& s)
{
	Planar p;
	p.t = mrpt::Clock::toDouble(mrpt::Clock::fromDouble(s.t));
	p.pose = mrpt::poses::CPose2D(s.position.x(), s.position.y(), s.euler.z());
	constexpr int idx[3] = {0, 1, 5};  // x, y, yaw of (x, y, z, roll, pitch, yaw)
	for (int i = 0; i < 3; ++i)
		for (int j = 0; j < 3; ++j) p.cov(i, j) = s.pose_cov(idx[i], idx[j]);
	return p;
}

/** Between two estimates, at t (linear in x, y, yaw and the covariance). */
inline Planar interpolate(const Planar& a, const Planar& b, double t)
{
	const double w = b.t > a.t ? std::clamp((t - a.t) / (b.t - a.t), 0.0, 1.0) : 1.0;
	Planar p;
	p.t = t;
	p.pose = mrpt::poses::CPose2D(
	    a.pose.x() + w * (b.pose.x() - a.pose.x()), a.pose.y() + w * (b.pose.y() - a.pose.y()),
	    a.pose.phi() + w * mrpt::math::wrapToPi(b.pose.phi() - a.pose.phi()));
	p.cov = a.cov + w * (b.cov - a.cov);
	return p;
}

inline bool isRange(const CObservation& o)
{
	using namespace mrpt::obs;
	return IS_CLASS(o, CObservation2DRangeScan) || IS_CLASS(o, CObservation3DRangeScan) ||
	       IS_CLASS(o, CObservationPointCloud) || IS_CLASS(o, CObservationVelodyneScan) ||
	       IS_CLASS(o, CObservationRotatingScan);
}

/** The range observations of an input object (those of its sensory frame too). */
template <class OnObservation>
void rangeObservations(const mrpt::serialization::CSerializable::Ptr& obj, OnObservation on_obs)
{
	io::forEachItem(
	    obj,
	    [&](const CObservation::Ptr& o)
	    {
		    if (o && isRange(*o)) on_obs(o);
	    },
	    [](const auto&) {});
}

/** A run's estimates.rawlog into `w`: its estimates and inputs, in the order the run had them. */
template <class W>
void replayFile(const std::string& file, W& w)
{
	io::RawlogReader in(file);
	while (auto obj = in.next())
		if (auto st = std::dynamic_pointer_cast<CObservationSkidSteerState>(obj))
			w.estimate(st->toState());
		else
			w.input(obj);
}
}  // namespace skidloc::pipeline::mrpt_frames
