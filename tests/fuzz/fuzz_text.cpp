// libFuzzer target: the text inputs of `eval` and `fit`, a TUM trajectory and a CSV table.
// Each input is parsed as both; only io::InputError may come out.

#include "fuzz_input.h"

#include <skidloc/io/csv_table.h>
#include <skidloc/io/errors.h>
#include <skidloc/io/tum_writer.h>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
	const std::string file = skidloc::fuzz::writeInput(data, size, ".txt");
	try
	{
		skidloc::io::readTum(file);
	}
	catch (const skidloc::io::InputError&)
	{
	}
	try
	{
		const auto t = skidloc::io::CsvTable::read(file);
		for (const auto& name : t.header()) t.numbers(name);
	}
	catch (const skidloc::io::InputError&)
	{
	}
	return 0;
}
