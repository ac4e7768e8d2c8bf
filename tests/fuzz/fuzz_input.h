#pragma once
// Fuzz targets read files, as skidloc does: the input is written to a temporary file first.

#include <unistd.h>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

namespace skidloc::fuzz
{
/** A per-process temporary file holding `data` (rewritten at each call). */
inline std::string writeInput(const uint8_t* data, size_t size, const char* suffix)
{
	const std::string path =
	    "/tmp/skidloc_fuzz_" + std::to_string(::getpid()) + std::string(suffix);
	std::FILE* f = std::fopen(path.c_str(), "wb");
	if (!f) __builtin_trap();
	if (size) std::fwrite(data, 1, size, f);
	std::fclose(f);
	return path;
}
}  // namespace skidloc::fuzz
