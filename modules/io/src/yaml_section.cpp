#include <skidloc/io/input_file.h>
#include <skidloc/io/yaml_section.h>
#include <skidloc/io/yaml_text.h>

#include <algorithm>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace skidloc::io
{
using mrpt::containers::yaml;

YamlSection::YamlSection(const yaml& node, std::string file, std::string path)
    : node_(node), file_(std::move(file)), path_(std::move(path))
{
	if (!node_.isMap())
		throw ConfigError(file_ + ": " +
		                  (path_.empty() ? std::string("document") : "key '" + path_ + "'") +
		                  ": expected a map of key: value entries");
}

yaml YamlSection::parseFile(const std::string& file)
{
	std::string text;
	try
	{
		text = readWholeFile(file, "config file", kMaxConfigFileBytes);
	}
	catch (const InputError& e)
	{
		throw ConfigError(e.what());
	}
	return parseYamlText(text, file);
}

std::string YamlSection::keyPath(const std::string& key) const
{
	return path_.empty() ? key : path_ + "." + key;
}

bool YamlSection::empty() const
{
	return node_.isNullNode() || (node_.isMap() && node_.asMap().empty());
}

void YamlSection::fail(const std::string& key, const std::string& what) const
{
	throw ConfigError(file_ + ": key '" + keyPath(key) + "': " + what);
}

YamlSection YamlSection::with(const std::string& key, const std::string& value) const
{
	YamlSection s(*this);
	s.node_[key] = value;
	return s;
}

bool YamlSection::has(const std::string& key) const
{
	known_.insert(key);
	return node_.has(key);
}

std::string YamlSection::scalarText(const std::string& key)
{
	used_.insert(key);
	const yaml v = node_[key];
	if (!v.isScalar()) fail(key, "expected a single value, got a " + v.node().typeName());
	return v.node().as<std::string>();
}

namespace
{
std::optional<double> parseDouble(const std::string& s)
{
	if (s.empty()) return std::nullopt;
	errno = 0;
	char* end = nullptr;
	const double v = std::strtod(s.c_str(), &end);
	if (errno == ERANGE || end != s.c_str() + s.size()) return std::nullopt;
	return v;
}
}  // namespace

double YamlSection::number(const std::string& key, const Check& check)
{
	if (!has(key)) fail(key, "missing required key");
	const std::string txt = scalarText(key);
	const auto v = parseDouble(txt);
	if (!v || !std::isfinite(*v)) fail(key, "expected a finite number, got '" + txt + "'");
	if (check)
		if (const std::string err = check(*v); !err.empty()) fail(key, err + ", got " + txt);
	return *v;
}

double YamlSection::number(const std::string& key, double default_value, const Check& check)
{
	return has(key) ? number(key, check) : default_value;
}

long YamlSection::integer(const std::string& key, const Check& check)
{
	if (!has(key)) fail(key, "missing required key");
	const std::string txt = scalarText(key);
	errno = 0;
	char* end = nullptr;
	const long v = std::strtol(txt.c_str(), &end, 10);
	if (txt.empty() || errno == ERANGE || end != txt.c_str() + txt.size())
		fail(key, "expected an integer, got '" + txt + "'");
	if (check)
		if (const std::string err = check(static_cast<double>(v)); !err.empty())
			fail(key, err + ", got " + txt);
	return v;
}

long YamlSection::integer(const std::string& key, long default_value, const Check& check)
{
	return has(key) ? integer(key, check) : default_value;
}

std::string YamlSection::string(const std::string& key)
{
	if (!has(key)) fail(key, "missing required key");
	return scalarText(key);
}

std::string YamlSection::string(const std::string& key, const std::string& default_value)
{
	return has(key) ? string(key) : default_value;
}

bool YamlSection::boolean(const std::string& key, bool default_value)
{
	if (!has(key)) return default_value;
	const std::string t = scalarText(key);
	if (t == "true" || t == "True" || t == "yes") return true;
	if (t == "false" || t == "False" || t == "no") return false;
	fail(key, "expected true or false, got '" + t + "'");
}

std::vector<double> YamlSection::numbers(const std::string& key, std::size_t size)
{
	const yaml v = node(key);
	if (!v.isSequence()) fail(key, "expected a list of numbers");
	std::vector<double> out;
	for (const auto& item : v.asSequence())
	{
		const std::string txt = item.isScalar() ? item.as<std::string>() : std::string("?");
		const auto d = parseDouble(txt);
		if (!d || !std::isfinite(*d)) fail(key, "expected finite numbers, got '" + txt + "'");
		out.push_back(*d);
	}
	if (size && out.size() != size)
		fail(key,
		     "expected " + std::to_string(size) + " numbers, got " + std::to_string(out.size()));
	return out;
}

std::vector<std::string> YamlSection::strings(const std::string& key,
                                              const std::vector<std::string>& allowed)
{
	const yaml v = node(key);
	if (!v.isSequence()) fail(key, "expected a list of names");
	std::vector<std::string> out;
	for (const auto& item : v.asSequence())
	{
		if (!item.isScalar()) fail(key, "expected a list of names");
		const std::string txt = item.as<std::string>();
		if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), txt) == allowed.end())
		{
			std::string all;
			for (const auto& a : allowed) all += (all.empty() ? "" : ", ") + a;
			fail(key, "unknown name '" + txt + "' (allowed: " + all + ")");
		}
		out.push_back(txt);
	}
	return out;
}

std::vector<YamlSection> YamlSection::sections(const std::string& key)
{
	const yaml v = node(key);
	if (!v.isSequence()) fail(key, "expected a list");
	std::vector<YamlSection> out;
	const auto& seq = v.asSequence();
	for (std::size_t i = 0; i < seq.size(); ++i)
	{
		const std::string path = keyPath(key) + "[" + std::to_string(i) + "]";
		if (!seq[i].isMap()) throw ConfigError(file_ + ": key '" + path + "': expected a map");
		out.emplace_back(yaml(seq[i]), file_, path);
	}
	return out;
}

YamlSection YamlSection::section(const std::string& key)
{
	if (!has(key)) fail(key, "missing required key");
	used_.insert(key);
	const yaml v = node_[key];
	if (!v.isMap()) fail(key, "expected a map of key: value entries");
	return YamlSection(v, file_, keyPath(key));
}

yaml YamlSection::node(const std::string& key)
{
	if (!has(key)) fail(key, "missing required key");
	used_.insert(key);
	return node_[key];
}

void YamlSection::rejectUnknownKeys() const
{
	for (const auto& kv : node_.asMap())
	{
		if (!kv.first.isScalar())
			throw ConfigError(file_ + ": " + (path_.empty() ? "document" : "key '" + path_ + "'") +
			                  ": a key that is not a single value");
		const std::string k = kv.first.as<std::string>();
		if (!used_.count(k))
		{
			std::string known;
			for (const auto& u : known_) known += (known.empty() ? "" : ", ") + u;
			fail(k, "unknown key" + (known.empty() ? std::string() : " (allowed: " + known + ")"));
		}
	}
}

YamlSection::Check YamlSection::positive()
{
	return [](double v) { return v > 0 ? std::string() : std::string("must be > 0"); };
}
YamlSection::Check YamlSection::nonNegative()
{
	return [](double v) { return v >= 0 ? std::string() : std::string("must be >= 0"); };
}
YamlSection::Check YamlSection::between(double lo, double hi)
{
	return [lo, hi](double v)
	{
		if (v >= lo && v <= hi) return std::string();
		std::ostringstream s;
		s << "must be in [" << lo << ", " << hi << "]";
		return s.str();
	};
}

}  // namespace skidloc::io
