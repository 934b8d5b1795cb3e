#include "app/command.hpp"

namespace crater::app {

namespace {
std::vector<Command>& registry() {
  static std::vector<Command> r;
  return r;
}
}  // namespace

RegisterCommand::RegisterCommand(Command c) { registry().push_back(std::move(c)); }
const std::vector<Command>& commands() { return registry(); }

bool take_value(const std::vector<std::string>& args, std::size_t& i, const std::string& name, std::string& value,
                std::string& error) {
  if (args[i].rfind(name + "=", 0) == 0) {
    value = args[i].substr(name.size() + 1);
    return true;
  }
  if (args[i] != name) return false;
  if (i + 1 >= args.size()) error = name + " needs a value";
  else value = args[++i];
  return true;
}

bool take_set_option(const std::vector<std::string>& args, std::size_t& i,
                     std::vector<std::pair<std::string, std::string>>& out, std::string& error) {
  std::string spec;
  if (args[i] == "--set") {
    if (i + 1 >= args.size()) {
      error = "--set needs NAME=VALUE";
      return false;
    }
    spec = args[++i];
  } else {
    spec = args[i].substr(6);  // "--set="
  }
  const auto eq = spec.find('=');
  if (eq == std::string::npos || eq == 0) {
    error = "--set " + spec + ": expected NAME=VALUE";
    return false;
  }
  out.emplace_back(spec.substr(0, eq), spec.substr(eq + 1));
  return true;
}

}  // namespace crater::app
