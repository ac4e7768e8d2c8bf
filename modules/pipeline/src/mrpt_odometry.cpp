#include <skidloc/io/atomic_file.h>
#include <skidloc/io/rawlog_items.h>
#include <skidloc/io/rawlog_reader.h>
#include <skidloc/io/tum_writer.h>
#include <skidloc/mrpt/CObservationSkidSteerState.h>
#include <skidloc/pipeline/mrpt_odometry.h>

#include <mrpt/io/CFileOutputStream.h>
#include <mrpt/maps/CSimpleMap.h>
#include <mrpt/math/wrap2pi.h>
#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CActionRobotMovement2D.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CObservation3DRangeScan.h>
#include <mrpt/obs/CObservationPointCloud.h>
#include <mrpt/obs/CObservationRotatingScan.h>
#include <mrpt/obs/CObservationVelodyneScan.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/poses/CPose3DPDFGaussian.h>
#include <mrpt/poses/CPosePDFGaussian.h>
#include <mrpt/serialization/CArchive.h>
#include <mrpt/system/datetime.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <deque>
#include <optional>
#include <stdexcept>

namespace skidloc::pipeline
{
namespace
{
using mrpt::obs::CObservation;

/** The planar part of an estimate: (x, y, yaw) and its covariance. */
struct Planar
{
	double t = 0;
	mrpt::poses::CPose2D pose;
	Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
};

Planar planar(const CObservationSkidSteerState& s)
{
	Planar p;
	p.t = mrpt::Clock::toDouble(s.timestamp);
	p.pose = mrpt::poses::CPose2D(s.position.x, s.position.y, s.yaw);
	constexpr int idx[3] = {0, 1, 5};  // x, y, yaw of (x, y, z, roll, pitch, yaw)
	for (int i = 0; i < 3; ++i)
		for (int j = 0; j < 3; ++j) p.cov(i, j) = s.covariance(idx[i], idx[j]);
	return p;
}

/** Between two estimates, at t (linear in x, y, yaw and the covariance). */
Planar interpolate(const Planar& a, const Planar& b, double t)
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

bool isRange(const CObservation& o)
{
	using namespace mrpt::obs;
	return IS_CLASS(o, CObservation2DRangeScan) || IS_CLASS(o, CObservation3DRangeScan) ||
	       IS_CLASS(o, CObservationPointCloud) || IS_CLASS(o, CObservationVelodyneScan) ||
	       IS_CLASS(o, CObservationRotatingScan);
}

class Writer
{
public:
	explicit Writer(const std::string& out) : path_(out), file_(path_.tempPath())
	{
		if (!file_.fileOpenCorrectly())
			throw std::runtime_error(out + ": cannot write the odometry rawlog");
	}

	/** One frame at `at`: the pose change since the previous frame, then `obs`. */
	void frame(const Planar& at, const std::vector<CObservation::Ptr>& obs)
	{
		if (!last_) last_ = first_;
		auto act = mrpt::obs::CActionRobotMovement2D();
		act.timestamp = mrpt::Clock::fromDouble(at.t);
		const mrpt::poses::CPose2D inc = at.pose - last_->pose;  // last⁻¹ ⊕ at
		// Not emOdometry: MRPT stores an odometry action as its raw increment and rebuilds the
		// PDF from its own motion model when reading it back, dropping the filter's
		// covariance. The other method keeps the PDF as written (and apps that sample the
		// motion, pf-localization, draw from it).
		act.estimationMethod = mrpt::obs::CActionRobotMovement2D::emScan2DMatching;
		act.rawOdometryIncrementReading = inc;
		act.poseChange = mrpt::poses::CPosePDFGaussian::Create(
		    inc, mrpt::math::CMatrixDouble33(incrementCovariance(*last_, at)));
		mrpt::obs::CActionCollection acts;
		acts.insert(act);
		mrpt::obs::CSensoryFrame sf;
		for (const auto& o : obs) sf.insert(o);
		auto ar = mrpt::serialization::archiveFrom(file_);
		ar << acts << sf;
		last_ = at;
		++stats.frames;
		stats.observations += obs.size();
	}

	void commit()
	{
		file_.close();
		path_.commit();
	}

	std::optional<Planar> first_;  ///< the frame before the first one: the first estimate
	MrptOdometryStats stats;

private:
	io::AtomicPath path_;
	mrpt::io::CFileOutputStream file_;
	std::optional<Planar> last_;

