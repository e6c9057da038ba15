// Hostile inputs (issue 6 §3, docs/limits.md): every reader refuses them with one InputError line
// naming the file, and no input crashes, hangs or escapes as another exception. The expected
// messages are written out by hand from the rules in docs/limits.md.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cstdint>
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
using garst::test::CliRun;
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
            "s.json: routes[0][0] must be an integer, a fire index in [0, 3) (got 1e+300)");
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
  // A fire without an id has the id of its position, unless the file gives that id to another
  // fire: then the first free "<default>-2", "-3", ... (docs/formats.md).
  const std::string taken = scenario_with(R"("radius": 10})", R"("radius": 10, "id": "fire-1"})");
  EXPECT_EQ(scenario_error(taken), "(no error)");
  const ScenarioSpec spec = parse_scenario(nlohmann::json::parse(taken), "s.json");
  EXPECT_EQ(spec.fires[0].id, "fire-1");
  EXPECT_EQ(spec.fires[1].id, "fire-1-2");
  EXPECT_EQ(spec.fires[2].id, "fire-2");
  std::string both = taken;
  both.replace(both.find(R"("radius": 5})"), 12, R"("radius": 5, "id": "fire-1-2"})");
  const ScenarioSpec spec2 = parse_scenario(nlohmann::json::parse(both), "s.json");
  EXPECT_EQ(spec2.fires[1].id, "fire-1-3");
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

// ---- issue 12 §4: no input breaks it ------------------------------------------------------

// Whether `text` is well-formed UTF-8 (RFC 3629: no overlong forms, surrogates or code points
// above U+10FFFF), written out independently of garst::one_line.
bool valid_utf8(const std::string& text) {
  std::size_t i = 0;
  while (i < text.size()) {
    const auto c = static_cast<unsigned char>(text[i]);
    std::size_t n = 0;
    std::uint32_t code = 0;
    if (c < 0x80)
      n = 1, code = c;
    else if ((c & 0xe0) == 0xc0)
      n = 2, code = c & 0x1f;
    else if ((c & 0xf0) == 0xe0)
      n = 3, code = c & 0x0f;
    else if ((c & 0xf8) == 0xf0)
      n = 4, code = c & 0x07;
    else
      return false;
    if (i + n > text.size()) return false;
    for (std::size_t k = 1; k < n; ++k) {
      const auto d = static_cast<unsigned char>(text[i + k]);
      if ((d & 0xc0) != 0x80) return false;
      code = (code << 6) | (d & 0x3f);
    }
    const std::uint32_t least[] = {0, 0, 0x80, 0x800, 0x10000};
    if (code < least[n] || code > 0x10ffff || (code >= 0xd800 && code <= 0xdfff)) return false;
    i += n;
  }
  return true;
}

std::string repeated(const std::string& piece, std::size_t times) {
  std::string out;
  out.reserve(piece.size() * times);
  for (std::size_t k = 0; k < times; ++k) out += piece;
  return out;
}

TEST(HostileInputs, LongListsOfObjectsAreReadInLinearTime) {
  // nlohmann's callback mode rescanned the enclosing list after every closed object: 10^6 `{}`
  // (3 MB) took ~160 s of CPU. ctest gives this test 60 s, 240 s when sanitized
  // (tests/timeouts.cmake); linear reading needs well under a second.
  const std::string empties = "[" + repeated("{},", 999999) + "{}]";
  const nlohmann::json list = parse_json_text(empties, "s.json");
  ASSERT_TRUE(list.is_array());
  EXPECT_EQ(list.size(), 1000000u);
  EXPECT_TRUE(list[999999].is_object());
  // A history at its documented cap of 10^6 records reads whole.
  std::string history = R"({"history": [)";
  for (int g = 0; g < 1000000; ++g)
    history += (g ? "," : "") + std::string(R"({"generation":)") + std::to_string(g) +
               R"(,"best_J":)" + std::to_string(1000000 - g) + R"(,"mean_J":2000000})";
  history += "]}";
  const auto records = parse_history(parse_json_text(history, "s.json"), "s.json");
  ASSERT_TRUE(records.has_value());
  ASSERT_EQ(records->size(), 1000000u);
  EXPECT_EQ(records->back().generation, 999999);
  EXPECT_EQ(records->back().best_J, 1.0);
}

TEST(HostileInputs, TheBuilderKeepsWhatThePlainParserReads) {
  // The guarded reader builds the same document as nlohmann's own parser on valid input.
  const std::string text =
      R"({"a": [1, -2, 3.5, "x", true, false, null, {"b": {"c": []}}], "d": {}, "e": 18446744073709551615})";
  EXPECT_EQ(parse_json_text(text, "s.json"), nlohmann::json::parse(text));
  EXPECT_EQ(parse_json_text("7", "s.json"), nlohmann::json(7));
  EXPECT_EQ(history_error(R"({"history": [{"a": [{"c": 1}, {"c": 2, "c": 3}]}]})"),
            "s.json: history[0].a[1] has the key \"c\" twice");
}

