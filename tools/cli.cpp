// The agm command as a function (see cli.hpp): flags parsed by CLI11, one command run, every
// failure turned into one line on 'err' and an exit code.
#include "cli.hpp"

#include "commands.hpp"

#include <cstdio>
#include <new>
#include <ostream>
#include <string>
#include <vector>

namespace agm::cli {
namespace {

// The length of the valid UTF-8 sequence starting at text[i] (2 to 4 bytes), or 0.
std::size_t utf8Length(const std::string& text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char lead = byte(i);
  std::size_t length = 0;
  if (lead >= 0xC2 && lead <= 0xDF) length = 2;
  else if (lead >= 0xE0 && lead <= 0xEF) length = 3;
  else if (lead >= 0xF0 && lead <= 0xF4) length = 4;
  if (length == 0 || i + length > text.size()) return 0;
  for (std::size_t k = 1; k < length; ++k) {
    if ((byte(i + k) & 0xC0) != 0x80) return 0;
  }
  return length;
}

// 'message' as one printable line: line breaks and tabs become spaces, other control bytes
// and bytes that are not UTF-8 become \xNN (a reader may quote a binary file's bytes).
std::string oneLine(const std::string& message) {
  std::string line;
  for (std::size_t i = 0; i < message.size(); ++i) {
    const auto c = static_cast<unsigned char>(message[i]);
    if (c == '\n' || c == '\r' || c == '\t') {
      line += ' ';
    } else if (c >= 0x20 && c < 0x7F) {
      line += static_cast<char>(c);
    } else if (const std::size_t length = c >= 0x80 ? utf8Length(message, i) : 0; length > 0) {
      line.append(message, i, length);
      i += length - 1;
    } else {
      char hex[5];
      std::snprintf(hex, sizeof hex, "\\x%02X", c);
      line += hex;
    }
  }
  while (!line.empty() && line.back() == ' ') line.pop_back();
  return line;
}

}  // namespace

int run(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  CLI::App app{"agm: adaptive occupancy grid maps on a multiway tree (Zhou et al.)", "agm"};
  // AGM_VERSION is the CMake project version (tools/CMakeLists.txt).
  app.set_version_flag("--version", std::string("agm ") + AGM_VERSION,
                       "Print the version (agm MAJOR.MINOR.PATCH) and exit");
  app.require_subcommand(1);
  std::vector<std::pair<CLI::App*, CommandRunner>> commands;
  auto add = [&](CommandRunner (*make)(CLI::App&)) {
    const std::size_t before = app.get_subcommands({}).size();
    CommandRunner runner = make(app);
    commands.emplace_back(app.get_subcommands({})[before], std::move(runner));
  };
  add(addMapCommand);
  add(addLogCommand);
  add(addInfoCommand);
  add(addRenderCommand);
  add(addExportCommand);
  add(addImportCommand);
  add(addExploreCommand);
  add(addPlanCommand);
  // CLI11 parses argv's form (its vector overload wants the arguments reversed).
  std::vector<const char*> argv{"agm"};
  for (const std::string& arg : args) argv.push_back(arg.c_str());
  const int argc = static_cast<int>(argv.size());
  try {
    app.parse(argc, argv.data());
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e, out, err);  // --help, --version
    // A mistyped command would otherwise read "A subcommand is required".
    if (app.get_subcommands().empty() && argc > 1 && argv[1][0] != '-') {
      std::string names;
      for (const auto& [command, runner] : commands) names += (names.empty() ? "" : ", ") + command->get_name();
      err << "agm: error: unknown command '" << oneLine(argv[1]) << "'; expected one of " << names << "\n";
      return 2;
    }
    err << "agm: error: " << oneLine(e.what()) << "\n";
    return 2;
  }
  try {
    const Streams streams{out, err};
    for (auto& [command, runner] : commands) {
      if (command->parsed()) runner(streams);
    }
  } catch (const std::bad_alloc&) {
    // Every size agm knows of is checked before it allocates; this is the last resort, in words.
    err << "agm: error: out of memory: the input needs more memory than the system gave agm\n";
    return 1;
  } catch (const std::exception& e) {
    err << "agm: error: " << oneLine(e.what()) << "\n";
    return 1;
  }
  return 0;
}

}  // namespace agm::cli
