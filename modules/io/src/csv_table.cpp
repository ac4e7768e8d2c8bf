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
/** The cells of a line, spaces around each trimmed (a CRLF file's '\r' included). */
std::vector<std::string> split(const std::string& line)
{
	std::vector<std::string> out;
	std::stringstream ss(line);
	const auto trimmed = [](const std::string& c)
	{
		const auto b = c.find_first_not_of(" \t\r");
		return b == std::string::npos ? std::string()
		                              : c.substr(b, c.find_last_not_of(" \t\r") - b + 1);
	};
	for (std::string c; std::getline(ss, c, ',');) out.push_back(trimmed(c));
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
	if (line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);  // a UTF-8 byte order mark
	t.header_ = split(line);
	for (int n = 2; std::getline(f, line); ++n)
	{
		if (line.empty() || line == "\r") continue;
		auto cells = split(line);
		if (cells.size() != t.header_.size())
			throw InputError(path + ": line " + std::to_string(n) + ": " +
			                 std::to_string(cells.size()) + " fields, the header has " +
			                 std::to_string(t.header_.size()));
		t.cells_.push_back(std::move(cells));
		t.lines_.push_back(n);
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
	std::string has;
	for (const auto& h : header_) has += (has.empty() ? "" : ", ") + h;
	throw InputError(path_ + ": no column '" + name + "' (the header has: " + has + ")");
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
			throw InputError(path_ + ": line " + std::to_string(lines_[r]) + ", column '" + name +
			                 "': not a number: '" + s + "'");
		v.push_back(d);
	}
	return v;
}

}  // namespace skidloc::io
