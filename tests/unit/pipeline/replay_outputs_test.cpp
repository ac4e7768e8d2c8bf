// ReplayOutputs writes an input's stored bytes (RawBytes) exactly where it would have written
// the object serialised: estimates.rawlog comes out the same either way, and in any mix.

#include <skidloc/io/byte_sink.h>
#include <skidloc/pipeline/replay_outputs.h>

#include <mrpt/obs/CObservationIMU.h>
#include <mrpt/serialization/CArchive.h>

#include <gtest/gtest.h>

#include "../../common/test_utils.h"

using skidloc::pipeline::RawBytes;
using skidloc::pipeline::ReplayOutputs;

namespace
{
std::string writeOutputs(const std::string& name,
                         const std::vector<mrpt::serialization::CSerializable::Ptr>& objs,
                         const std::vector<RawBytes>& raw)
{
	const auto dir = skidloc::test::freshDir(name);
	{
		ReplayOutputs out(dir.string(), true);
		skidloc::estimation::EstimatorState st;
		st.pose_cov.setIdentity();
		for (std::size_t i = 0; i < objs.size(); ++i)
		{
			out.input(objs[i], raw[i]);
			if (i % 3 == 0)  // estimates between some of the inputs, as a replay makes them
			{
				st.t = 1000.0 + static_cast<double>(i);
				st.position.x() = 0.01 * static_cast<double>(i);
				out.estimate(st, i % 2 == 0);
			}
		}
		out.commit();
	}
	return skidloc::test::slurp(dir / "estimates.rawlog");
}
}  // namespace

TEST(ReplayOutputs, StoredBytesOfAnInputAreWrittenAsItsSerialisation)
{
	std::vector<mrpt::serialization::CSerializable::Ptr> objs;
	for (int i = 0; i < 700; ++i)  // more than one of the writer's batches
	{
		auto o = mrpt::obs::CObservationIMU::Create();
		o->timestamp = mrpt::Clock::fromDouble(1000.0 + i);
		o->sensorLabel = "IMU" + std::to_string(i);
		objs.push_back(o);
	}
	// The stored bytes in blocks of 50 objects, as the read-ahead shares them.
	std::vector<RawBytes> raw(objs.size()), none(objs.size());
	for (std::size_t b = 0; b < objs.size(); b += 50)
	{
		skidloc::io::ByteSink sink;
		auto a = mrpt::serialization::archiveFrom(sink);
		std::vector<std::size_t> ends;
		for (std::size_t i = b; i < b + 50; ++i) a << *objs[i], ends.push_back(sink.size());
		const auto block =
		    std::make_shared<const std::vector<char>>(sink.data(), sink.data() + sink.size());
		for (std::size_t i = b; i < b + 50; ++i)
			raw[i] = {block, i == b ? 0 : ends[i - b - 1], ends[i - b]};
	}
	std::vector<RawBytes> mixed = raw;
	for (std::size_t i = 0; i < mixed.size(); i += 7) mixed[i] = {};  // some serialised

	const std::string serialised = writeOutputs("outputs_serialised", objs, none);
	ASSERT_GT(serialised.size(), 700u * 40);
	EXPECT_EQ(writeOutputs("outputs_raw", objs, raw), serialised);
	EXPECT_EQ(writeOutputs("outputs_mixed", objs, mixed), serialised);
}
