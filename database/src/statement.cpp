#include "rotorstudio/database/statement.hpp"

#include <sqlite3.h>

#include <cmath>
#include <cstring>
#include <limits>

namespace rotorstudio::database {

Statement::Statement(Connection& db, const std::string& sql) : db_(db) {
  if (sqlite3_prepare_v2(db.handle(), sql.c_str(), -1, &stmt_, nullptr) != SQLITE_OK)
    fail("cannot prepare \"" + sql + "\"");
}

Statement::~Statement() {
  sqlite3_finalize(stmt_);
}

void Statement::fail(const std::string& what) const {
  throw DatabaseError(db_.path().string() + ": " + what + ": " + sqlite3_errmsg(db_.handle()));
}

Statement& Statement::bind(int index, long long value) {
  if (sqlite3_bind_int64(stmt_, index, value) != SQLITE_OK)
    fail("cannot bind");
  return *this;
}

Statement& Statement::bind(int index, double value) {
  if (!std::isfinite(value))
    return bindNull(index);
  if (sqlite3_bind_double(stmt_, index, value) != SQLITE_OK)
    fail("cannot bind");
  return *this;
}

Statement& Statement::bind(int index, const std::string& value) {
  if (sqlite3_bind_text(stmt_, index, value.data(), static_cast<int>(value.size()),
                        SQLITE_TRANSIENT) != SQLITE_OK)
    fail("cannot bind");
  return *this;
}

Statement& Statement::bindBlob(int index, const std::vector<double>& values) {
  if (sqlite3_bind_blob(stmt_, index, values.data(),
                        static_cast<int>(values.size() * sizeof(double)),
                        SQLITE_TRANSIENT) != SQLITE_OK)
    fail("cannot bind");
  return *this;
}

Statement& Statement::bindNull(int index) {
  if (sqlite3_bind_null(stmt_, index) != SQLITE_OK)
    fail("cannot bind");
  return *this;
}

bool Statement::step() {
  const int rc = sqlite3_step(stmt_);
  if (rc == SQLITE_ROW)
    return true;
  if (rc == SQLITE_DONE)
    return false;
  fail("statement failed");
}

void Statement::run() {
  while (step()) {
  }
  reset();
}

void Statement::reset() {
  sqlite3_reset(stmt_);
  sqlite3_clear_bindings(stmt_);
}

long long Statement::integer(int column) const {
  return sqlite3_column_int64(stmt_, column);
}

double Statement::real(int column) const {
  if (isNull(column))
    return std::numeric_limits<double>::infinity();
  return sqlite3_column_double(stmt_, column);
}

std::string Statement::text(int column) const {
  const auto* p = sqlite3_column_text(stmt_, column);
  return p ? std::string(reinterpret_cast<const char*>(p)) : std::string();
}

std::vector<double> Statement::blob(int column) const {
  const void* p = sqlite3_column_blob(stmt_, column);
  const auto bytes = static_cast<std::size_t>(sqlite3_column_bytes(stmt_, column));
  if (bytes % sizeof(double) != 0)
    throw DatabaseError(db_.path().string() + ": a stored array has a truncated value");
  std::vector<double> out(bytes / sizeof(double));
  if (bytes > 0)
    std::memcpy(out.data(), p, bytes);
  return out;
}

bool Statement::isNull(int column) const {
  return sqlite3_column_type(stmt_, column) == SQLITE_NULL;
}

int Statement::columns() const {
  return sqlite3_column_count(stmt_);
}

Transaction::Transaction(Connection& db) : db_(db) {
  db_.execute("BEGIN IMMEDIATE");
}

Transaction::~Transaction() {
  if (!done_) {
    try {
      db_.execute("ROLLBACK");
    } catch (...) {  // nothing more can be done in a destructor
    }
  }
}

void Transaction::commit() {
  db_.execute("COMMIT");
  done_ = true;
}

}  // namespace rotorstudio::database
