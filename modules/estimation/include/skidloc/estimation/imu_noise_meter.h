#pragma once
// The IMU's white noise, measured from its own samples as the robot drives. A datasheet's
// noise density describes a part at rest, sampled as designed; on a robot the motors, the
// terrain and a logger that decimates the part (the Warthog's 20 Hz of a faster IMU) make
// its samples 10–50× noisier (docs/results.md, "Real robots"): a filter that trusts the IMU
// by its datasheet integrates that vibration into velocity and learns it as wheel scale and
// Ŝ(γ), and rejects its standstill updates as outliers.
//
// The robot's own motion is smooth from one sample to the next; the noise is not. The second
// difference d_k = a_k − 2 a_{k−1} + a_{k−2} of the samples cancels any motion that is linear
// over three samples (a ramp of acceleration, a turn entry's yaw acceleration) and keeps
// 6 σ² of white noise of variance σ² (coefficients 1, −2, 1), so |d_k|²/18 per axis (three
// axes) measures σ², and σ² ΔT the density² for a sample interval ΔT (the variance of a
// sample is density²/ΔT: ImuNoise). The density in effect is the median of the last
// kWindow samples' (about 2 s at 20 Hz, less at higher rates; the median of a χ²₃/3 is
// kChi3Median of its mean): vibration lasts, it follows speed and ground; a manoeuvre that
// is not linear over three samples lasts a sample or two and does not move a median
// (docs/equations.md, "The IMU's noise, measured").

#include <skidloc/estimation/ekf_core.h>

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>

namespace skidloc::estimation
{
class ImuNoiseMeter
{
public:
	/** Samples needed before a measured density is used. */
	static constexpr int kMinSamples = 10;
	/** The configured density is kept unless the measured one exceeds it by this factor: a
	 *  part that meets its datasheet is filtered as configured (a variance from a few dozen
	 *  differences scatters by tens of percent). */
	static constexpr double kRatio = 2.0;
	/** Samples the median is taken over. */
	static constexpr int kWindow = 41;
	/** The median of χ²₃/3 (a sum of three squared standard normals over 3) [-]. */
	static constexpr double kChi3Median = 0.7887;

	/** One IMU sample, dt [s] after the one before (dt ≤ 0: a new start, nothing measured). */
	void add(const Eigen::Vector3d& gyro, const Eigen::Vector3d& accel, double dt)
	{
		if (!(dt > 0)) return restart();
		if (kept_ == 2)
		{
			// density² per axis: |d|² / (6 · 3 axes) · ΔT, the median corrected to the mean
			const double k = dt / (18.0 * kChi3Median);
			ring_g_[n_ % kWindow] = (gyro - 2 * g_[1] + g_[0]).squaredNorm() * k;
			ring_a_[n_ % kWindow] = (accel - 2 * a_[1] + a_[0]).squaredNorm() * k;
			++n_;
			dens2_g_ = median(ring_g_), dens2_a_ = median(ring_a_);
		}
		g_[0] = g_[1], a_[0] = a_[1];
		g_[1] = gyro, a_[1] = accel;
		kept_ = std::min(kept_ + 1, 2);
	}

	/** The next samples start afresh (a gap in the data: the motion across it is no noise). */
	void restart() { kept_ = 0; }

	int samples() const { return n_; }

	/** `configured` with each white-noise density replaced by the measured one where that is
	 *  kRatio times larger (the bias walks are kept). A simulated robot on sand shakes its IMU
	 *  to 1.5× the part's noise, a real one on grass to 10–50×. */
	ImuNoise effective(const ImuNoise& configured) const
	{
		ImuNoise n = configured;
		if (n_ < kMinSamples) return n;
		const double g = std::sqrt(dens2_g_), a = std::sqrt(dens2_a_);
		if (g > kRatio * n.gyro_noise_density) n.gyro_noise_density = g;
		if (a > kRatio * n.accel_noise_density) n.accel_noise_density = a;
		return n;
	}

private:
	int kept_ = 0;  ///< previous samples held (g_[1] the last)
	Eigen::Vector3d g_[2] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
	Eigen::Vector3d a_[2] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
	std::array<double, kWindow> ring_g_{}, ring_a_{};  ///< the last bins' density² [unit²/Hz]
	double dens2_g_ = 0, dens2_a_ = 0;                 ///< their medians

	double median(std::array<double, kWindow> v) const
	{
		const int n = std::min(n_, kWindow);
		std::nth_element(v.begin(), v.begin() + n / 2, v.begin() + n);
		return v[n / 2];
	}
	int n_ = 0;
};

}  // namespace skidloc::estimation
