#pragma once
// Statement: one prepared SQLite statement (RAII), with typed binds and column reads. Binding
// indices start at 1 (SQLite's convention), columns at 0. Errors throw DatabaseError naming the
// connection's file.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "rotorstudio/database/connection.hpp"

struct sqlite3_stmt;

namespace rotorstudio::database {

class Statement {
 public:
  Statement(Connection& db, const std::string& sql);
  ~Statement();
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  Statement& bind(int index, long long value);
  Statement& bind(int index, double value);  // a non-finite value is stored as NULL
  Statement& bind(int index, const std::string& value);
  Statement& bindBlob(int index, const std::vector<double>& values);  // exact doubles
  Statement& bindNull(int index);

  // Steps once: true while there is a row to read, false when done.
  bool step();
  // Steps to completion (a statement that returns no rows) and resets for reuse.
  void run();
  void reset();

  long long integer(int column) const;
  // NULL reads as +infinity (how non-finite values are stored).
  double real(int column) const;
  std::string text(int column) const;
  std::vector<double> blob(int column) const;
  bool isNull(int column) const;
  int columns() const;  // of the statement's rows

 private:
  [[noreturn]] void fail(const std::string& what) const;
  Connection& db_;
  sqlite3_stmt* stmt_ = nullptr;
};

// BEGIN IMMEDIATE ... COMMIT, rolled back if destroyed before commit().
class Transaction {
 public:
  explicit Transaction(Connection& db);
  ~Transaction();
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;
  void commit();

 private:
  Connection& db_;
  bool done_ = false;
};

}  // namespace rotorstudio::database
