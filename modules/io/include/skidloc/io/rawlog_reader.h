#pragma once
// Streams an MRPT rawlog one object at a time, in constant memory, in either format
// (actions/sensory-frame pairs or observations only), plain or gzip-compressed.

#include <skidloc/io/buffered_input.h>
#include <skidloc/io/errors.h>

#include <skidloc/io/gzip_input.h>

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
	/** The memory one object may take while it is read, by default [bytes]. */
	static constexpr std::size_t kDefaultMaxObjectBytes = std::size_t(256) << 20;

	/** Throws InputError when the file is missing, unreadable, empty or not a regular file.
	 *  An object that needs more than `max_object_bytes` while it is read is an error (with
	 *  the allocation guard linked: allocation_budget.h). */
	explicit RawlogReader(const std::string& file,
	                      std::size_t max_object_bytes = kDefaultMaxObjectBytes);

	/** Reads the next top-level object (CActionCollection, CSensoryFrame or CObservation).
	 *  Returns nullptr at a clean end of file. Throws InputError naming the file and the
	 *  0-based object index on a corrupt object, one larger than the limit, or a class that
	 *  is not registered (with a hint to load it with --plugins); TruncatedInput when the file
	 *  ends inside an object or a gzip file before the end of its stream. */
	mrpt::serialization::CSerializable::Ptr next();
	/** The same, and appends the object's bytes as stored in the file (its serialised form,
	 *  class name to end marker) to `raw`. On an error `raw` may hold a partial object. */
	mrpt::serialization::CSerializable::Ptr next(std::vector<char>& raw);

	/** Bytes of the data (decompressed) read so far. */
	std::uint64_t bytesRead() const { return in_->getPosition(); }
	/** Objects read so far. */
	std::size_t objectsRead() const { return index_; }
	const std::string& file() const { return file_; }
	/** Size of the file on disk [bytes] and how much of it has been consumed, for progress
	 *  (compressed bytes for .gz files, so both are comparable). */
	std::uint64_t fileSize() const { return file_size_; }

private:
	std::string file_;
	std::uint64_t file_size_ = 0;
	std::size_t max_object_bytes_;
	std::unique_ptr<GzipInput> file_in_;
	std::unique_ptr<BufferedInput> in_;  ///< in front of file_in_
	std::unique_ptr<mrpt::serialization::CArchive> archive_;
	std::size_t index_ = 0;

	[[noreturn]] void throwTruncated(const std::string& why = {}) const;
};

}  // namespace skidloc::io
