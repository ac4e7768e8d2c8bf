// A single timestamp far ahead of the stream is skipped; a stream that moved is followed.

#include <skidloc/pipeline/time_jump_filter.h>

#include <gtest/gtest.h>

using skidloc::pipeline::TimeJumpFilter;

TEST(TimeJumpFilter, OneSampleAYearAheadIsSkipped)
{
	TimeJumpFilter f(60.0);
	const double t0 = 1.7e9;
	for (int k = 0; k < 100; ++k) EXPECT_TRUE(f.accept(t0 + 0.01 * k));
	EXPECT_FALSE(f.accept(t0 + 365 * 86400.0));  // a year ahead
	for (int k = 100; k < 200; ++k) EXPECT_TRUE(f.accept(t0 + 0.01 * k)) << k;
	EXPECT_FALSE(f.accept(t0 - 3600));  // an hour back
	EXPECT_TRUE(f.accept(t0 + 2.0));
}

TEST(TimeJumpFilter, AStreamThatMovedIsFollowedAfterAFewAgreeingSamples)
{
	TimeJumpFilter f(60.0, 3);
	EXPECT_TRUE(f.accept(100));
	EXPECT_FALSE(f.accept(1000));
	EXPECT_FALSE(f.accept(1000.1));
	EXPECT_TRUE(f.accept(1000.2));  // the third in a row: a pause in the recording
	EXPECT_TRUE(f.accept(1000.3));
	EXPECT_FALSE(f.accept(100.4));  // the old time is now the jump
}
