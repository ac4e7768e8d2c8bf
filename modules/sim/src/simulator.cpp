#include <skidloc/dynamics/integrator.h>
#include <skidloc/io/atomic_file.h>
#include <skidloc/io/rawlog_names.h>
#include <skidloc/kinematics/s_model.h>
#include <skidloc/mrpt/CActionSkidSteerMovement.h>
#include <skidloc/mrpt/register.h>
#include <skidloc/sim/kinematic_icr.h>
#include <skidloc/sim/lidar.h>
#include <skidloc/sim/simulator.h>
#include <skidloc/sim/truth_writer.h>

#include <mrpt/io/CFileGZOutputStream.h>
#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CObservationIMU.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/serialization/CArchive.h>

#include <cmath>
#include <optional>
#include <random>

namespace skidloc::sim
{
SimOutputs SimOutputs::beside(const std::string& rawlog)
{
	const std::string base = io::rawlogBase(rawlog);
	return {rawlog, base + ".gt.tum", base + ".truth.csv", base + ".slides.json"};
}

namespace
{
using Ground = std::array<const dynamics::TerrainMaterial*, dynamics::kWheels>;

/** Emits samples at a fixed rate from a simulation running at a faster one. */
struct Schedule
{
	double period;
	double next = 0;
	bool due(double t) const { return t + 1e-9 >= next; }
	void advance() { next += period; }
};

/** The firmware side of the wheel encoders: ticks, and diff-drive odometry from them. */
class EncoderFirmware
{
public:
	/** `r`: what the firmware believes (robot.yaml); `real_ticks_per_rev`: the encoder's own
	 *  resolution (0: robot.yaml's). */
	EncoderFirmware(const io::RobotConfig& r, long real_ticks_per_rev)
	    : r_(r), real_(real_ticks_per_rev > 0 ? real_ticks_per_rev : r.encoder_ticks_per_rev)
	{
	}
	void reading(double t, double angle_l, double angle_r, mrpt::obs::CObservationOdometry& o,
	             CActionSkidSteerMovement* action)
	{
		const double per_rad = r_.encoder_ticks_per_rev / (2 * M_PI);
		// The encoder counts its own ticks; the firmware reports them in robot.yaml's.
		const double ratio = static_cast<double>(r_.encoder_ticks_per_rev) / real_;
		const auto ticks = [&](double angle)
		{
			const double real = std::floor(angle * real_ / (2 * M_PI));
			return static_cast<int64_t>(ratio == 1.0 ? real : std::floor(real * ratio));
		};
		const auto tl = ticks(angle_l), tr = ticks(angle_r);
		o.timestamp = mrpt::Clock::fromDouble(kSimEpoch + t);
		o.sensorLabel = "wheels";
		o.hasEncodersInfo = true;
		o.encoderLeftTicks = static_cast<int32_t>(tl);
		o.encoderRightTicks = static_cast<int32_t>(tr);
		if (has_prev_)
		{
			const double dt = t - t_prev_;
			const double wl = (tl - tl_prev_) / per_rad / dt, wr = (tr - tr_prev_) / per_rad / dt;
			const double v = 0.5 * r_.wheel_radius * (wl + wr);
			const double w = r_.wheel_radius * (wr - wl) / r_.track_width;
			o.hasVelocities = true;
			o.velocityLocal = {v, 0.0, w};
			pose_ = pose_ + mrpt::poses::CPose2D(v * dt, 0, w * dt);  // what firmware reports
			if (action)
			{
				action->timestamp = o.timestamp;
				action->dt = dt;
				action->omega_left = wl;
				action->omega_right = wr;
				action->has_encoder_ticks = true;
				action->encoder_ticks_left = tl;
				action->encoder_ticks_right = tr;
				action->geometry = r_.geometry();
			}
		}
		o.odometry = pose_;
		has_prev_ = true;
		t_prev_ = t;
		tl_prev_ = tl;
		tr_prev_ = tr;
	}
	bool hasPrevious() const { return has_prev_; }

private:
	io::RobotConfig r_;
	long real_;
	bool has_prev_ = false;
	double t_prev_ = 0;
	int64_t tl_prev_ = 0, tr_prev_ = 0;
	mrpt::poses::CPose2D pose_;
};

/** What moves the robot: the tyre-force dynamics (RK4) or the kinematic ICR model. */
class Plant
{
public:
	Plant(const Scenario& sc, const io::RobotConfig& robot, unsigned long seed)
	    : p_(robot.dynamicsParams()), kinematic_(sc.model == Scenario::Model::kinematic_icr)
	{
		if (kinematic_) icr_.emplace(sc.kinematic_icr, robot, seed);
	}
	const dynamics::RobotDynamicsParams& params() const { return p_; }
	dynamics::DynamicsOutput evaluate(const dynamics::PlanarState& s, double wl, double wr,
	                                  const Ground& g) const
	{
		return kinematic_ ? icr_->evaluate(s, wl, wr, g)
		                  : dynamics::robotDynamics(p_, s, wl, wr, g);
	}
	dynamics::PlanarState step(const dynamics::PlanarState& s, double wl, double wr,
	                           const Ground& g, double dt)
	{
		return kinematic_ ? icr_->step(s, wl, wr, g, dt) : dynamics::rk4Step(p_, s, wl, wr, g, dt);
	}

private:
	dynamics::RobotDynamicsParams p_;
	bool kinematic_;
	std::optional<KinematicIcrModel> icr_;
};

/** What an IMU at r_M reports for one sample: the mean specific force and yaw rate over the
 *  interval since the previous sample, from the motion the integrator actually produced.
 *  (The derivative at the sample instant is no such thing: at low speed the tyre forces are
 *  stiff (slip = Δv/0.05 m/s), so inside an RK4 step the stages disagree, and at a start the
 *  instantaneous acceleration read 1.5 m/s² while the robot gained 0.67 m/s per second.) */
class ImuAverager
{
public:
	explicit ImuAverager(const Eigen::Vector3d& imu_position) : m_(imu_position) {}

