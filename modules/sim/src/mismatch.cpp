#include <skidloc/kinematics/rotation.h>
#include <skidloc/sim/mismatch.h>

#include <cmath>

namespace skidloc::sim
{
Mismatch Mismatch::load(io::YamlSection s)
{
	using io::YamlSection;
	Mismatch m;
	m.wheel_radius_scale =
	    s.number("wheel_radius_scale", m.wheel_radius_scale, YamlSection::between(0.5, 2.0));
	m.track_width_scale =
	    s.number("track_width_scale", m.track_width_scale, YamlSection::between(0.5, 2.0));
	if (s.has("imu_misalignment_deg"))
	{
		const auto v = s.numbers("imu_misalignment_deg", 3);
		for (int i = 0; i < 3; ++i)
		{
			if (std::abs(v[i]) > 30)
				s.fail("imu_misalignment_deg", "each angle must be within [-30, 30] degrees");
			m.imu_misalignment[i] = v[i] * M_PI / 180;
		}
	}
	if (s.has("imu_offset"))
	{
		const auto v = s.numbers("imu_offset", 3);
		for (int i = 0; i < 3; ++i)
		{
			if (std::abs(v[i]) > 1) s.fail("imu_offset", "each component must be within [-1, 1] m");
			m.imu_offset[i] = v[i];
		}
	}
	m.encoder_dropout =
	    s.number("encoder_dropout", m.encoder_dropout, YamlSection::between(0, 0.9));
	m.encoder_dropout_burst = static_cast<int>(
	    s.integer("encoder_dropout_burst", m.encoder_dropout_burst, YamlSection::between(1, 1000)));
	m.encoder_ticks_per_rev =
	    s.integer("encoder_ticks_per_rev", m.encoder_ticks_per_rev, YamlSection::between(0, 1e9));
	s.rejectUnknownKeys();
	return m;
}

io::RobotConfig Mismatch::trueRobot(const io::RobotConfig& nominal) const
{
	io::RobotConfig r = nominal;
	r.wheel_radius *= wheel_radius_scale;
	r.track_width *= track_width_scale;
	r.imu_position += imu_offset;
	return r;
}

void Mismatch::toImuFrame(Eigen::Vector3d& accel, Eigen::Vector3d& gyro) const
{
	if (imu_misalignment.isZero()) return;
	// The IMU's axes are R_m = C(roll, pitch, yaw) in B: a body vector v reads R_mᵀ v.
	const Eigen::Matrix3d Rt = kinematics::rotationBodyToInertial(imu_misalignment).transpose();
	accel = Rt * accel;
	gyro = Rt * gyro;
}

EncoderDropouts::EncoderDropouts(const Mismatch& m, unsigned long seed)
    : start_probability_(m.encoder_dropout /
                         (m.encoder_dropout_burst * (1 - m.encoder_dropout) + m.encoder_dropout)),
      burst_(m.encoder_dropout_burst),
      rng_(seed ^ 0xd209f0ffULL)
{
}

bool EncoderDropouts::drop()
{
	if (start_probability_ <= 0) return false;
	if (left_ > 0) return --left_, true;
	if (u_(rng_) < start_probability_)
	{
		left_ = burst_ - 1;
		return true;
	}
	return false;
}

}  // namespace skidloc::sim
