#include "commands.hpp"

#include <fmt/format.h>
#include <sys/stat.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <optional>
#include <stdexcept>
#include <utility>
#include <vector>

#include "uavdyn/core/closest_name.hpp"
#include "uavdyn/core/printable.hpp"
#include "uavdyn/core/renamed_name.hpp"
#include "uavdyn/io/input_file.hpp"

namespace uavdyn::cli {

namespace {

// Longest path and command-line word shown in a message (characters, after escaping).
constexpr std::size_t kMaxShownPath = 256;
constexpr std::size_t kMaxShownWord = 80;

std::map<const CLI::App*, Action>& actions() {
  static std::map<const CLI::App*, Action> table;
  return table;
}

std::string quote_word(std::string_view word) { return "'" + printable(word, kMaxShownWord) + "'"; }

// --- checks of input-file arguments ------------------------------------------------------------

// Why `path` cannot be read as an input file, or "" when it can (as far as stat can tell).
std::string input_file_problem(const std::string& path) {
  if (path.empty()) {
    return "'': an empty file name";
  }
  const std::optional<std::string> reason = check_input_file(path);
  return reason ? printable(path, kMaxShownPath) + ": " + *reason : std::string();
}

// --- the report of a command line that did not parse -------------------------------------------

std::vector<std::string> command_names(const CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
    names.push_back(sub->get_name());
  }
  return names;
}

// The option names of `app` as written on a command line ("--quiet", "-q").
std::vector<std::string> option_names(const CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::Option* opt : app.get_options()) {
    for (const std::string& l : opt->get_lnames()) {
      names.push_back("--" + l);
    }
    for (const std::string& s : opt->get_snames()) {
      names.push_back("-" + s);
    }
  }
  return names;
}

std::string did_you_mean(std::string_view word, const std::vector<std::string>& candidates) {
  // "--quite=1": the option's name is the part before '='. A one-letter option ("-x") is one edit
  // from every other: no guess.
  const std::string_view name = word.substr(0, word.find('='));
  const std::string renamed = renamed_hint(name, candidates);  // "--altitude-m": use '--h-m'
  if (!renamed.empty()) {
    return renamed;
  }
  const std::optional<std::string> guess =
      name.size() > 2 ? find_closest_name(name, candidates) : std::optional<std::string>();
  return guess ? fmt::format(" (did you mean '{}'?)", *guess) : "";
}

bool is_option_word(std::string_view word) { return word.size() > 1 && word[0] == '-'; }

// The message (without "error: ") for a parse error before any command was recognized.
std::string top_level_message(const CLI::App& app, const CLI::ParseError& e) {
  const std::vector<std::string> commands = command_names(app);
  const std::string list = fmt::format("commands: {}", fmt::join(commands, ", "));
  std::vector<std::string> rest = app.remaining();
  if (!rest.empty() && rest.front() == "--") {
    rest.erase(rest.begin());  // "uavdyn -- sim": after "--" nothing is a command
    if (!rest.empty() && std::find(commands.begin(), commands.end(), rest.front()) != commands.end()) {
      return fmt::format("'--' before the command {}: the command must come first; {}", quote_word(rest.front()), list);
    }
  }
  if (rest.empty()) {
    if (dynamic_cast<const CLI::RequiredError*>(&e) != nullptr) {
      return "no command given; " + list;
    }
    return printable_message(e.what(), 300);
  }
  const std::string& word = rest.front();
  if (is_option_word(word)) {
    return fmt::format("unknown option {}{}; the options before a command are --help and --version; {}",
                       quote_word(word), did_you_mean(word, option_names(app)), list);
  }
  return fmt::format("unknown command {}{}; {}", quote_word(word), did_you_mean(word, commands), list);
}

// The message (without "error: ") for a parse error of the command `sub`. A word that CLI11 could
// not place (an unknown option, an extra argument) is reported first whatever the error, since it
// is the likely cause: `sim --quiett x.yaml` is a misspelt option, not a missing scenario.
std::string command_message(const CLI::App& app, const CLI::App& sub, const CLI::ParseError& e) {
  std::vector<std::string> rest = sub.remaining();
  for (const std::string& word : app.remaining()) {
    rest.push_back(word);
  }
  if (rest.empty()) {
    return sub.get_name() + ": " + printable_message(e.what(), 300);
  }
  const std::string& word = rest.front();
  const std::string more = rest.size() > 1 ? fmt::format(" (and {} more)", rest.size() - 1) : "";
  if (is_option_word(word) && word != "--") {
    return fmt::format("{}: unknown option {}{}{}", sub.get_name(), quote_word(word),
                       did_you_mean(word, option_names(sub)), more);
  }
  return fmt::format("{}: unexpected argument {}{}", sub.get_name(), quote_word(word), more);
}

}  // namespace

void set_action(const CLI::App* sub, Action action) { actions()[sub] = std::move(action); }

int run_selected(const CLI::App& app) {
  for (const CLI::App* sub : app.get_subcommands()) {
    const auto it = actions().find(sub);
    if (it != actions().end()) {
      return it->second();
    }
  }
  throw std::logic_error("no action registered for the selected subcommand");
}

bool asks_for_help(int argc, const char* const* argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (arg == "--") {
      return false;
    }
    if (arg == "-h" || arg == "--help") {
      return true;
    }
  }
  return false;
}

int report_parse_error(const CLI::App& app, const CLI::ParseError& e, bool help_asked) {
  if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) {
    return app.exit(e);  // --help, --version: their text on stdout, status 0
  }
  if (help_asked) {
    std::fputs(app.help().c_str(), stdout);  // the help of the command named, if one was
    return 0;
  }
  const std::vector<CLI::App*> parsed = app.get_subcommands();
  const std::string name = app.get_name();
  if (parsed.empty()) {
    std::fprintf(stderr, "error: %s\nRun '%s --help' for the commands and their options.\n",
                 top_level_message(app, e).c_str(), name.c_str());
  } else {
    const CLI::App& sub = *parsed.front();
    std::fprintf(stderr, "error: %s\nRun '%s %s --help' for its arguments and options.\n",
                 command_message(app, sub, e).c_str(), name.c_str(), sub.get_name().c_str());
  }
  return 2;
}

CLI::Validator input_file_check() {
  return CLI::Validator([](std::string& path) { return input_file_problem(path); }, "FILE", "input file");
}

CLI::Validator airframe_check() {
  return CLI::Validator(
      [](std::string& name) -> std::string {
        struct stat st {};
        if (!name.empty() && ::lstat(name.c_str(), &st) != 0) {
          return "";  // nothing there: a bundled airframe's name (resolve_airframe at run time)
        }
        // Something there is read as it is (load_vehicle), so it must be a regular file.
        return input_file_problem(name);
      },
      "", "airframe");
}

std::string printable_message(std::string_view text, std::size_t max_line_chars) {
  std::string out;
  std::size_t line_chars = 0;
  bool cut = false;
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (c == '\n') {
      out += c;
      line_chars = 0;
      cut = false;
      continue;
    }
    if (cut) {
      continue;
    }
    const std::string piece = byte >= 0x20 && byte < 0x7f ? std::string(1, c) : fmt::format("\\x{:02x}", byte);
    if (line_chars + piece.size() > max_line_chars) {
      out += "...";
      cut = true;
      continue;
    }
    out += piece;
    line_chars += piece.size();
  }
  return out;
}

}  // namespace uavdyn::cli