TEST(HostileInputs, HistoryRecordsRefuseUnknownKeys) {
  EXPECT_EQ(history_error(R"({"history": [{"generation": 0, "best_J": 1, "mean_J": 1,
      "feasible": 2, "population": 3}, {"generation": 1, "best_j": 1, "best_J": 1, "mean_J": 1}]})"),
            "s.json: history[1].best_j is not a known field");
}

TEST(HostileInputs, EchoedKeysAndTokensAreCutToOneValidUtf8Line) {
  const TempDir dir;
  // A 1 MB unknown key of two-byte letters, after one ASCII letter or none, so that a cut at a
  // byte count falls inside a letter in one of the two.
  for (const std::string lead : {"", "x"}) {
    const std::string key = lead + repeated("\xc3\xa9", 500000);
    write_text(dir / "s.json",
               scenario_with(R"("speed": 20)", "\"" + key + "\": 1, \"speed\": 20"));
    const auto r = garst("solve s.json --solver greedy -o out.json", dir);
    EXPECT_EQ(r.status, 2);
    // The key is shown cut to 60 bytes at a letter boundary: "..." after 57 bytes or fewer.
    const std::string shown = lead + repeated("\xc3\xa9", 28) + "...";
    EXPECT_EQ(r.err, "error: s.json: " + shown + " is not a known field\n");
    EXPECT_FALSE(fs::exists(dir / "out.json"));
  }
  // A 1 MB string that the parser refuses at its end echoes its token: one short valid line.
  for (const std::string lead : {"", "x"}) {
    write_text(dir / "t.json", "{\"name\": \"" + lead + repeated("\xc3\xa9", 500000) + "\xff\"}");
    const auto r = garst("solve t.json --solver greedy", dir);
    EXPECT_EQ(r.status, 2);
    EXPECT_LE(r.err.size(), 420u);
    EXPECT_TRUE(valid_utf8(r.err)) << r.err;
    EXPECT_EQ(r.err.find("\\x"), std::string::npos) << r.err;  // no letter cut in half
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1);
  }
}

TEST(HostileInputs, EveryReaderSharesTheInputLimit) {
  const TempDir dir;
  // An endless device is refused after the cap, as solve refuses it.
  for (const std::string command :
       {"solve /dev/zero --solver greedy", "import-firms /dev/zero --uav=-120,38 -o f.geojson"}) {
    const auto r = garst(command, dir);
    EXPECT_EQ(r.status, 2) << command;
    EXPECT_EQ(r.err, "error: /dev/zero: is larger than the limit of 256 MiB\n") << command;
  }
  EXPECT_FALSE(fs::exists(dir / "f.geojson"));
  // A regular file over the cap is refused from its size, unread.
  const fs::path huge = dir / "huge.csv";
  write_text(huge, "latitude,longitude\n");
  fs::resize_file(huge, (256u << 20) + 1);
  const auto r = garst("import-firms huge.csv --uav=-120,38 -o f.geojson", dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "error: huge.csv: is larger than the limit of 256 MiB (got 268435457 bytes)\n");
}

// `plot --view convergence` of `records` (the text of a history list) for kScenario.
CliRun plot_convergence(const TempDir& dir, const std::string& records) {
  write_text(dir / "s.json", kScenario);
  write_text(dir / "sol.json", R"({"routes": [[0], [1, 2]], "history": [)" + records + "]}");
  fs::remove(dir / "c.svg");
  return garst("plot s.json sol.json --view convergence -o c.svg", dir);
}

// A reader outside garst (librsvg, scripts/install-deps.sh) parses the file as XML and renders it.
bool xml_reader_accepts(const TempDir& dir, const std::string& file) {
  return garst::test::run("rsvg-convert " + file, dir).status == 0;
}

std::string record(long long generation, const std::string& best, const std::string& mean) {
  return R"({"generation": )" + std::to_string(generation) + R"(, "best_J": )" + best +
         R"(, "mean_J": )" + mean + "}";
}

TEST(HostileInputs, ConvergenceOfAMillionRecordsIsAPictureOfBoundedSize) {
  // Before: minutes to read and plot, and a 27 MB SVG no viewer renders. ctest gives this test
  // 60 s (tests/timeouts.cmake).
  const TempDir dir;
  std::string records;
  for (int g = 0; g < 1000000; ++g)
    records += (g ? "," : "") + record(g, std::to_string(2000000 - g), "3000000");
  const auto r = plot_convergence(dir, records);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string svg = garst::test::read_text(dir / "c.svg");
  // Two series of at most 4 points per each of 1000 runs, ~20 bytes a point, plus the frame.
  EXPECT_LT(svg.size(), 250000u);
  EXPECT_NE(svg.find("1000000 generations"), std::string::npos);
  EXPECT_TRUE(xml_reader_accepts(dir, "c.svg"));
}

