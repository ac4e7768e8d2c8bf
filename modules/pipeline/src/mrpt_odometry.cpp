#include <skidloc/io/atomic_file.h>
#include <skidloc/io/errors.h>
#include <skidloc/io/tum_writer.h>
#include <skidloc/pipeline/mrpt_frames.h>
#include <skidloc/pipeline/mrpt_odometry.h>

#include <mrpt/io/CFileOutputStream.h>
#include <mrpt/maps/CSimpleMap.h>
#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CActionRobotMovement2D.h>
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
using namespace mrpt_frames;

class Writer
{
public:
	/** The file is opened with the first frame (a run's output folder is made by the run). */
	explicit Writer(const std::string& out) : out_(out) {}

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
		auto ar = mrpt::serialization::archiveFrom(file());
		ar << acts << sf;
		last_ = at;
		++stats.frames;
		stats.observations += obs.size();
	}

	void commit()
	{
		file().close();
		path_->commit();
	}

	std::optional<Planar> first_;  ///< the frame before the first one: the first estimate
	MrptOdometryStats stats;

private:
	const std::string out_;
	std::optional<io::AtomicPath> path_;
	std::optional<mrpt::io::CFileOutputStream> file_;
	std::optional<Planar> last_;

	/** The covariance of last⁻¹ ⊕ at: the filter's growth over the frame, P_at − P_last,
	 *  rotated into last's body axes. A dead-reckoning filter (nothing corrects x, y, yaw
	 *  absolutely) adds independent errors, so that growth is the increment's covariance;
	 *  made symmetric positive definite (σ ≥ 0.1 mm, 0.1 mrad) for apps that sample it. */
	mrpt::io::CFileOutputStream& file()
	{
		if (file_) return *file_;
		path_.emplace(out_);
		try
		{
			file_.emplace(path_->tempPath());  // MRPT throws when it cannot open it
		}
		catch (const std::exception&)
		{
			file_.reset();
		}
		if (!file_ || !file_->fileOpenCorrectly())
			throw io::OutputError(out_ + ": cannot write the odometry rawlog");
		return *file_;
	}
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

/** writeMrptOdometry()'s frames, streamed: range observations wait for the estimate after
 *  their time (a frame's pose is interpolated between the two estimates around it). */
class OdometryFrames
{
public:
	explicit OdometryFrames(const std::string& out) : w_(out) {}
	void estimate(const estimation::EstimatorState& st)
	{
		const Planar p = planar(st);
		++w_.stats.states;
		if (!w_.first_) w_.first_ = p;
		flush(&p);
		prev_ = p;
		// Without range observations, the odometry alone at 5 Hz: its frames are kept
		// aside until the end tells whether any range observation came.
		if (p.t + 1e-4 >= next_odometry_t_)  // stamps of 1.7e9 s: 0.2 µs steps
			odometry_only_.push_back(p), next_odometry_t_ = p.t + 0.2;
	}
	void input(const mrpt::serialization::CSerializable::Ptr& obj)
	{
		rangeObservations(
		    obj,
		    [&](const CObservation::Ptr& o)
		    {
			    // In time order (the reader's reordering window may deliver
			    // one late).
			    auto at = pending_.end();
			    while (at != pending_.begin() && (*std::prev(at))->timestamp > o->timestamp) --at;
			    pending_.insert(at, o);
		    });
	}
	/** Writes what waits; throws naming `from` when no estimate came. */
	void finish(const std::string& from)
	{
		if (!prev_) throw io::InputError(from + ": no skidloc estimates in it");
		flush(nullptr);
		if (w_.stats.frames == 0)
			for (const auto& p : odometry_only_) w_.frame(p, {});
	}
	void commit() { w_.commit(); }
	const MrptOdometryStats& stats() const { return w_.stats; }

private:
	Writer w_;
	std::optional<Planar> prev_;  ///< the latest estimate
	std::deque<CObservation::Ptr> pending_;
	std::vector<Planar> odometry_only_;
	double next_odometry_t_ = -INFINITY;

	void flush(const Planar* next)
	{
		while (!pending_.empty())
		{
			const double t = mrpt::Clock::toDouble(pending_.front()->timestamp);
			if (next && next->t < t) return;
			std::vector<CObservation::Ptr> same;
			while (!pending_.empty() && mrpt::Clock::toDouble(pending_.front()->timestamp) == t)
				same.push_back(pending_.front()), pending_.pop_front();
			w_.frame(!next                    ? *prev_
			         : prev_ && prev_->t <= t ? interpolate(*prev_, *next, t)
			                                  : *next,
			         same);
		}
	}
};

/** writeMrptSimpleMap()'s keyframes: the range observations and the poses to put them at. */
class SimpleMapFrames
{
public:
	SimpleMapFrames(std::string poses_tum, std::string out)
	    : poses_tum_(std::move(poses_tum)), out_(std::move(out))
	{
	}
	void estimate(const estimation::EstimatorState& st)
	{
		++stats_.states;
		if (poses_tum_.empty()) poses_.push_back(planar(st));
	}
	void input(const mrpt::serialization::CSerializable::Ptr& obj)
	{
		rangeObservations(obj, [&](const CObservation::Ptr& o) { obs_.push_back(o); });
	}
	/** Writes the map under a temporary name; `from`: what the estimates came from, for
	 *  errors. Throws when there are fewer than 2 poses to map with. */
	void finish(const std::string& from);
	/** Renames it onto its name. */
	void commit() { path_->commit(); }
	bool mapsAtGivenPoses() const { return !poses_tum_.empty(); }
	const MrptOdometryStats& stats() const { return stats_; }

private:
	const std::string poses_tum_, out_;
	std::optional<io::AtomicPath> path_;
	MrptOdometryStats stats_;
	std::vector<Planar> poses_;
	std::vector<CObservation::Ptr> obs_;
};

