// The command registry: each command declares its name, one-line summary and
// options once; main() builds the parser, `--help` and `list` from it.
#pragma once

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "colourconv/result.hpp"
#include "report.hpp"

namespace colourconv::cli {

// Bad usage or input: one line on stderr, exit status 2.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
// The system failed the command (a read or write error, a full disk, a
// refused permission, memory): one line on stderr, exit status 1, as for
// any other exception.
struct SystemError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

[[noreturn]] inline void fail(const Error& e) {
  if (e.kind == ErrorKind::System) throw SystemError(e.message);
  throw InputError(e.message);
}

// The value of a Result, or the error its kind calls for, carrying its message.
template <typename T>
T take(Result<T> r) {
  if (!r) fail(r.error());
  return std::move(r).value();
}
// The same, the message prefixed with `where` (e.g. the file name).
template <typename T>
T take(Result<T> r, const std::string& where) {
  if (!r) fail(r.error().prefixed(where + ": "));
  return std::move(r).value();
}

using Action = std::function<int()>;

struct Command {
  std::string name;
  std::string summary;
  // Declares the options on `app` (the subcommand) and returns the action
  // that runs once they are parsed.
  std::function<Action(CLI::App& app)> declare;
};

const std::vector<Command>& commands();

Command spectrum_command();
Command describe_command();
Command list_command();
Command convert_command();
Command matrix_command();
Command delta_e_command();
Command gamut_command();
Command image_command();
Command composite_command();
Command compare_command();

// Options shared by the commands that print numbers.
void add_output_options(CLI::App& app, OutputOptions& options);

}  // namespace colourconv::cli