TEST(HostileInputs, ConvergenceOfOddHistoriesIsAPictureOrAnInputError) {
  const TempDir dir;
  const std::vector<std::string> histories = {
      record(0, "100", "200"),                                            // one record
      record(3, "100", "200") + "," + record(3, "90", "150"),             // generation twice
      record(0, "1e300", "1e308") + "," + record(1, "1", "1e308"),        // huge J
      record(0, "-1e308", "1e308") + "," + record(1, "1e308", "-1e308"),  // huge both ways
      record(0, "0", "0") + "," + record(1, "0", "0"),                    // flat at zero
      record(5, "7", "7") + "," + record(2, "7", "7") + "," + record(9, "7", "7"),  // unsorted
  };
  for (const std::string& history : histories) {
    const auto r = plot_convergence(dir, history);
    EXPECT_TRUE(r.status == 0 || r.status == 2) << history << ": " << r.status << " " << r.err;
    if (r.status == 0) {
      EXPECT_TRUE(xml_reader_accepts(dir, "c.svg")) << history;
      EXPECT_EQ(garst::test::read_text(dir / "c.svg").find("nan"), std::string::npos) << history;
    } else {
      EXPECT_FALSE(fs::exists(dir / "c.svg"));
    }
  }
}

TEST(HostileInputs, ControlBytesInTheScenarioNameMakeValidSvg) {
  const TempDir dir;
  for (const std::string name : {R"(a\u0000b)", R"(\u0001\u001b[31m\u007f<&>\"')"}) {
    write_text(dir / "s.json",
               scenario_with(R"("speed": 20)", "\"name\": \"" + name + "\", \"speed\": 20"));
    write_text(
        dir / "sol.json",
        R"({"routes": [[0], [1, 2]], "history": [{"generation": 0, "best_J": 1, "mean_J": 2}]})");
    for (const std::string view : {"map", "gantt", "convergence", "areas"}) {
      const auto r = garst("plot s.json sol.json --view " + view + " -o v.svg", dir);
      ASSERT_EQ(r.status, 0) << name << " " << view << ": " << r.err;
      EXPECT_TRUE(xml_reader_accepts(dir, "v.svg")) << name << " " << view;
    }
  }
}

TEST(HostileInputs, FirmsFilesWithAnyLineEndingsReadAlike) {
  // The same detections with "\n", "\r\n" and lone "\r" line ends make the same scenario.
  const TempDir dir;
  const std::string lf =
      garst::test::read_text(garst::test::source_path("tests/data/tiny-firms.csv"));
  std::string crlf, cr;
  for (const char c : lf) {
    crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
    cr += c == '\n' ? '\r' : c;
  }
  // One file name in three folders: the name is part of the scenario.
  std::vector<std::string> outputs;
  for (const auto& [folder, text] : {std::pair{"lf", lf}, {"crlf", crlf}, {"cr", cr}}) {
    fs::create_directories(dir / folder);
    write_text(dir / folder / "f.csv", text);
    const auto r = garst("import-firms f.csv --uav=-122,38", dir / folder);
    ASSERT_EQ(r.status, 0) << folder << ": " << r.err;
    outputs.push_back(r.out);
  }
  EXPECT_EQ(outputs[1], outputs[0]);
  EXPECT_EQ(outputs[2], outputs[0]);
}

TEST(HostileInputs, CalibrateRefusesFireCountsThePaperHasNoRowFor) {
  // Table II has rows for 15, 20 and 25 fires only; 7 would score 0 at every spread rate.
  const auto r = garst("calibrate --fires 15,7 --runs 1 --from 0.07 --to 0.07");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err,
            "error: --fires: the paper's Table II has no row for 7 fires, so it cannot be scored "
            "(it has 15, 20, 25)\n");
  EXPECT_EQ(r.out, "");
}

TEST(HostileInputs, CalibrateReportsProgressUnlessQuiet) {
  const std::string run = "calibrate --fires 15 --runs 2 --from 0.07 --to 0.08 --solver greedy";
  const auto loud = garst(run);
  ASSERT_EQ(loud.status, 0) << loud.err;
  // 2 spread rates × 1 seed × 1 number of fires × 2 runs: the last line says all 4 are done.
  EXPECT_NE(loud.err.find(" 4/4 runs"), std::string::npos) << loud.err;  // the progress bar
  const auto quiet = garst(run + " -q");
  ASSERT_EQ(quiet.status, 0) << quiet.err;
  EXPECT_EQ(quiet.err, "");
  EXPECT_EQ(quiet.out, loud.out);
}

