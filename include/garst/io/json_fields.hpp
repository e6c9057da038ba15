// Reading JSON fields with errors that name the file, the field and the value:
//   "s.json: fires[3].radius must be > 0 (got -2)"
#pragma once

#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace garst::io {

class Fields {
 public:
  // `where` is the path of `object` inside the file ("" for the top level, "fires[3]").
  Fields(const nlohmann::json& object, std::string file, std::string where);

  // Throws unless every key is one of `known`.
  void allow_only(std::initializer_list<std::string_view> known) const;
  bool has(std::string_view key) const;

  double positive(std::string_view key) const;  // finite and > 0
  std::optional<double> optional_positive(std::string_view key) const;
  double coordinate(std::string_view key) const;  // finite, |value| ≤ kMaxCoordinate
  std::optional<std::string> optional_string(std::string_view key) const;
  const nlohmann::json& array(std::string_view key, std::size_t max_size) const;
  const nlohmann::json& object(std::string_view key) const;

  std::string path(std::string_view key) const;                  // "fires[3].radius"
  [[noreturn]] void fail(std::string_view key, const std::string& what) const;

  static constexpr double kMaxCoordinate = 1e8;  // m: 100 000 km, far past any mission

 private:
  const nlohmann::json& require(std::string_view key) const;
  double number(std::string_view key) const;

  const nlohmann::json& object_;
  std::string file_, where_;
};

// The value as it would appear in the file, shortened to keep the error on one line.
std::string show(const nlohmann::json& value);

// Parse a whole file as JSON; InputError with the file name on a missing file or bad JSON.
nlohmann::json read_json_file(const std::string& path);

}  // namespace garst::io
