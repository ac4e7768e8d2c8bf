#include <skidloc/io/stderr_capture.h>

#include <unistd.h>

#include <iostream>

namespace skidloc::io
{
StderrCapture::StderrCapture()
{
	std::fflush(stderr);
	std::cerr.flush();
	tmp_ = std::tmpfile();
	if (tmp_) saved_ = ::dup(STDERR_FILENO);
	if (saved_ >= 0) ::dup2(::fileno(tmp_), STDERR_FILENO);
}

StderrCapture::~StderrCapture()
{
	text();
}

std::string StderrCapture::text()
{
	if (saved_ < 0) return done_;
	std::fflush(stderr);
	std::cerr.flush();
	::dup2(saved_, STDERR_FILENO);
	::close(saved_);
	saved_ = -1;
	std::rewind(tmp_);
	char buf[4096];
	for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, tmp_)) > 0;) done_.append(buf, n);
	std::fclose(tmp_);
	tmp_ = nullptr;
	return done_;
}
}  // namespace skidloc::io
