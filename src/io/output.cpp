// Output files: the rules are in include/garst/io/output.hpp and docs/cli.md#atomic-output.
#include "garst/io/output.hpp"

#include <cerrno>
#include <climits>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <sys/stat.h>
#include <system_error>
#include <unistd.h>

#include "garst/util/error.hpp"

namespace garst::io {

namespace fs = std::filesystem;

namespace {

std::string system_reason(int error) { return std::strerror(error); }

[[noreturn]] void refuse(const std::string& path, const std::string& why) {
  throw InputError("cannot write " + one_line(path) + ": " + one_line(why));
}

// The folder a new file at `path` goes into ("." for a bare name).
fs::path folder_of(const fs::path& path) {
  return path.has_parent_path() ? path.parent_path() : fs::path(".");
}

long name_limit(const fs::path& folder) {
  const long limit = ::pathconf(folder.c_str(), _PC_NAME_MAX);
  return limit > 0 ? limit : NAME_MAX;
}

// A regular file is replaced by a rename in its folder, so the folder must take a new file.
void check_folder(const std::string& output, const fs::path& target) {
  const fs::path folder = folder_of(target);
  struct stat st {};
  if (::stat(folder.c_str(), &st) != 0) {
    if (errno == ENOENT) refuse(output, "folder " + folder.string() + " does not exist");
    refuse(output, "folder " + folder.string() + ": " + system_reason(errno));
  }
  if (!S_ISDIR(st.st_mode)) refuse(output, folder.string() + " is not a folder");
  if (::access(folder.c_str(), W_OK | X_OK) != 0)
    refuse(output, "folder " + folder.string() + " is not writable (" + system_reason(errno) + ")");
  const std::string name = target.filename().string();
  if (static_cast<long>(name.size()) > name_limit(folder))
    refuse(output, "the name is " + std::to_string(name.size()) +
                       " bytes, longer than the limit of its folder (" +
                       std::to_string(name_limit(folder)) + ")");
}

// What writing to `path` means; see the header.
enum class Kind { Stdout, WriteThrough, Replace };

struct Plan {
  Kind kind = Kind::Replace;
  fs::path target;  // Replace: the file renamed over (a symbolic link's target)
};

// Names of the open descriptor 1, not of a file: written to it directly (a rename over the file
// behind a `> out.txt` redirection would leave the shell's descriptor on the old, deleted one).
bool names_stdout(const std::string& path) {
  return path == "/dev/stdout" || path == "/dev/fd/1" || path == "/proc/self/fd/1";
}

Plan plan_for(const std::string& path) {
  if (is_stdio(path) || names_stdout(path)) return {Kind::Stdout, {}};
  if (path.empty()) refuse(path, "the name is empty");
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) refuse(path, "is a directory");
    if (!S_ISREG(st.st_mode)) {
      if (::access(path.c_str(), W_OK) != 0) refuse(path, system_reason(errno));
      return {Kind::WriteThrough, path};
    }
    std::error_code ec;
    const fs::path target = fs::canonical(path, ec);  // follows symbolic links
    if (ec) refuse(path, ec.message());
    check_folder(path, target);
    return {Kind::Replace, target};
  }
  if (errno != ENOENT) refuse(path, system_reason(errno));  // ENAMETOOLONG, ENOTDIR, EACCES
  struct stat link {};
  if (::lstat(path.c_str(), &link) == 0 && S_ISLNK(link.st_mode))
    refuse(path, "is a symbolic link to a missing file");
  check_folder(path, path);
  return {Kind::Replace, path};
}

// The identity of an existing file, to tell two names of one file apart from two files.
bool same_file(const std::string& a, const std::string& b) {
  std::error_code ec;
  return fs::equivalent(a, b, ec) && !ec;
}

void check_stdio_once(const std::vector<std::string>& paths, const char* stream, const char* what) {
  int count = 0;
  for (const std::string& p : paths) count += is_stdio(p) ? 1 : 0;
  if (count > 1)
    throw InputError(std::string("- (") + stream + ") is given for " + std::to_string(count) + " " +
                     what + "; at most one may be -");
}

void write_all(int fd, const std::string& content) {
  const char* data = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, data, left);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw std::system_error(errno, std::generic_category());
    data += n;
    left -= static_cast<std::size_t>(n);
  }
}

