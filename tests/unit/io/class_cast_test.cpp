#include <skidloc/io/class_cast.h>

#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CObservationIMU.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/obs/CSensoryFrame.h>

#include <gtest/gtest.h>

using namespace skidloc;

TEST(ClassCast, AgreesWithDynamicCastAlongTheClassChain)
{
	const auto imu = mrpt::obs::CObservationIMU::Create();
	const mrpt::rtti::CObject& o = *imu;
	EXPECT_TRUE(io::isA<mrpt::obs::CObservationIMU>(o));
	EXPECT_TRUE(io::isA<mrpt::obs::CObservation>(o));  // a base class
	EXPECT_TRUE(io::isA<mrpt::serialization::CSerializable>(o));
	EXPECT_FALSE(io::isA<mrpt::obs::CObservationOdometry>(o));  // a sibling
	EXPECT_FALSE(io::isA<mrpt::obs::CSensoryFrame>(o));         // another branch
	EXPECT_EQ(io::classCast<mrpt::obs::CObservation>(o),
	          dynamic_cast<const mrpt::obs::CObservation*>(&o));
	EXPECT_EQ(io::classCast<mrpt::obs::CObservationOdometry>(o), nullptr);

	const mrpt::serialization::CSerializable::Ptr p = imu;
	EXPECT_EQ(io::classPointerCast<mrpt::obs::CObservation>(p).get(), imu.get());
	EXPECT_EQ(io::classPointerCast<mrpt::obs::CActionCollection>(p), nullptr);
	EXPECT_EQ(
	    io::classPointerCast<mrpt::obs::CObservation>(mrpt::serialization::CSerializable::Ptr()),
	    nullptr);
}
