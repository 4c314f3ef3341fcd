// `tinydem help [COMMAND]`: the help of the app, which lists every command, or
// the help of COMMAND (as `tinydem COMMAND --help`).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <memory>

#include "scenes/cli/commands.hpp"
#include "scenes/files/input_error.hpp"

namespace tinydem {

Command add_help(CLI::App& app) {
  auto command = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand("help", "this text; help COMMAND: the options of COMMAND");
  cmd->add_option("[COMMAND]", *command, "a command: its options, as COMMAND --help");
  cmd->callback([&app, command] {
    if (command->empty()) return;
    try {
      app.get_subcommand(*command);
    } catch (const CLI::OptionNotFound&) {
      throw InputError("unknown command '" + *command + "' (try: tinydem help)");
    }
  });
  return [&app, command] {
    // app.help() would give the help of this command, the one parsed.
    const CLI::App* of = command->empty() ? &app : app.get_subcommand(*command);
    const std::string name = of == &app ? app.get_name() : app.get_name() + " " + of->get_name();
    std::fputs(app.get_formatter()->make_help(of, name, CLI::AppFormatMode::Normal).c_str(), stdout);
    return 0;
  };
}

}  // namespace tinydem
