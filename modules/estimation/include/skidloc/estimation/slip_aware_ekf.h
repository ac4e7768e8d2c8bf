#pragma once
// skidloc::SlipAwareEKF: the IMU-driven EKF of paper §III-B with the slip-aware body-velocity
// constraints, and the baselines that share its machinery.

#include <skidloc/estimation/ekf_core.h>
#include <skidloc/estimation/estimator.h>
#include <skidloc/kinematics/skid_steer_motion.h>

#include <map>
#include <optional>

namespace skidloc
{
/** Which pseudo-measurements of v_B an estimator applies at each IMU step. */
struct MeasurementSet
{
	bool vz = false;       ///< v_Bz = 0, eq. (5)
	bool vx = false;       ///< v_Bx from the wheels, eq. (6)
	bool vx_slip = false;  ///< ... with the estimated slips and the clipping (7)
	bool vy = false;       ///< v_By from Ŝ(γ), eq. (8)–(10)
	bool vy_zero = false;  ///< v_Gy = 0: the differential-drive (no skid) assumption

	/** The paper's three schemes (§V). */
	static MeasurementSet scheme(int n);
};

class SlipAwareEKF : public Estimator
{
	DEFINE_MRPT_OBJECT(SlipAwareEKF, skidloc)

public:
	struct Parameters
	{
		int scheme = 3;                ///< the paper's measurement set 1, 2 or 3
		bool estimate_biases = false;  ///< 15 states with IMU biases instead of 9
		estimation::ImuNoise imu;
		double vx_std = 0.03, vx_rel = 0.02;  ///< σ(v_Bx) = vx_std + vx_rel |v| [m/s]
		double vy_std = 0.03, s_std = 0.05;   ///< σ(v_By) = vy_std + s_std |ψ̇| [m/s], [m]
		/** Huber weight of the v_By constraint (8) [innovation σ]: an innovation of z > vy_huber
		 *  standard deviations counts as one of vy_huber σ (its variance grows by z/vy_huber).
		 *  On sand S leaves Ŝ(γ) by 15–100 cm, and the constraint pulled the estimate the wrong
		 *  way through the whole slide (docs/results.md, "Robust lateral constraint").
		 *  0: the paper's plain update, the better one with 9 states (without bias states the
		 *  constraint is also what holds a lateral accelerometer bias). */
		double vy_huber = 1.0;
		double vz_std = 0.02;  ///< σ(v_Bz) [m/s]
		/** Low-pass of the slip estimates [s]. The raw estimate (2) comes from the filter's own
		 *  v_Gx, whose error swings with the body rotation; 3 s averages that out
		 *  (docs/results.md, "Slip estimate low-pass"). */
		double slip_time_constant = 3.0;
		double min_rim_speed = 0.05;  ///< no slip estimate below this rim speed [m/s]
		double s_min_yaw_rate = 0.1;  ///< S = −v_Gy/ψ̇ only above this |ψ̇| [rad/s]
		double wheel_timeout = 0.1;   ///< wheel data older than this is not used [s]
		double max_gap = 0.5;         ///< an IMU gap longer than this inflates the covariance [s]
		double alignment_time = 1.0;  ///< static alignment at rest before moving [s]
		double init_yaw_std = 0.01;   ///< [rad]
		double init_velocity_std = 0.05;                               ///< [m/s]
		double init_accel_bias_std = 0.1, init_gyro_bias_std = 0.002;  ///< 15-state only

		void loadFrom(io::YamlSection& p);
	};

	void initialize(const io::RobotConfig& robot, io::YamlSection& params) override;
	bool needsImu() const override { return true; }
	bool onImu(const estimation::ImuSample& s) override;
	bool onWheelSpeeds(const estimation::WheelSpeedSample& s) override;
	estimation::EstimatorState state() const override;
	std::map<std::string, std::size_t> events() const override { return events_; }

	const Parameters& parameters() const { return params_; }
	/** Overrides the scheme after initialize() (the `--scheme` option). */
	void setScheme(int scheme);

protected:
	/** Baselines fix their own measurement set and parameters. */
	virtual MeasurementSet measurementSet() const { return MeasurementSet::scheme(params_.scheme); }

	Parameters params_;

private:
	io::RobotConfig robot_;
	estimation::EkfCore<9> core9_;
	estimation::EkfCore<15> core15_;
	bool initialized_ = false;
	std::size_t steps_ = 0;
	double last_dt_ = 0;
	Eigen::Matrix3d W2_ = Eigen::Matrix3d::Zero();  ///< velocity block of this step's gains
	double t_ = 0;
	std::optional<estimation::WheelSpeedSample> wheels_;
	// Static alignment: IMU means while the wheels stand still at the start.
	Eigen::Vector3d align_acc_ = Eigen::Vector3d::Zero(), align_gyro_ = Eigen::Vector3d::Zero();
	int align_n_ = 0;
	double align_start_ = -1;
	Eigen::Vector3d gyro_offset_ = Eigen::Vector3d::Zero();  ///< from the alignment (9 states)
	Eigen::Vector3d last_acc_ = Eigen::Vector3d::Zero(), last_gyro_ = Eigen::Vector3d::Zero();
	double slip_l_ = 0, slip_r_ = 0, yaw_rate_ = 0;
	Eigen::Vector3d innovation_ = Eigen::Vector3d::Constant(estimation::EstimatorState::kNaN);
	std::map<std::string, std::size_t> events_;

	template <class Core>
	bool step(Core& c, const estimation::ImuSample& s);
	template <class Core>
	void start(Core& c, const estimation::ImuSample& s);
	template <class Core>
	void applyMeasurements(Core& c, double t);
	template <class Core>
	void updateSlips(const Core& c, double dt);
	template <class Core>
	estimation::EstimatorState stateOf(const Core& c) const;
	bool wheelsFresh(double t) const;
	bool standingStill() const;
};

/** IMU-only strapdown integration: the same prediction, no constraints at all. */
class ImuStrapdown : public SlipAwareEKF
{
	DEFINE_MRPT_OBJECT(ImuStrapdown, skidloc)
protected:
	MeasurementSet measurementSet() const override { return {}; }
};

/** A conventional EKF fusing the IMU with differential-drive odometry and no slip model
 *  (what a robot_localization user gets): v_Bx from the wheels without slip, v_Gy = 0,
 *  v_Bz = 0. */
class ConventionalEKF : public SlipAwareEKF
{
	DEFINE_MRPT_OBJECT(ConventionalEKF, skidloc)
protected:
	MeasurementSet measurementSet() const override;
};

}  // namespace skidloc
