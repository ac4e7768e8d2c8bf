// Writes a synthetic observations-only rawlog of N CObservationOdometry readings (encoder
// ticks of a constant 80/40 rpm-like drive at 100 Hz), for memory and interruption tests.
// Usage: make_odometry_rawlog OUT.rawlog N

#include <mrpt/io/CFileGZOutputStream.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/serialization/CArchive.h>

#include <cstdlib>
#include <iostream>

int main(int argc, char** argv)
{
	if (argc != 3)
	{
		std::cerr << "usage: make_odometry_rawlog OUT.rawlog N\n";
		return 2;
	}
	const long n = std::atol(argv[2]);
	mrpt::io::CFileGZOutputStream f(argv[1]);
	auto arch = mrpt::serialization::archiveFrom(f);
	for (long k = 0; k < n; ++k)
	{
		mrpt::obs::CObservationOdometry o;
		o.timestamp = mrpt::Clock::fromDouble(1.7e9 + k * 0.01);
		o.hasEncodersInfo = true;
		o.encoderLeftTicks = static_cast<int32_t>(k * 14);  // 500 ticks/rev: ≈ 84 rpm
		o.encoderRightTicks = static_cast<int32_t>(k * 7);
		arch << o;
	}
	return 0;
}
