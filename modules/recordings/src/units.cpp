#include <skidloc/recordings/units.h>

#include <cmath>

namespace skidloc::recordings
{
namespace
{
/** FRD → FLU for a vector: the rotation by π about x. */
Eigen::Vector3d toFlu(const Eigen::Vector3d& v, Frame f)
{
	return f == Frame::frd ? Eigen::Vector3d(v.x(), -v.y(), -v.z()) : v;
}
}  // namespace

ImuRecord imuRecord(double t, const Eigen::Vector3d& gyro, const Eigen::Vector3d& accel,
                    const ImportOptions& o)
{
	ImuRecord r;
	r.t = t;
	r.gyro = toFlu(gyro * o.gyro_scale, o.imu_frame);
	r.accel = toFlu(accel * o.accel_scale, o.imu_frame);
	return r;
}

WheelQuantity quantityOf(WheelUnit u)
{
	switch (u)
	{
		case WheelUnit::rad:
		case WheelUnit::deg:
			return WheelQuantity::angle;
		case WheelUnit::ticks:
			return WheelQuantity::ticks;
		default:
			return WheelQuantity::speed;
	}
}

double wheelValue(double raw, bool left, const ImportOptions& o)
{
	double scale = 1.0;
	switch (o.wheel_unit)
	{
		case WheelUnit::deg_per_s:
		case WheelUnit::deg:
			scale = M_PI / 180;
			break;
		case WheelUnit::rpm:
			scale = 2 * M_PI / 60;
			break;
		case WheelUnit::rim_m_per_s:
			scale = 1.0 / o.wheel_radius;
			break;
		default:
			break;
	}
	return raw * scale * (left ? o.left_sign : o.right_sign);
}

io::StampedPose referencePose(const io::StampedPose& p, const ImportOptions& o)
{
	if (o.reference_frame == Frame::flu) return p;
	// R_x(π) q R_x(π) and R_x(π) p: the same rigid motion seen from z-up axes.
	const Eigen::Quaterniond rx(0, 1, 0, 0);
	io::StampedPose out = p;
	out.position = toFlu(p.position, Frame::frd);
	out.orientation = (rx * p.orientation * rx.conjugate()).normalized();
	return out;
}

}  // namespace skidloc::recordings
