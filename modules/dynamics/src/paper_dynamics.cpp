#include <skidloc/dynamics/paper_dynamics.h>

#include <cmath>

namespace skidloc::dynamics
{
namespace
{
double sgn(double x)
{
	return x >= 0 ? 1.0 : -1.0;
}  // the paper's sgn: sgn(0) = 1
}  // namespace

Eigen::Vector3d paperDynamics(const FrictionCurve& f, double r, double W, double L, double m,
                              double I_G, double g, const PaperDynamicsInput& in)
{
	const double l1 = in.slip_l, l3 = in.slip_r, K = f.K;
	const double s11 = f.sigma1(std::abs(l1)), s13 = f.sigma1(std::abs(l3));
	const double s21 = f.sigma2(std::abs(l1)), s23 = f.sigma2(std::abs(l3));
	const double u1 = 1.0 / (r * in.omega_l), u2 = 1.0 / (r * in.omega_r);
	const double v1 = s21 * u1 - s23 * u2, v2 = s21 * u1 + s23 * u2;
	const double psi = in.yaw_rate;
	// σ_r1, σ_r2 are 0/0 in the stable region (σ1 = 0); take their limit 0 there.
	const double q1 = s11 == 0 ? 0.0 : s11 * sgn(l1 * psi) / (l1 * s21);
	const double q3 = s13 == 0 ? 0.0 : s13 * sgn(l3 * psi) / (l3 * s23);
	const double sr1 = q1 - q3, sr2 = q1 + q3;
	const double s1S = s11 * sgn(l1) + s13 * sgn(l3), s1D = s11 * sgn(l1) - s13 * sgn(l3);
	const double sS = s1S + (s21 + s23), sD = s1D + (s21 - s23);

	Eigen::Vector3d d;
	d[0] = g * K * (0.5 * sS + 0.25 * W * psi * v1 - 0.5 * in.v_x * v2);     // (26a)
	d[1] = -0.5 * g * K * in.v_y * (v2 * (1 + 0.5 * sr1) + 0.5 * sr2 * v1);  // (26b)
	d[2] = m * g / (4 * I_G) * K *
	       (-W * sD + (W * in.v_x + 0.5 * L * L * psi * sr1) * v1 -
	        0.5 * (W * W + L * L * (1 + 0.5 * sr2)) * psi * v2);  // (26c)
	return d;
}

}  // namespace skidloc::dynamics