	/** The covariance of last⁻¹ ⊕ at: the filter's growth over the frame, P_at − P_last,
	 *  rotated into last's body axes. A dead-reckoning filter (nothing corrects x, y, yaw
	 *  absolutely) adds independent errors, so that growth is the increment's covariance;
	 *  made symmetric positive definite (σ ≥ 0.1 mm, 0.1 mrad) for apps that sample it. */
	static Eigen::Matrix3d incrementCovariance(const Planar& last, const Planar& at)
	{
		const double c = std::cos(last.pose.phi()), s = std::sin(last.pose.phi());
		Eigen::Matrix3d J = Eigen::Matrix3d::Identity();
		J.topLeftCorner<2, 2>() << c, s, -s, c;  // world → last's body axes
		Eigen::Matrix3d C = J * (at.cov - last.cov) * J.transpose();
		C = 0.5 * (C + C.transpose());
		Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(C);
		Eigen::Vector3d ev = es.eigenvalues().cwiseMax(1e-8);
		return es.eigenvectors() * ev.asDiagonal() * es.eigenvectors().transpose();
	}
};

/** The estimates of a run, one at a time, with the observations between them. */
template <class OnState, class OnObservation>
void stream(const std::string& file, OnState on_state, OnObservation on_obs)
{
	io::RawlogReader in(file);
	while (auto obj = in.next())
	{
		if (auto st = std::dynamic_pointer_cast<CObservationSkidSteerState>(obj))
			on_state(planar(*st));
		else
			io::forEachItem(
			    obj,
			    [&](const CObservation::Ptr& o)
			    {
				    if (o) on_obs(o);
			    },
			    [](const auto&) {});
	}
}
}  // namespace

MrptOdometryStats writeMrptOdometry(const std::string& estimates_rawlog, const std::string& out)
{
	Writer w(out);
	std::optional<Planar> prev;  ///< the latest estimate
	// Range observations wait for the estimate after their time: a frame's pose is
	// interpolated between the two estimates around it.
	std::deque<CObservation::Ptr> pending;
	const auto flush = [&](const Planar* next)
	{
		while (!pending.empty())
		{
			const double t = mrpt::Clock::toDouble(pending.front()->timestamp);
			if (next && next->t < t) return;
			std::vector<CObservation::Ptr> same;
			while (!pending.empty() && mrpt::Clock::toDouble(pending.front()->timestamp) == t)
				same.push_back(pending.front()), pending.pop_front();
			w.frame(!next ? *prev : (prev && prev->t <= t ? interpolate(*prev, *next, t) : *next),
			        same);
		}
	};
	stream(
	    estimates_rawlog,
	    [&](const Planar& p)
	    {
		    ++w.stats.states;
		    if (!w.first_) w.first_ = p;
		    flush(&p);
		    prev = p;
	    },
	    [&](const CObservation::Ptr& o)
	    {
		    if (!isRange(*o)) return;
		    // In time order (the reader's reordering window may deliver one late).
		    auto at = pending.end();
		    while (at != pending.begin() && (*std::prev(at))->timestamp > o->timestamp) --at;
		    pending.insert(at, o);
	    });
	if (!prev) throw std::runtime_error(estimates_rawlog + ": no skidloc estimates in it");
	flush(nullptr);
	if (w.stats.frames == 0)
	{
		// No range observations: the odometry alone, at 5 Hz, with empty sensory frames.
		double next_t = w.first_->t;
		stream(
		    estimates_rawlog,
		    [&](const Planar& p)
		    {
			    if (p.t + 1e-4 < next_t) return;  // stamps of 1.7e9 s: 0.2 µs steps
			    w.frame(p, {});
			    next_t = p.t + 0.2;
		    },
		    [](const CObservation::Ptr&) {});
	}
	w.commit();
	return w.stats;
}

MrptOdometryStats writeMrptSimpleMap(const std::string& estimates_rawlog,
                                     const std::string& poses_tum, const std::string& out)
{
	MrptOdometryStats st;
	std::vector<Planar> poses;
	std::vector<CObservation::Ptr> obs;
	stream(
	    estimates_rawlog,
	    [&](const Planar& p)
	    {
		    ++st.states;
		    if (poses_tum.empty()) poses.push_back(p);
	    },
	    [&](const CObservation::Ptr& o)
	    {
		    if (isRange(*o)) obs.push_back(o);
	    });
	if (!poses_tum.empty())
		for (const auto& p : io::readTum(poses_tum))
		{
			const Eigen::Vector3d x = p.orientation.toRotationMatrix().col(0);
			Planar q;
			q.t = p.t;
			q.pose = mrpt::poses::CPose2D(p.position.x(), p.position.y(), std::atan2(x.y(), x.x()));
			poses.push_back(q);
		}
	const std::string& from = poses_tum.empty() ? estimates_rawlog : poses_tum;
	if (poses.size() < 2) throw std::runtime_error(from + ": fewer than 2 poses to map with");
	std::stable_sort(obs.begin(), obs.end(),
	                 [](const auto& a, const auto& b) { return a->timestamp < b->timestamp; });
	mrpt::maps::CSimpleMap map;
	for (std::size_t i = 0; i < obs.size();)
	{
		const auto stamp = obs[i]->timestamp;
		auto sf = mrpt::obs::CSensoryFrame::Create();
		for (; i < obs.size() && obs[i]->timestamp == stamp; ++i) sf->insert(obs[i]);
		const double t = mrpt::Clock::toDouble(stamp);
		if (t < poses.front().t || t > poses.back().t) continue;  // not covered by the poses
		const auto b = std::lower_bound(poses.begin(), poses.end(), t,
		                                [](const Planar& p, double x) { return p.t < x; });
		const Planar at = b == poses.begin() ? *b : interpolate(*std::prev(b), *b, t);
		map.insert(mrpt::poses::CPose3DPDFGaussian::Create(mrpt::poses::CPose3D(at.pose)), sf);
		++st.frames;
		st.observations += sf->size();
	}
	io::AtomicPath path(out);
	if (!map.saveToFile(path.tempPath()))
		throw std::runtime_error(out + ": cannot write the simple map");
	path.commit();
	return st;
}
}  // namespace skidloc::pipeline
