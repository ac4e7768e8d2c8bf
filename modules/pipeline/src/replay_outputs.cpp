#include <skidloc/mrpt/CObservationSkidSteerState.h>
#include <skidloc/pipeline/replay_outputs.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>

namespace skidloc::pipeline
{
const char* ReplayOutputs::statesCsvHeader()
{
	return "t,x,y,z,roll,pitch,yaw,v_x,v_y,v_z,yaw_rate,var_x,var_y,var_yaw,slip_l,slip_r,gamma,"
		   "s_hat,s_measured,innovation_x,innovation_y,innovation_z,slide\n";
}

ReplayOutputs::ReplayOutputs(const std::string& dir, bool with_rawlog)
	: tum_(dir + "/trajectory.tum"), csv_(dir + "/states.csv")
{
	csv_.stream() << statesCsvHeader();
	if (with_rawlog)
	{
		rawlog_path_ = std::make_unique<io::AtomicPath>(dir + "/estimates.rawlog");
		rawlog_ = std::make_unique<mrpt::io::CFileGZOutputStream>();
		// Level 1: estimates.rawlog repeats the input, fast compression keeps replay quick.
		if (!rawlog_->open(rawlog_path_->tempPath(), 1))
			throw std::runtime_error("cannot write '" + rawlog_path_->path() + "'");
		archive_ = std::make_unique<mrpt::serialization::CArchiveStreamBase<mrpt::io::CFileGZOutputStream>>(*rawlog_);
	}
}

void ReplayOutputs::input(const mrpt::serialization::CSerializable& obj)
{
	if (archive_) *archive_ << obj;
}

void ReplayOutputs::estimate(const estimation::EstimatorState& st, bool slide)
{
	io::StampedPose p;
	p.t = st.t;
	p.position = st.position;
	p.orientation = Eigen::AngleAxisd(st.euler.z(), Eigen::Vector3d::UnitZ()) *
		Eigen::AngleAxisd(st.euler.y(), Eigen::Vector3d::UnitY()) *
		Eigen::AngleAxisd(st.euler.x(), Eigen::Vector3d::UnitX());
	tum_.write(p);

	char b[640];
	const auto& v = st.velocity_body;
	std::snprintf(
		b, sizeof(b),
		"%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.5f,%.5f,%.5f,%.5f,%.4e,%.4e,%.4e,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%d\n",
		st.t, st.position.x(), st.position.y(), st.position.z(), st.euler.x(), st.euler.y(),
		st.euler.z(), v.x(), v.y(), v.z(), st.yaw_rate, st.pose_cov(0, 0), st.pose_cov(1, 1),
		st.pose_cov(5, 5), st.slip_l, st.slip_r, st.gamma, st.s_hat, st.s_measured,
		st.innovation.x(), st.innovation.y(), st.innovation.z(), slide ? 1 : 0);
	csv_.stream() << b;
	if (archive_) *archive_ << *CObservationSkidSteerState::fromState(st, slide);
}

void ReplayOutputs::commit()
{
	tum_.commit();
	csv_.commit();
	if (rawlog_)
	{
		archive_.reset();
		rawlog_->close();
		rawlog_path_->commit();
	}
}
}  // namespace skidloc::pipeline
