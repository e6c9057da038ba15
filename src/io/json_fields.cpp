#include "garst/io/json_fields.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string_view>
#include <vector>

#include "garst/io/output.hpp"
#include "garst/util/error.hpp"
#include "garst/util/text.hpp"

namespace garst::io {

namespace {

// A limit as people write it: 0, 100, 360, 0.5 (not nlohmann's 100.0).
std::string short_number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", value);
  return buffer;
}

}  // namespace

using nlohmann::json;

namespace {

// Builds the document from the parser's SAX events and refuses, as it goes, what nlohmann accepts
// but a garst file must not contain: an object key given twice (nlohmann keeps the last one
// silently, so a typo'd copy would win unnoticed), nesting deep enough to make the recursive
// dump()/copy/compare of nlohmann::json overflow the stack, and documents so large that memory
// runs out before any size limit of a reader applies.
// Not nlohmann's parser callback: after every closed object or list its callback mode scans the
// enclosing list from the start for discarded values, so a list of n objects took O(n²) — minutes
// for 10^6 history records (docs/limits.md, "Reading is linear"). Every step here is O(1) or a
// lookup in the object being built.
class GuardedBuilder : public nlohmann::json_sax<json> {
 public:
  explicit GuardedBuilder(const std::string& file) : file_(file) {}

  json take() { return std::move(root_); }

  bool null() override { return add(json(nullptr)); }
  bool boolean(bool v) override { return add(json(v)); }
  bool number_integer(number_integer_t v) override { return add(json(v)); }
  bool number_unsigned(number_unsigned_t v) override { return add(json(v)); }
  bool number_float(number_float_t v, const string_t& /*text*/) override { return add(json(v)); }
  bool string(string_t& v) override { return add(json(std::move(v))); }
  bool binary(binary_t& v) override { return add(json::binary(std::move(v))); }
  bool start_object(std::size_t /*elements*/) override { return open(json::object()); }
  bool start_array(std::size_t /*elements*/) override { return open(json::array()); }
  bool end_object() override { return close(); }
  bool end_array() override { return close(); }

  bool key(string_t& name) override {
    Frame& frame = frames_.back();
    if (frame.container->contains(name))
      fail(container_path() + " has the key \"" + shorten(name) + "\" twice");
    frame.member = &(*frame.container)[name];
    frame.key = std::move(name);
    return true;
  }

  bool parse_error(std::size_t /*position*/, const std::string& /*last_token*/,
                   const nlohmann::detail::exception& error) override {
    throw error;  // caught as json::exception by parse_json_text
  }

 private:
  struct Frame {
    json* container = nullptr;  // the open object or list
    json* member = nullptr;     // objects: the value of the current key
    std::string key;            // objects: the current key
  };

  // Places `value` where the parser is (the root, the end of a list, the current key's value)
  // and returns where it now lives.
  json* place(json&& value) {
    if (++values_ > kMaxJsonValues)
      fail("has more than " + std::to_string(kMaxJsonValues) + " JSON values");
    if (frames_.empty()) {
      root_ = std::move(value);
      return &root_;
    }
    Frame& frame = frames_.back();
    if (frame.container->is_array()) {
      frame.container->push_back(std::move(value));
      return &frame.container->back();
    }
    *frame.member = std::move(value);
    return frame.member;
  }

  bool add(json&& value) {
    place(std::move(value));
    return true;
  }

