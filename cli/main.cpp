// colourconv: the command-line face of the library.
#include <signal.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <new>
#include <string_view>

#include <fmt/format.h>

#include "colourconv/colorimetry/data_credits.hpp"
#include "colourconv/fb/io/image_file.hpp"
#include "command.hpp"
#include "message.hpp"
#include "version.hpp"

namespace colourconv::cli {

const std::vector<Command>& commands() {
  static const std::vector<Command> all = {
      convert_command(), spectrum_command(), describe_command(), matrix_command(),
      delta_e_command(), gamut_command(),    image_command(),    composite_command(),
      compare_command(), list_command()};
  return all;
}

void add_output_options(CLI::App& app, OutputOptions& options) {
  app.add_option("--precision", options.precision, "Decimals in the output (default 6)")
      ->check(CLI::Range(0, 17))
      ->option_text("N");
  app.add_flag("--json", options.json, "One JSON object per result, one per line");
}

namespace {

std::string version_text() {
  std::string text = fmt::format("colourconv {}\n", kVersion);
  text += "Contains CIE data tables under CC BY-SA 4.0 (see NOTICE; colourconv list --credits):\n";
  for (const std::string& line : data_credits()) text += "  " + line + "\n";
  return text;
}

// CLI11 reports errors over several lines and with its own codes; the tool
// reports one line and exits 2 for every usage error.
int usage_error(const std::string& message) {
  fmt::print(stderr, "colourconv: {} (see colourconv --help)\n", printable(message));
  return 2;
}

}  // namespace

int run(int argc, char** argv) {
  CLI::App app{
      "colourconv: colour science from the command line — spectra to CIE numbers, chromaticity, "
      "correlated colour temperature.\n"
      "XYZ is scaled so that the reference white has Y = 1; values are printed as `KEY v1 v2 ...`"
      " lines, or with --json as one JSON object per line.",
      "colourconv"};
  app.require_subcommand(0, 1);
  app.set_version_flag("--version", version_text, "Print the version and the data credits");
  app.footer(
      "Errors go to stderr as one line; the exit status is 2 for bad usage or input (a value, a "
      "file's contents, a file that does not exist), 1 when the system fails the command (a read "
      "or write error, a full disk, a refused permission, memory).");

  // Only the command being run declares its options (the image command alone
  // declares dozens, which would cost every run); the others are there by
  // name and summary for --help. The tool's own options are flags, so the
  // first argument that is not an option names the command.
  std::string_view chosen;
  for (int i = 1; i < argc && chosen.empty(); ++i)
    if (argv[i][0] != '-') chosen = argv[i];
  Action action;
  for (const Command& command : commands()) {
    CLI::App* sub = app.add_subcommand(command.name, command.summary);
    if (command.name != chosen) continue;
    Action a = command.declare(*sub);
    sub->callback([&action, a] { action = a; });
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    std::string message = e.what();
    for (char& c : message)
      if (c == '\n') c = ' ';
    return usage_error(message);
  }
  if (!action) {  // no command: usage to stderr, as for any other usage error
    fmt::print(stderr, "{}\n", app.help());
    return 2;
  }
  try {
    return action();
  } catch (const InputError& e) {
    fmt::print(stderr, "colourconv: {}\n", printable(e.what()));
    return 2;
  } catch (const std::bad_alloc&) {
    fmt::print(stderr, "colourconv: out of memory\n");
    return 1;
  } catch (const std::exception& e) {  // SystemError and every other failure
    fmt::print(stderr, "colourconv: {}\n", printable(e.what()));
    return 1;
  }
}

}  // namespace colourconv::cli

namespace {

// Interrupted (Ctrl-C, kill, a closed terminal): the outputs being written
// are removed, then the signal ends the process as it would have
// (SA_RESETHAND restored the default action), with its usual status.
extern "C" void end_on_signal(int signal) {
  colourconv::fb::remove_unfinished_outputs();
  std::raise(signal);
}

}  // namespace

int main(int argc, char** argv) {
  struct sigaction on_signal {};
  on_signal.sa_handler = end_on_signal;
  on_signal.sa_flags = SA_RESETHAND;
  sigemptyset(&on_signal.sa_mask);
  for (int s : {SIGINT, SIGTERM, SIGHUP}) sigaction(s, &on_signal, nullptr);
  // A library that ends the process itself (libjpeg's default error exit,
  // under OpenImageIO's JPEG writer, on a full disk) leaves no temporary.
  std::atexit(colourconv::fb::remove_unfinished_outputs);
  // A file-size limit (ulimit -f) crossed while writing: a failed write
  // (EFBIG) that the writer reports and cleans up after, not SIGXFSZ, which
  // would kill the process and leave its temporary file behind.
  std::signal(SIGXFSZ, SIG_IGN);
  return colourconv::cli::run(argc, argv);
}
