#pragma once
// The IMU's white noise measured where the truth is known: at standstill the gyro reads its
// bias and the accelerometer gravity plus its bias, so what varies about their means is the
// sensor's noise (and the idling motors' vibration). A datasheet's noise density describes a
// part sampled as designed; a logger that decimates it (the Warthog's 20 Hz of a faster IMU)
// or a robot that shakes it gives samples 2–10× noisier. A filter that trusts the IMU more
// than its own samples allow rejects its standstill updates as outliers and keeps a wrong gyro
// bias (docs/equations.md, "The IMU's noise, measured at rest").
//
// Each still period's samples are taken about that period's own mean (a bias or tilt that
// differs between stops is no noise), pooled over the periods, and expressed as a density
// σ √ΔT for a sample interval ΔT: the variance of a sample is density²/ΔT (ImuNoise). A
// sample counts once kHoldBack has passed with the robot still at rest: the wheels report a
// start a reading late, and the first fraction of a second of motion is no noise.

#include <skidloc/estimation/ekf_core.h>

#include <Eigen/Core>
#include <array>
#include <cmath>

namespace skidloc::estimation
{
class ImuNoiseMeter
{
public:
	/** Samples needed before a measured density is used (and per still period). */
	static constexpr int kMinSamples = 10;
	/** The configured density is kept unless the measured one exceeds it by this factor: a
	 *  variance from 10 samples of 3 axes (27 degrees of freedom) scatters by about 27 %, and a
	 * part that meets its datasheet should be filtered as configured. */
	static constexpr double kRatio = 1.5;

	/** Samples of the last kHoldBack [s] wait (at most kHeld of them) before they count. */
	static constexpr double kHoldBack = 0.25;
	static constexpr int kHeld = 256;

	/** One IMU sample at time t of interval dt [s] taken while the robot stands still. */
	void add(double t, const Eigen::Vector3d& gyro, const Eigen::Vector3d& accel, double dt)
	{
		if (!(dt > 0)) return;
		if (held_ == kHeld || (held_ > 0 && t - ring_[first_].t >= kHoldBack))
		{
			const Held& h = ring_[first_];
			count(h.gyro, h.accel, h.dt);
			first_ = (first_ + 1) % kHeld;
			--held_;
		}
		ring_[(first_ + held_) % kHeld] = {t, gyro, accel, dt};
		++held_;
	}

	/** The robot moves again: the samples still held are dropped, this period's join the
	 *  pool. */
	void endPeriod()
	{
		held_ = first_ = 0;
		if (n_ >= 2)
		{
			pool_g_ += m2_g_, pool_a_ += m2_a_;
			pool_dof_ += 3.0 * (n_ - 1);
			pool_dt_ += sum_dt_, pool_n_ += n_;
		}
		n_ = 0;
		mean_g_.setZero(), mean_a_.setZero();
		m2_g_ = m2_a_ = sum_dt_ = 0;
	}

	/** Samples counted so far, the current period's included. */
	int samples() const { return pool_n_ + n_; }

	/** `configured` with each white-noise density replaced by the measured one where that is
	 *  kRatio times larger (the bias walks are kept). */
	ImuNoise effective(const ImuNoise& configured) const
	{
		ImuNoise n = configured;
		const double dof = pool_dof_ + (n_ >= 2 ? 3.0 * (n_ - 1) : 0.0);
		const int count = samples();
		if (count < kMinSamples || dof <= 0) return n;
		const double dt = (pool_dt_ + sum_dt_) / count;  // mean sample interval
		const double g = std::sqrt((pool_g_ + (n_ >= 2 ? m2_g_ : 0.0)) / dof * dt);
		const double a = std::sqrt((pool_a_ + (n_ >= 2 ? m2_a_ : 0.0)) / dof * dt);
		if (g > kRatio * n.gyro_noise_density) n.gyro_noise_density = g;
		if (a > kRatio * n.accel_noise_density) n.accel_noise_density = a;
		return n;
	}

private:
	struct Held
	{
		double t = 0;
		Eigen::Vector3d gyro, accel;
		double dt = 0;
	};
	std::array<Held, kHeld> ring_;
	int first_ = 0, held_ = 0;
	int n_ = 0, pool_n_ = 0;
	Eigen::Vector3d mean_g_ = Eigen::Vector3d::Zero(), mean_a_ = Eigen::Vector3d::Zero();
	double m2_g_ = 0, m2_a_ = 0, sum_dt_ = 0;
	double pool_g_ = 0, pool_a_ = 0, pool_dof_ = 0, pool_dt_ = 0;

	void count(const Eigen::Vector3d& gyro, const Eigen::Vector3d& accel, double dt)
	{
		++n_;
		const Eigen::Vector3d dg = gyro - mean_g_, da = accel - mean_a_;
		mean_g_ += dg / n_;
		mean_a_ += da / n_;
		m2_g_ += dg.cwiseProduct(gyro - mean_g_).sum();
		m2_a_ += da.cwiseProduct(accel - mean_a_).sum();
		sum_dt_ += dt;
	}
};

}  // namespace skidloc::estimation