  bool open(json&& empty) {
    if (frames_.size() >= static_cast<std::size_t>(kMaxJsonDepth))
      fail("lists and objects nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
    // Pointers into a list stay valid: nothing is added to a list while one of its elements is
    // open.
    frames_.push_back(Frame{place(std::move(empty)), nullptr, {}});
    return true;
  }

  bool close() {
    frames_.pop_back();
    return true;
  }

  // Where the innermost open object or list sits, in the notation of field errors: "fires[2]".
  std::string container_path() const {
    if (frames_.size() <= 1) return "the top level";
    std::string path;
    for (std::size_t i = 0; i + 1 < frames_.size(); ++i) {
      const Frame& f = frames_[i];
      if (f.container->is_object())
        path += (path.empty() ? "" : ".") + shorten(f.key);
      else
        path += "[" + std::to_string(f.container->size() - 1) + "]";
    }
    return path;
  }

  static std::string shorten(const std::string& text) { return shorten_utf8(one_line(text), 60); }

  [[noreturn]] void fail(const std::string& what) const { throw InputError(file_ + ": " + what); }

  const std::string& file_;
  json root_;
  std::vector<Frame> frames_;
  std::size_t values_ = 0;
};

}  // namespace

json parse_json_text(std::string_view text, const std::string& file) {
  GuardedBuilder builder(file);
  try {
    json::sax_parse(text.begin(), text.end(), &builder);
    return builder.take();
  } catch (const json::exception& e) {
    // nlohmann's message is "[json.exception.parse_error.101] parse error at line 1, ...".
    std::string what = e.what();
    const auto pos = what.find("] ");
    if (pos != std::string::npos) what = what.substr(pos + 2);
    what = shorten_utf8(one_line(what), 200);  // a huge bad token stays one short line
    throw InputError(file + ": not valid JSON: " + what);
  }
}

std::string read_stream_capped(std::istream& in, const std::string& file, std::size_t max_bytes) {
  const std::string too_big =
      file + ": is larger than the limit of " + std::to_string(max_bytes >> 20) + " MiB";
  std::string text;
  char chunk[1 << 16];
  while (in.read(chunk, sizeof chunk) || in.gcount() > 0) {
    text.append(chunk, static_cast<std::size_t>(in.gcount()));
    if (text.size() > max_bytes) throw InputError(too_big);
  }
  if (in.bad()) throw InputError(file + ": cannot read file");
  return text;
}

std::string read_input_file(const std::string& path, std::size_t max_bytes) {
  if (is_stdio(path)) return read_stream_capped(std::cin, input_label(path), max_bytes);
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(path + ": is a directory, not a file");
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec && size > max_bytes)
    throw InputError(path + ": is larger than the limit of " + std::to_string(max_bytes >> 20) +
                     " MiB (got " + std::to_string(size) + " bytes)");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open file");
  return read_stream_capped(in, path, max_bytes);
}

json read_json_file(const std::string& path) {
  return parse_json_text(read_input_file(path, kMaxFileBytes), input_label(path));
}

Fields::Fields(const json& object, std::string file, std::string where)
    : object_(object), file_(std::move(file)), where_(std::move(where)) {
  if (!object_.is_object())
    throw InputError(file_ + ": " + (where_.empty() ? std::string("the top level") : where_) +
                     " must be an object (got " + show(object_) + ")");
}

std::string Fields::path(std::string_view key) const {
  // An unknown key comes from the file and may be a megabyte long: shown cut, as values are.
  const std::string shown = shorten_utf8(one_line(key), 60);
  return where_.empty() ? shown : where_ + "." + shown;
}

void Fields::fail(std::string_view key, const std::string& what) const {
  throw InputError(file_ + ": " + path(key) + " " + what);
}

void Fields::allow_only(std::initializer_list<std::string_view> known) const {
  for (const auto& [key, value] : object_.items()) {
    bool ok = false;
    for (auto k : known) ok = ok || key == k;
    if (!ok) fail(key, "is not a known field");
  }
}

bool Fields::has(std::string_view key) const { return object_.contains(key); }

const json& Fields::require(std::string_view key) const {
  const auto it = object_.find(key);
  if (it == object_.end()) fail(key, "is missing");
  return *it;
}

double Fields::number(std::string_view key) const {
  const json& v = require(key);
  if (!v.is_number()) fail(key, "must be a number (got " + show(v) + ")");
  const double d = v.get<double>();
  if (!std::isfinite(d)) fail(key, "must be finite (got " + show(v) + ")");
  return d;
}

int Fields::whole_number(std::string_view key) const {
  const double d = number(key);
  if (d < 0 || d >= 2147483648.0 || std::floor(d) != d)
    fail(key, "must be a whole number >= 0 (got " + show(object_.at(key)) + ")");
  return static_cast<int>(d);
}

