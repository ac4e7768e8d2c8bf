#include <skidloc/estimation/estimator_factory.h>
#include <skidloc/io/atomic_file.h>
#include <skidloc/io/rawlog_reader.h>
#include <skidloc/io/tum_writer.h>
#include <skidloc/pipeline/observation_adapter.h>
#include <skidloc/pipeline/progress.h>
#include <skidloc/pipeline/replay.h>

#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CObservation.h>
#include <mrpt/obs/CSensoryFrame.h>

#include <Eigen/Geometry>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <vector>

namespace skidloc::pipeline
{
namespace
{
namespace fs = std::filesystem;
using nlohmann::json;

/** The per-run state of one replay: counts, pending untimed samples, writers. */
class ReplayRun
{
   public:
	ReplayRun(const ReplayOptions& o)
		: opt_(o), adapter_(o.config.robot), reader_(o.rawlog), tum_(prepareOut(o) + "/trajectory.tum")
	{
		estimator_ = estimation::createEstimator(o.config.estimator_class);
		io::YamlSection params(
			o.config.estimator_params, o.config.file, "estimator.params");
		estimator_->initialize(o.config.robot, params);
	}

	void handle(const mrpt::serialization::CSerializable::Ptr& obj)
	{
		if (auto sf = std::dynamic_pointer_cast<mrpt::obs::CSensoryFrame>(obj))
		{
			for (const auto& o : *sf) handleObservation(*o);
		}
		else if (auto acts = std::dynamic_pointer_cast<mrpt::obs::CActionCollection>(obj))
		{
			for (const auto& a : *acts)
				if (auto s = adapter_.fromAction(*a)) dispatch(*s);
		}
		else if (auto o = std::dynamic_pointer_cast<mrpt::obs::CObservation>(obj))
			handleObservation(*o);
		else
			++other_objects_;
	}

	void finish() { flushPending(last_time_); }

	json summary(double wall_time, const std::string& status, const std::string& error) const
	{
		json s;
		s["rawlog"] = opt_.rawlog;
		s["config"] = opt_.config.file;
		s["estimator"] = opt_.config.estimator_class;
		s["objects_read"] = reader_.objectsRead();
		s["observations"] = observations_;
		s["other_objects"] = other_objects_;
		s["samples"] = {{"imu", n_imu_}, {"wheel_speeds", n_wheels_}, {"odometry_increments", n_odom_}};
		std::size_t total = 0;
		json sk = json::object();
		for (const auto& [k, v] : adapter_.skipped()) sk[k] = v, total += v;
		s["skipped"] = sk;
		s["skipped_total"] = total;
		s["poses_written"] = tum_.count();
		const bool have_t = first_time_ <= last_time_;
		s["data_start"] = have_t ? json(first_time_) : json(nullptr);
		s["data_end"] = have_t ? json(last_time_) : json(nullptr);
		const double duration = have_t ? last_time_ - first_time_ : 0.0;
		s["duration"] = duration;
		s["wall_time"] = wall_time;
		s["realtime_factor"] = wall_time > 0 ? json(duration / wall_time) : json(nullptr);
		const auto st = estimator_->state();
		s["final_pose"] = {{"x", st.position.x()}, {"y", st.position.y()}, {"z", st.position.z()},
						   {"yaw", st.euler.z()}};
		s["status"] = status;
		if (!error.empty()) s["error"] = error;
		return s;
	}

	bool hasMotionSource() const { return n_wheels_ + n_odom_ > 0; }
	io::RawlogReader& reader() { return reader_; }
	void commitTrajectory() { tum_.commit(); }
	double lastTime() const { return last_time_; }

   private:
	const ReplayOptions& opt_;
	ObservationAdapter adapter_;
	io::RawlogReader reader_;
	io::TumWriter tum_;
	std::shared_ptr<Estimator> estimator_;
	std::vector<Sample> pending_;  ///< samples waiting for a timestamp
	double first_time_ = INFINITY, last_time_ = -INFINITY;
	std::size_t observations_ = 0, other_objects_ = 0;
	std::size_t n_imu_ = 0, n_wheels_ = 0, n_odom_ = 0;

	static std::string prepareOut(const ReplayOptions& o)
	{
		std::error_code ec;
		fs::create_directories(o.out_dir, ec);
		if (!fs::is_directory(o.out_dir))
			throw std::runtime_error("cannot create output folder '" + o.out_dir + "'");
		return o.out_dir;
	}

	void handleObservation(const mrpt::obs::CObservation& o)
	{
		++observations_;
		const double t = toSeconds(o.timestamp);
		if (t != kUnknownTime && std::isfinite(t)) flushPending(t), noteTime(t);
		if (auto s = adapter_.fromObservation(o)) dispatch(*s);
	}

	void noteTime(double t)
	{
		first_time_ = std::min(first_time_, t);
		last_time_ = std::max(last_time_, t);
	}

	static double& timeOf(Sample& s)
	{
		return std::visit([](auto& x) -> double& { return x.t; }, s);
	}

	void flushPending(double t)
	{
		if (pending_.empty() || !std::isfinite(t)) return;
		std::vector<Sample> p;
		p.swap(pending_);
		for (auto& s : p)
		{
			timeOf(s) = t;
			dispatch(s);
		}
	}

	void dispatch(Sample s)
	{
		if (timeOf(s) == kUnknownTime)
		{
			pending_.push_back(s);
			return;
		}
		noteTime(timeOf(s));
		if (auto* imu = std::get_if<estimation::ImuSample>(&s))
		{
			++n_imu_;
			estimator_->onImu(*imu);
			return;
		}
		if (auto* w = std::get_if<estimation::WheelSpeedSample>(&s))
			++n_wheels_, estimator_->onWheelSpeeds(*w);
		else if (auto* d = std::get_if<estimation::OdometryIncrementSample>(&s))
			++n_odom_, estimator_->onOdometryIncrement(*d);
		writePose();
	}

	void writePose()
	{
		const auto st = estimator_->state();
		io::StampedPose p;
		p.t = st.t;
		p.position = st.position;
		p.orientation = Eigen::AngleAxisd(st.euler.z(), Eigen::Vector3d::UnitZ()) *
			Eigen::AngleAxisd(st.euler.y(), Eigen::Vector3d::UnitY()) *
			Eigen::AngleAxisd(st.euler.x(), Eigen::Vector3d::UnitX());
		tum_.write(p);
	}
};
}  // namespace

ReplayResult runReplay(const ReplayOptions& opt, const std::atomic<bool>& stop)
{
	const auto t0 = std::chrono::steady_clock::now();
	ReplayRun run(opt);
	Progress progress(opt.progress, "replay");

	ReplayResult res;
	try
	{
		while (auto obj = run.reader().next())
		{
			run.handle(obj);
			progress.update(run.reader().objectsRead(), run.lastTime());
			if (stop.load())
			{
				res.interrupted = true;
				break;
			}
		}
		run.finish();
		if (!res.interrupted && !run.hasMotionSource())
			res.error = opt.rawlog +
				": no motion source: the rawlog holds no CObservationOdometry, "
				"CActionSkidSteerMovement or CActionRobotMovement2D";
	}
	catch (const std::exception& e)
	{
		run.finish();
		res.error = io::oneLine(e);  // reader errors already name the file and object
	}
	progress.done();

	const double wall =
		std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
	const std::string status = !res.error.empty() ? "error" : res.interrupted ? "interrupted" : "ok";
	res.summary = run.summary(wall, status, res.error);
	run.commitTrajectory();
	io::writeFileAtomically(opt.out_dir + "/summary.json", res.summary.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
	return res;
}

}  // namespace skidloc::pipeline
