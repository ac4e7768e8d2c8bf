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
	/** The file's line number of a row (1 is the header). */
	std::size_t line(std::size_t row) const { return lines_[row]; }
	const std::string& path() const { return path_; }

private:
	std::string path_;
	std::vector<std::string> header_;
	std::vector<std::vector<std::string>> cells_;
	std::vector<std::size_t> lines_;
};
}  // namespace skidloc::io
