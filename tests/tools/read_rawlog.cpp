// MRPT's plain reading loop, as a whole process: CFileGZInputStream and CArchive::ReadObject
// over every object of a rawlog, nothing else (scripts/bench_replay_long.sh compares replay
// against it). Prints the number of objects.

#include <skidloc/mrpt/register.h>

#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/serialization/CArchive.h>

#include <iostream>

int main(int argc, char** argv)
{
	if (argc != 2)
	{
		std::cerr << "usage: read_rawlog FILE.rawlog\n";
		return 2;
	}
	skidloc::registerAllClasses_skidloc_mrpt();
	mrpt::io::CFileGZInputStream f(argv[1]);
	auto a = mrpt::serialization::archiveFrom(f);
	std::size_t n = 0;
	try
	{
		for (;;)
		{
			a.ReadObject();
			++n;
		}
	}
	catch (const mrpt::serialization::CExceptionEOF&)
	{
	}
	std::cout << n << "\n";
	return 0;
}
