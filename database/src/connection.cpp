#include "rotorstudio/database/connection.hpp"

#include <sqlite3.h>

#include <utility>

namespace rotorstudio::database {

Connection::Connection(const std::filesystem::path& path, Mode mode, int busy_timeout_ms)
    : path_(path), read_only_(mode == Mode::ReadOnly) {
  int flags = SQLITE_OPEN_NOMUTEX;
  switch (mode) {
    case Mode::ReadOnly:
      flags |= SQLITE_OPEN_READONLY;
      break;
    case Mode::ReadWrite:
      flags |= SQLITE_OPEN_READWRITE;
      break;
    case Mode::Create:
      flags |= SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE;
      break;
  }
  if (mode != Mode::Create && !std::filesystem::exists(path)) {
    throw DatabaseError(path.string() + ": no such file");
  }
  const int rc = sqlite3_open_v2(path.string().c_str(), &db_, flags, nullptr);
  if (rc != SQLITE_OK) {
    const std::string message = db_ ? sqlite3_errmsg(db_) : sqlite3_errstr(rc);
    sqlite3_close(db_);
    db_ = nullptr;
    throw DatabaseError(path.string() + ": cannot open: " + message);
  }
  try {
    configure(busy_timeout_ms);
  } catch (...) {
    sqlite3_close_v2(db_);
    db_ = nullptr;
    throw;
  }
}

void Connection::configure(int busy_timeout_ms) {
  sqlite3_extended_result_codes(db_, 1);
  sqlite3_busy_timeout(db_, busy_timeout_ms);
  // Reading the schema version touches the file header: a file that is not SQLite fails here.
  queryInteger("PRAGMA user_version");
  execute("PRAGMA foreign_keys=ON");
  if (!read_only_) {
    const std::string journal = queryText("PRAGMA journal_mode=WAL");
    if (journal != "wal")
      fail("cannot switch to WAL journal (got " + journal + ")");
    execute("PRAGMA synchronous=NORMAL");
  }
}

Connection::~Connection() {
  close();
}

void Connection::close() noexcept {
  if (!db_)
    return;
  try {
    checkpoint();
  } catch (const DatabaseError&) {  // the file stays consistent: the WAL keeps what is not copied
  }
  sqlite3_close_v2(db_);
  db_ = nullptr;
}

bool Connection::checkpoint() {
  if (read_only_)
    return true;
  int wal_frames = 0, copied = 0;
  const int rc =
      sqlite3_wal_checkpoint_v2(db_, nullptr, SQLITE_CHECKPOINT_TRUNCATE, &wal_frames, &copied);
  if (rc == SQLITE_BUSY)
    return false;
  if (rc != SQLITE_OK)
    fail("cannot copy the WAL into the file");
  return true;
}

Connection::Connection(Connection&& other) noexcept
    : path_(std::move(other.path_)),
      db_(std::exchange(other.db_, nullptr)),
      read_only_(other.read_only_) {}

Connection& Connection::operator=(Connection&& other) noexcept {
  if (this != &other) {
    close();
    path_ = std::move(other.path_);
    db_ = std::exchange(other.db_, nullptr);
    read_only_ = other.read_only_;
  }
  return *this;
}

void Connection::fail(const std::string& what) const {
  throw DatabaseError(path_.string() + ": " + what + ": " + sqlite3_errmsg(db_));
}

void Connection::execute(const std::string& sql) {
  char* error = nullptr;
  if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &error) != SQLITE_OK) {
    const std::string message = error ? error : "unknown error";
    sqlite3_free(error);
    throw DatabaseError(path_.string() + ": " + message);
  }
}

namespace {

// Prepares `sql`, steps to its first row and hands the statement to `read`; finalises always.
template <typename Read>
auto firstRow(sqlite3* db, const std::string& sql, Read read, const std::filesystem::path& path) {
  sqlite3_stmt* stmt = nullptr;
  if (sqlite3_prepare_v2(db, sql.c_str(), -1, &stmt, nullptr) != SQLITE_OK) {
    throw DatabaseError(path.string() + ": " + sqlite3_errmsg(db));
  }
  const int rc = sqlite3_step(stmt);
  if (rc != SQLITE_ROW) {
    const std::string message = rc == SQLITE_DONE ? "query returned no row" : sqlite3_errmsg(db);
    sqlite3_finalize(stmt);
    throw DatabaseError(path.string() + ": " + message);
  }
  auto value = read(stmt);
  sqlite3_finalize(stmt);
  return value;
}

}  // namespace

long long Connection::queryInteger(const std::string& sql) {
  return firstRow(
      db_, sql, [](sqlite3_stmt* s) { return sqlite3_column_int64(s, 0); }, path_);
}

std::string Connection::queryText(const std::string& sql) {
  return firstRow(
      db_, sql,
      [](sqlite3_stmt* s) {
        const auto* text = sqlite3_column_text(s, 0);
        return text ? std::string(reinterpret_cast<const char*>(text)) : std::string();
      },
      path_);
}

}  // namespace rotorstudio::database
