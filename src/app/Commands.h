#pragma once
// Each subcommand lives in its own file and registers itself on the root CLI11 app.
// A command's callback returns the process exit code; dermis::Error thrown from it is
// printed as one line on stderr with exit code 1 (main.cpp).
#include <CLI/CLI.hpp>
#include <functional>

namespace dermis::app {

// The action a subcommand runs once parsing succeeded; returns the exit code.
using CommandAction = std::function<int()>;

void registerRenderCommand(CLI::App& root, CommandAction& action);
void registerBenchCommand(CLI::App& root, CommandAction& action);
void registerBenchPlotCommand(CLI::App& root, CommandAction& action);
void registerFitCommand(CLI::App& root, CommandAction& action);
void registerBakeCommand(CLI::App& root, CommandAction& action);
void registerViewCommand(CLI::App& root, CommandAction& action);
void registerGalleryCommand(CLI::App& root, CommandAction& action);
void registerCompareCommand(CLI::App& root, CommandAction& action);
void registerReferenceCommand(CLI::App& root, CommandAction& action);

// Text shared by --help and the README: who made the demo assets (CC BY 3.0 needs it).
extern const char* const kAssetCredits;

}  // namespace dermis::app