	/** One integration step from `a` to `b` over `dt`. */
	void add(const dynamics::PlanarState& a, const dynamics::PlanarState& b, double dt)
	{
		// Body-frame acceleration of G over the step, a = (u̇ − ψ̇v, v̇ + ψ̇u) at the midpoint.
		const double u = 0.5 * (a.v_x + b.v_x), v = 0.5 * (a.v_y + b.v_y);
		const double w = 0.5 * (a.yaw_rate + b.yaw_rate), wd = (b.yaw_rate - a.yaw_rate) / dt;
		force_ += dt * atImu({(b.v_x - a.v_x) / dt - w * v, (b.v_y - a.v_y) / dt + w * u}, w, wd);
		yaw_ += dt * w;
		time_ += dt;
	}
	/** The sample: means since the previous one (or the state's own values before any step),
	 *  then starts a new interval. */
	std::pair<Eigen::Vector3d, double> take(const dynamics::PlanarState& s,
	                                        const dynamics::DynamicsOutput& d)
	{
		std::pair<Eigen::Vector3d, double> r;
		if (time_ > 0)
			r = {force_ / time_, yaw_ / time_};
		else
			r = {atImu(d.accel_body.head<2>(), s.yaw_rate, d.yaw_accel), s.yaw_rate};
		force_.setZero();
		yaw_ = time_ = 0;
		return r;
	}

private:
	/** Specific force at r_M from the planar acceleration a_G of G, the yaw rate w and its
	 *  rate wd: a_M = a_G + ψ̈ ẑ × r_M − ψ̇² r_M (planar), plus +g on z. */
	Eigen::Vector3d atImu(const Eigen::Vector2d& a_G, double w, double wd) const
	{
		return {a_G.x() - wd * m_.y() - w * w * m_.x(), a_G.y() + wd * m_.x() - w * w * m_.y(),
		        9.81};
	}

