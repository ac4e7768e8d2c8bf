#pragma once
// The EKF of paper §III-B on fixed-size matrices: state X = [P_I, V_I, Θ] ∈ R⁹ (position and
// velocity of the IMU in the inertial frame, Z-Y-X Euler angles), optionally extended by
// accelerometer and gyro biases to R¹⁵, and beyond that by slowly varying robot parameters
// (from index kX on: constant in the prediction, driven by the caller's random walk).
// Prediction (13)–(15) by the IMU, scalar body-velocity pseudo-measurements (11), (16) in
// Joseph form. No heap allocation.

#include <skidloc/kinematics/euler_rates.h>
#include <skidloc/kinematics/rotation.h>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <cmath>

namespace skidloc::estimation
{
constexpr int kP = 0, kV = 3, kTh = 6, kBa = 9, kBg = 12, kX = 15;
constexpr double kGravity = 9.81;

/** IMU noise as continuous-time densities. */
struct ImuNoise
{
	double accel_noise_density = 0.003;  ///< [m/s²/√Hz]
	double gyro_noise_density = 1.7e-4;  ///< [rad/s/√Hz]
	double accel_bias_walk = 1e-4;       ///< [m/s³/√Hz]
	double gyro_bias_walk = 1e-5;        ///< [rad/s²/√Hz]
};

template <int N>
class EkfCore
{
	static_assert(N == 9 || N >= 15, "9 states, or 15 with IMU biases, or more with parameters");

public:
	using Vec = Eigen::Matrix<double, N, 1>;
	using Mat = Eigen::Matrix<double, N, N>;
	using Row = Eigen::Matrix<double, 1, N>;
	static constexpr bool kBiases = N >= 15;
	static constexpr int kParameters = N >= 15 ? N - 15 : 0;
	/** The robot parameters' and model errors' part of the state, and of its covariance. */
	using ParameterVec = Eigen::Matrix<double, kParameters, 1>;
	using ParameterMat = Eigen::Matrix<double, kParameters, kParameters>;

	Vec x = Vec::Zero();
	Mat P = Mat::Identity();

	Eigen::Vector3d position() const { return x.template segment<3>(kP); }
	Eigen::Vector3d velocity() const { return x.template segment<3>(kV); }
	Eigen::Vector3d euler() const { return x.template segment<3>(kTh); }

	/** The sines and cosines of the current attitude, computed when the attitude has changed
	 *  since the last call. One EKF step visits each attitude several times (prediction,
	 *  process noise, yaw rate, an update, the slips, the published state): this computes
	 *  each once. Keyed on the attitude's values, so writes to x need no bookkeeping. */
	const kinematics::EulerTrig& trig() const
	{
		if (x.template segment<3>(kTh) != trig_of_)
		{
			trig_of_ = x.template segment<3>(kTh);
			trig_ = kinematics::EulerTrig(trig_of_);
		}
		return trig_;
	}
	Eigen::Vector3d accelBias() const
	{
		if constexpr (kBiases) return x.template segment<3>(kBa);
		return Eigen::Vector3d::Zero();
	}
	Eigen::Vector3d gyroBias() const
	{
		if constexpr (kBiases) return x.template segment<3>(kBg);
		return Eigen::Vector3d::Zero();
	}

	/** x(k) = x(k−1) + ΔT f(x(k−1), u(k−1)), eq. (13)–(14); F of (15) (extended by the bias
	 *  columns when present). With `midpoint`, the specific force is rotated by the attitude
	 *  at the middle of the interval, Θ + ½ΔT f_Θ, instead of the one at its start: the
	 *  second-order form for a sample that is the mean over the interval (docs/equations.md,
	 *  "The EKF (13)–(16) as implemented"). Pure: does not touch the filter. */
	static Vec predictState(const Vec& x, const Eigen::Vector3d& accel, const Eigen::Vector3d& gyro,
	                        double dt, Mat* F = nullptr, bool midpoint = false)
	{
		return predictState(x, kinematics::EulerTrig(x.template segment<3>(kTh)), accel, gyro, dt,
		                    F, midpoint);
	}

