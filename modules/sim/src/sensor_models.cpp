#include <skidloc/sim/sensor_models.h>

#include <cmath>

namespace skidloc::sim
{
ImuErrors::ImuErrors(const ImuModel& m, std::mt19937_64& rng) : m_(m), rng_(rng)
{
	for (int k = 0; k < 3; ++k) b_acc_[k] = m_.accel_bias_sigma * n_(rng_);
	for (int k = 0; k < 3; ++k) b_gyr_[k] = m_.gyro_bias_sigma[k] * n_(rng_);
}

void ImuErrors::corrupt(Eigen::Vector3d& accel, Eigen::Vector3d& gyro)
{
	const double dt = 1.0 / m_.rate;
	// White noise of density N [unit/√Hz] sampled at rate f has σ = N·√f.
	const double sa = m_.accel_noise_density * std::sqrt(m_.rate);
	const double sg = m_.gyro_noise_density * std::sqrt(m_.rate);
	for (int k = 0; k < 3; ++k)
	{
		b_acc_[k] += m_.accel_bias_walk * std::sqrt(dt) * n_(rng_);
		b_gyr_[k] += m_.gyro_bias_walk * std::sqrt(dt) * n_(rng_);
		accel[k] += b_acc_[k] + sa * n_(rng_);
		gyro[k] += b_gyr_[k] + sg * n_(rng_);
	}
}

}  // namespace skidloc::sim
