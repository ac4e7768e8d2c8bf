#pragma once
// Checked reading of one YAML map: every key read is typed and range-checked, and keys nobody
// read are reported as unknown. Errors name the file, the key path and what is allowed.

#include <skidloc/io/errors.h>

#include <mrpt/containers/yaml.h>

#include <functional>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace skidloc::io
{
class YamlSection
{
public:
	/** `path` is the dotted key path of this map ("" for the document root). */
	YamlSection(const mrpt::containers::yaml& node, std::string file, std::string path = "");

	/** Parses a file and returns its root map. Throws ConfigError naming the file. */
	static mrpt::containers::yaml parseFile(const std::string& file);

	bool has(const std::string& key) const;

	/** Required / optional numbers. `check` returns an error text ("must be > 0") or "". */
	using Check = std::function<std::string(double)>;
	double number(const std::string& key, const Check& check = {});
	double number(const std::string& key, double default_value, const Check& check);
	long integer(const std::string& key, const Check& check = {});
	long integer(const std::string& key, long default_value, const Check& check);
	std::string string(const std::string& key);
	std::string string(const std::string& key, const std::string& default_value);
	bool boolean(const std::string& key, bool default_value);
	/** One of a fixed set of names, as the value it stands for (`names` may give several names
	 *  to one value); absent: `default_value`. Anything else fails naming the choices. */
	template <class E>
	E choice(const std::string& key, E default_value,
	         const std::vector<std::pair<std::string, E>>& names)
	{
		std::string default_name;
		for (const auto& [n, v] : names)
			if (v == default_value && default_name.empty()) default_name = n;
		const std::string got = string(key, default_name);
		std::string list;
		for (std::size_t i = 0; i < names.size(); ++i)
		{
			if (names[i].first == got) return names[i].second;
			list += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i].first;
		}
		fail(key, "must be " + list + ", got '" + got + "'");
	}

	/** A fixed-size list of numbers, e.g. `[x, y, z]` (size 0: any size). */
	std::vector<double> numbers(const std::string& key, std::size_t size = 0);
	/** A list of names, each one of `allowed` (if not empty). */
	std::vector<std::string> strings(const std::string& key,
	                                 const std::vector<std::string>& allowed = {});
	/** The maps of a list of maps, each with its path `key[i]`. */
	std::vector<YamlSection> sections(const std::string& key);

	/** A nested map. */
	YamlSection section(const std::string& key);
	/** The raw node of a key (marks it as used); for values with their own schema. */
	mrpt::containers::yaml node(const std::string& key);

	/** A copy of this map with `key` set to `value` (e.g. a parameter fixed by the caller). */
	YamlSection with(const std::string& key, const std::string& value) const;

	/** Throws ConfigError if the map holds keys that were never read. */
	void rejectUnknownKeys() const;

	const std::string& file() const { return file_; }
	/** This map's own key path ("" for the document root). */
	const std::string& path() const { return path_; }
	/** The map holds no key at all. */
	bool empty() const;
	std::string keyPath(const std::string& key) const;
	[[noreturn]] void fail(const std::string& key, const std::string& what) const;

	/** Common range checks. */
	static Check positive();
	static Check nonNegative();
	static Check between(double lo, double hi);

private:
	mrpt::containers::yaml node_;
	std::string file_, path_;
	std::set<std::string> used_;
	mutable std::set<std::string> known_;  ///< every key asked for: the allowed ones

	std::string scalarText(const std::string& key);
};

}  // namespace skidloc::io
