// skidloc::CActionSkidSteerMovement: serialization, motion model, MRPT conversion, and MRPT's
// own rawlog-edit reading it through --plugins.

#include "../../common/test_utils.h"

#include <skidloc/mrpt/CActionSkidSteerMovement.h>
#include <skidloc/mrpt/register.h>

#include <mrpt/io/CMemoryStream.h>
#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/serialization/CArchive.h>
#include <mrpt/system/datetime.h>

#include <gtest/gtest.h>

using skidloc::CActionSkidSteerMovement;
using namespace skidloc::test;

namespace
{
CActionSkidSteerMovement::Ptr sampleAction(double t = 1000.0)
{
	auto a = CActionSkidSteerMovement::Create();
	a->timestamp = mrpt::Clock::fromDouble(t);
	a->dt = 0.05;
	a->omega_left = 8.377;   // 80 rpm
	a->omega_right = 4.189;  // 40 rpm
	a->slip_left = 0.03;
	a->slip_right = -0.02;
	a->has_encoder_ticks = true;
	a->encoder_ticks_left = 123456;
	a->encoder_ticks_right = -42;
	a->geometry.wheel_radius = 0.1075;
	a->geometry.track_width = 0.4;
	a->geometry.s_model = {0.03, 0.2, 0.05};
	a->noise.s_std = 0.07;
	return a;
}
}  // namespace

TEST(CActionSkidSteerMovement, SerializationRoundTrip)
{
	skidloc::registerAllClasses_skidloc_mrpt();
	const auto a = sampleAction();
	mrpt::io::CMemoryStream mem;
	auto arch = mrpt::serialization::archiveFrom(mem);
	arch << *a;
	mem.Seek(0);
	const auto obj = arch.ReadObject();
	const auto b = std::dynamic_pointer_cast<CActionSkidSteerMovement>(obj);
	ASSERT_TRUE(b) << "read back as " << obj->GetRuntimeClass()->className;
	EXPECT_EQ(b->timestamp, a->timestamp);
	EXPECT_EQ(b->dt, a->dt);
	EXPECT_EQ(b->omega_left, a->omega_left);
	EXPECT_EQ(b->omega_right, a->omega_right);
	EXPECT_EQ(b->slip_left, a->slip_left);
	EXPECT_EQ(b->slip_right, a->slip_right);
	EXPECT_TRUE(b->has_encoder_ticks);
	EXPECT_EQ(b->encoder_ticks_left, 123456);
	EXPECT_EQ(b->encoder_ticks_right, -42);
	EXPECT_EQ(b->geometry.wheel_radius, 0.1075);
	EXPECT_EQ(b->geometry.s_model.a1, 0.03);
	EXPECT_EQ(b->geometry.s_model.a3, 0.05);
	EXPECT_EQ(b->noise.s_std, 0.07);
	EXPECT_EQ(std::string(b->GetRuntimeClass()->className), "skidloc::CActionSkidSteerMovement");
}

TEST(CActionSkidSteerMovement, PoseIncrementIsTheKinematicModel)
{
	const auto a = sampleAction();
	const auto inc = skidloc::kinematics::skidSteerIncrement(
	    a->geometry, {a->omega_left, a->omega_right, a->slip_left, a->slip_right}, a->dt, a->noise);
	const auto pdf = a->poseIncrement();
	EXPECT_NEAR(pdf.mean.x(), inc.delta.x(), 1e-15);
	EXPECT_NEAR(pdf.mean.y(), inc.delta.y(), 1e-15);
	EXPECT_NEAR(pdf.mean.phi(), inc.delta.z(), 1e-15);
	EXPECT_NEAR(pdf.cov(2, 2), inc.cov(2, 2), 1e-18);
	EXPECT_LT(pdf.mean.phi(), 0);  // left faster: turning clockwise
	EXPECT_GT(pdf.cov(0, 0), 0);
}

TEST(CActionSkidSteerMovement, ConvertsToRobotMovement2D)
{
	const auto a = sampleAction();
	const auto m = a->toRobotMovement2D();
	ASSERT_TRUE(m.poseChange);
	const auto pdf = a->poseIncrement();
	EXPECT_NEAR(m.poseChange->getMeanVal().x(), pdf.mean.x(), 1e-15);
	EXPECT_NEAR(m.poseChange->getMeanVal().phi(), pdf.mean.phi(), 1e-15);
	EXPECT_NEAR(m.rawOdometryIncrementReading.y(), pdf.mean.y(), 1e-15);
	EXPECT_EQ(m.estimationMethod, mrpt::obs::CActionRobotMovement2D::emOdometry);
	EXPECT_TRUE(m.hasVelocities);
	EXPECT_NEAR(m.velocityLocal.omega * a->dt, pdf.mean.phi(), 1e-12);
	EXPECT_TRUE(m.hasEncodersInfo);
	EXPECT_EQ(m.encoderLeftTicks, 123456);
	EXPECT_EQ(m.timestamp, a->timestamp);
}

TEST(CActionSkidSteerMovement, RawlogEditListsItWithPluginsAndFailsWithout)
{
	skidloc::registerAllClasses_skidloc_mrpt();
	const auto dir = freshDir("rawlog_edit");
	const std::string file = (dir / "with_action.rawlog").string();
	std::vector<mrpt::serialization::CSerializable::Ptr> objs;
	for (int k = 0; k < 5; ++k)
	{
		auto acts = mrpt::obs::CActionCollection::Create();
		acts->insert(*sampleAction(1000.0 + 0.05 * k));
		auto sf = mrpt::obs::CSensoryFrame::Create();
		auto odo = mrpt::obs::CObservationOdometry::Create();
		odo->timestamp = mrpt::Clock::fromDouble(1000.0 + 0.05 * k);
		sf->insert(odo);
		objs.push_back(acts);
		objs.push_back(sf);
	}
	writeRawlog(file, objs, true);

	const auto with = run(quote(SKIDLOC_RAWLOG_EDIT) + " --plugins " + quote(SKIDLOC_PLUGIN_PATH) +
	                      " -i " + quote(file) + " --info");
	// rawlog-edit exits 0 even when it cannot read a class: check what it printed.
	EXPECT_NE(with.output.find("Overall number of objects         : 10"), std::string::npos)
	    << with.output;
	EXPECT_NE(with.output.find("Actions/SensoryFrame format       : Yes"), std::string::npos)
	    << with.output;

	// --describe prints every object's class name and getDescriptionAsText().
	const auto described = run(quote(SKIDLOC_RAWLOG_EDIT) + " --plugins " +
	                           quote(SKIDLOC_PLUGIN_PATH) + " -i " + quote(file) + " --describe");
	size_t n = 0;
	for (size_t p = described.output.find("ClassName: skidloc::CActionSkidSteerMovement");
	     p != std::string::npos;
	     p = described.output.find("ClassName: skidloc::CActionSkidSteerMovement", p + 1))
		++n;
	EXPECT_EQ(n, 5u) << described.output;
	EXPECT_NE(described.output.find("omega_left  = 8.377 rad/s"), std::string::npos);

	const auto without = run(quote(SKIDLOC_RAWLOG_EDIT) + " -i " + quote(file) + " --info");
	EXPECT_EQ(without.output.find("Overall number of objects         : 10"), std::string::npos)
	    << "without the plugin rawlog-edit must not read the action\n"
	    << without.output;
}
