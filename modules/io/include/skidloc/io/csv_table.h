#pragma once
// Reading CSV files with a header row (truth files, states) by column name.

#include <string>
#include <vector>

namespace skidloc::io
{
class CsvTable
{
public:
	/** Throws InputError naming the file (and line) if it is missing or malformed. */
	static CsvTable read(const std::string& path);

	const std::vector<std::string>& header() const { return header_; }
	std::size_t rows() const { return cells_.size(); }
	bool has(const std::string& name) const;
	/** Index of a column; throws InputError naming the file and column if absent. */
	std::size_t column(const std::string& name) const;
	/** A column as numbers ("nan" and empty cells give NaN). */
	std::vector<double> numbers(const std::string& name) const;
	const std::string& cell(std::size_t row, std::size_t col) const { return cells_[row][col]; }

private:
	std::string path_;
	std::vector<std::string> header_;
	std::vector<std::vector<std::string>> cells_;
};
}  // namespace skidloc::io
