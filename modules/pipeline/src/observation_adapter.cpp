#include <skidloc/io/class_cast.h>
#include <skidloc/mrpt/CActionSkidSteerMovement.h>
#include <skidloc/pipeline/observation_adapter.h>

#include <mrpt/obs/CActionRobotMovement2D.h>
#include <mrpt/obs/CObservationIMU.h>
#include <mrpt/poses/CPosePDFGaussian.h>
#include <mrpt/system/datetime.h>

#include <cmath>
#include <tuple>

namespace skidloc::pipeline
{
using namespace skidloc::estimation;

double toSeconds(const mrpt::Clock::time_point& t)
{
	if (t == INVALID_TIMESTAMP) return kUnknownTime;
	return mrpt::Clock::toDouble(t);
}

bool ObservationAdapter::checkInterval(double dt)
{
	if (!std::isfinite(dt)) return ++skipped_.non_finite, false;
	if (dt <= 0) return ++skipped_.non_positive_interval, false;
	return true;
}

std::optional<Sample> ObservationAdapter::fromObservation(const mrpt::obs::CObservation& obs)
{
	if (const auto* imu = io::classCast<mrpt::obs::CObservationIMU>(obs))
	{
		using namespace mrpt::obs;
		for (auto k : {IMU_X_ACC, IMU_Y_ACC, IMU_Z_ACC, IMU_WX, IMU_WY, IMU_WZ})
			if (!imu->has(k)) return ++skipped_.imu_missing_fields, std::nullopt;
		ImuSample s;
		s.t = toSeconds(imu->timestamp);
		s.accel_body = {imu->get(IMU_X_ACC), imu->get(IMU_Y_ACC), imu->get(IMU_Z_ACC)};
		s.gyro_body = {imu->get(IMU_WX), imu->get(IMU_WY), imu->get(IMU_WZ)};
		if (!s.accel_body.allFinite() || !s.gyro_body.allFinite() || s.t == kUnknownTime)
			return ++skipped_.non_finite, std::nullopt;
		return s;
	}
	if (const auto* odo = io::classCast<mrpt::obs::CObservationOdometry>(obs))
		return fromOdometry(*odo);
	return std::nullopt;
}

std::optional<Sample> ObservationAdapter::fromOdometry(const mrpt::obs::CObservationOdometry& o)
{
	const bool finite = std::isfinite(o.odometry.x()) && std::isfinite(o.odometry.y()) &&
	                    std::isfinite(o.odometry.phi()) &&
	                    (!o.hasVelocities || (std::isfinite(o.velocityLocal.vx) &&
	                                          std::isfinite(o.velocityLocal.omega)));
	if (!finite || o.timestamp == INVALID_TIMESTAMP) return ++skipped_.non_finite, std::nullopt;

	const std::optional<OdometryReading> prev = last_odom_;
	if (prev && o.timestamp < prev->timestamp)
	{
		// A reading from the past: keep the newest as reference, drop this one.
		return ++skipped_.non_positive_interval, std::nullopt;
	}
	last_odom_ = OdometryReading{o.timestamp, o.hasEncodersInfo, o.encoderLeftTicks,
	                             o.encoderRightTicks, o.odometry};
	const double t = toSeconds(o.timestamp);
	if (o.hasEncodersInfo) encoders_.add({t, o.encoderLeftTicks, o.encoderRightTicks});
	if (!prev) return std::nullopt;  // the first reading only sets the reference

	const double dt = t - toSeconds(prev->timestamp);
	if (!checkInterval(dt)) return std::nullopt;

	const double r = robot_.wheel_radius, W = robot_.track_width;
	if (o.hasEncodersInfo && prev->has_ticks)
	{
		// Absolute tick counts (CObservationOdometry's convention); int32 wrap-around handled
		// by the unsigned difference. From the previous reading, or from further back when
		// the encoder is coarser than one interval allows (EncoderSpeed).
		WheelSpeedSample s{t, dt, 0, 0};
		if (const auto w = encoders_.speeds(); w && encoders_.window() > 0)
			std::tie(s.omega_l, s.omega_r) = *w;
		else
			std::tie(s.omega_l, s.omega_r) =
			    encoders_.speedsBetween({toSeconds(prev->timestamp), prev->ticks_l, prev->ticks_r},
			                            {t, o.encoderLeftTicks, o.encoderRightTicks});
		return s;
	}
	if (o.hasVelocities)
	{
		// Differential-drive inversion of the reported (v, ψ̇): the wheel speeds a no-slip
		// robot would need, which the skid-steer model then reinterprets.
		const double v = o.velocityLocal.vx, w = o.velocityLocal.omega;
		return WheelSpeedSample{t, dt, (v - 0.5 * W * w) / r, (v + 0.5 * W * w) / r};
	}
	OdometryIncrementSample s;
	s.t = t;
	s.dt = dt;
	const mrpt::poses::CPose2D d = o.odometry - prev->pose;
	s.delta = {d.x(), d.y(), d.phi()};
	return s;
}

std::optional<Sample> ObservationAdapter::fromAction(const mrpt::obs::CAction& act)
{
	if (const auto* ss = io::classCast<CActionSkidSteerMovement>(act))
	{
		if (!std::isfinite(ss->omega_left) || !std::isfinite(ss->omega_right))
			return ++skipped_.non_finite, std::nullopt;
		if (!checkInterval(ss->dt)) return std::nullopt;
		WheelSpeedSample s{toSeconds(ss->timestamp), ss->dt, ss->omega_left, ss->omega_right};
		if (ss->has_encoder_ticks && s.t != kUnknownTime)
		{
			// Its ticks are absolute counts too: a coarse encoder's speeds are taken over the
			// window it needs (the action's own speeds otherwise).
			const auto low32 = [](int64_t c)
			{ return static_cast<int32_t>(static_cast<uint32_t>(static_cast<uint64_t>(c))); };
			encoders_.add({s.t, low32(ss->encoder_ticks_left), low32(ss->encoder_ticks_right)});
			if (const auto w = encoders_.speeds(); w && encoders_.window() > 0)
				std::tie(s.omega_l, s.omega_r) = *w;
		}
		return s;
	}
	if (const auto* mv = io::classCast<mrpt::obs::CActionRobotMovement2D>(act))
	{
		if (!mv->poseChange) return ++skipped_.odometry_without_pose_change, std::nullopt;
		mrpt::poses::CPosePDFGaussian g;
		g.copyFrom(*mv->poseChange);
		OdometryIncrementSample s;
		s.t = toSeconds(mv->timestamp);
		s.delta = {g.mean.x(), g.mean.y(), g.mean.phi()};
		for (int i = 0; i < 3; ++i)
			for (int j = 0; j < 3; ++j) s.cov(i, j) = g.cov(i, j);
		if (!s.delta.allFinite() || !s.cov.allFinite()) return ++skipped_.non_finite, std::nullopt;
		return s;
	}
	return std::nullopt;
}

}  // namespace skidloc::pipeline
