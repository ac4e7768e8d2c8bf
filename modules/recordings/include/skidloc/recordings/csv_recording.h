#pragma once
// A recording from CSV files with a header row: an IMU file and a wheel file (the columns of
// ImportOptions), and optionally a reference trajectory in the TUM format.

#include <skidloc/recordings/import_options.h>
#include <skidloc/recordings/recording.h>

#include <string>

namespace skidloc::recordings
{
struct CsvFiles
{
	std::string imu, wheels;
	std::string reference;  ///< TUM (`t x y z qx qy qz qw`); "": none
};

/** Reads the files. Throws io::InputError with one line naming the file, its line and the
 *  column on a missing column, a cell that is not a number, or a time that goes back; rows
 *  with a non-finite value or a time equal to the previous row's are dropped and counted. */
Recording readCsvRecording(const CsvFiles& f, const ImportOptions& o);

/** Reads a TUM reference into `r` (converted to z up by ImportOptions::reference_frame);
 *  shared by every kind of input. */
void readReferenceTum(const std::string& file, const ImportOptions& o, Recording& r);

}  // namespace skidloc::recordings
