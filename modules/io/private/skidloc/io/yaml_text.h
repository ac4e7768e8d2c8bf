#pragma once
// Parsing YAML text strictly. mrpt::containers::yaml (libfyaml underneath) prints some errors
// on stderr and returns what it parsed before them, and keeps the last of duplicate keys:
// here any parser message, a tab in the indentation or a key given twice in one map is an
// error naming the file and the line.

#include <mrpt/containers/yaml.h>

#include <string>

namespace skidloc::io
{
/** Throws ConfigError "FILE:LINE: ..." on any of the above. */
mrpt::containers::yaml parseYamlText(const std::string& text, const std::string& file);

/** The checks done on the text before parsing (tabs, duplicate keys in block maps). */
void checkYamlText(const std::string& text, const std::string& file);
}  // namespace skidloc::io
