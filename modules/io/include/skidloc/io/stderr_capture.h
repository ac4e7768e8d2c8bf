#pragma once
// Capturing what libraries print on stderr (libfyaml's parser errors, OctoMap's read errors):
// file descriptor 2 is redirected into a temporary file while a capture is alive, so that the
// text can become part of a one-line error instead of preceding it.

#include <cstdio>
#include <string>

namespace skidloc::io
{
class StderrCapture
{
public:
	StderrCapture();
	~StderrCapture();
	StderrCapture(const StderrCapture&) = delete;
	StderrCapture& operator=(const StderrCapture&) = delete;
	/** Restores stderr and returns what was written to it. */
	std::string text();

private:
	std::FILE* tmp_ = nullptr;
	int saved_ = -1;
	std::string done_;
};
}  // namespace skidloc::io
