// BufferedInput hands out exactly the bytes of the stream behind it, whatever the read sizes,
// reports the bytes handed out as its position, and ends where the stream ends.

#include <skidloc/io/buffered_input.h>

#include <mrpt/io/CMemoryStream.h>

#include <gtest/gtest.h>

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
