// A private temporary folder per test or per run, removed with all it holds when its owner goes
// out of scope, also when a failed ASSERT returns early: a test run leaves nothing in /tmp.
#pragma once

#include <gtest/gtest.h>

#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>

#include <stdlib.h>

namespace garst::test {

inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void write_text(const std::filesystem::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

class TempDir {
 public:
  TempDir() : path_(make_unique_folder()) {}
  ~TempDir() {
    std::error_code ignored;  // a destructor must not throw; a leftover is the lesser harm
    std::filesystem::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  operator const std::filesystem::path&() const { return path_; }  // where a folder is wanted
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  // Writes `text` to the file `name` in the folder and returns the file's path.
  std::string write(const std::string& name, const std::string& text) const {
    write_text(path_ / name, text);
    return file(name);
  }

 private:
  // Unique by mkdtemp, since ctest runs tests in parallel processes; named after the running test
  // so that a folder left by a crash says where it came from.
  static std::filesystem::path make_unique_folder() {
    std::string label = "garst";
    if (const auto* test = ::testing::UnitTest::GetInstance()->current_test_info())
      label += std::string("-") + test->test_suite_name() + "." + test->name();
    label = label.substr(0, 80);
    for (char& c : label)
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '-') c = '_';
    std::string pattern = (std::filesystem::temp_directory_path() / (label + "-XXXXXX")).string();
    if (::mkdtemp(pattern.data()) == nullptr)
      throw std::runtime_error("cannot create " + pattern + ": " + std::strerror(errno));
    return pattern;
  }

  std::filesystem::path path_;
};

}  // namespace garst::test
