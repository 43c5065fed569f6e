// dermis: real-time skin rendering with texture-space diffusion (d'Eon & Luebke 2007).
#include <cstdio>
#include <exception>
#include <string>

#include "Commands.h"
#include "dermis/base/Error.h"
#include "dermis/base/MessageText.h"

namespace dermis::app {
const char* const kAssetCredits =
    "Demo assets: \"Infinite, 3D Head Scan\" by Lee Perry-Smith (Infinite-Realities,\n"
    "www.ir-ltd.net), CC BY 3.0, based on a work at www.triplegangers.com; \"Jerry the Ogre\"\n"
    "and \"Spot\" by Keenan Crane (public domain); WebXR generic hands (c) 2019 Amazon, MIT;\n"
    "HDR environments from Poly Haven (CC0).";
}

int main(int argc, char** argv) {
    using namespace dermis;
    CLI::App root{
        "dermis: real-time skin rendering with texture-space diffusion\n"
        "(d'Eon & Luebke, \"Advanced Techniques for Realistic Real-Time Skin Rendering\",\n"
        "GDC 2007 / GPU Gems 3 ch. 14)."};
    root.footer(
        std::string("\nAssets are searched next to the scene file, then along DERMIS_ASSET_PATH\n"
                    "(colon-separated folders; when unset: assets/ and ../shared/assets beside\n"
                    "the sources this binary was built from).\n\n") +
        app::kAssetCredits);
    root.require_subcommand(1);
    root.set_version_flag("--version", DERMIS_VERSION);
    app::CommandAction action;
    app::registerRenderCommand(root, action);
    app::registerBenchCommand(root, action);
    app::registerBenchPlotCommand(root, action);
    app::registerFitCommand(root, action);
    app::registerBakeCommand(root, action);
    app::registerViewCommand(root, action);
    app::registerGalleryCommand(root, action);
    app::registerCompareCommand(root, action);
    app::registerReferenceCommand(root, action);
    try {
        root.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        // --help and --version: CLI11 prints them and the exit status is 0.
        if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return root.exit(e);
        // A usage error is a bad input like any other: one line, exit 1 (README §Commands).
        // A first word that names no command: say so (CLI11 says "A subcommand is required").
        if (root.get_subcommands().empty() && argc > 1 && argv[1][0] != '-') {
            std::string names;
            for (const CLI::App* sub : root.get_subcommands({}))
                names += (names.empty() ? "" : ", ") + sub->get_name();
            std::fprintf(stderr, "dermis: unknown command %s (commands: %s; see dermis --help)\n",
                         base::quotedInput(argv[1]).c_str(), names.c_str());
            return 1;
        }
        std::string command = "dermis";
        for (const CLI::App* app = &root; !app->get_subcommands().empty();) {
            app = app->get_subcommands().front();
            command += " " + app->get_name();
        }
        std::fprintf(stderr, "dermis: %s (see %s --help)\n",
                     base::oneLineText(e.what(), 4096).c_str(), command.c_str());
        return 1;
    }
    try {
        return action ? action() : 0;
    } catch (const Error& e) {
        // One line whatever the message quotes (a file name with a newline, a token): the
        // loaders escape and clip already; this is the last guard.
        std::fprintf(stderr, "dermis: %s\n", base::oneLineText(e.what(), 4096).c_str());
        return 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "dermis: internal error: %s\n",
                     base::oneLineText(e.what(), 4096).c_str());
        return 2;
    }
}
