#pragma once
// Connection: one SQLite connection on the system libsqlite3, configured as every RotorStudio
// connection must be (docs/architecture.md, "SQLite"): WAL journal, synchronous=NORMAL,
// foreign_keys=ON and a busy timeout. One connection per thread; not copyable.
//
// A read-write connection folds the WAL into the main file when it closes (checkpoint(), as
// SQLite does by itself only when the last connection closes, and never when that last one is
// read-only: the GUI's), so that a closed session's `.rotorstudy` file alone is the whole session.
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

struct sqlite3;

namespace rotorstudio::database {

// A database error; the message names the file and what SQLite reported, on one line. When
// there were several problems (a damaged file's check), the message gives the first and their
// count, and details() lists every one.
class DatabaseError : public std::runtime_error {
 public:
  explicit DatabaseError(const std::string& message, std::vector<std::string> details = {})
      : std::runtime_error(message), details_(std::move(details)) {}
  const std::vector<std::string>& details() const { return details_; }

 private:
  std::vector<std::string> details_;
};

class Connection {
 public:
  enum class Mode { ReadOnly, ReadWrite, Create };

  // Opens `path`. ReadOnly and ReadWrite require the file to exist; Create makes it if missing.
  // Throws DatabaseError naming the file when SQLite refuses it (not a database, locked, ...).
  Connection(const std::filesystem::path& path, Mode mode, int busy_timeout_ms = 5000);
  ~Connection();
  Connection(const Connection&) = delete;
  Connection& operator=(const Connection&) = delete;
  Connection(Connection&& other) noexcept;
  Connection& operator=(Connection&& other) noexcept;

  // Runs one or more SQL statements that return no rows; throws DatabaseError on failure.
  void execute(const std::string& sql);
  // Runs a query whose first row's first column is an integer (for example a PRAGMA).
  long long queryInteger(const std::string& sql);
  // Runs a query whose first row's first column is text.
  std::string queryText(const std::string& sql);
  // Copies every committed transaction of the WAL into the main file and truncates the WAL
  // (PRAGMA wal_checkpoint(TRUNCATE)), waiting up to the busy timeout for readers in the middle
  // of a read. Returns false when a reader kept it from completing (the WAL then still holds
  // what it could not copy: SQLite copies it at a later checkpoint); a no-op returning true on a
  // read-only connection. Throws DatabaseError when SQLite fails otherwise.
  bool checkpoint();

  bool readOnly() const { return read_only_; }
  const std::filesystem::path& path() const { return path_; }
  sqlite3* handle() const { return db_; }

 private:
  void configure(int busy_timeout_ms);
  // checkpoint(), then sqlite3_close_v2 (no throw: a failed checkpoint leaves the WAL as it is).
  void close() noexcept;
  [[noreturn]] void fail(const std::string& what) const;
  std::filesystem::path path_;
  sqlite3* db_ = nullptr;
  bool read_only_ = false;
};

}  // namespace rotorstudio::database
