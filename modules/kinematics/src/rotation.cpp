#include <skidloc/kinematics/rotation.h>

#include <cmath>

namespace skidloc::kinematics
{
EulerTrig::EulerTrig(const Euler& e)
    : sf(std::sin(e[0])),
      cf(std::cos(e[0])),
      st(std::sin(e[1])),
      ct(std::cos(e[1])),
      sp(std::sin(e[2])),
      cp(std::cos(e[2]))
{
}

Eigen::Matrix3d rotationBodyToInertial(const Euler& e, RotationDerivatives* d)
{
	return rotationBodyToInertial(EulerTrig(e), d);
}

Eigen::Matrix3d rotationBodyToInertial(const EulerTrig& t, RotationDerivatives* d)
{
	const double sf = t.sf, cf = t.cf, st = t.st, ct = t.ct, sp = t.sp, cp = t.cp;

	// eq. (1)
	Eigen::Matrix3d C;
	C << ct * cp, -sp * cf + cp * sf * st, sf * sp + cp * st * cf,  //
	    ct * sp, cf * cp + st * sf * sp, -sf * cp + st * cf * sp,   //
	    -st, ct * sf, cf * ct;

	if (d)
	{
		// Element-wise derivatives of (1).
		d->d_roll << 0, sp * sf + cp * cf * st, cf * sp - cp * st * sf,  //
		    0, -sf * cp + st * cf * sp, -cf * cp - st * sf * sp,         //
		    0, ct * cf, -sf * ct;
		d->d_pitch << -st * cp, cp * sf * ct, cp * ct * cf,  //
		    -st * sp, ct * sf * sp, ct * cf * sp,            //
		    -ct, -st * sf, -cf * st;
		d->d_yaw << -ct * sp, -cp * cf - sp * sf * st, sf * cp - sp * st * cf,  //
		    ct * cp, -cf * sp + st * sf * cp, sf * sp + st * cf * cp,           //
		    0, 0, 0;
	}
	return C;
}

Eigen::Vector3d bodyToInertial(const Euler& euler, const Eigen::Vector3d& v_body,
                               Eigen::Matrix3d* J_euler)
{
	return bodyToInertial(EulerTrig(euler), v_body, J_euler);
}

Eigen::Vector3d bodyToInertial(const EulerTrig& t, const Eigen::Vector3d& v_body,
                               Eigen::Matrix3d* J_euler)
{
	RotationDerivatives d;
	const Eigen::Matrix3d C = rotationBodyToInertial(t, J_euler ? &d : nullptr);
	if (J_euler)
	{
		J_euler->col(0) = d.d_roll * v_body;
		J_euler->col(1) = d.d_pitch * v_body;
		J_euler->col(2) = d.d_yaw * v_body;
	}
	return C * v_body;
}

Eigen::Vector3d inertialToBody(const Euler& euler, const Eigen::Vector3d& v_world,
                               Eigen::Matrix3d* J_euler, Eigen::Matrix3d* J_v)
{
	return inertialToBody(EulerTrig(euler), v_world, J_euler, J_v);
}

Eigen::Vector3d inertialToBody(const EulerTrig& t, const Eigen::Vector3d& v_world,
                               Eigen::Matrix3d* J_euler, Eigen::Matrix3d* J_v)
{
	RotationDerivatives d;
	const Eigen::Matrix3d C = rotationBodyToInertial(t, J_euler ? &d : nullptr);
	if (J_euler)
	{
		J_euler->col(0) = d.d_roll.transpose() * v_world;
		J_euler->col(1) = d.d_pitch.transpose() * v_world;
		J_euler->col(2) = d.d_yaw.transpose() * v_world;
	}
	if (J_v) *J_v = C.transpose();  // H_V of (16)
	return C.transpose() * v_world;
}

}  // namespace skidloc::kinematics
