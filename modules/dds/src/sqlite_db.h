#pragma once
// Internal: a read-only SQLite database and its statements, errors as io::InputError naming
// the file.

#include <skidloc/io/errors.h>

#include <sqlite3.h>

#include <cstdint>
#include <string>

namespace skidloc::dds
{
class SqliteDb
{
public:
	explicit SqliteDb(const std::string& file) : file_(file)
	{
		if (sqlite3_open_v2(file.c_str(), &db_, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK)
		{
			const std::string why = db_ ? sqlite3_errmsg(db_) : "out of memory";
			sqlite3_close(db_);
			throw io::InputError(file + ": cannot open as SQLite: " + why);
		}
	}
	~SqliteDb() { sqlite3_close(db_); }
	SqliteDb(const SqliteDb&) = delete;
	SqliteDb& operator=(const SqliteDb&) = delete;

	[[noreturn]] void fail(const std::string& what) const
	{
		throw io::InputError(file_ + ": " + what + ": " + sqlite3_errmsg(db_) +
		                     " (a truncated or damaged bag?)");
	}
	sqlite3* handle() const { return db_; }
	const std::string& file() const { return file_; }

private:
	std::string file_;
	sqlite3* db_ = nullptr;
};

class SqliteStatement
{
public:
	SqliteStatement(const SqliteDb& db, const std::string& sql) : db_(db)
	{
		if (sqlite3_prepare_v2(db.handle(), sql.c_str(), -1, &st_, nullptr) != SQLITE_OK)
			db.fail("cannot read its tables");
	}
	~SqliteStatement() { sqlite3_finalize(st_); }
	SqliteStatement(const SqliteStatement&) = delete;
	SqliteStatement& operator=(const SqliteStatement&) = delete;

	/** The next row; false at the end. */
	bool step()
	{
		const int rc = sqlite3_step(st_);
		if (rc == SQLITE_ROW) return true;
		if (rc != SQLITE_DONE) db_.fail("reading its messages");
		return false;
	}
	std::int64_t integer(int col) const { return sqlite3_column_int64(st_, col); }
	std::string text(int col) const
	{
		const auto* t = sqlite3_column_text(st_, col);
		return t ? reinterpret_cast<const char*>(t) : "";
	}
	const unsigned char* blob(int col) const
	{
		return static_cast<const unsigned char*>(sqlite3_column_blob(st_, col));
	}
	std::size_t bytes(int col) const { return std::size_t(sqlite3_column_bytes(st_, col)); }

private:
	const SqliteDb& db_;
	sqlite3_stmt* st_ = nullptr;
};

}  // namespace skidloc::dds