int Fields::index(std::string_view key, std::size_t count, std::string_view what) const {
  const json& v = require(key);
  if (!v.is_number_integer() || v.get<std::int64_t>() < 0 ||
      v.get<std::int64_t>() >= static_cast<std::int64_t>(count))
    fail(key, "must be a " + std::string(what) + " index in [0, " + std::to_string(count) +
                  ") (got " + show(v) + ")");
  return v.get<int>();
}

bool Fields::boolean(std::string_view key) const {
  const json& v = require(key);
  if (!v.is_boolean()) fail(key, "must be true or false (got " + show(v) + ")");
  return v.get<bool>();
}

double Fields::positive(std::string_view key) const {
  const double d = number(key);
  if (!(d > 0)) fail(key, "must be > 0 (got " + show(object_.at(key)) + ")");
  // The floor keeps the physics in range: the quench-time closed form divides by (K·φs)², which
  // underflows to 0 for a spread rate such as 5e-324 and turns every quench time into NaN; below
  // a picometre or a picometre per second nothing physical is being described anyway.
  if (d < kMinMagnitude) fail(key, "must be at least 1e-12 (got " + show(object_.at(key)) + ")");
  if (d > kMaxMagnitude) fail(key, "must be at most 1e12 (got " + show(object_.at(key)) + ")");
  return d;
}

std::optional<double> Fields::optional_positive(std::string_view key) const {
  if (!has(key)) return std::nullopt;
  return positive(key);
}

std::optional<double> Fields::optional_in_range(std::string_view key, double lo, double hi,
                                                std::string_view unit) const {
  if (!has(key)) return std::nullopt;
  const double d = number(key);
  if (!(d >= lo && d <= hi))
    fail(key, "must be in [" + short_number(lo) + ", " + short_number(hi) + "]" +
                  (unit.empty() ? "" : " " + std::string(unit)) + " (got " + show(object_.at(key)) +
                  ")");
  return d;
}

double Fields::coordinate(std::string_view key) const {
  const double d = number(key);
  if (std::abs(d) > kMaxCoordinate)
    fail(key, "must be within ±1e8 m (got " + show(object_.at(key)) + ")");
  return d;
}

double Fields::time_or_zero(std::string_view key) const {
  if (!has(key)) return 0.0;
  const double d = number(key);
  if (!(d >= 0 && d <= kMaxTime))
    fail(key, "must be a time in [0, 1e9] s (got " + show(object_.at(key)) + ")");
  return d;
}

std::optional<double> Fields::optional_loss_time(std::string_view key,
                                                 std::string_view after_key) const {
  if (!has(key)) return std::nullopt;
  const double d = time_or_zero(key), after = time_or_zero(after_key);
  if (!(d > after))
    fail(key, "must be after " + std::string(after_key) + " = " +
                  (has(after_key) ? show(object_.at(after_key)) : std::string("0")) + " (got " +
                  show(object_.at(key)) + ")");
  return d;
}

std::optional<std::string> Fields::optional_string(std::string_view key) const {
  if (!has(key)) return std::nullopt;
  const json& v = object_.at(key);
  if (!v.is_string()) fail(key, "must be a string (got " + show(v) + ")");
  return v.get<std::string>();
}

std::optional<std::string> Fields::optional_id(std::string_view key) const {
  if (!has(key)) return std::nullopt;
  const json& v = object_.at(key);
  if (v.is_string() && !v.get<std::string>().empty()) return v.get<std::string>();
  if (v.is_number_integer()) return v.dump();
  fail(key, "must be a non-empty string or a whole number (got " + show(v) + ")");
}

const json& Fields::array(std::string_view key, std::size_t max_size) const {
  const json& v = require(key);
  if (!v.is_array()) fail(key, "must be a list (got " + show(v) + ")");
  if (v.size() > max_size)
    fail(key, "must have at most " + std::to_string(max_size) + " entries (got " +
                  std::to_string(v.size()) + ")");
  return v;
}

const json& Fields::object(std::string_view key) const {
  const json& v = require(key);
  if (!v.is_object()) fail(key, "must be an object (got " + show(v) + ")");
  return v;
}

}  // namespace garst::io