// The first line of stderr of `study` run with the test hook that fails its first run (so that a
// study that would take days ends at once, docs/cluster.md#failures), and its exit status.
std::pair<std::string, int> first_line_of_failed_study(const std::string& study,
                                                       const fs::path& dir) {
  const CliRun r = test::run("GARST_STUDY_FAIL_RUN=0 " + test::garst_command(study), dir);
  return {r.err.substr(0, r.err.find('\n') + 1), r.status};
}

// Instances are streamed (docs/limits.md#studies-and-solvers-at-their-maxima), so memory no
// longer refuses 100 000 instances of 10 000 fires (7.5 GB then bad_alloc, before). What cannot
// finish is refused before any work: 2·10^5 cbba and greedy runs at 10 000 fires and 1 000 UAVs.
TEST(HostileInputs, CompareRefusesUpFrontWhatCannotFinish) {
  const TempDir dir;
  const auto r = garst(
      "compare --instances 100000 --fires 10000 --uavs 1000 --solvers cbba,greedy --json c.json",
      dir);
  EXPECT_EQ(r.status, 3);  // a refusal (docs/cli.md#exit-status)
  EXPECT_EQ(r.err.rfind("error: --instances: compare: 200000 runs would take about ", 0), 0U)
      << r.err;
  EXPECT_NE(r.err.find(" years on 1 thread (a rough estimate from the runs' sizes, "
                       "docs/limits.md); studies estimated beyond a year are refused"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1);
  EXPECT_FALSE(fs::exists(dir / "c.json"));
}

// The issue's command (garst and greedy, 5 UAVs) is weeks, not years: it starts, with a warning.
TEST(HostileInputs, CompareOfWeeksWarnsBeforeItStarts) {
  const TempDir dir;
  const auto [line, status] =
      first_line_of_failed_study("compare --instances 100000 --fires 10000 --uavs 5", dir);
  EXPECT_EQ(line.rfind("warning: compare: 200000 runs would take about ", 0), 0U) << line;
  EXPECT_NE(line.find(" days on 1 thread (a rough estimate"), std::string::npos) << line;
  EXPECT_NE(status, 0);  // the hook failed its first run
}

// At its maxima montecarlo with garst is about three months (the issue saw an ETA of 88 days):
// a warning. With cbba, whose auctions grow with the tables, it is years: refused.
TEST(HostileInputs, MontecarloAtItsMaximaWarnsOrIsRefusedUpFront) {
  const TempDir dir;
  const std::string maxima = "montecarlo --fires 10000 --uavs 1000 --runs 1000000 -q";
  const auto [line, status] = first_line_of_failed_study(maxima, dir);
  EXPECT_EQ(line.rfind("warning: montecarlo: 1000000 runs would take about ", 0), 0U) << line;
  EXPECT_NE(line.find(" days on 1 thread"), std::string::npos) << line;
  const auto r = garst(maxima + " --solver cbba --json m.json", dir);
  EXPECT_EQ(r.status, 3);
  EXPECT_EQ(r.err.rfind("error: --runs: montecarlo: 1000000 runs would take about ", 0), 0U)
      << r.err;
  EXPECT_NE(r.err.find(" years on 1 thread"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "m.json"));
}

// A study estimated beyond a day (10^6 greedy runs on 1000 fires) starts with a warning line
// naming the estimate. The test hook fails its first run, so that it ends at once.
TEST(HostileInputs, MontecarloBeyondADayWarnsBeforeItStarts) {
  const TempDir dir;
  // Many small runs rather than few large ones: the 8-thread run below starts seven runs beside
  // the failing one, and at 10 000 fires each took 15 s (40 s under the sanitizers).
  const std::string study = "montecarlo --fires 1000 --uavs 10 --runs 1000000 --solver greedy -q";
  const auto r = test::run("GARST_STUDY_FAIL_RUN=0 " + test::garst_command(study), dir);
  EXPECT_EQ(r.err.rfind("warning: montecarlo: 1000000 runs would take about ", 0), 0U) << r.err;
  EXPECT_NE(r.err.find(" days on 1 thread (a rough estimate from the runs' sizes, "
                       "docs/limits.md)\n"),
            std::string::npos)
      << r.err;
  // Spread over 8 threads it is a day's work or less: no warning.
  const auto spread =
      test::run("GARST_STUDY_FAIL_RUN=0 " + test::garst_command(study + " --threads 8"), dir);
  EXPECT_EQ(spread.err.find("warning:"), std::string::npos) << spread.err;
}

}  // namespace
}  // namespace garst::io
