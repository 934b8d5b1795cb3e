#pragma once
// `crater COMMAND ...`: each command lives in its own file and registers itself with one
// CRATER_COMMAND(...) line.
#include <string>
#include <vector>

namespace crater::app {

// Exit codes shared by every command.
inline constexpr int kExitOk = 0;
inline constexpr int kExitDeckError = 1;  // the deck (or a run) has problems; messages say which
inline constexpr int kExitUsage = 2;      // the command line is wrong

struct Command {
  std::string name;
  std::string summary;
  std::string usage;
  int (*run)(const std::vector<std::string>& args);
  bool own_help = false;  // `--help` goes to run (help that depends on the arguments before it)
};

struct RegisterCommand {
  explicit RegisterCommand(Command c);
};
const std::vector<Command>& commands();

// "--name value" or "--name=value" at args[i]: true with `value` set (i moved past it), or
// false if args[i] is another option; `error` is set when --name has no value.
bool take_value(const std::vector<std::string>& args, std::size_t& i, const std::string& name, std::string& value,
                std::string& error);

// --set NAME=VALUE (or --set=NAME=VALUE): appends to `out`; false with a message if malformed.
bool take_set_option(const std::vector<std::string>& args, std::size_t& i, std::vector<std::pair<std::string, std::string>>& out,
                     std::string& error);

}  // namespace crater::app

#define CRATER_COMMAND(...) \
  static const ::crater::app::RegisterCommand CRATER_CONCAT(crater_command_, __LINE__){::crater::app::Command{__VA_ARGS__}};
#ifndef CRATER_CONCAT
#define CRATER_CONCAT_(a, b) a##b
#define CRATER_CONCAT(a, b) CRATER_CONCAT_(a, b)
#endif
