#include <skidloc/io/csv_table.h>
#include <skidloc/io/errors.h>
#include <skidloc/recordings/csv_recording.h>
#include <skidloc/recordings/units.h>

#include <cmath>

namespace skidloc::recordings
{
namespace
{
/** The named columns of a table as numbers, row by row, in time order. */
class TimedColumns
{
public:
	template <std::size_t N>
	TimedColumns(const io::CsvTable& t, const std::array<std::string, N>& names, double scale)
	    : table_(t)
	{
		for (const auto& n : names) columns_.push_back(t.numbers(n));
		names_.assign(names.begin(), names.end());
		for (double& v : columns_[0]) v *= scale;
	}

	std::size_t rows() const { return table_.rows(); }
	double operator()(std::size_t row, std::size_t col) const { return columns_[col][row]; }

	/** Whether `row` is kept: finite, and later than the last kept row (an equal time is
	 *  dropped and counted, an earlier one is an error naming both lines). */
	bool keep(std::size_t row, StreamStats& st)
	{
		++st.read;
		for (std::size_t c = 0; c < columns_.size(); ++c)
			if (!std::isfinite(columns_[c][row])) return ++st.dropped["non_finite"], false;
		const double t = columns_[0][row];
		if (last_ >= 0 && t < columns_[0][last_])
			throw io::InputError(table_.path() + ": line " + std::to_string(table_.line(row)) +
			                     ", column '" + names_[0] + "': time goes back (" + text(t) +
			                     " after " + text(columns_[0][last_]) + " on line " +
			                     std::to_string(table_.line(last_)) + ")");
		if (last_ >= 0 && t == columns_[0][last_]) return ++st.dropped["same_time"], false;
		last_ = static_cast<long>(row);
		return true;
	}

private:
	const io::CsvTable& table_;
	std::vector<std::vector<double>> columns_;
	std::vector<std::string> names_;
	long last_ = -1;

	static std::string text(double t)
	{
		char b[40];
		std::snprintf(b, sizeof b, "%.6f", t);
		return b;
	}
};

void readImu(const std::string& file, const ImportOptions& o, Recording& r)
{
	const auto table = io::CsvTable::read(file);
	TimedColumns c(table, o.imu_columns, o.time_scale);
	r.imu_stats.source = file;
	r.imu.reserve(c.rows());
	for (std::size_t i = 0; i < c.rows(); ++i)
		if (c.keep(i, r.imu_stats))
			r.imu.push_back(
			    imuRecord(c(i, 0), {c(i, 1), c(i, 2), c(i, 3)}, {c(i, 4), c(i, 5), c(i, 6)}, o));
}

void readWheels(const std::string& file, const ImportOptions& o, Recording& r)
{
	const auto table = io::CsvTable::read(file);
	TimedColumns c(table, o.wheel_columns, o.time_scale);
	r.wheel_stats.source = file;
	r.wheel_quantity = quantityOf(o.wheel_unit);
	r.ticks_per_rev = o.ticks_per_rev;
	r.wheels.reserve(c.rows());
	for (std::size_t i = 0; i < c.rows(); ++i)
		if (c.keep(i, r.wheel_stats))
			r.wheels.push_back(
			    {c(i, 0), wheelValue(c(i, 1), true, o), wheelValue(c(i, 2), false, o)});
}
}  // namespace

void readReferenceTum(const std::string& file, const ImportOptions& o, Recording& r)
{
	// io::readTum names the line of a malformed row or of a time that does not increase.
	r.reference_stats.source = file;
	for (const auto& p : io::readTum(file))
	{
		++r.reference_stats.read;
		r.reference.push_back(referencePose(p, o));
	}
}

Recording readCsvRecording(const CsvFiles& f, const ImportOptions& o)
{
	o.validate();
	Recording r;
	readImu(f.imu, o, r);
	readWheels(f.wheels, o, r);
	if (!f.reference.empty()) readReferenceTum(f.reference, o, r);
	return r;
}

}  // namespace skidloc::recordings
