// The service's database (docs/service.md#the-database): missions, their events and their plans
// in one SQLite file, in WAL mode with synchronous=FULL, so that a call that returns has put its
// rows on disk (an event is acknowledged only after add_event returns) and a process killed at
// any moment leaves every committed row and no half-written one.
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

struct sqlite3;

namespace garst::service {

struct MissionRow {
  std::string id, created_utc;
  std::string options;   // JSON: the mission's planning options
  std::string scenario;  // JSON: the scenario it was created with
};

struct EventRow {
  std::int64_t seq = 0;  // 1, 2, ... per mission, in the order the events were applied
  std::string received_utc;
  std::string body;  // JSON: the event as posted
};

// A plan the service published. `snapshot` is the mission as it stood when the plan was adopted
// (after event adopted_seq): a restart takes it and applies the later events again.
struct PlanRow {
  std::int64_t version = 0;
  std::string made_utc;
  std::int64_t planned_seq = 0;  // the last event the planner had seen when it started
  std::int64_t adopted_seq = 0;  // the last event applied when the plan was adopted
  std::string snapshot;          // JSON
  std::string document;          // JSON: the plan as GET /missions/ID/plan serves it
};

class Store {
 public:
  // Opens (creating it and its tables if need be) the database at `path`; InputError naming
  // the file when it cannot be opened or is not a garst database.
  explicit Store(const std::string& path);
  ~Store();
  Store(const Store&) = delete;
  Store& operator=(const Store&) = delete;

  // A new mission and its first plan, in one transaction. Its id: "m" + a number one past the
  // largest so far.
  std::string add_mission(const std::string& created_utc, const std::string& options,
                          const std::string& scenario, const PlanRow& first_plan);
  void add_event(const std::string& mission, const EventRow& event);
  void add_plan(const std::string& mission, const PlanRow& plan);

  std::vector<MissionRow> missions();
  std::vector<EventRow> events(const std::string& mission, std::int64_t after_seq = 0);
  std::optional<PlanRow> latest_plan(const std::string& mission);

 private:
  void exec(const char* sql);
  sqlite3* db_ = nullptr;
  std::string path_;
  std::mutex mutex_;  // one connection, one caller at a time
};

}  // namespace garst::service