void SimpleMapFrames::finish(const std::string& from_estimates)
{
	if (!poses_tum_.empty())
		for (const auto& p : io::readTum(poses_tum_))
		{
			const Eigen::Vector3d x = p.orientation.toRotationMatrix().col(0);
			Planar q;
			q.t = p.t;
			q.pose = mrpt::poses::CPose2D(p.position.x(), p.position.y(), std::atan2(x.y(), x.x()));
			poses_.push_back(q);
		}
	const std::string& from = poses_tum_.empty() ? from_estimates : poses_tum_;
	if (poses_.size() < 2) throw io::InputError(from + ": fewer than 2 poses to map with");
	std::stable_sort(obs_.begin(), obs_.end(),
	                 [](const auto& a, const auto& b) { return a->timestamp < b->timestamp; });
	mrpt::maps::CSimpleMap map;
	for (std::size_t i = 0; i < obs_.size();)
	{
		const auto stamp = obs_[i]->timestamp;
		auto sf = mrpt::obs::CSensoryFrame::Create();
		for (; i < obs_.size() && obs_[i]->timestamp == stamp; ++i) sf->insert(obs_[i]);
		const double t = mrpt::Clock::toDouble(stamp);
		if (t < poses_.front().t || t > poses_.back().t) continue;  // not covered by the poses
		const auto b = std::lower_bound(poses_.begin(), poses_.end(), t,
		                                [](const Planar& p, double x) { return p.t < x; });
		const Planar at = b == poses_.begin() ? *b : interpolate(*std::prev(b), *b, t);
		map.insert(mrpt::poses::CPose3DPDFGaussian::Create(mrpt::poses::CPose3D(at.pose)), sf);
		++stats_.frames;
		stats_.observations += sf->size();
	}
	path_.emplace(out_);
	if (!map.saveToFile(path_->tempPath()))
		throw io::OutputError(out_ + ": cannot write the simple map");
}
}  // namespace

MrptOdometryStats writeMrptOdometry(const std::string& estimates_rawlog, const std::string& out)
{
	OdometryFrames f(out);
	replayFile(estimates_rawlog, f);
	f.finish(estimates_rawlog);
	f.commit();
	return f.stats();
}

MrptOdometryStats writeMrptSimpleMap(const std::string& estimates_rawlog,
                                     const std::string& poses_tum, const std::string& out)
{
	SimpleMapFrames f(poses_tum, out);
	replayFile(estimates_rawlog, f);
	f.finish(estimates_rawlog);
	f.commit();
	return f.stats();
}

/** The two writers as one stage of the run. */
class MrptAppsStage::Impl
{
public:
	std::optional<OdometryFrames> odometry;
	std::optional<SimpleMapFrames> simplemap;
	std::string from;  ///< what the estimates are named by in errors
	const std::atomic<bool>* stop = nullptr;
};

MrptAppsStage::MrptAppsStage(const MrptAppsOutputs& o) : impl_(std::make_unique<Impl>())
{
	impl_->from = o.rawlog;
	impl_->stop = o.stop;
	if (!o.odometry.empty()) impl_->odometry.emplace(o.odometry);
	if (!o.simplemap.empty()) impl_->simplemap.emplace(o.map_poses, o.simplemap);
}
MrptAppsStage::~MrptAppsStage() = default;
void MrptAppsStage::onInput(const mrpt::serialization::CSerializable::Ptr& obj, const RawBytes&)
{
	if (impl_->odometry) impl_->odometry->input(obj);
	if (impl_->simplemap) impl_->simplemap->input(obj);
}
void MrptAppsStage::onEstimate(const estimation::EstimatorState& st, const EstimateNotes&)
{
	if (impl_->odometry) impl_->odometry->estimate(st);
	if (impl_->simplemap) impl_->simplemap->estimate(st);
}
void MrptAppsStage::finish()
{
	// Made here, where an error is the run's (its summary.json says it), and renamed in
	// commit(). Without estimates there is nothing to make: the run says why (no motion
	// source), or the caller (written() false); stopped before two poses, likewise.
	auto& m = *impl_;
	const bool stopped = m.stop && m.stop->load();
	if (m.simplemap && (m.simplemap->mapsAtGivenPoses() || m.simplemap->stats().states > 0))
	{
		try
		{
			m.simplemap->finish(m.from);
			simplemap_made_ = true;
		}
		catch (const std::exception&)
		{
			if (!stopped) throw;
		}
	}
	if (m.odometry && m.odometry->stats().states > 0)
	{
		m.odometry->finish(m.from);
		odometry_made_ = true;
	}
}
void MrptAppsStage::commit()
{
	if (simplemap_made_) impl_->simplemap->commit();
	if (odometry_made_) impl_->odometry->commit();
}
bool MrptAppsStage::written() const
{
	return (!impl_->simplemap || simplemap_made_) && (!impl_->odometry || odometry_made_);
}
MrptOdometryStats MrptAppsStage::odometryStats() const
{
	return impl_->odometry ? impl_->odometry->stats() : MrptOdometryStats{};
}
MrptOdometryStats MrptAppsStage::simplemapStats() const
{
	return impl_->simplemap ? impl_->simplemap->stats() : MrptOdometryStats{};
}
}  // namespace skidloc::pipeline