	Eigen::Vector3d m_, force_ = Eigen::Vector3d::Zero();
	double yaw_ = 0, time_ = 0;
};

using Ground = std::array<const dynamics::TerrainMaterial*, dynamics::kWheels>;

/** The terrain under each wheel of the robot at `s`. */
Ground groundUnder(const dynamics::RobotDynamicsParams& p, const dynamics::PlanarState& s,
                   const TerrainMap& terrain)
{
	Ground ground;
	for (int i = 0; i < dynamics::kWheels; ++i)
	{
		const Eigen::Vector2d pw = p.wheelPosition(i);
		const double c = std::cos(s.yaw), sn = std::sin(s.yaw);
		ground[i] =
		    &terrain.materialAt({s.x + c * pw.x() - sn * pw.y(), s.y + sn * pw.x() + c * pw.y()});
	}
	return ground;
}

/** The IMU's reading at t: the means since the last one, in the IMU's frame, with its errors. */
mrpt::obs::CObservationIMU::Ptr imuReading(double t, const io::RobotConfig& robot,
                                           const Scenario& sc, ImuAverager& mean, ImuErrors& errors,
                                           const dynamics::PlanarState& s,
                                           const dynamics::DynamicsOutput& d)
{
	auto o = mrpt::obs::CObservationIMU::Create();
	o->timestamp = mrpt::Clock::fromDouble(kSimEpoch + t);
	o->sensorLabel = "imu";
	o->sensorPose = mrpt::poses::CPose3D(robot.imu_position.x(), robot.imu_position.y(),
	                                     robot.imu_position.z(), 0, 0, 0);
	auto [acc, yaw_rate] = mean.take(s, d);
	Eigen::Vector3d gyr(0, 0, yaw_rate);
	sc.mismatch.toImuFrame(acc, gyr);
	errors.corrupt(acc, gyr);
	using namespace mrpt::obs;
	o->set(IMU_X_ACC, acc.x());
	o->set(IMU_Y_ACC, acc.y());
	o->set(IMU_Z_ACC, acc.z());
	o->set(IMU_WX, gyr.x());
	o->set(IMU_WY, gyr.y());
	o->set(IMU_WZ, gyr.z());
	return o;
}
/** A wheel reading at t, unless the encoders drop it: the odometry observation, with the action
 *  collection before it when the scenario records actions. */
void writeWheelReading(mrpt::serialization::CArchive& arch, double t, double angle_l,
                       double angle_r, bool actions, EncoderFirmware& encoders,
                       EncoderDropouts& dropouts, SimStats& st)
{
	auto o = mrpt::obs::CObservationOdometry::Create();
	auto a = CActionSkidSteerMovement::Create();
	const bool had_prev = encoders.hasPrevious();
	if (dropouts.drop()) return;
	encoders.reading(t, angle_l, angle_r, *o, actions ? a.get() : nullptr);
	if (actions && had_prev)
	{
		mrpt::obs::CActionCollection acts;
		acts.insert(*a);
		arch << acts;
		++st.actions;
	}
	arch << *o;
	++st.odometry;
}

/** When each sensor, the ground truth and the progress report are next due. */
struct Schedules
{
	explicit Schedules(const Scenario& sc)
	    : imu{1.0 / sc.sensors.imu.rate},
	      wheels{1.0 / sc.sensors.wheels.rate},
	      lidar{1.0 / sc.sensors.lidar.rate},
	      lidar2d{1.0 / sc.sensors.lidar2d.rate},
	      gt{1.0 / sc.sensors.ground_truth.rate}
	{
	}
	Schedule imu, wheels, lidar, lidar2d, gt, progress{1.0};
};
}  // namespace

SimStats runSimulation(const Scenario& sc, const io::RobotConfig& robot, unsigned long seed,
                       const SimOutputs& out, const std::function<void(double)>& progress)
{
	registerAllClasses_skidloc_mrpt();
	io::AtomicPath rawlog_path(out.rawlog);
	// `robot` is what robot.yaml says; `real` is the robot simulated (mismatch knobs).
	const io::RobotConfig real = sc.mismatch.trueRobot(robot);
	TruthWriter truth(out, sc, real, seed);
	LidarSimulator lidar(sc.sensors.lidar, sc.world, seed);
	Lidar2DSimulator lidar2d(sc.sensors.lidar2d, sc.world, seed);
	std::mt19937_64 rng(seed);
	ImuErrors imu_errors(sc.sensors.imu, rng);
	ImuAverager imu_mean(real.imu_position);
	EncoderFirmware encoders(robot, sc.mismatch.encoder_ticks_per_rev);
	EncoderDropouts dropouts(sc.mismatch, seed);
	Plant plant(sc, real, seed);
	SimStats st;
	const auto& p = plant.params();
	const double dt = 1.0 / sc.dynamics_rate;
	dynamics::PlanarState s;
	s.x = sc.start_x, s.y = sc.start_y, s.yaw = sc.start_yaw;
	double angle_l = 0, angle_r = 0;
	Schedules due(sc);
	{
		mrpt::io::CFileGZOutputStream f;
		if (!f.open(rawlog_path.tempPath()))
			throw std::runtime_error("cannot write '" + out.rawlog + "'");
		auto arch = mrpt::serialization::archiveFrom(f);
		const long steps = std::lround(sc.duration * sc.dynamics_rate);
		for (long k = 0; k <= steps; ++k)
		{
			const double t = k * dt;
			const auto [wl, wr] = sc.commandAt(t);
			const Ground ground = groundUnder(p, s, sc.terrain);
			const dynamics::DynamicsOutput d = plant.evaluate(s, wl, wr, ground);
			truth.step(t, s, d, wl, wr, ground, dt);

			if (due.imu.due(t))
			{
				arch << *imuReading(t, robot, sc, imu_mean, imu_errors, s, d);
				truth.imuSample(t, s, d, wl, wr);
				++st.imu;
				due.imu.advance();
			}
			if (due.wheels.due(t))
			{
				writeWheelReading(arch, t, angle_l, angle_r, sc.sensors.wheels.actions, encoders,
				                  dropouts, st);
				due.wheels.advance();
			}
			if (sc.sensors.lidar.enabled && due.lidar.due(t))
				arch << *lidar.scan(kSimEpoch + t, s), ++st.scans, due.lidar.advance();
			if (sc.sensors.lidar2d.enabled && due.lidar2d.due(t))
				arch << *lidar2d.scan(kSimEpoch + t, s), ++st.scans_2d, due.lidar2d.advance();
			if (due.gt.due(t))
			{
				truth.groundTruth(t, s);
				++st.gt_poses;
				due.gt.advance();
			}
			if (progress && due.progress.due(t)) progress(t), due.progress.advance();

			const dynamics::PlanarState before = s;
			s = plant.step(s, wl, wr, ground, dt);
			imu_mean.add(before, s, dt);
			angle_l += wl * dt;
			angle_r += wr * dt;
		}
		if (!f.fileOpenCorrectly()) throw std::runtime_error("error writing '" + out.rawlog + "'");
	}
	truth.finish(st);
	rawlog_path.commit();
	return st;
}

}  // namespace skidloc::sim
