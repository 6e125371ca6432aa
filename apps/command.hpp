// Subcommands of the graceloop executable register themselves here.
//
// A command file (apps/cmd_NAME.cpp) defines a static Registration with the name, a one-line
// help and a setup function; setup adds the subcommand's options to its CLI11 App and returns
// the action that main runs after parsing, on every MPI rank.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

#include "parallel/mpi.hpp"

namespace graceloop::app {

/// What a command does once its options are parsed; returns the exit code.
using Action = std::function<int(const parallel::Comm& world)>;
using Setup = std::function<Action(CLI::App& command)>;

struct Command {
  std::string name;
  std::string help;
  Setup setup;
};

/// Adds a command to the registry (used by static Registration objects).
struct Registration {
  Registration(std::string name, std::string help, Setup setup);
};

const std::vector<Command>& commands();

/// Parses "x,y,z" into three numbers (option helper).
std::array<double, 3> parse_triple(const std::string& text, const std::string& option);

}  // namespace graceloop::app
