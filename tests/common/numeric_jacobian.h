#pragma once
// Central-difference Jacobians, to check the analytic ones.

#include <Eigen/Core>

namespace skidloc::test
{
template <int M, int N, typename F>
Eigen::Matrix<double, M, N> numericJacobian(F f, const Eigen::Matrix<double, N, 1>& x,
                                            double h = 1e-6)
{
	Eigen::Matrix<double, M, N> J;
	for (int j = 0; j < N; ++j)
	{
		Eigen::Matrix<double, N, 1> xp = x, xm = x;
		xp[j] += h;
		xm[j] -= h;
		J.col(j) = (f(xp) - f(xm)) / (2 * h);
	}
	return J;
}
}  // namespace skidloc::test
