// BufferedInput and ByteSink, the byte buffers around MRPT streams. BufferedInput hands out exactly
// the bytes of the stream behind it, whatever the read sizes, reports the bytes handed out as its
// position, and ends where the stream ends.

#include <skidloc/io/buffered_input.h>
#include <skidloc/io/byte_sink.h>

#include <mrpt/io/CMemoryStream.h>

#include <gtest/gtest.h>

#include <cstring>
#include <numeric>
#include <random>

TEST(BufferedInput, SameBytesForAnyReadSizes)
{
	std::vector<unsigned char> data(100'003);
	std::iota(data.begin(), data.end(), 0);  // wraps every 256: offsets show in the values
	mrpt::io::CMemoryStream mem(data.data(), data.size());
	skidloc::io::BufferedInput in(mem, 4096);
	std::mt19937 rng(3);
	std::uniform_int_distribution<int> size(0, 9000);  // around and above the block size
	std::vector<unsigned char> got;
	for (;;)
	{
		std::vector<unsigned char> b(size(rng));
		const size_t r = in.Read(b.data(), b.size());
		got.insert(got.end(), b.begin(), b.begin() + static_cast<long>(r));
		ASSERT_EQ(in.getPosition(), got.size());
		if (r < b.size()) break;  // short only at the end
	}
	EXPECT_EQ(got, data);
	unsigned char c;
	EXPECT_EQ(in.Read(&c, 1), 0u);  // the end stays the end
	EXPECT_EQ(in.getPosition(), data.size());
}

TEST(ByteSink, KeepsEveryByteInOrderAcrossGrowthAndClear)
{
	skidloc::io::ByteSink sink;
	std::vector<unsigned char> expect;
	for (int i = 0; i < 5000; ++i)
	{
		const unsigned char b[3] = {static_cast<unsigned char>(i),
		                            static_cast<unsigned char>(i >> 8), 7};
		const size_t n = 1 + i % 3;
		EXPECT_EQ(sink.Write(b, n), n);
		expect.insert(expect.end(), b, b + n);
	}
	ASSERT_EQ(sink.size(), expect.size());
	EXPECT_EQ(sink.getPosition(), expect.size());
	EXPECT_TRUE(std::equal(expect.begin(), expect.end(),
	                       reinterpret_cast<const unsigned char*>(sink.data())));
	sink.clear();
	EXPECT_EQ(sink.size(), 0u);
	const char z[2] = {'o', 'k'};
	sink.Write(z, 2);
	EXPECT_EQ(std::string(sink.data(), sink.size()), "ok");
	EXPECT_THROW(sink.Read(nullptr, 1), std::logic_error);
}

TEST(BufferedInput, TapCopiesExactlyTheBytesHandedOutWhileOn)
{
	// Taps that start and stop anywhere: inside a block, across refills, and around reads
	// larger than the block, which bypass the buffer.
	std::vector<unsigned char> data(200'011);
	std::iota(data.begin(), data.end(), 0);
	mrpt::io::CMemoryStream mem(data.data(), data.size());
	skidloc::io::BufferedInput in(mem, 4096);
	std::mt19937 rng(11);
	std::uniform_int_distribution<int> size(0, 9000), reads(0, 6);
	std::size_t pos = 0;
	int taps = 0;
	while (pos < data.size())
	{
		std::vector<char> tap;
		in.startTap(tap);
		const std::size_t from = pos;
		for (int k = reads(rng); k > 0; --k)
		{
			std::vector<unsigned char> b(size(rng));
			pos += in.Read(b.data(), b.size());
		}
		in.stopTap();
		ASSERT_EQ(tap.size(), pos - from) << "tap " << taps;
		// (memcmp on an empty tap would pass it a null pointer: undefined behaviour)
		ASSERT_TRUE(tap.empty() || std::memcmp(tap.data(), data.data() + from, tap.size()) == 0)
		    << "tap " << taps;
		// Bytes read with the tap off are not copied.
		const std::size_t tapped = tap.size();
		std::vector<unsigned char> skip(size(rng) / 3);
		pos += in.Read(skip.data(), skip.size());
		ASSERT_EQ(tap.size(), tapped) << "tap " << taps;
		++taps;
	}
	EXPECT_GE(taps, 10);
}
