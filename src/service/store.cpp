#include "garst/service/store.hpp"

#include <string_view>

#include <sqlite3.h>

#include "garst/util/error.hpp"

namespace garst::service {

namespace {

constexpr const char* kSchema = R"sql(
CREATE TABLE IF NOT EXISTS missions(
  id TEXT PRIMARY KEY, number INTEGER UNIQUE NOT NULL, created_utc TEXT NOT NULL,
  options TEXT NOT NULL, scenario TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS events(
  mission TEXT NOT NULL REFERENCES missions(id), seq INTEGER NOT NULL,
  received_utc TEXT NOT NULL, body TEXT NOT NULL, PRIMARY KEY(mission, seq));
CREATE TABLE IF NOT EXISTS plans(
  mission TEXT NOT NULL REFERENCES missions(id), version INTEGER NOT NULL,
  made_utc TEXT NOT NULL, planned_seq INTEGER NOT NULL, adopted_seq INTEGER NOT NULL,
  snapshot TEXT NOT NULL, document TEXT NOT NULL, PRIMARY KEY(mission, version));
)sql";

// One prepared statement, finalised on every path out.
class Statement {
 public:
  Statement(sqlite3* db, const char* sql, const std::string& path) : db_(db), path_(path) {
    if (sqlite3_prepare_v2(db, sql, -1, &stmt_, nullptr) != SQLITE_OK) fail();
  }
  ~Statement() { sqlite3_finalize(stmt_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  Statement& bind(int k, std::string_view text) {
    if (sqlite3_bind_text(stmt_, k, text.data(), static_cast<int>(text.size()), SQLITE_TRANSIENT) !=
        SQLITE_OK)
      fail();
    return *this;
  }
  Statement& bind(int k, std::int64_t value) {
    if (sqlite3_bind_int64(stmt_, k, value) != SQLITE_OK) fail();
    return *this;
  }
  bool step() {  // true while there is a row
    const int rc = sqlite3_step(stmt_);
    if (rc == SQLITE_ROW) return true;
    if (rc != SQLITE_DONE) fail();
    return false;
  }
  std::string text(int k) const {
    const auto* p = reinterpret_cast<const char*>(sqlite3_column_text(stmt_, k));
    return p ? std::string(p, static_cast<std::size_t>(sqlite3_column_bytes(stmt_, k))) : "";
  }
  std::int64_t integer(int k) const { return sqlite3_column_int64(stmt_, k); }

 private:
  [[noreturn]] void fail() const {
    throw std::runtime_error(path_ + ": database error: " + sqlite3_errmsg(db_));
  }
  sqlite3* db_;
  sqlite3_stmt* stmt_ = nullptr;
  const std::string& path_;
};

// A transaction that rolls back unless committed: a failure half-way writes nothing.
class Transaction {
 public:
  Transaction(sqlite3* db, const std::string& path) : db_(db), path_(path) {
    run("BEGIN IMMEDIATE");
  }
  ~Transaction() {
    if (!done_) sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
  }
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;
  void commit() {
    run("COMMIT");
    done_ = true;
  }

 private:
  void run(const char* sql) {
    if (sqlite3_exec(db_, sql, nullptr, nullptr, nullptr) != SQLITE_OK)
      throw std::runtime_error(path_ + ": database error: " + sqlite3_errmsg(db_));
  }
  sqlite3* db_;
  const std::string& path_;
  bool done_ = false;
};

void insert_plan(sqlite3* db, const std::string& path, const std::string& mission,
                 const PlanRow& p) {
  Statement(db,
            "INSERT INTO plans(mission, version, made_utc, planned_seq, adopted_seq, snapshot, "
            "document) VALUES(?, ?, ?, ?, ?, ?, ?)",
            path)
      .bind(1, mission)
      .bind(2, p.version)
      .bind(3, p.made_utc)
      .bind(4, p.planned_seq)
      .bind(5, p.adopted_seq)
      .bind(6, p.snapshot)
      .bind(7, p.document)
      .step();
}

}  // namespace

Store::Store(const std::string& path) : path_(path) {
  if (sqlite3_open_v2(path.c_str(), &db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr) !=
      SQLITE_OK) {
    const std::string why = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    throw InputError(path + ": cannot open the database (" + why + ")");
  }
  sqlite3_busy_timeout(db_, 5000);
  try {
    // WAL: readers never wait for the writer; FULL: a commit returns once it is on disk.
    exec("PRAGMA journal_mode=WAL");
    exec("PRAGMA synchronous=FULL");
    exec("PRAGMA foreign_keys=ON");
    exec(kSchema);
  } catch (const std::runtime_error& e) {
    sqlite3_close(db_);
    throw InputError(path + ": is not a garst service database (" + e.what() + ")");
  }
}

Store::~Store() { sqlite3_close(db_); }

void Store::exec(const char* sql) {
  char* message = nullptr;
  if (sqlite3_exec(db_, sql, nullptr, nullptr, &message) != SQLITE_OK) {
    const std::string why = message ? message : sqlite3_errmsg(db_);
    sqlite3_free(message);
    throw std::runtime_error(why);
  }
}

std::string Store::add_mission(const std::string& created_utc, const std::string& options,
                               const std::string& scenario, const PlanRow& first_plan) {
  const std::lock_guard lock(mutex_);
  Transaction tx(db_, path_);
  std::int64_t number = 1;
  {
    Statement last(db_, "SELECT COALESCE(MAX(number), 0) + 1 FROM missions", path_);
    if (last.step()) number = last.integer(0);
  }
  std::string id = "m" + std::to_string(number);
  Statement(db_,
            "INSERT INTO missions(id, number, created_utc, options, scenario) "
            "VALUES(?, ?, ?, ?, ?)",
            path_)
      .bind(1, id)
      .bind(2, number)
      .bind(3, created_utc)
      .bind(4, options)
      .bind(5, scenario)
      .step();
  insert_plan(db_, path_, id, first_plan);
  tx.commit();
  return id;
}

void Store::add_event(const std::string& mission, const EventRow& e) {
  const std::lock_guard lock(mutex_);
  Statement(db_, "INSERT INTO events(mission, seq, received_utc, body) VALUES(?, ?, ?, ?)", path_)
      .bind(1, mission)
      .bind(2, e.seq)
      .bind(3, e.received_utc)
      .bind(4, e.body)
      .step();
}

void Store::add_plan(const std::string& mission, const PlanRow& plan) {
  const std::lock_guard lock(mutex_);
  insert_plan(db_, path_, mission, plan);
}

std::vector<MissionRow> Store::missions() {
  const std::lock_guard lock(mutex_);
  Statement q(db_, "SELECT id, created_utc, options, scenario FROM missions ORDER BY number",
              path_);
  std::vector<MissionRow> out;
  while (q.step()) out.push_back({q.text(0), q.text(1), q.text(2), q.text(3)});
  return out;
}

std::vector<EventRow> Store::events(const std::string& mission, std::int64_t after_seq) {
  const std::lock_guard lock(mutex_);
  Statement q(db_,
              "SELECT seq, received_utc, body FROM events WHERE mission = ? AND seq > ? "
              "ORDER BY seq",
              path_);
  q.bind(1, mission).bind(2, after_seq);
  std::vector<EventRow> out;
  while (q.step()) out.push_back({q.integer(0), q.text(1), q.text(2)});
  return out;
}

std::optional<PlanRow> Store::latest_plan(const std::string& mission) {
  const std::lock_guard lock(mutex_);
  Statement q(db_,
              "SELECT version, made_utc, planned_seq, adopted_seq, snapshot, document FROM plans "
              "WHERE mission = ? ORDER BY version DESC LIMIT 1",
              path_);
  q.bind(1, mission);
  if (!q.step()) return std::nullopt;
  return PlanRow{q.integer(0), q.text(1), q.integer(2), q.integer(3), q.text(4), q.text(5)};
}

}  // namespace garst::service
