#pragma once
// The files that go with a rawlog X.rawlog: X.gt.tum, X.truth.csv, X.slides.json, ...

#include <string>

namespace skidloc::io
{
/** `X.rawlog` → `X` (a name without that extension is returned as it is). */
inline std::string rawlogBase(const std::string& rawlog)
{
	const std::string ext = ".rawlog";
	if (rawlog.size() > ext.size() &&
	    rawlog.compare(rawlog.size() - ext.size(), ext.size(), ext) == 0)
		return rawlog.substr(0, rawlog.size() - ext.size());
	return rawlog;
}
}  // namespace skidloc::io
