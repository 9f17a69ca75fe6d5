// Every subcommand on one CLI11 app, and a way for one command (`ratchet demo`) to run the others
// exactly as a user would type them.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace app {

// Registers every subcommand, in the order `ratchet --help` lists them.
void RegisterAll(CLI::App& cli);

// Runs `ratchet ARGS...` in this process (a fresh parser each time). Failures propagate as the
// subcommand throws them (rio::InputError, CommandError, ...).
void RunCommand(const std::vector<std::string>& args);

}  // namespace app
