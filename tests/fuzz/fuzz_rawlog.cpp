// libFuzzer target: rawlog reading as `replay` does it (RawlogReader with the allocation guard
// and a 64 MB cap per object), with a structured mutator: the input is an uncompressed rawlog;
// the mutator overwrites length fields after class names, and the first byte's low bits choose
// how the target stores it (plain, gzip, gzip cut short) so that the gzip checks are fuzzed too.
// Only io::InputError (TruncatedInput included) may come out.

#include "fuzz_input.h"

#include <skidloc/io/errors.h>
#include <skidloc/io/rawlog_reader.h>
#include <skidloc/mrpt/register.h>

#include <zlib.h>

#include <cstring>
#include <vector>

extern "C" size_t LLVMFuzzerMutate(uint8_t* data, size_t size, size_t max_size);

namespace
{
std::vector<uint8_t> gzip(const uint8_t* data, size_t size)
{
	std::vector<uint8_t> out(compressBound(size) + 64);
	z_stream s{};
	deflateInit2(&s, 1, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY);
	s.next_in = const_cast<uint8_t*>(data);
	s.avail_in = static_cast<uInt>(size);
	s.next_out = out.data();
	s.avail_out = static_cast<uInt>(out.size());
	deflate(&s, Z_FINISH);
	out.resize(s.total_out);
	deflateEnd(&s);
	return out;
}
}  // namespace

extern "C" size_t LLVMFuzzerCustomMutator(uint8_t* data, size_t size, size_t max_size,
                                          unsigned int seed)
{
	// Half of the time: a length field (the 4 bytes after a class name and its version
	// byte, or a little later) set to a large or random count.
	if (seed % 2 == 0 && size > 16)
	{
		std::vector<size_t> names;
		for (size_t i = 1; i + 6 < size; ++i)
			if (std::memcmp(data + i, "mrpt::", 6) == 0 && (data[i - 1] & 0x80))
				names.push_back(i + (data[i - 1] & 0x7f));
		if (!names.empty())
		{
			const size_t at = names[(seed / 2) % names.size()] + 1 + (seed / 7) % 16;
			const uint32_t values[] = {0x7fffffffu, 0xffffffffu, 0x10000000u, seed * 2654435761u};
			const uint32_t v = values[(seed / 3) % 4];
			if (at + 4 <= size)
			{
				std::memcpy(data + at, &v, 4);
				return size;
			}
		}
	}
	return LLVMFuzzerMutate(data, size, max_size);
}

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
	skidloc::registerAllClasses_skidloc_mrpt();
	return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
	if (size < 1) return 0;
	const unsigned mode = data[0] % 3;  // 0: plain, 1: gzip, 2: gzip without its last bytes
	std::vector<uint8_t> bytes(data + 1, data + size);
	if (mode > 0) bytes = gzip(bytes.data(), bytes.size());
	if (mode == 2 && !bytes.empty()) bytes.resize(bytes.size() - 1 - data[0] / 3 % bytes.size());
	const std::string file = skidloc::fuzz::writeInput(bytes.data(), bytes.size(), ".rawlog");
	try
	{
		skidloc::io::RawlogReader reader(file, std::size_t(64) << 20);
		for (int k = 0; k < 100000 && reader.next(); ++k)
		{
		}
	}
	catch (const skidloc::io::InputError&)
	{
	}
	return 0;
}
