// The command line: the bytes are split at NUL into argv words and parsed by garst's own CLI11
// app (every subcommand, option and validator of src/cli), stopped once the words are parsed and
// before any command runs. A CLI::ParseError (bad usage, --help, --version) or an
// InputError is the parser doing its job; anything else escaping, a crash or a sanitizer report
// is a bug. The message main would print is built too (parse_error_message, message_line).
#include "harness.hpp"

#include <string>
#include <vector>

#include "commands.hpp"
#include "garst/util/text.hpp"

namespace {

// Thrown by the root app once parsing is complete. The root's parse-complete callback runs
// before any subcommand's callback; the commands' callbacks stay in place because they own the
// storage their options write into (replacing them freed it under the parser).
struct Parsed {};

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
  app.parse_complete_callback([] { throw Parsed{}; });
  try {
    app.parse(reversed);
  } catch (const Parsed&) {
  } catch (const CLI::ParseError& e) {
    (void)garst::message_line(garst::cli::parse_error_message(app, e));
  }
}
