// Output files, written whole or not at all, and "-" for the standard streams
// (docs/cli.md#atomic-output).
//
// A regular file (or a missing one) is replaced atomically: the content goes to a temporary file
// in the same folder, which is then renamed over it; a symbolic link to a regular file has its
// target replaced, the link kept. Anything else that exists (a terminal, /dev/null, a FIFO) is
// written through, as is "-" (stdout): renaming over those would destroy them. Several outputs
// of one command are all or none: every temporary file is written before any is renamed.
#pragma once

#include <string>
#include <vector>

namespace garst::io {

// "-" names stdin where a file is read and stdout where one is written.
inline bool is_stdio(const std::string& path) { return path == "-"; }
// How a path is named in messages: "<stdin>" for "-", else the path as given.
inline std::string input_label(const std::string& path) {
  return is_stdio(path) ? "<stdin>" : path;
}

// The check every command runs on its outputs before doing any work (empty paths are skipped).
// InputError (exit 2), e.g. "cannot write out/x.json: folder out does not exist", when an output
// is a directory, is in a missing, non-folder or unwritable folder, has a name longer than its
// folder allows, is given twice, or is also one of `inputs`; or when more than one output, or
// more than one input, is "-".
void check_output_paths(const std::vector<std::string>& outputs,
                        const std::vector<std::string>& inputs = {});

struct OutputFile {
  std::string path;
  std::string content;
};

// Writes every file or none (check_output_paths first). A failure while writing throws
// std::runtime_error "cannot write <path>: <the system's reason>" and leaves every target as it
// was; only a failed rename after others succeeded (not seen in practice: the folders were
// checked) can leave the earlier ones written.
void write_outputs(const std::vector<OutputFile>& files);

// One output: write_outputs({{path, content}}).
void write_file_atomic(const std::string& path, const std::string& content);

// The hidden temporary file a regular output goes through: ".<name>.tmp.<pid>" in the target's
// folder, <name> cut so that the whole stays within the folder's name limit (NAME_MAX).
std::string temporary_path(const std::string& target);

}  // namespace garst::io
