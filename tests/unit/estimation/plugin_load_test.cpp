// Loading libskidloc_mrpt.so at run time (mrpt::system::loadPluginModule) registers its
// classes. This executable does not link the plugin, so nothing is registered before.

#include <mrpt/rtti/CObject.h>
#include <mrpt/system/os.h>

#include <gtest/gtest.h>

TEST(Plugin, LoadPluginModuleRegistersSkidlocClasses)
{
	using mrpt::rtti::findRegisteredClass;
	ASSERT_EQ(findRegisteredClass("skidloc::CActionSkidSteerMovement"), nullptr);
	ASSERT_EQ(findRegisteredClass("skidloc::WheelOdometry"), nullptr);

	std::string err;
	ASSERT_TRUE(mrpt::system::loadPluginModule(SKIDLOC_PLUGIN_PATH, err)) << err;

	const auto* action = findRegisteredClass("skidloc::CActionSkidSteerMovement");
	ASSERT_NE(action, nullptr);
	EXPECT_TRUE(action->derivedFrom("mrpt::obs::CAction"));
	const auto* odo = findRegisteredClass("skidloc::WheelOdometry");
	ASSERT_NE(odo, nullptr);
	EXPECT_TRUE(odo->derivedFrom("skidloc::Estimator"));
	// Creatable by name, as MRPT programs do.
	EXPECT_TRUE(mrpt::rtti::classFactory("skidloc::CActionSkidSteerMovement"));
}

TEST(Plugin, MissingLibraryReportsAnError)
{
	std::string err;
	EXPECT_FALSE(mrpt::system::loadPluginModule("/nonexistent/libnothing.so", err));
	EXPECT_FALSE(err.empty());
}
