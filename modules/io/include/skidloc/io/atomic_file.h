#pragma once
// Output files that appear complete or not at all: written under a temporary name in the
// same folder and renamed onto the final name by commit().

#include <fstream>
#include <string>

namespace skidloc::io
{
class AtomicFile
{
   public:
	/** Opens `path.tmp-PID` for writing. Throws std::runtime_error naming `path` when the
	 *  folder is not writable. */
	explicit AtomicFile(std::string path, bool binary = false);
	/** Removes the temporary file if commit() was never called. */
	~AtomicFile();
	AtomicFile(const AtomicFile&) = delete;
	AtomicFile& operator=(const AtomicFile&) = delete;

	std::ostream& stream() { return out_; }
	const std::string& path() const { return path_; }
	const std::string& tempPath() const { return tmp_; }

	/** Flushes, closes and renames onto the final path. Throws on any I/O error. */
	void commit();

   private:
	std::string path_, tmp_;
	std::ofstream out_;
	bool committed_ = false;
};

/** Writes `text` to `path` atomically. */
void writeFileAtomically(const std::string& path, const std::string& text);

}  // namespace skidloc::io
