#include <skidloc/kinematics/skid_steer_motion.h>
#include <skidloc/kinematics/wheel_slip.h>

#include <cmath>

namespace skidloc::kinematics
{
Eigen::Vector3d se2Exp(const Eigen::Vector3d& tau, Eigen::Matrix3d* J)
{
	// increment = [A·ρ_x − B·ρ_y, B·ρ_x + A·ρ_y, θ] with A = sinθ/θ, B = (1−cosθ)/θ.
	const double th = tau[2];
	double A, B, dA, dB;
	if (std::abs(th) < 1e-4)
	{
		const double t2 = th * th;
		A = 1.0 - t2 / 6.0;
		B = th / 2.0 - th * t2 / 24.0;
		dA = -th / 3.0;
		dB = 0.5 - t2 / 8.0;
	}
	else
	{
		const double s = std::sin(th), c = std::cos(th);
		A = s / th;
		B = (1.0 - c) / th;
		dA = (th * c - s) / (th * th);
		dB = (th * s - (1.0 - c)) / (th * th);
	}
	const double rx = tau[0], ry = tau[1];
	if (J)
	{
		*J << A, -B, dA * rx - dB * ry,  //
		    B, A, dB * rx + dA * ry,     //
		    0, 0, 1;
	}
	return {A * rx - B * ry, B * rx + A * ry, th};
}

PlanarTwist skidSteerTwist(const SkidSteerGeometry& g, const WheelState& w, double e_S,
                           Eigen::Matrix3d* J_u, double* gamma_out, double* S_out)
{
	const double r = g.wheel_radius, W = g.track_width;
	double dg_dl = 0, dg_dr = 0, dS_dg = 0;
	const double gamma =
	    gammaFromWheels(w.omega_l, w.omega_r, w.lambda_l, w.lambda_r, &dg_dl, &dg_dr);
	const double S = g.s_model(gamma, &dS_dg) + e_S;
	const PlanarTwist t = twistFromWheels(r, W, w, S);
	if (gamma_out) *gamma_out = gamma;
	if (S_out) *S_out = S;

	if (J_u)
	{
		// (6): v_x = r/2 [(1−λ'_L)ω_L + (1−λ'_R)ω_R]; clipped slips are locally constant.
		const ClippedSlips c = clipSlips(w.omega_l, w.omega_r, w.lambda_l, w.lambda_r);
		const double dvx_dl = 0.5 * r * (1.0 - c.left);
		const double dvx_dr = 0.5 * r * (1.0 - c.right);
		const double dw_dl = -r * (1.0 - w.lambda_l) / W;
		const double dw_dr = r * (1.0 - w.lambda_r) / W;
		// v_y = −S ψ̇ with S = Ŝ(γ(ω)) + e_S
		const double dvy_dl = -(dS_dg * dg_dl) * t.yaw_rate - S * dw_dl;
		const double dvy_dr = -(dS_dg * dg_dr) * t.yaw_rate - S * dw_dr;
		*J_u << dvx_dl, dvx_dr, 0,        //
		    dvy_dl, dvy_dr, -t.yaw_rate,  //
		    dw_dl, dw_dr, 0;
	}
	return t;
}

PoseIncrement skidSteerIncrement(const SkidSteerGeometry& g, const WheelState& w, double dt,
                                 const MotionNoise& n)
{
	Eigen::Matrix3d J_u, J_exp;
	PoseIncrement inc;
	const PlanarTwist t = skidSteerTwist(g, w, 0.0, &J_u, &inc.gamma, &inc.S);
	inc.twist = t;
	inc.delta = se2Exp(Eigen::Vector3d(t.v_x, t.v_y, t.yaw_rate) * dt, &J_exp);

	const double sl = n.omega_rel * std::abs(w.omega_l) + n.omega_abs;
	const double sr = n.omega_rel * std::abs(w.omega_r) + n.omega_abs;
	const Eigen::Vector3d var_u(sl * sl, sr * sr, n.s_std * n.s_std);
	const Eigen::Matrix3d J = J_exp * J_u * dt;  // ∂increment/∂(ω_L, ω_R, e_S)
	inc.cov = J * var_u.asDiagonal() * J.transpose();
	return inc;
}

}  // namespace skidloc::kinematics
