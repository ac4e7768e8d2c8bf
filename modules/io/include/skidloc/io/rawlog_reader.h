#pragma once
// Streams an MRPT rawlog one object at a time, in constant memory, in either format
// (actions/sensory-frame pairs or observations only), plain or gzip-compressed.

#include <skidloc/io/buffered_input.h>
#include <skidloc/io/errors.h>

#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/serialization/CArchive.h>
#include <mrpt/serialization/CSerializable.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace skidloc::io
{
class RawlogReader
{
public:
	/** Throws InputError when the file is missing, unreadable or empty. */
	explicit RawlogReader(const std::string& file);

	/** Reads the next top-level object (CActionCollection, CSensoryFrame or CObservation).
	 *  Returns nullptr at a clean end of file. Throws InputError naming the file and the
	 *  0-based object index on a truncated or corrupt object or a class that is not
	 *  registered (with a hint to load it with --plugins). */
	mrpt::serialization::CSerializable::Ptr next();
	/** The same, and appends the object's bytes as stored in the file (its serialised form,
	 *  class name to end marker) to `raw`. On an error `raw` may hold a partial object. */
	mrpt::serialization::CSerializable::Ptr next(std::vector<char>& raw);

	/** Objects read so far. */
	std::size_t objectsRead() const { return index_; }
	const std::string& file() const { return file_; }
	/** Size of the file on disk [bytes] and how much of it has been consumed, for progress
	 *  (compressed bytes for .gz files, so both are comparable). */
	std::uint64_t fileSize() const { return file_size_; }

private:
	std::string file_;
	std::uint64_t file_size_ = 0;
	std::unique_ptr<mrpt::io::CFileGZInputStream> file_in_;
	std::unique_ptr<BufferedInput> in_;  ///< in front of file_in_
	std::unique_ptr<mrpt::serialization::CArchive> archive_;
	std::size_t index_ = 0;

	[[noreturn]] void throwTruncated() const;
};

}  // namespace skidloc::io
