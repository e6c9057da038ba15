// Hostile inputs (issue 6 §3, docs/limits.md): every reader refuses them with one InputError line
// naming the file, and no input crashes, hangs or escapes as another exception. The expected
// messages are written out by hand from the rules in docs/limits.md.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "garst/io/history_io.hpp"
#include "garst/io/json_fields.hpp"
#include "garst/io/scenario_io.hpp"
#include "garst/io/solution_io.hpp"
#include "garst/util/error.hpp"
#include "support/run.hpp"

namespace garst::io {
namespace {

namespace fs = std::filesystem;
using garst::test::garst;
using garst::test::TempDir;
using garst::test::write_text;

const std::string kScenario = R"({"speed": 20, "quench_rate": 20, "spread_rate": 0.1,
  "uavs": [{"x": 0, "y": 0}, {"x": 500, "y": 500}],
  "fires": [{"x": 100, "y": 300, "radius": 10}, {"x": 400, "y": 300, "radius": 8}, {"x": 900, "y": 100, "radius": 5}]})";

// "(no error)" when the reader accepts `text`; the InputError message otherwise. Any other
// exception fails the test by escaping.
template <class Reader>
std::string error_of(const std::string& text, Reader read) {
  try {
    read(parse_json_text(text, "s.json"));
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

std::string scenario_error(const std::string& text) {
  return error_of(text, [](const nlohmann::json& doc) { parse_scenario(doc, "s.json"); });
}

const Scenario& three_fires() {
  static const Scenario s(parse_scenario(nlohmann::json::parse(kScenario), "s.json"));
  return s;
}

std::string routes_error(const std::string& text) {
  return error_of(text,
                  [](const nlohmann::json& doc) { parse_routes(doc, "s.json", three_fires()); });
}

std::string history_error(const std::string& text) {
  return error_of(text, [](const nlohmann::json& doc) { parse_history(doc, "s.json"); });
}

bool one_printable_line(const std::string& message) {
  return !message.empty() && std::none_of(message.begin(), message.end(),
                                          [](unsigned char c) { return c < 0x20 || c == 0x7f; });
}

std::string scenario_with(const std::string& from, const std::string& to) {
  std::string s = kScenario;
  s.replace(s.find(from), from.size(), to);
  return s;
}

TEST(HostileInputs, TheBaseScenarioIsValid) { EXPECT_EQ(scenario_error(kScenario), "(no error)"); }

TEST(HostileInputs, EveryTruncationIsRefused) {
  // No proper prefix of a JSON object is a JSON document: each must be a parse error.
  for (std::size_t n = 0; n < kScenario.size(); ++n) {
    const std::string e = scenario_error(kScenario.substr(0, n));
    EXPECT_EQ(e.rfind("s.json: not valid JSON: parse error", 0), 0u) << n << ": " << e;
    EXPECT_TRUE(one_printable_line(e)) << e;
  }
}

TEST(HostileInputs, WrongTypes) {
  EXPECT_EQ(scenario_error(scenario_with(R"("x": 0, "y": 0)", R"("x": "0", "y": 0)")),
            "s.json: uavs[0].x must be a number (got \"0\")");
  EXPECT_EQ(scenario_error(scenario_with(R"("speed": 20)", R"("speed": [20])")),
            "s.json: speed must be a number (got [20])");
  EXPECT_EQ(scenario_error("[]"), "s.json: the top level must be an object (got [])");
  EXPECT_EQ(routes_error(R"({"routes": [[true], [], []]})"),
            "s.json: routes[0][0] must be a fire index in [0, 3) (got true)");
  EXPECT_EQ(routes_error(R"({"routes": {"0": [1]}})"),
            "s.json: routes must be a list (got {\"0\":[1]})");
  EXPECT_EQ(history_error(R"({"history": [{"generation": 0, "best_J": "x", "mean_J": 1}]})"),
            "s.json: history[0].best_J must be a number (got \"x\")");
  EXPECT_EQ(history_error(R"({"history": {}})"), "s.json: history must be a list (got {})");
}

TEST(HostileInputs, ListsThatAreNotLists) {
  EXPECT_EQ(
      scenario_error(
          R"({"speed": 20, "quench_rate": 20, "spread_rate": 0.1, "uavs": {"x": 0, "y": 0}, "fires": []})"),
      "s.json: uavs must be a list (got {\"x\":0,\"y\":0})");
  EXPECT_EQ(
      scenario_error(
          R"({"speed": 20, "quench_rate": 20, "spread_rate": 0.1, "uavs": [{"x": 0, "y": 0}], "fires": null})"),
      "s.json: fires must be a list (got null)");
}

TEST(HostileInputs, EmptyFleetAndNoFires) {
  EXPECT_EQ(
      scenario_error(
          R"({"speed": 20, "quench_rate": 20, "spread_rate": 0.1, "uavs": [], "fires": [{"x": 0, "y": 0, "radius": 1}]})"),
      "s.json: uavs must not be empty");
  EXPECT_EQ(
      scenario_error(
          R"({"speed": 20, "quench_rate": 20, "spread_rate": 0.1, "uavs": [{"x": 0, "y": 0}], "fires": []})"),
      "s.json: fires must not be empty");
  EXPECT_EQ(routes_error(R"({"routes": []})"),
            "s.json: routes must have one list per UAV (2), got 0");
}

TEST(HostileInputs, AbsurdSizes) {
  // A million fires, written compactly so the test stays cheap: the count is checked before any
  // fire is read.
  std::string million =
      R"({"speed": 20, "quench_rate": 20, "spread_rate": 0.1, "uavs": [{"x": 0, "y": 0}], "fires": [0)";
  for (int k = 1; k < 1000000; ++k) million += ",0";
  million += "]}";
  EXPECT_EQ(scenario_error(million), "s.json: fires must have at most 10000 entries (got 1000000)");
  EXPECT_EQ(scenario_error(scenario_with(R"("x": 900)", R"("x": 1e300)")),
            "s.json: fires[2].x must be within ±1e8 m (got 1e+300)");
  EXPECT_EQ(scenario_error(scenario_with(R"("radius": 5)", R"("radius": 1e13)")),
            "s.json: fires[2].radius must be at most 1e12 (got 10000000000000.0)");
  EXPECT_EQ(routes_error(R"({"routes": [[1e300], [], []]})"),
            "s.json: routes[0][0] must be a fire index in [0, 3) (got 1e+300)");
  EXPECT_EQ(routes_error(R"({"routes": [[18446744073709551615], [], []]})"),
            "s.json: routes[0][0] must be a fire index in [0, 3) (got 18446744073709551615)");
  EXPECT_EQ(history_error(R"({"history": [{"generation": 4294967296, "best_J": 1, "mean_J": 1}]})"),
            "s.json: history[0].generation must be a whole number >= 0 (got 4294967296)");
}

TEST(HostileInputs, NanAndInfinityAreNotJson) {
  // JSON has no NaN or Infinity; a number too large for a double is refused by the parser.
  EXPECT_EQ(scenario_error(scenario_with("20", "NaN"))
                .rfind("s.json: not valid JSON: parse error at line 1, column ", 0),
            0u);
  EXPECT_EQ(scenario_error(scenario_with("20", "Infinity"))
                .rfind("s.json: not valid JSON: parse error", 0),
            0u);
  EXPECT_EQ(scenario_error(scenario_with("20", "-1e400")),
            "s.json: not valid JSON: number overflow parsing '-1e400'");
  EXPECT_EQ(history_error(R"({"history": [{"generation": 0, "best_J": 1e999, "mean_J": 1}]})"),
            "s.json: not valid JSON: number overflow parsing '1e999'");
}

TEST(HostileInputs, DuplicateIdsNameBothPositions) {
  EXPECT_EQ(scenario_error(scenario_with(R"("radius": 10})", R"("radius": 10, "id": "a"})")),
            "(no error)");
  std::string twice = scenario_with(R"("radius": 10})", R"("radius": 10, "id": "a"})");
  twice = twice.replace(twice.find(R"("radius": 5})"), 12, R"("radius": 5, "id": "a"})");
  EXPECT_EQ(scenario_error(twice), "s.json: fires[2] id \"a\" is already the id of fires[0]");
  EXPECT_EQ(
      scenario_error(scenario_with(R"({"x": 0, "y": 0}, {"x": 500, "y": 500})",
                                   R"({"x": 0, "y": 0, "id": 7}, {"x": 500, "y": 500, "id": 7})")),
      "s.json: uavs[1] id \"7\" is already the id of uavs[0]");
  // A whole number is kept as its text, so the string "7" and the number 7 are one id.
  EXPECT_EQ(scenario_error(
                scenario_with(R"({"x": 0, "y": 0}, {"x": 500, "y": 500})",
                              R"({"x": 0, "y": 0, "id": 7}, {"x": 500, "y": 500, "id": "7"})")),
            "s.json: uavs[1] id \"7\" is already the id of uavs[0]");
  // A fire without an id has the id of its position, which no other fire may take.
  EXPECT_EQ(
      scenario_error(scenario_with(R"("radius": 10})", R"("radius": 10, "id": "fire-1"})")),
      "s.json: fires[1] has no id and its default id \"fire-1\" is already the id of fires[0]");
  EXPECT_EQ(scenario_error(scenario_with(R"("radius": 8})", R"("radius": 8, "id": ""})")),
            "s.json: fires[1].id must be a non-empty string or a whole number (got \"\")");
  EXPECT_EQ(scenario_error(scenario_with(R"("radius": 8})", R"("radius": 8, "id": 1.5})")),
            "s.json: fires[1].id must be a non-empty string or a whole number (got 1.5)");
  EXPECT_EQ(scenario_error(scenario_with(R"("radius": 8})", R"("radius": 8, "id": [1]})")),
            "s.json: fires[1].id must be a non-empty string or a whole number (got [1])");
}

TEST(HostileInputs, DuplicateKeysAreRefusedWhereverTheyAre) {
  EXPECT_EQ(scenario_error(scenario_with(R"("speed": 20)", R"("speed": 20, "speed": 30)")),
            "s.json: the top level has the key \"speed\" twice");
  EXPECT_EQ(scenario_error(scenario_with(R"("radius": 8})", R"("radius": 8, "x": 1})")),
            "s.json: fires[1] has the key \"x\" twice");
  EXPECT_EQ(history_error(R"({"history": [{}, {}, {"a": {"b": [0, {"c": 1, "c": 2}]}}]})"),
            "s.json: history[2].a.b[1] has the key \"c\" twice");
  // The same key in two different objects is fine.
  EXPECT_EQ(routes_error(R"({"routes": [[0], [1, 2]], "x": {"a": 1}, "y": {"a": 1}})"),
            "(no error)");
}

TEST(HostileInputs, InvalidUtf8IsRefusedOnOnePrintableLine) {
  for (const std::string bad : {"\xff", "\xc0\xaf", "\xed\xa0\x80", "\xe2\x82", "a\x01"}) {
    const std::string e = scenario_error(R"({"name": ")" + bad + R"(", "speed": 20})");
    EXPECT_EQ(e.rfind("s.json: not valid JSON: parse error at line 1, column ", 0), 0u) << e;
    EXPECT_TRUE(std::all_of(e.begin(), e.end(), [](unsigned char c) {
      return c >= 0x20 && c < 0x7f;
    })) << e;
  }
  // Valid UTF-8 passes.
  EXPECT_EQ(scenario_error(scenario_with(
                R"("speed": 20)",
                "\"name\": \"Pal\xc3\xa0 \xe2\x80\x94 \xf0\x9f\x94\xa5\", \"speed\": 20")),
            "(no error)");
}

TEST(HostileInputs, DeepNestingIsRefusedWithoutRecursion) {
  // 64 nested lists are allowed, 65 are not; 100 000 unclosed '[' stop at level 65.
  const auto nested = [](int depth) { return std::string(depth, '[') + std::string(depth, ']'); };
  EXPECT_NO_THROW(parse_json_text(nested(64), "s.json"));
  EXPECT_EQ(scenario_error(nested(65)), "s.json: lists and objects nested deeper than 64 levels");
  EXPECT_EQ(scenario_error(std::string(100000, '[')),
            "s.json: lists and objects nested deeper than 64 levels");
  std::string objects;
  for (int k = 0; k < 100000; ++k) objects += "{\"a\":";
  EXPECT_EQ(history_error(objects), "s.json: lists and objects nested deeper than 64 levels");
}

TEST(HostileInputs, RandomBytesOnlyEverGiveInputErrors) {
  rc::check([](const std::string& bytes) {
    // error_of lets anything but InputError escape, which fails the property.
    scenario_error(bytes);
    routes_error(bytes);
    history_error(bytes);
  });
}

TEST(HostileInputs, MutatedValidFilesOnlyEverGiveInputErrors) {
  // Random byte edits of valid files reach deeper into the readers than random bytes do.
  rc::check([](std::size_t at, char byte) {
    for (
        std::string text :
        {kScenario,
         std::string(
             R"({"routes": [[0, 2], [1]], "history": [{"generation": 0, "best_J": 1, "mean_J": 2}]})")}) {
      text[at % text.size()] = byte;
      scenario_error(text);
      routes_error(text);
      history_error(text);
    }
  });
}

TEST(HostileInputs, FileLargerThanTheCapIsRefusedUnread) {
  const TempDir dir;
  const fs::path huge = dir / "huge.json";
  write_text(huge, "{}");
  fs::resize_file(huge, (256u << 20) + 1);  // sparse: costs no disk space
  try {
    read_scenario_file(huge.string());
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              huge.string() + ": is larger than the limit of 256 MiB (got 268435457 bytes)");
  }
}

TEST(HostileInputs, CliExitsTwoWithOneLineAndWritesNothing) {
  const TempDir dir;
  write_text(dir / "s.json", kScenario);
  struct Case {
    std::string file, content, message;
  };
  std::string binary;
  for (int i = 0; i < 1024; ++i) binary += static_cast<char>((i * 7919 + 3) % 256);
  const std::vector<Case> cases = {
      {"dup.json", scenario_with(R"("speed": 20)", R"("speed": 20, "speed": 30)"),
       "error: dup.json: the top level has the key \"speed\" twice"},
      {"deep.json", std::string(100000, '['),
       "error: deep.json: lists and objects nested deeper than 64 levels"},
      {"ids.json",
       scenario_with(R"({"x": 0, "y": 0}, {"x": 500, "y": 500})",
                     R"({"x": 0, "y": 0, "id": "u"}, {"x": 500, "y": 500, "id": "u"})"),
       "error: ids.json: uavs[1] id \"u\" is already the id of uavs[0]"},
      {"utf8.json", "{\"name\": \"\xff\"}",
       "error: utf8.json: not valid JSON: parse error at line 1, column 11: syntax error while "
       "parsing value - "
       "invalid string: ill-formed UTF-8 byte; last read: '\"\\xff'"},
      {"bin.json", binary, ""},
  };
  for (const Case& c : cases) {
    write_text(dir / c.file, c.content);
    const auto r = garst("solve " + c.file + " --solver greedy -o out.json", dir);
    EXPECT_EQ(r.status, 2) << c.file;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << c.file << ": " << r.err;
    if (!c.message.empty()) {
      EXPECT_EQ(r.err, c.message + "\n") << c.file;
    }
    EXPECT_FALSE(fs::exists(dir / "out.json")) << c.file;
  }
  // The solution readers of `evaluate` and `plot`.
  write_text(dir / "sol.json", R"({"routes": [[0], [1, 2]], "routes": [[0, 1, 2], []]})");
  auto r = garst("evaluate s.json sol.json", dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "error: sol.json: the top level has the key \"routes\" twice\n");
  write_text(
      dir / "hist.json",
      R"({"routes": [[0], [1, 2]], "history": [{"generation": 0, "best_J": 1, "mean_J": [[]]}]})");
  r = garst("plot s.json hist.json --view convergence -o out.svg", dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "error: hist.json: history[0].mean_J must be a number (got [[]])\n");
  EXPECT_FALSE(fs::exists(dir / "out.svg"));
}

}  // namespace
}  // namespace garst::io