	/** The same, with the trigonometry `th` of x's attitude already computed. */
	static Vec predictState(const Vec& x, const kinematics::EulerTrig& th,
	                        const Eigen::Vector3d& accel, const Eigen::Vector3d& gyro, double dt,
	                        Mat* F = nullptr, bool midpoint = false)
	{
		Eigen::Vector3d a = accel, w = gyro;
		if constexpr (kBiases)
		{
			a -= x.template segment<3>(kBa);
			w -= x.template segment<3>(kBg);
		}
		Eigen::Matrix3d F_V, F_Th, J_w;
		const Eigen::Vector3d f_Th =
		    kinematics::eulerRates(th, w, F ? &F_Th : nullptr, F ? &J_w : nullptr);
		const Eigen::Vector3d th_mid = x.template segment<3>(kTh) + 0.5 * dt * f_Th;
		const kinematics::EulerTrig trig_mid = midpoint ? kinematics::EulerTrig(th_mid) : th;
		const Eigen::Vector3d f_V = kinematics::bodyToInertial(trig_mid, a, F ? &F_V : nullptr) +
		                            Eigen::Vector3d(0, 0, -kGravity);
		Vec out = x;
		out.template segment<3>(kP) += dt * x.template segment<3>(kV);  // (4a)
		out.template segment<3>(kV) += dt * f_V;                        // (4b)
		out.template segment<3>(kTh) += dt * f_Th;                      // (4c)–(4e)
		if (F)
		{
			// With the midpoint, ∂Θ_mid/∂Θ = I + ½ΔT F_Θ and ∂Θ_mid/∂b_g = −½ΔT J_ω.
			const Eigen::Matrix3d F_V_th =
			    midpoint ? Eigen::Matrix3d(F_V * (Eigen::Matrix3d::Identity() + 0.5 * dt * F_Th))
			             : F_V;
			F->setIdentity();
			F->template block<3, 3>(kP, kV) = dt * Eigen::Matrix3d::Identity();
			F->template block<3, 3>(kV, kTh) = dt * F_V_th;
			F->template block<3, 3>(kTh, kTh) += dt * F_Th;
			if constexpr (kBiases)
			{
				F->template block<3, 3>(kV, kBa) =
				    -dt * kinematics::rotationBodyToInertial(trig_mid);
				F->template block<3, 3>(kTh, kBg) = -dt * J_w;
				if (midpoint) F->template block<3, 3>(kV, kBg) = -0.5 * dt * dt * F_V * J_w;
			}
		}
		return out;
	}

	/** Prediction with process noise from the IMU's noise densities. */
	void predict(const Eigen::Vector3d& accel, const Eigen::Vector3d& gyro, double dt,
	             const ImuNoise& n, bool midpoint = false)
	{
		Mat F;
		x = predictState(x, trig(), accel, gyro, dt, &F, midpoint);
		propagateCovariance(F);
		addProcessNoise(dt, n);
	}

	/** P ← F P Fᵀ using the block structure of (15): F = I + E, where E is non-zero only in
	 *  the 3×3 blocks (P,V), (V,Θ), (Θ,Θ) and, with biases, (V,b_a), (Θ,b_g) and (with the
	 *  midpoint attitude) (V,b_g). Then
	 *  F P Fᵀ = P + E P + (E P)ᵀ + E (E P)ᵀ, and E times anything touches 3 block rows only.
	 *  Equal to the dense product (tested), at a fraction of its cost. */
	void propagateCovariance(const Mat& F)
	{
		Mat EP, EPEt;
		leftMultiplyByE(F, P, EP);
		leftMultiplyByE(F, EP.transpose(), EPEt);
		P += EP + EP.transpose() + EPEt;
	}

