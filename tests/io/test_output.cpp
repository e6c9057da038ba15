// Output files (io/output.hpp, docs/cli.md#atomic-output): a regular file is replaced whole, a
// symbolic link keeps being a link (its target is replaced), a device or a FIFO is written
// through and stays what it was, bad paths are refused up front with exit-2 errors, several
// outputs are all or none, and a failure names the system's reason.
#include <gtest/gtest.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <thread>
#include <unistd.h>

#include "garst/io/output.hpp"
#include "garst/util/error.hpp"
#include "support/temp_dir.hpp"

namespace garst::io {
namespace {

namespace fs = std::filesystem;
using test::TempDir;

std::string text_of(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The InputError message of check_output_paths, or "" when it accepts.
std::string refusal(const std::vector<std::string>& outputs,
                    const std::vector<std::string>& inputs = {}) {
  try {
    check_output_paths(outputs, inputs);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::vector<std::string> entries(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(Output, ARegularFileIsReplacedWholeAndKeepsItsMode) {
  TempDir dir;
  const std::string path = dir.write("a.json", "old");
  fs::permissions(path, fs::perms(0640));
  write_file_atomic(path, "new content");
  EXPECT_EQ(text_of(path), "new content");
  EXPECT_EQ(fs::status(path).permissions() & fs::perms::all, fs::perms(0640));
  EXPECT_EQ(entries(dir), std::vector<std::string>{"a.json"});  // no temporary left
}

TEST(Output, ASymbolicLinkStaysALinkAndItsTargetIsReplaced) {
  TempDir dir;
  const std::string target = dir.write("target.json", "old");
  fs::create_symlink("target.json", dir / "link.json");
  write_file_atomic(dir.file("link.json"), "new");
  EXPECT_TRUE(fs::is_symlink(dir / "link.json"));
  EXPECT_EQ(text_of(target), "new");
  // A link to a missing file is refused: there is no target to replace.
  fs::create_symlink("nowhere.json", dir / "dangling.json");
  EXPECT_NE(refusal({dir.file("dangling.json")}).find("symbolic link to a missing file"),
            std::string::npos);
}

TEST(Output, AFifoIsWrittenThroughAndStaysAFifo) {
  TempDir dir;
  const std::string fifo = dir.file("pipe");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string received;
  std::thread reader([&] { received = text_of(fifo); });  // blocks until the writer opens it
  write_file_atomic(fifo, "through the pipe");
  reader.join();
  EXPECT_EQ(received, "through the pipe");
  struct stat st {};
  ASSERT_EQ(::lstat(fifo.c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode));
  EXPECT_EQ(entries(dir), std::vector<std::string>{"pipe"});
}

TEST(Output, ADeviceIsWrittenThroughNotRenamedOver) {
  TempDir dir;
  // Through a link to /dev/null: a rename would replace the link (and, as root, a rename onto
  // /dev/null itself would replace the device), a write-through leaves both.
  fs::create_symlink("/dev/null", dir / "null");
  write_file_atomic(dir.file("null"), "discarded");
  EXPECT_TRUE(fs::is_symlink(dir / "null"));
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  EXPECT_EQ(entries(dir), std::vector<std::string>{"null"});
}

TEST(Output, BadPathsAreRefusedUpFront) {
  TempDir dir;
  const std::string input = dir.write("in.json", "{}");
  EXPECT_EQ(refusal({dir.path().string()}),
            "cannot write " + dir.path().string() + ": is a directory");
  EXPECT_EQ(refusal({dir.file("no/such/x.json")}), "cannot write " + dir.file("no/such/x.json") +
                                                       ": folder " + dir.file("no/such") +
                                                       " does not exist");
  EXPECT_EQ(refusal({dir.file("in.json/x.json")}),
            "cannot write " + dir.file("in.json/x.json") + ": Not a directory");
  EXPECT_EQ(refusal({input}, {input}), "cannot write " + input + ": it is also an input (" + input +
                                           "); write to another file");
  fs::create_symlink("in.json", dir / "alias.json");  // the same file under another name
  EXPECT_NE(refusal({dir.file("alias.json")}, {input}).find("it is also an input"),
            std::string::npos);
  EXPECT_EQ(refusal({dir.file("a"), dir.file("a")}),
            "cannot write " + dir.file("a") + ": it is given for two outputs");
  EXPECT_EQ(refusal({"-", "-"}), "- (stdout) is given for 2 outputs; at most one may be -");
  EXPECT_EQ(refusal({}, {"-", "-"}), "- (stdin) is given for 2 inputs; at most one may be -");
  EXPECT_EQ(refusal({"-", dir.file("a")}, {"-"}), "");  // stdin and stdout are two streams
}

TEST(Output, AReadOnlyFolderIsRefused) {
  if (::geteuid() == 0)
    GTEST_SKIP() << "root writes into read-only folders; tests/cli/test_cli_output.cpp checks "
                    "this case as an unprivileged user";
  TempDir dir;
  fs::create_directory(dir / "ro");
  fs::permissions(dir / "ro", fs::perms(0555));
  EXPECT_EQ(refusal({dir.file("ro/x.json")}), "cannot write " + dir.file("ro/x.json") +
                                                  ": folder " + dir.file("ro") +
                                                  " is not writable (Permission denied)");
  fs::permissions(dir / "ro", fs::perms(0755));
}

TEST(Output, ALegalLongNameWorksAndATooLongOneIsRefused) {
  TempDir dir;
  const long limit = ::pathconf(dir.path().c_str(), _PC_NAME_MAX);
  ASSERT_GT(limit, 10);
  const std::string longest(static_cast<std::size_t>(limit) - 1, 'n');  // 254 bytes on ext4
  EXPECT_LE(fs::path(temporary_path(dir.file(longest))).filename().string().size(),
            static_cast<std::size_t>(limit));
  write_file_atomic(dir.file(longest), "fits");
  EXPECT_EQ(text_of(dir / longest), "fits");
  const std::string too_long(static_cast<std::size_t>(limit) + 1, 'n');
  EXPECT_EQ(refusal({dir.file(too_long)}),
            "cannot write " + dir.file(too_long) + ": File name too long");
}

TEST(Output, SeveralOutputsAreAllOrNone) {
  TempDir dir;
  const std::string first = dir.write("first.json", "old");
  // Refused up front: the second is in a missing folder, the first is not touched.
  EXPECT_THROW(write_outputs({{first, "new"}, {dir.file("none/second.svg"), "x"}}), InputError);
  EXPECT_EQ(text_of(first), "old");
  // Failing while written: /dev/full takes no byte (ENOSPC). The first output was written to its
  // temporary file already; it is removed, the target left as it was, and the reason is the
  // system's, not "Success".
  fs::create_symlink("/dev/full", dir / "full");
  try {
    write_outputs({{first, "new"}, {dir.file("fresh.json"), "new"}, {dir.file("full"), "x"}});
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()),
              "cannot write " + dir.file("full") + ": " + std::strerror(ENOSPC));
  }
  EXPECT_EQ(text_of(first), "old");
  EXPECT_EQ(entries(dir), (std::vector<std::string>{"first.json", "full"}));
}

}  // namespace
}  // namespace garst::io
