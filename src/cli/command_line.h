// One command-line grammar for every hydrofit command, on CLI11.
//
// A command states its arguments once, on a CommandLine; the same
// definitions parse the arguments, print `--help`, and write the command's
// reference in docs/cli.md (`hydrofit help --markdown COMMAND`, checked by
// tests/cli_grammar_test.cc). Every command takes
//   --flag VALUE and --flag=VALUE, -o DIR/--out DIR, -q/--quiet,
//   -h/--help, and where it reads a case or fit file --set KEY.PATH=VALUE;
// a usage error prints "hydrofit COMMAND: MESSAGE; see 'hydrofit COMMAND
// --help'" (or the option's own "hydrofit COMMAND: --flag: got 'x',
// expected ...") and exits 1, as bad input does.
//
//   int Decay(const std::vector<std::string>& args) {
//     hydrofit::cli::CommandLine cl("decay", "Free-decay analysis ...");
//     std::string record, out;
//     cl.Positional("RECORD", "record file", "the record file ...", &record);
//     cl.Out(&out, "output directory (created if missing)");
//     double mass = 0;
//     cl.Number("--mass", "KG", "M [kg] ...", &mass, cli::Positive());
//     if (const auto status = cl.Parse(args)) return *status;
//     ...
//   }

#ifndef HYDROFIT_CLI_COMMAND_LINE_H_
#define HYDROFIT_CLI_COMMAND_LINE_H_

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hydrofit/overrides.h"

namespace hydrofit {
namespace cli {

/// Checks a parsed number: "" when it is acceptable, else what was
/// expected ("a positive number [s]"), shown as "--flag: got 'V',
/// expected ...".
using NumberCheck = std::function<std::string(double)>;
NumberCheck AnyNumber();
NumberCheck Positive(const std::string& unit = "");
NumberCheck NonNegative(const std::string& unit = "");
NumberCheck InRange(double lo, bool lo_open, double hi, bool hi_open);

/// Parses and stores a value of an option; returns "" on success, else the
/// message after "--flag: " ("got 'x', expected ...").
using Take = std::function<std::string(const std::string& value)>;

/// A number as hydrofit reads one everywhere: the whole text, finite,
/// independent of the locale ("1e-3", "+2"; not "1,5", "nan", "0x10").
bool ParseNumber(const std::string& text, double* x);

/// "a,b,,c" -> {"a", "b", "", "c"}: the items of a comma-separated value,
/// empty ones kept (the caller says what an empty one means).
std::vector<std::string> SplitCommas(const std::string& text);

/// What --help and the docs show of one argument.
struct ArgumentHelp {
  std::string names;    ///< "-o, --out" or "CASE.yaml"
  std::string metavar;  ///< "DIR"; "" for a flag or a positional
  std::string help;     ///< one paragraph; wrapped when printed
  bool required = false;
  bool positional = false;
};

class CommandLine {
 public:
  /// `command`: the word after hydrofit; `description`: paragraphs (blank
  /// lines between) printed after the usage line.
  CommandLine(std::string command, std::string description);
  ~CommandLine();
  CommandLine(const CommandLine&) = delete;
  CommandLine& operator=(const CommandLine&) = delete;

  /// The command's one positional argument (required): "CASE.yaml".
  /// `noun` names it in messages ("case file").
  void Positional(const std::string& metavar, const std::string& noun,
                  const std::string& help, std::string* value);
  /// A flag: --netcdf (or "-q,--quiet").
  void Flag(const std::string& names, const std::string& help, bool* value);
  /// An option whose value `take` parses and stores.
  void Option(const std::string& names, const std::string& metavar,
              const std::string& help, Take take, bool required = false);
  /// A text value stored as given (not empty).
  void Text(const std::string& names, const std::string& metavar,
            const std::string& help, std::string* value,
            bool required = false);
  /// A number, checked.
  void Number(const std::string& names, const std::string& metavar,
              const std::string& help, double* value, NumberCheck check,
              bool required = false);
  /// A number that is either given (and checked) or left unset.
  void Number(const std::string& names, const std::string& metavar,
              const std::string& help, std::optional<double>* value,
              NumberCheck check);
  /// A comma-separated list of non-empty items (A,B,...).
  void List(const std::string& names, const std::string& metavar,
            const std::string& help, std::vector<std::string>* value,
            bool required = false);

  /// -o, --out: the output directory or file (required).
  void Out(std::string* value, const std::string& metavar,
           const std::string& help);
  /// -q, --quiet: no progress lines on stderr.
  void Quiet(bool* value);
  /// --report: also the report of the output directory.
  void Report(bool* value);
  /// --threads N, 1 to 1024 (0: all cores, the default).
  void Threads(int* value, const std::string& help);
  /// --set KEY.PATH=VALUE (repeatable): overrides of the input file's keys;
  /// `file` names it in the help ("the case file").
  void Set(std::vector<KeyOverride>* value, const std::string& file);

  /// Text printed after the arguments (the outputs, notes).
  void Epilog(const std::string& text);

  /// Parses `args` (after the command name). nullopt: go on and run;
  /// otherwise the exit status to return now: 0 after --help, 1 after a
  /// usage error (printed on stderr).
  std::optional<int> Parse(const std::vector<std::string>& args);

  /// The --help text.
  std::string Help() const;
  /// The reference for docs/cli.md: the usage line in a text block and a
  /// table of the arguments.
  std::string Markdown() const;
  /// "simulate CASE.yaml --out DIR" (the required arguments only).
  std::string Synopsis() const;
  /// The usage: the synopsis and every optional argument in brackets.
  std::string Usage() const;
  /// "usage: " and the usage wrapped at 78 columns, ending in a newline.
  std::string WrappedUsage() const;

  const std::string& command() const { return command_; }
  const std::vector<ArgumentHelp>& arguments() const { return arguments_; }

  /// While set, Parse calls it with the command line instead of parsing and
  /// returns 0 (the command does not run): how `hydrofit --help` and
  /// `hydrofit help --markdown` read the commands' definitions.
  static std::function<void(const CommandLine&)>* inspector;

 private:
  struct Impl;
  std::string command_;
  std::string description_;
  std::string epilog_;
  std::vector<ArgumentHelp> arguments_;
  std::unique_ptr<Impl> impl_;
};

/// Word-wraps `text` at `width` columns, every line after the first
/// indented by `indent` spaces (the first by `first_indent`).
std::string Wrap(const std::string& text, size_t width, size_t indent,
                 size_t first_indent = 0);

}  // namespace cli
}  // namespace hydrofit

#endif  // HYDROFIT_CLI_COMMAND_LINE_H_