	void addProcessNoise(double dt, const ImuNoise& n)
	{
		Eigen::Matrix3d J_w;
		kinematics::eulerRates(trig(), Eigen::Vector3d::Zero(), nullptr, &J_w);
		const double qa = n.accel_noise_density * n.accel_noise_density * dt;
		const double qg = n.gyro_noise_density * n.gyro_noise_density * dt;
		P.template block<3, 3>(kV, kV).diagonal().array() += qa;  // C σ² I Cᵀ = σ² I
		P.template block<3, 3>(kTh, kTh) += qg * J_w * J_w.transpose();
		if constexpr (kBiases)
		{
			P.template block<3, 3>(kBa, kBa).diagonal().array() +=
			    n.accel_bias_walk * n.accel_bias_walk * dt;
			P.template block<3, 3>(kBg, kBg).diagonal().array() +=
			    n.gyro_bias_walk * n.gyro_bias_walk * dt;
		}
	}

	/** Component `axis` of the IMU body velocity v_B = (C_B^I)ᵀ V_I, eq. (11), and its row of
	 *  H = [0, H_V, H_Θ] of (16). */
	static double bodyVelocity(const Vec& x, int axis, Row* H = nullptr)
	{
		return bodyVelocity(x, kinematics::EulerTrig(x.template segment<3>(kTh)), axis, H);
	}

	/** The same, with the trigonometry `th` of x's attitude already computed. */
	static double bodyVelocity(const Vec& x, const kinematics::EulerTrig& th, int axis,
	                           Row* H = nullptr)
	{
		Eigen::Matrix3d H_Th, H_V;
		const Eigen::Vector3d v = kinematics::inertialToBody(
		    th, x.template segment<3>(kV), H ? &H_Th : nullptr, H ? &H_V : nullptr);
		if (H)
		{
			H->setZero();
			H->template segment<3>(kV) = H_V.row(axis);
			H->template segment<3>(kTh) = H_Th.row(axis);
		}
		return v[axis];
	}

	/** Scalar update with measurement y of v_B[axis] and variance R. Joseph form,
	 *  P⁺ = (I − KH) P (I − KH)ᵀ + K R Kᵀ, expanded for a scalar measurement so it costs O(N²),
	 *  then symmetrised. With `huber` > 0, an innovation of z > huber standard deviations
	 *  (of HPHᵀ + R) is weighted as Huber's M-estimator does: R grows by z/huber. With a
	 *  `mask`, states whose entry is 0 are consider states (Schmidt): the measurement does
	 *  not move them, and the Joseph form keeps P the covariance of that suboptimal gain.
	 *  Returns the innovation. */
	double updateBodyVelocity(int axis, double y, double R, Vec* K_out = nullptr, double huber = 0,
	                          const Vec* mask = nullptr)
	{
		return apply(prepareBodyVelocity(axis, y), R, K_out, huber, mask);
	}

	/** A body-velocity measurement prepared but not applied: its innovation, HP and HPHᵀ, so
	 *  that a gate can look at its normalised innovation first. */
	struct Pending
	{
		double innovation = 0, HPH = 0;
		Row HP;
		/** |ν|/√(HPHᵀ + R) */
		double normalised(double R) const { return std::abs(innovation) / std::sqrt(HPH + R); }
	};
	/** `dy_dx`: where the model value y itself depends on parameter states, its gradient
	 *  (non-zero from kX on only); the measurement is then 0 = v_B − y(x) + noise. */
	Pending prepareBodyVelocity(int axis, double y, const Row* dy_dx = nullptr) const
	{
		Row H;
		Pending m;
		m.innovation = y - bodyVelocity(x, trig(), axis, &H);
		// H is non-zero in its V and Θ segments only (16): HP touches 6 rows of P.
		m.HP = H.template segment<6>(kV).lazyProduct(P.template middleRows<6>(kV));
		if constexpr (kParameters > 0)
			if (dy_dx)
			{
				const auto g = dy_dx->template tail<kParameters>();
				m.HP -= g.lazyProduct(P.template bottomRows<kParameters>());
				H.template tail<kParameters>() = -g;
			}
		m.HPH = m.HP.dot(H);
		return m;
	}
	/** Applies a prepared measurement with variance R (see updateBodyVelocity). */
	double apply(const Pending& m, double R, Vec* K_out = nullptr, double huber = 0,
	             const Vec* mask = nullptr)
	{
		return applyScalar(m.innovation, m.HP, m.HPH, R, K_out, huber, mask);
	}

