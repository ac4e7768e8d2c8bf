// ReadAhead: file order across batch boundaries, the end and a read error where they occur,
// and no object kept alive once the consumer and the reader are done with it.

#include <skidloc/io/byte_sink.h>
#include <skidloc/io/errors.h>
#include <skidloc/io/rawlog_reader.h>
#include <skidloc/pipeline/read_ahead.h>

#include <mrpt/obs/CObservationIMU.h>
#include <mrpt/serialization/CArchive.h>

#include <gtest/gtest.h>

#include <filesystem>

#include "../../common/test_utils.h"

namespace fs = std::filesystem;
using skidloc::pipeline::ReadAhead;
using skidloc::test::freshDir;

namespace
{
std::vector<mrpt::serialization::CSerializable::Ptr> imuSeries(int n)
{
	std::vector<mrpt::serialization::CSerializable::Ptr> v;
	for (int i = 0; i < n; ++i)
	{
		auto o = mrpt::obs::CObservationIMU::Create();
		o->timestamp = mrpt::Clock::fromDouble(1000.0 + i);
		o->sensorLabel = "IMU" + std::to_string(i);
		v.push_back(o);
	}
	return v;
}

double stampOf(const mrpt::serialization::CSerializable::Ptr& p)
{
	return mrpt::Clock::toDouble(std::dynamic_pointer_cast<mrpt::obs::CObservation>(p)->timestamp);
}
}  // namespace

class ReadAheadTest : public ::testing::TestWithParam<std::pair<int, int>>
{
};

TEST_P(ReadAheadTest, DeliversEveryObjectInFileOrderThenTheEnd)
{
	const auto [batch, batches] = GetParam();
	const std::string file = (freshDir("read_ahead_order") / "a.rawlog").string();
	skidloc::test::writeRawlog(file, imuSeries(301));
	skidloc::io::RawlogReader reader(file);
	ReadAhead ahead(reader, batch, batches);
	int n = 0;
	while (auto o = ahead.next())
	{
		ASSERT_DOUBLE_EQ(stampOf(o), 1000.0 + n) << "object " << n;
		++n;
	}
	EXPECT_EQ(n, 301);
	EXPECT_EQ(ahead.next(), nullptr);  // the end stays the end
}

INSTANTIATE_TEST_SUITE_P(BatchShapes, ReadAheadTest,
                         ::testing::Values(std::pair{1, 1}, std::pair{7, 2}, std::pair{64, 4},
                                           std::pair{301, 1}, std::pair{1000, 3}));

TEST(ReadAhead, ReadErrorArrivesAfterTheObjectsBeforeIt)
{
	const std::string file = (freshDir("read_ahead_error") / "t.rawlog").string();
	skidloc::test::writeRawlog(file, imuSeries(200));
	fs::resize_file(file, fs::file_size(file) - 5);  // cut inside the last object
	skidloc::io::RawlogReader reader(file);
	ReadAhead ahead(reader, 16, 2);
	int n = 0;
	try
	{
		while (ahead.next()) ++n;
		FAIL() << "no error after " << n << " objects";
	}
	catch (const skidloc::io::InputError& e)
	{
		EXPECT_NE(std::string(e.what()).find("object #199"), std::string::npos) << e.what();
	}
	EXPECT_EQ(n, 199);
}

TEST(ReadAhead, ReleasesObjectsAndKeepsTheConsumersCopy)
{
	const std::string file = (freshDir("read_ahead_release") / "r.rawlog").string();
	skidloc::test::writeRawlog(file, imuSeries(100));
	skidloc::io::RawlogReader reader(file);
	std::vector<std::weak_ptr<mrpt::serialization::CSerializable>> seen;
	mrpt::serialization::CSerializable::Ptr kept;
	{
		ReadAhead ahead(reader, 8, 2);
		while (auto o = ahead.next())
		{
			seen.push_back(o);
			if (seen.size() == 3) kept = o;
		}
		// Objects of batches long consumed have been handed back and destroyed already.
		EXPECT_TRUE(seen.front().expired());
	}
	ASSERT_EQ(seen.size(), 100u);
	for (std::size_t i = 0; i < seen.size(); ++i)
		EXPECT_EQ(seen[i].expired(), i != 2) << "object " << i;
	EXPECT_DOUBLE_EQ(stampOf(kept), 1002.0);
}

TEST(ReadAhead, StopsEarlyWithoutReadingTheRest)
{
	const std::string file = (freshDir("read_ahead_stop") / "s.rawlog").string();
	skidloc::test::writeRawlog(file, imuSeries(5000));
	skidloc::io::RawlogReader reader(file);
	{
		ReadAhead ahead(reader, 16, 2);
		ASSERT_NE(ahead.next(), nullptr);
	}  // joins the reading thread while it waits for room
	EXPECT_LT(reader.objectsRead(), 5000u);
}

TEST(ReadAhead, KeepsEachObjectsStoredBytes)
{
	// lastRaw() is what MRPT writes for the object, for small objects and for one larger than
	// the reader's 64 KiB block, in gzip and plain files, across batch boundaries.
	auto objs = imuSeries(150);
	std::dynamic_pointer_cast<mrpt::obs::CObservation>(objs[70])->sensorLabel =
	    std::string(200'000, 'x');
	for (const bool gzip : {true, false})
	{
		const std::string file = (freshDir("read_ahead_raw") / "r.rawlog").string();
		skidloc::test::writeRawlog(file, objs, gzip);
		skidloc::io::RawlogReader reader(file);
		ReadAhead ahead(reader, 16, 2, true);
		std::size_t n = 0;
		while (auto o = ahead.next())
		{
			skidloc::io::ByteSink expect;
			mrpt::serialization::archiveFrom(expect) << *objs[n];
			const auto raw = ahead.lastRaw();
			ASSERT_TRUE(raw) << "object " << n;
			ASSERT_EQ(raw.end - raw.begin, expect.size()) << "object " << n << " gzip " << gzip;
			ASSERT_TRUE(std::equal(expect.data(), expect.data() + expect.size(),
			                       raw.block->data() + raw.begin))
			    << "object " << n << " gzip " << gzip;
			++n;
		}
		EXPECT_EQ(n, objs.size());
		EXPECT_FALSE(ahead.lastRaw());  // nothing after the end
	}
	// Without keep_raw nothing is kept.
	const std::string file = (freshDir("read_ahead_noraw") / "r.rawlog").string();
	skidloc::test::writeRawlog(file, imuSeries(3));
	skidloc::io::RawlogReader reader(file);
	ReadAhead ahead(reader);
	ASSERT_NE(ahead.next(), nullptr);
	EXPECT_FALSE(ahead.lastRaw());
}
