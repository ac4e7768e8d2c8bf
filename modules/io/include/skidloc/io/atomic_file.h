#pragma once
// Output files that appear complete or not at all: written under a temporary name in the
// same folder and renamed onto the final name by commit().

#include <fstream>
#include <memory>
#include <string>

namespace skidloc::io
{
/** A temporary path beside `path` that commit() renames onto it; removed if never committed.
 *  For writers that open files themselves (e.g. MRPT's CFileGZOutputStream). */
class AtomicPath
{
public:
	explicit AtomicPath(std::string path);
	~AtomicPath();
	AtomicPath(const AtomicPath&) = delete;
	AtomicPath& operator=(const AtomicPath&) = delete;
	const std::string& path() const { return path_; }
	const std::string& tempPath() const { return tmp_; }
	void commit();

private:
	std::string path_, tmp_;
	bool committed_ = false;
};

class AtomicFile
{
public:
	/** Opens `path.tmp-PID` for writing, through a buffer of `buffer_bytes` (large for
	 *  per-sample outputs: each flush is a system call). Throws std::runtime_error naming
	 *  `path` when the folder is not writable. */
	explicit AtomicFile(std::string path, bool binary = false,
	                    std::size_t buffer_bytes = kDefaultBuffer);
	static constexpr std::size_t kDefaultBuffer = 8192;
	static constexpr std::size_t kPerSampleBuffer = 1 << 16;  ///< for files of one row per sample
	/** Removes the temporary file if commit() was never called. */
	~AtomicFile();
	AtomicFile(const AtomicFile&) = delete;
	AtomicFile& operator=(const AtomicFile&) = delete;

	std::ostream& stream() { return out_; }
	const std::string& path() const { return target_.path(); }
	const std::string& tempPath() const { return target_.tempPath(); }

	/** Flushes, closes and renames onto the final path. Throws on any I/O error. */
	void commit();
	/** Flushes and closes, throwing on any I/O error: a later commit() only renames (outputs
	 *  written at different times, renamed together). */
	void close();

private:
	AtomicPath target_;
	std::unique_ptr<char[]> buffer_;  ///< before out_: it outlives the stream using it
	std::ofstream out_;
};

/** Writes `text` to `path` atomically. */
void writeFileAtomically(const std::string& path, const std::string& text);

}  // namespace skidloc::io