[[noreturn]] void write_failed(const std::string& path, int error) {
  throw std::runtime_error("cannot write " + one_line(path) + ": " + system_reason(error));
}

// Writes `content` into a new file `tmp` (mode of `like` when it exists); throws on failure,
// leaving no file behind.
void write_temporary(const fs::path& tmp, const fs::path& like, const std::string& content,
                     const std::string& path) {
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) write_failed(path, errno);
  int error = 0;
  try {
    struct stat st {};
    if (::stat(like.c_str(), &st) == 0) ::fchmod(fd, st.st_mode & 07777);
    write_all(fd, content);
  } catch (const std::system_error& e) {
    error = e.code().value();
  }
  if (::close(fd) != 0 && error == 0) error = errno;
  if (error != 0) {
    ::unlink(tmp.c_str());
    write_failed(path, error);
  }
}

void write_through(const Plan& plan, const std::string& path, const std::string& content) {
  if (plan.kind == Kind::Stdout) {
    std::cout.flush();  // what the command printed before comes first
    try {
      write_all(STDOUT_FILENO, content);
    } catch (const std::system_error& e) {
      write_failed("- (stdout)", e.code().value());
    }
    return;
  }
  const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
  if (fd < 0) write_failed(path, errno);
  int error = 0;
  try {
    write_all(fd, content);
  } catch (const std::system_error& e) {
    error = e.code().value();
  }
  if (::close(fd) != 0 && error == 0) error = errno;
  if (error != 0) write_failed(path, error);
}

}  // namespace

std::string temporary_path(const std::string& target) {
  const fs::path path(target);
  const std::string suffix = ".tmp." + std::to_string(::getpid());
  std::string name = path.filename().string();
  const auto room = static_cast<std::size_t>(name_limit(folder_of(path))) - 1 - suffix.size();
  if (name.size() > room) name.resize(room);
  return (folder_of(path) / ("." + name + suffix)).string();
}

void check_output_paths(const std::vector<std::string>& outputs,
                        const std::vector<std::string>& inputs) {
  std::vector<std::string> given, read;
  for (const std::string& p : outputs)
    if (!p.empty()) given.push_back(p);
  for (const std::string& p : inputs)
    if (!p.empty()) read.push_back(p);
  check_stdio_once(given, "stdout", "outputs");
  check_stdio_once(read, "stdin", "inputs");
  for (std::size_t k = 0; k < given.size(); ++k) {
    const std::string& out = given[k];
    if (is_stdio(out)) continue;
    plan_for(out);
    for (std::size_t other = 0; other < k; ++other)
      if (given[other] == out || same_file(given[other], out))
        refuse(out, "it is given for two outputs");
    for (const std::string& in : read)
      if (!is_stdio(in) && (in == out || same_file(in, out)))
        refuse(out, "it is also an input (" + one_line(in) + "); write to another file");
  }
}

void write_outputs(const std::vector<OutputFile>& files) {
  std::vector<std::string> paths;
  for (const OutputFile& f : files) paths.push_back(f.path);
  check_output_paths(paths);
  std::vector<Plan> plans;
  for (const OutputFile& f : files) plans.push_back(plan_for(f.path));

  std::vector<std::pair<fs::path, fs::path>> renames;  // temporary → target
  auto discard = [&] {
    for (const auto& [tmp, target] : renames) ::unlink(tmp.c_str());
  };
  try {
    for (std::size_t k = 0; k < files.size(); ++k) {
      if (plans[k].kind != Kind::Replace) continue;
      const fs::path tmp = temporary_path(plans[k].target.string());
      write_temporary(tmp, plans[k].target, files[k].content, files[k].path);
      renames.emplace_back(tmp, plans[k].target);
    }
    for (std::size_t k = 0; k < files.size(); ++k)
      if (plans[k].kind != Kind::Replace) write_through(plans[k], files[k].path, files[k].content);
  } catch (...) {
    discard();
    throw;
  }
  for (std::size_t k = 0; k < renames.size(); ++k) {
    if (::rename(renames[k].first.c_str(), renames[k].second.c_str()) != 0) {
      const int error = errno;
      for (std::size_t rest = k; rest < renames.size(); ++rest)
        ::unlink(renames[rest].first.c_str());
      write_failed(renames[k].second.string(), error);
    }
  }
}

void write_file_atomic(const std::string& path, const std::string& content) {
  write_outputs({{path, content}});
}

}  // namespace garst::io
