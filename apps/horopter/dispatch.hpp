#pragma once
/// @file
/// The top level of the `horopter` program: the table of subcommands and the
/// dispatch to them (main.cpp; tested by tests/apps/test_dispatch.cpp).
///
///   horopter --help          the subcommands that were built, one line each
///   horopter --version       "horopter <version>"
///   horopter <sub> args...   <sub>'s function on (argc - 1, argv + 1) with
///                            argv[0] = "horopter <sub>"
/// A subcommand whose module was not built (HOROPTER_ENABLE_MODULES) is left
/// out of --help; invoking it prints "horopter <sub>: needs the <module>
/// module (not built: HOROPTER_ENABLE_MODULES)" and returns 2, as an unknown
/// subcommand or a bad top-level option does.

#include <ostream>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <CLI/CLI.hpp>

namespace horopter::cli {

/// One subcommand: its name on the command line, the module it needs, its
/// line in --help and its function (null when the module was not built).
struct Subcommand {
  std::string_view name;
  std::string_view module;
  std::string_view summary;
  int (*run)(int argc, char** argv) = nullptr;
};

/// The top-level App: the built subcommands (their summaries are the --help lines).
inline void describe(CLI::App& app, std::span<const Subcommand> table, const std::string& version) {
  app.set_version_flag("--version", "horopter " + version);
  for (const Subcommand& s : table)
    if (s.run) app.add_subcommand(std::string(s.name), std::string(s.summary));
  app.footer("horopter <subcommand> --help: the subcommand's options");
}

/// Runs the command line (argc, argv) against `table`; returns the exit status.
inline int dispatch(std::span<const Subcommand> table, const std::string& version, int argc, char** argv,
                    std::ostream& out, std::ostream& err) {
  CLI::App app{"Horopter: conformal geometric algebra perception for humanoid robots", "horopter"};
  describe(app, table, version);
  if (argc >= 2 && argv[1][0] != '-') {
    const std::string_view name = argv[1];
    for (const Subcommand& s : table) {
      if (s.name != name) continue;
      if (!s.run) {
        err << "horopter " << s.name << ": needs the " << s.module << " module (not built: HOROPTER_ENABLE_MODULES)\n";
        return 2;
      }
      std::string program = "horopter " + std::string(s.name);
      std::vector<char*> args(argv + 1, argv + argc);
      args[0] = program.data();
      args.push_back(nullptr);
      return s.run(argc - 1, args.data());
    }
    err << "horopter: unknown subcommand '" << name << "' (horopter --help lists them)\n";
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    out << app.help();
    return 0;
  } catch (const CLI::CallForAllHelp&) {
    out << app.help("", CLI::AppFormatMode::All);
    return 0;
  } catch (const CLI::CallForVersion& e) {
    out << e.what() << '\n';
    return 0;
  } catch (const CLI::ParseError& e) {
    err << "horopter: error: " << e.what() << " (horopter --help lists the subcommands)\n";
    return 2;
  }
  err << app.help();  // no subcommand
  return 2;
}

}  // namespace horopter::cli
