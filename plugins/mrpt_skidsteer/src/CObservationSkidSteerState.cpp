#include <skidloc/mrpt/CObservationSkidSteerState.h>

#include <mrpt/math/matrix_serialization.h>
#include <mrpt/serialization/CArchive.h>
#include <mrpt/system/datetime.h>

#include <cstdio>
#include <ostream>

IMPLEMENTS_SERIALIZABLE(CObservationSkidSteerState, mrpt::obs::CObservation, skidloc)

namespace skidloc
{
uint8_t CObservationSkidSteerState::serializeGetVersion() const
{
	return 0;
}

void CObservationSkidSteerState::serializeTo(mrpt::serialization::CArchive& out) const
{
	out << timestamp << sensorLabel << position << roll << pitch << yaw << velocity_body
	    << yaw_rate;
	covariance_buffer_ = covariance;  // `out << covariance`, without its temporary CMatrixD
	out.WriteObject(&covariance_buffer_);
	out << slip_left << slip_right << gamma << s_hat << s_measured << innovation << slide;
}

void CObservationSkidSteerState::serializeFrom(mrpt::serialization::CArchive& in, uint8_t version)
{
	switch (version)
	{
		case 0:
			in >> timestamp >> sensorLabel >> position >> roll >> pitch >> yaw >> velocity_body >>
			    yaw_rate >> covariance >> slip_left >> slip_right >> gamma >> s_hat >> s_measured >>
			    innovation >> slide;
			break;
		default:
			MRPT_THROW_UNKNOWN_SERIALIZATION_VERSION(version);
	}
}

CObservationSkidSteerState::Ptr CObservationSkidSteerState::fromState(
    const estimation::EstimatorState& st, bool slide)
{
	auto o = Create();
	o->assign(st, slide);
	return o;
}

void CObservationSkidSteerState::assign(const estimation::EstimatorState& st, bool slide_flag)
{
	timestamp = mrpt::Clock::fromDouble(st.t);
	position = {st.position.x(), st.position.y(), st.position.z()};
	roll = st.euler.x();
	pitch = st.euler.y();
	yaw = st.euler.z();
	velocity_body = {st.velocity_body.x(), st.velocity_body.y(), st.velocity_body.z()};
	yaw_rate = st.yaw_rate;
	for (int i = 0; i < 6; ++i)
		for (int j = 0; j < 6; ++j) covariance(i, j) = st.pose_cov(i, j);
	slip_left = st.slip_l;
	slip_right = st.slip_r;
	gamma = st.gamma;
	s_hat = st.s_hat;
	s_measured = st.s_measured;
	innovation = {st.innovation.x(), st.innovation.y(), st.innovation.z()};
	slide = slide_flag;
}

estimation::EstimatorState CObservationSkidSteerState::toState() const
{
	estimation::EstimatorState st;
	st.t = mrpt::Clock::toDouble(timestamp);
	st.position = {position.x, position.y, position.z};
	st.euler = {roll, pitch, yaw};
	st.velocity_body = {velocity_body.x, velocity_body.y, velocity_body.z};
	st.yaw_rate = yaw_rate;
	for (int i = 0; i < 6; ++i)
		for (int j = 0; j < 6; ++j) st.pose_cov(i, j) = covariance(i, j);
	st.slip_l = slip_left;
	st.slip_r = slip_right;
	st.gamma = gamma;
	st.s_hat = s_hat;
	st.s_measured = s_measured;
	st.innovation = {innovation.x, innovation.y, innovation.z};
	return st;
}

mrpt::poses::CPose3D CObservationSkidSteerState::pose() const
{
	return mrpt::poses::CPose3D(position.x, position.y, position.z, yaw, pitch, roll);
}

void CObservationSkidSteerState::getDescriptionAsText(std::ostream& o) const
{
	CObservation::getDescriptionAsText(o);
	o << "Skid-steer state estimate\n";
	o << "  position (x, y, z)       = " << position.x << ", " << position.y << ", " << position.z
	  << " m\n";
	o << "  attitude (roll, pitch, yaw) = " << roll << ", " << pitch << ", " << yaw << " rad\n";
	o << "  body velocity of G       = " << velocity_body.x << ", " << velocity_body.y << ", "
	  << velocity_body.z << " m/s, yaw rate " << yaw_rate << " rad/s\n";
	o << "  slips (left, right)      = " << slip_left << ", " << slip_right << "\n";
	o << "  gamma = " << gamma << ", S_hat = " << s_hat << " m, S measured = " << s_measured
	  << " m\n";
	o << "  innovations (vx, vy, vz) = " << innovation.x << ", " << innovation.y << ", "
	  << innovation.z << " m/s\n";
	o << "  slide: " << (slide ? "yes" : "no") << "\n";
	o << "  covariance (x, y, z, roll, pitch, yaw):\n" << covariance << "\n";
}

std::string CObservationSkidSteerState::exportTxtHeader() const
{
	return "x y z roll pitch yaw v_x v_y v_z yaw_rate var_x var_y var_yaw slip_l slip_r gamma "
	       "s_hat s_measured slide\n";
}

std::string CObservationSkidSteerState::exportTxtDataRow() const
{
	char b[512];
	std::snprintf(b, sizeof(b),
	              "%.6f %.6f %.6f %.6f %.6f %.6f %.5f %.5f %.5f %.5f %.4e %.4e %.4e %.5f %.5f %.5f "
	              "%.5f %.5f %d\n",
	              position.x, position.y, position.z, roll, pitch, yaw, velocity_body.x,
	              velocity_body.y, velocity_body.z, yaw_rate, covariance(0, 0), covariance(1, 1),
	              covariance(5, 5), slip_left, slip_right, gamma, s_hat, s_measured, slide ? 1 : 0);
	return b;
}
}  // namespace skidloc
