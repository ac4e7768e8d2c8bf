#include <skidloc/io/csv_table.h>
#include <skidloc/io/errors.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace skidloc::io
{
namespace
{
std::vector<std::string> split(const std::string& line)
{
	std::vector<std::string> out;
	std::stringstream ss(line);
	for (std::string c; std::getline(ss, c, ',');) out.push_back(c);
	if (!line.empty() && line.back() == ',') out.emplace_back();
	return out;
}
}  // namespace

CsvTable CsvTable::read(const std::string& path)
{
	std::ifstream f(path);
	if (!f) throw InputError(path + ": cannot open CSV file");
	CsvTable t;
	t.path_ = path;
	std::string line;
	if (!std::getline(f, line)) throw InputError(path + ": empty CSV file (no header row)");
	t.header_ = split(line);
	for (int n = 2; std::getline(f, line); ++n)
	{
		if (line.empty()) continue;
		auto cells = split(line);
		if (cells.size() != t.header_.size())
			throw InputError(path + ": line " + std::to_string(n) + ": " +
			                 std::to_string(cells.size()) + " fields, the header has " +
			                 std::to_string(t.header_.size()));
		t.cells_.push_back(std::move(cells));
	}
	return t;
}

bool CsvTable::has(const std::string& name) const
{
	return std::find(header_.begin(), header_.end(), name) != header_.end();
}

std::size_t CsvTable::column(const std::string& name) const
{
	for (std::size_t i = 0; i < header_.size(); ++i)
		if (header_[i] == name) return i;
	throw InputError(path_ + ": no column '" + name + "'");
}

std::vector<double> CsvTable::numbers(const std::string& name) const
{
	const std::size_t c = column(name);
	std::vector<double> v;
	v.reserve(cells_.size());
	for (std::size_t r = 0; r < cells_.size(); ++r)
	{
		const std::string& s = cells_[r][c];
		char* end = nullptr;
		const double d = std::strtod(s.c_str(), &end);
		if (s.empty() || end != s.c_str() + s.size())
			throw InputError(path_ + ": line " + std::to_string(r + 2) + ", column '" + name +
			                 "': not a number: '" + s + "'");
		v.push_back(d);
	}
	return v;
}

}  // namespace skidloc::io
