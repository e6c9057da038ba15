// The command line: the bytes are split at NUL into argv words and parsed by garst's own CLI11
// app (every subcommand, option and validator of src/cli) with every command's action replaced
// by nothing, so that only parsing runs. A CLI::ParseError (bad usage, --help, --version) or an
// InputError is the parser doing its job; anything else escaping, a crash or a sanitizer report
// is a bug. The message main would print is built too (parse_error_message, message_line).
#include "harness.hpp"

#include <string>
#include <vector>

#include "commands.hpp"
#include "garst/util/text.hpp"

namespace {

// Every subcommand at any depth does nothing once parsed.
void disarm(CLI::App& app) {
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) {
    sub->callback([] {});
    disarm(*sub);
  }
}

}  // namespace

GARST_FUZZ_READER(text) {
  std::vector<std::string> words;  // CLI11 takes the words last first
  std::string word;
  for (const char c : text) {
    if (c == '\0') {
      words.push_back(word);
      word.clear();
    } else {
      word += c;
    }
  }
  if (!text.empty()) words.push_back(word);
  if (words.size() > 64) return;  // a command line, not a corpus of words
  std::vector<std::string> reversed(words.rbegin(), words.rend());
  CLI::App app{"garst"};
  garst::cli::add_commands(app);
  disarm(app);
  try {
    app.parse(reversed);
  } catch (const CLI::ParseError& e) {
    (void)garst::message_line(garst::cli::parse_error_message(app, e));
  }
}
