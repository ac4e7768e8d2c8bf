#pragma once
// Consistency of the published covariance of (x, y, yaw): the normalised estimation error
// squared (NEES) ε = eᵀ P⁻¹ e of each sample, its averages over one run, and the N-run test of
// Bar-Shalom, Li and Kirubarajan, "Estimation with Applications to Tracking and Navigation"
// (Wiley 2001), §5.4.2: for a consistent filter ε ~ χ²(3), and the mean of N runs' ε at one
// time, times N, ~ χ²(3N).

#include <skidloc/eval/pose_error.h>

#include <string>
#include <vector>

namespace skidloc::eval
{
/** The NEES of one run: a sample per pose error whose P is positive definite. */
struct NeesSeries
{
	std::vector<double> t;                 ///< [s]
	std::vector<double> nees;              ///< eᵀ P⁻¹ e [–]
	std::vector<double> ratio_x, ratio_y;  ///< e_x²/var_x, e_y²/var_y [–]
	std::vector<double> ratio_yaw;         ///< e_yaw²/var_yaw [–]
	std::size_t skipped = 0;  ///< pose errors whose P is not positive definite (or not finite)

	/** ε_k = e_kᵀ P_k⁻¹ e_k (Bar-Shalom et al. §5.4.2) of every error with a positive-definite
	 *  P_k (Cholesky factorisation); the others are counted in `skipped`. */
	static NeesSeries of(const std::vector<PoseError>& errors);
};

/** Time averages of one run's NEES. */
struct NeesStats
{
	std::size_t samples = 0, skipped = 0;
	double mean = 0;                     ///< time-averaged NEES; 3 for a consistent filter
	double band_low = 0, band_high = 0;  ///< two-sided 95 % band of χ²(3): 0.216, 9.35
	double inside_band = 0;              ///< share of samples with ε inside that band (0.95)
	double mean_x = 0, mean_y = 0, mean_yaw = 0;  ///< averages of e_i²/P_ii; 1 if consistent

	/** NaN averages when the series is empty. */
	static NeesStats of(const NeesSeries& s);
};

/** Bar-Shalom et al.'s N-run test (§5.4.2) over runs of one scenario. The time average of
 *  ε̄_k is held against the band of one ε̄_k, not the much narrower χ²(3NK)/(NK): the errors of
 *  a filter are correlated in time, so the K times are not K independent samples. */
struct MultiRunNees
{
	std::size_t runs = 0;     ///< N
	std::size_t times = 0;    ///< sample times k that every run has (matched within 1 ms)
	double mean = 0;          ///< mean over k of ε̄_k, ε̄_k = mean over the runs of ε_k
	double band_low = 0;      ///< χ²_{3N}(0.025) / N
	double band_high = 0;     ///< χ²_{3N}(0.975) / N
	bool inside = false;      ///< band_low ≤ mean ≤ band_high
	double inside_share = 0;  ///< share of the k with ε̄_k inside the band (0.95 if consistent)
	std::vector<double> t, eps_bar;  ///< the ε̄_k

	/** Matches the runs' samples by time (within 1 ms) to the first run's. Throws
	 *  std::invalid_argument when there are no runs, or when the common times are fewer than
	 *  half of the shortest run's samples, naming the counts. */
	static MultiRunNees of(const std::vector<NeesSeries>& runs);
};
}  // namespace skidloc::eval
