#pragma once
// skidloc::CObservationSkidSteerState: one estimate of a skid-steered robot's state, as an MRPT
// observation, so estimates travel in rawlogs next to the data they came from.

#include <skidloc/estimation/estimator_state.h>

#include <mrpt/math/CMatrixD.h>
#include <mrpt/math/CMatrixFixed.h>
#include <mrpt/obs/CObservation.h>
#include <mrpt/poses/CPose3D.h>

namespace skidloc
{
class CObservationSkidSteerState : public mrpt::obs::CObservation
{
	DEFINE_SERIALIZABLE(CObservationSkidSteerState, skidloc)

public:
	CObservationSkidSteerState() { sensorLabel = "skidloc_state"; }
	/** From an estimator state stamped `st.t` [s since the epoch]. */
	static Ptr fromState(const estimation::EstimatorState& st, bool slide = false);
	/** Sets every field from an estimator state (reuse one object in a per-sample loop). */
	void assign(const estimation::EstimatorState& st, bool slide);
	estimation::EstimatorState toState() const;

	mrpt::math::TPoint3D position;           ///< of G in the world [m]
	double roll = 0, pitch = 0, yaw = 0;     ///< [rad]
	mrpt::math::TPoint3D velocity_body;      ///< of G in B [m/s]
	double yaw_rate = 0;                     ///< [rad/s]
	mrpt::math::CMatrixDouble66 covariance;  ///< of (x, y, z, roll, pitch, yaw)
	double slip_left = 0, slip_right = 0;    ///< λ_L, λ_R, eq. (2)
	double gamma = 0;                        ///< eq. (9)
	double s_hat = 0;                        ///< Ŝ(γ), eq. (10) [m]
	double s_measured = 0;                   ///< −v_Gy/ψ̇, eq. (3) [m]; NaN at small yaw rates
	mrpt::math::TPoint3D innovation;         ///< of the v_Bx, v_By, v_Bz pseudo-measurements [m/s]
	bool slide = false;                      ///< set by the slide monitor when it reports sliding

	mrpt::poses::CPose3D pose() const;

	void getSensorPose(mrpt::poses::CPose3D& out) const override { out = mrpt::poses::CPose3D(); }
	void setSensorPose(const mrpt::poses::CPose3D&) override {}
	void getDescriptionAsText(std::ostream& o) const override;
	bool exportTxtSupported() const override { return true; }
	std::string exportTxtHeader() const override;
	std::string exportTxtDataRow() const override;

private:
	/** What `out << covariance` would build for each write: reused, so that serialising one
	 *  object per IMU sample does not allocate (the bytes are the same; tested). */
	mutable mrpt::math::CMatrixD covariance_buffer_;
};
}  // namespace skidloc
