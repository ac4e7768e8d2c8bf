// skidloc::CObservationSkidSteerState: a serialisation round trip, and its bytes equal to
// serialising the fields with MRPT's own operators (the covariance as MRPT writes a
// CMatrixDouble66: through a CMatrixD), so rawlogs written before and after stay one format.

#include <skidloc/mrpt/CObservationSkidSteerState.h>
#include <skidloc/mrpt/register.h>

#include <mrpt/io/CMemoryStream.h>
#include <mrpt/math/matrix_serialization.h>
#include <mrpt/serialization/CArchive.h>

#include <gtest/gtest.h>

#include <cmath>
#include <string>

using skidloc::CObservationSkidSteerState;

namespace
{
skidloc::estimation::EstimatorState sampleState(double k)
{
	skidloc::estimation::EstimatorState st;
	st.t = 1700000000.25 + k;
	st.position = {1.5 + k, -2.25, 0.125};
	st.euler = {0.01, -0.02, 2.5 + k};
	st.velocity_body = {0.7, 0.05, 0.0};
	st.yaw_rate = -1.1;
	for (int i = 0; i < 6; ++i)
		for (int j = 0; j < 6; ++j) st.pose_cov(i, j) = (i == j ? 1e-3 : 1e-5 * (i + j)) + k;
	st.slip_l = 0.04, st.slip_r = -0.02, st.gamma = 0.31, st.s_hat = 0.0212, st.s_measured = NAN;
	st.innovation = {0.01, -0.02, 0.003};
	return st;
}

/** Exposes the protected serialisation of the payload. */
struct Payload : CObservationSkidSteerState
{
	using CObservationSkidSteerState::serializeTo;
};

std::string bytesOf(const mrpt::io::CMemoryStream& m)
{
	return {static_cast<const char*>(m.getRawBufferData()),
	        static_cast<std::size_t>(m.getTotalBytesCount())};
}
}  // namespace

TEST(CObservationSkidSteerState, PayloadBytesAreMrptsFieldByFieldFormat)
{
	skidloc::registerAllClasses_skidloc_mrpt();
	Payload p;
	for (double k : {0.0, 1.0})  // twice: the reused covariance buffer holds no stale state
	{
		p.assign(sampleState(k), k > 0);
		mrpt::io::CMemoryStream ours, mrpts;
		auto a = mrpt::serialization::archiveFrom(ours);
		p.serializeTo(a);
		auto b = mrpt::serialization::archiveFrom(mrpts);
		b << p.timestamp << p.sensorLabel << p.position << p.roll << p.pitch << p.yaw
		  << p.velocity_body << p.yaw_rate << p.covariance << p.slip_left << p.slip_right << p.gamma
		  << p.s_hat << p.s_measured << p.innovation << p.slide;
		EXPECT_EQ(bytesOf(ours), bytesOf(mrpts)) << "k = " << k;
	}
}

TEST(CObservationSkidSteerState, RoundTripThroughAnArchive)
{
	skidloc::registerAllClasses_skidloc_mrpt();
	CObservationSkidSteerState o;
	o.assign(sampleState(0.5), true);
	mrpt::io::CMemoryStream m;
	auto a = mrpt::serialization::archiveFrom(m);
	a << o;
	m.Seek(0);
	auto back = std::dynamic_pointer_cast<CObservationSkidSteerState>(a.ReadObject());
	ASSERT_TRUE(back);
	const auto st = back->toState();
	const auto ref = sampleState(0.5);
	EXPECT_NEAR(st.t, ref.t, 1e-6);
	EXPECT_EQ(st.position, ref.position);
	EXPECT_EQ(st.pose_cov, ref.pose_cov);
	EXPECT_TRUE(std::isnan(st.s_measured));
	EXPECT_TRUE(back->slide);
}
