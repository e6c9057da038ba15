#include "garst/io/json_fields.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "garst/util/error.hpp"

namespace garst::io {

using nlohmann::json;

namespace {
// Keeps an error on one printable line: control and non-ASCII bytes become \xNN.
std::string printable(const std::string& text) {
  std::string out;
  for (const unsigned char ch : text) {
    if (ch >= 0x20 && ch < 0x7f) {
      out += static_cast<char>(ch);
    } else {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", ch);
      out += hex;
    }
  }
  return out;
}
}  // namespace

std::string show(const json& value) {
  if (value.is_number_float() && !std::isfinite(value.get<double>())) {
    const double d = value.get<double>();
    return std::isnan(d) ? "NaN" : (d > 0 ? "inf" : "-inf");
  }
  std::string text;
  try {
    text = value.dump();
  } catch (const json::exception&) {
    text = "<unprintable>";
  }
  if (text.size() > 60) text = text.substr(0, 57) + "...";
  return text;
}

json read_json_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(path + ": is a directory, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open file");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  try {
    return json::parse(buffer.str());
  } catch (const json::exception& e) {
    // nlohmann's message is "[json.exception.parse_error.101] parse error at line 1, ...".
    std::string what = e.what();
    const auto pos = what.find("] ");
    if (pos != std::string::npos) what = what.substr(pos + 2);
    throw InputError(path + ": not valid JSON: " + printable(what));
  }
}

Fields::Fields(const json& object, std::string file, std::string where)
    : object_(object), file_(std::move(file)), where_(std::move(where)) {
  if (!object_.is_object())
    throw InputError(file_ + ": " + (where_.empty() ? std::string("the top level") : where_) +
                     " must be an object (got " + show(object_) + ")");
}

std::string Fields::path(std::string_view key) const {
  return where_.empty() ? std::string(key) : where_ + "." + std::string(key);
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

double Fields::positive(std::string_view key) const {
  const double d = number(key);
  if (!(d > 0)) fail(key, "must be > 0 (got " + show(object_.at(key)) + ")");
  if (d > 1e12) fail(key, "must be at most 1e12 (got " + show(object_.at(key)) + ")");
  return d;
}

std::optional<double> Fields::optional_positive(std::string_view key) const {
  if (!has(key)) return std::nullopt;
  return positive(key);
}

double Fields::coordinate(std::string_view key) const {
  const double d = number(key);
  if (std::abs(d) > kMaxCoordinate)
    fail(key, "must be within ±1e8 m (got " + show(object_.at(key)) + ")");
  return d;
}

std::optional<std::string> Fields::optional_string(std::string_view key) const {
  if (!has(key)) return std::nullopt;
  const json& v = object_.at(key);
  if (!v.is_string()) fail(key, "must be a string (got " + show(v) + ")");
  return v.get<std::string>();
}

const json& Fields::array(std::string_view key, std::size_t max_size) const {
  const json& v = require(key);
  if (!v.is_array()) fail(key, "must be a list (got " + show(v) + ")");
  if (v.size() > max_size)
    fail(key, "must have at most " + std::to_string(max_size) + " entries (got " + std::to_string(v.size()) + ")");
  return v;
}

const json& Fields::object(std::string_view key) const {
  const json& v = require(key);
  if (!v.is_object()) fail(key, "must be an object (got " + show(v) + ")");
  return v;
}

}  // namespace garst::io