	/** Scalar update with a direct measurement y of state `index` (a zero-velocity or
	 *  zero-rate update), variance R; `mask` as in updateBodyVelocity. Returns the
	 *  innovation. */
	double updateState(int index, double y, double R, const Vec* mask = nullptr)
	{
		const Row HP = P.row(index);
		return applyScalar(y - x[index], HP, P(index, index), R, nullptr, 0, mask);
	}

	/** out = E M with E = F − I (see propagateCovariance). The 3×3 by 3×N products are
	 *  coefficient-based (lazyProduct): at N = 15 Eigen would otherwise send them through its
	 *  blocked GEMM, whose packing costs more than the arithmetic. */
	static void leftMultiplyByE(const Mat& F, const Mat& M, Mat& out)
	{
		// The (P,V) block of F is ΔT·I (4a): a scaling, not a product.
		out.template middleRows<3>(kP).noalias() = F(kP, kV) * M.template middleRows<3>(kV);
		out.template middleRows<3>(kV).noalias() =
		    F.template block<3, 3>(kV, kTh).lazyProduct(M.template middleRows<3>(kTh));
		const Eigen::Matrix3d E_thth =
		    F.template block<3, 3>(kTh, kTh) - Eigen::Matrix3d::Identity();
		out.template middleRows<3>(kTh).noalias() =
		    E_thth.lazyProduct(M.template middleRows<3>(kTh));
		if constexpr (kBiases)
		{
			out.template middleRows<3>(kV).noalias() +=
			    F.template block<3, 3>(kV, kBa).lazyProduct(M.template middleRows<3>(kBa));
			out.template middleRows<3>(kV).noalias() +=
			    F.template block<3, 3>(kV, kBg).lazyProduct(M.template middleRows<3>(kBg));
			out.template middleRows<3>(kTh).noalias() +=
			    F.template block<3, 3>(kTh, kBg).lazyProduct(M.template middleRows<3>(kBg));
			out.template bottomRows<N - 9>().setZero();  // biases, parameters: constant in (15)
		}
	}

	/** True when P is symmetric positive semi-definite with finite entries and x is finite
	 *  (semi: a parameter held fixed has zero variance). */
	bool healthy() const
	{
		if (!x.allFinite() || !P.allFinite()) return false;
		const Eigen::LDLT<Mat> ldlt(P);
		return ldlt.info() == Eigen::Success && ldlt.isPositive();
	}

private:
	/** The scalar update shared by the measurements above, given the innovation, HP and
	 *  HPHᵀ. */
	double applyScalar(double innovation, const Row& HP, double HPH, double R, Vec* K_out,
	                   double huber, const Vec* mask)
	{
		if (huber > 0)
		{
			const double z = std::abs(innovation) / std::sqrt(HPH + R);
			if (z > huber) R *= z / huber;
		}
		const double S = HPH + R;
		Vec K = HP.transpose() / S;
		if (mask) K = K.cwiseProduct(*mask);
		if (K_out) *K_out = K;
		x += K * innovation;
		// P_ij += −(K_i HP_j + HP_i K_j) + S (K_i K_j), one vectorised pass over whole columns:
		// the Joseph form for any gain K, so also for a masked one. Each term is the same at
		// (i, j) and (j, i) (products and sums commute exactly), so a symmetric P stays
		// exactly symmetric.
		P = P - (K.lazyProduct(HP) + HP.transpose().lazyProduct(K.transpose())) +
		    S * K.lazyProduct(K.transpose());
		return innovation;
	}

	mutable Eigen::Vector3d trig_of_ = Eigen::Vector3d::Zero();
	mutable kinematics::EulerTrig trig_{Eigen::Vector3d::Zero()};
};

}  // namespace skidloc::estimation
