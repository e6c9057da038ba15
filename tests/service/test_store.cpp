// The service's database (docs/service.md#the-database): what is written is read back after the
// file is closed and opened again, and a write that fails leaves nothing.
#include <gtest/gtest.h>

#include "garst/service/store.hpp"
#include "garst/util/error.hpp"
#include "support/temp_dir.hpp"

namespace garst::service {
namespace store_test {

PlanRow plan(std::int64_t version, std::int64_t seq) {
  return {version,
          "2026-01-01T00:00:00.000Z",
          seq,
          seq,
          "{\"snap\":" + std::to_string(version) + "}",
          "{\"version\":" + std::to_string(version) + "}"};
}

TEST(Store, RowsSurviveClosingAndOpeningTheFile) {
  const test::TempDir dir;
  const std::string db = dir.file("m.db");
  {
    Store s(db);
    EXPECT_EQ(s.add_mission("t0", "{}", "{\"uavs\":[]}", plan(1, 0)), "m1");
    EXPECT_EQ(s.add_mission("t1", "{}", "{}", plan(1, 0)), "m2");
    s.add_event("m1", {1, "t2", "{\"e\":1}"});
    s.add_event("m1", {2, "t3", "{\"e\":2}"});
    s.add_plan("m1", plan(2, 2));
  }
  Store s(db);
  const auto missions = s.missions();
  ASSERT_EQ(missions.size(), 2u);
  EXPECT_EQ(missions[0].id, "m1");
  EXPECT_EQ(missions[0].scenario, "{\"uavs\":[]}");
  const auto events = s.events("m1");
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[1].seq, 2);
  EXPECT_EQ(events[1].body, "{\"e\":2}");
  EXPECT_EQ(s.events("m1", 1).size(), 1u);
  EXPECT_TRUE(s.events("m2").empty());
  const auto latest = s.latest_plan("m1");
  ASSERT_TRUE(latest);
  EXPECT_EQ(latest->version, 2);
  EXPECT_EQ(latest->document, "{\"version\":2}");
  EXPECT_EQ(s.latest_plan("m2")->version, 1);
  EXPECT_EQ(s.add_mission("t4", "{}", "{}", plan(1, 0)), "m3");  // numbers go on after a restart
}

TEST(Store, AFailedWriteLeavesNothing) {
  const test::TempDir dir;
  Store s(dir.file("m.db"));
  s.add_mission("t0", "{}", "{}", plan(1, 0));
  s.add_event("m1", {1, "t1", "{}"});
  EXPECT_ANY_THROW(s.add_event("m1", {1, "t2", "{\"again\":1}"}));  // a sequence number twice
  EXPECT_ANY_THROW(s.add_event("m9", {1, "t2", "{}"}));             // no such mission
  EXPECT_ANY_THROW(s.add_plan("m1", plan(1, 0)));                   // a version twice
  ASSERT_EQ(s.events("m1").size(), 1u);
  EXPECT_EQ(s.events("m1")[0].body, "{}");
  EXPECT_EQ(s.latest_plan("m1")->version, 1);
}

TEST(Store, AFileThatIsNoDatabaseIsNamed) {
  const test::TempDir dir;
  const std::string path = dir.write("notes.db", std::string(4096, 'x'));
  try {
    Store s(path);
    FAIL() << "opened a file of x's as a database";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ": is not a garst service database"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace store_test
}  // namespace garst::service
