// shellfrag: the single command line of the toolkit. Subcommands come from commands.hpp.
// Exit codes: 0 success, 2 usage error, 1 any other error (input, numerical).
#include <algorithm>
#include <iostream>
#include <new>
#include <sstream>
#include <string>
#include <vector>

#include "command_line.hpp"
#include "commands.hpp"
#include "shellfrag/core/display_text.hpp"
#include "shellfrag/core/errors.hpp"
#include "shellfrag/core/nearest_name.hpp"
#include "shellfrag/core/version.hpp"

namespace {

// Every name a user could have meant at the level where parsing stopped: the options of the
// deepest subcommand given (and the global ones), or the subcommand names.
std::vector<std::string> valid_names(const CLI::App& app, bool as_option) {
  const CLI::App* level = &app;
  while (!level->get_subcommands().empty()) level = level->get_subcommands().front();
  std::vector<std::string> names;
  if (!as_option) {
    for (const auto* sub : level->get_subcommands({})) names.push_back(sub->get_name());
    return names;
  }
  for (const CLI::App* a : {level, &app}) {
    for (const auto* option : a->get_options()) {
      for (const auto& l : option->get_lnames()) names.push_back("--" + l);
      for (const auto& s : option->get_snames()) names.push_back("-" + s);
    }
  }
  return names;
}

// "unknown option '--ouptut' (did you mean '--output'?)", "unknown subcommand 'infoo' ..."
std::string explain_extras(const CLI::App& app, const CLI::ExtrasError& error) {
  std::string text = error.what();
  const auto colon = text.find(": ");
  std::istringstream extras(colon == std::string::npos ? "" : text.substr(colon + 2));
  // An unknown option also strands the value after it, so report the option when there is one.
  std::string first;
  for (std::string token; extras >> token;) {
    if (first.empty() || (token.front() == '-' && first.front() != '-')) first = token;
  }
  if (first.empty()) return text;
  const bool is_option = first.front() == '-';
  const std::string name = first.substr(0, first.find('='));
  const bool top_level = app.get_subcommands().empty();
  const std::string what = is_option ? "unknown option" : (top_level ? "unknown subcommand" : "unexpected argument");
  return what + " '" + first + "'" + shellfrag::did_you_mean(name, valid_names(app, is_option)) + "; see --help";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "shellfrag: scanned egg-shell fragments and DEM simulations of breaking shells\n"
      "into fragment-mass statistics (Wittel et al., PRE 71, 016108, 2005).",
      "shellfrag"};
  app.set_version_flag("--version", [] { return shellfrag::written_by(); });
  app.require_subcommand(1);
  app.fallthrough(false);
  for (const auto& command : shellfrag::app::commands) command.add(app);
  // A repeatable option takes one value per occurrence: `--provenance k=v IN` leaves IN the input
  // (CLI11's default lets a vector option swallow the positional arguments after it).
  for (auto* sub : app.get_subcommands({}))
    for (auto* option : sub->get_options())
      if (option->nonpositional()) option->allow_extra_args(false);
  shellfrag::app::remember_command_line(argc, argv);

  // CLI11 reports a misspelt subcommand only as "a subcommand is required": name it instead.
  const auto subcommands = valid_names(app, false);
  if (argc > 1 && argv[1][0] != '-' &&
      std::find(subcommands.begin(), subcommands.end(), argv[1]) == subcommands.end()) {
    std::cerr << "shellfrag: usage error: "
              << shellfrag::for_display("unknown subcommand '" + std::string(argv[1]) + "'" +
                                        shellfrag::did_you_mean(argv[1], subcommands) + "; see --help")
              << '\n';
    return 2;
  }

  try {
    app.parse(argc, argv);
    return 0;
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ExtrasError& e) {
    std::cerr << "shellfrag: usage error: " << shellfrag::for_display(explain_extras(app, e)) << '\n';
    return 2;
  } catch (const CLI::ParseError& e) {
    std::cerr << "shellfrag: usage error: " << shellfrag::for_display(e.what()) << "; see --help\n";
    return 2;
  } catch (const shellfrag::UsageError& e) {
    std::cerr << "shellfrag: usage error: " << shellfrag::for_display(e.what()) << '\n';
    return e.exit_code();
  } catch (const shellfrag::Error& e) {
    std::cerr << "shellfrag: error: " << shellfrag::for_display(e.what()) << '\n';
    return e.exit_code();
  } catch (const std::bad_alloc&) {
    // Out of memory where no memory check came first (the mesh of a huge scene, a ulimit).
    std::cerr << "shellfrag: error: out of memory (a smaller problem, e.g. fewer mesh.nodes, or more memory)\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "shellfrag: internal error: " << shellfrag::for_display(e.what()) << '\n';
    return 1;
  }
}
