#include "cli/command_line.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <utility>

#include "io/yaml_tree.h"

namespace hydrofit {
namespace cli {

std::function<void(const CommandLine&)>* CommandLine::inspector = nullptr;

bool ParseNumber(const std::string& text, double* x) {
  return io_internal::ParseNumber(text, x) == io_internal::NumberStatus::kOk;
}

namespace {

std::string Suffix(const std::string& unit) {
  return unit.empty() ? "" : " [" + unit + "]";
}

}  // namespace

std::vector<std::string> SplitCommas(const std::string& text) {
  std::vector<std::string> items;
  size_t start = 0;
  while (true) {
    const size_t comma = text.find(',', start);
    items.push_back(text.substr(
        start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) return items;
    start = comma + 1;
  }
}

NumberCheck AnyNumber() {
  return [](double) { return std::string(); };
}

NumberCheck Positive(const std::string& unit) {
  return [unit](double x) {
    return x > 0.0 ? std::string() : "a positive number" + Suffix(unit);
  };
}

NumberCheck NonNegative(const std::string& unit) {
  return [unit](double x) {
    return x >= 0.0 ? std::string() : "a number >= 0" + Suffix(unit);
  };
}

NumberCheck InRange(double lo, bool lo_open, double hi, bool hi_open) {
  return [=](double x) {
    const bool ok = (lo_open ? x > lo : x >= lo) && (hi_open ? x < hi : x <= hi);
    if (ok) return std::string();
    std::ostringstream s;
    s << "a number in " << (lo_open ? "(" : "[") << lo << ", " << hi
      << (hi_open ? ")" : "]");
    return s.str();
  };
}

std::string Wrap(const std::string& text, size_t width, size_t indent,
                 size_t first_indent) {
  std::string out, line(first_indent, ' ');
  size_t line_words = 0;
  std::istringstream words(text);
  std::string word;
  while (words >> word) {
    if (line_words > 0 && line.size() + 1 + word.size() > width) {
      out += line + "\n";
      line = std::string(indent, ' ');
      line_words = 0;
    }
    if (line_words > 0) line += ' ';
    line += word;
    ++line_words;
  }
  return out + line;
}

namespace {

// "-o,--out" -> "-o, --out"; "--out" -> "--out".
std::string ShownNames(const std::string& names) {
  std::string s;
  for (const char c : names) s += c == ',' ? std::string(", ") : std::string(1, c);
  return s;
}

// The long name ("--out" of "-o,--out").
std::string LongName(const std::string& names) {
  const size_t comma = names.rfind(',');
  return comma == std::string::npos ? names : names.substr(comma + 1);
}

std::string Article(const std::string& noun) {
  const char c = noun.empty() ? 'x' : noun[0];
  return (c == 'a' || c == 'e' || c == 'i' || c == 'o' || c == 'u' ? "an "
                                                                   : "a ") +
         noun;
}

std::string MarkdownCell(const std::string& text) {
  std::string s;
  for (const char c : text) {
    if (c == '|') s += "\\|";
    else if (c == '\n') s += ' ';
    else s += c;
  }
  return s;
}

}  // namespace

struct CommandLine::Impl {
  CLI::App app;
  struct Slot {
    std::string names;
    std::string metavar;
    bool flag = false;
    bool required = false;
    bool* flag_value = nullptr;
    Take take;
    std::vector<std::string> many;   // every value given, in order
    CLI::Option* option = nullptr;
  };
  std::vector<std::unique_ptr<Slot>> slots;  // in definition order
  std::string positional_metavar, positional_noun, positional_raw;
  std::string* positional = nullptr;
  bool help = false;

  Slot* Add(const std::string& names, const std::string& metavar) {
    slots.push_back(std::make_unique<Slot>());
    Slot* s = slots.back().get();
    s->names = names;
    s->metavar = metavar;
    return s;
  }
};

CommandLine::CommandLine(std::string command, std::string description)
    : command_(std::move(command)),
      description_(std::move(description)),
      impl_(std::make_unique<Impl>()) {
  impl_->app.name(command_);
  impl_->app.set_help_flag();  // ours below, with the other arguments
  impl_->app.allow_extras();   // reported by Parse, with suggestions
  impl_->app.allow_windows_style_options(false);
}

CommandLine::~CommandLine() = default;

void CommandLine::Positional(const std::string& metavar,
                             const std::string& noun, const std::string& help,
                             std::string* value) {
  impl_->positional_metavar = metavar;
  impl_->positional_noun = noun;
  impl_->positional = value;
  impl_->app.add_option(metavar, impl_->positional_raw);
  arguments_.push_back({metavar, "", help, true, true});
}

void CommandLine::Flag(const std::string& names, const std::string& help,
                       bool* value) {
  Impl::Slot* s = impl_->Add(names, "");
  s->flag = true;
  s->flag_value = value;
  s->option = impl_->app.add_flag(names, *value);
  arguments_.push_back({ShownNames(names), "", help, false, false});
}

void CommandLine::Option(const std::string& names, const std::string& metavar,
                         const std::string& help, Take take, bool required) {
  Impl::Slot* s = impl_->Add(names, metavar);
  s->take = std::move(take);
  s->required = required;
  // given twice, each value is taken in order: the last one wins, and a
  // list adds up
  // (one value per occurrence: a word after it is the positional argument)
  s->option = impl_->app.add_option(names, s->many)
                  ->expected(1)
                  ->allow_extra_args(false)
                  ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  arguments_.push_back({ShownNames(names), metavar, help, required, false});
}

void CommandLine::Text(const std::string& names, const std::string& metavar,
                       const std::string& help, std::string* value,
                       bool required) {
  Option(
      names, metavar, help,
      [value, metavar](const std::string& v) {
        if (v.empty()) return "got an empty value, expected " + metavar;
        *value = v;
        return std::string();
      },
      required);
}

void CommandLine::Number(const std::string& names, const std::string& metavar,
                         const std::string& help, double* value,
                         NumberCheck check, bool required) {
  Option(
      names, metavar, help,
      [value, check](const std::string& v) {
        double x = 0.0;
        if (!ParseNumber(v, &x)) return "got '" + v + "', expected a number";
        const std::string expected = check(x);
        if (!expected.empty()) return "got " + v + ", expected " + expected;
        *value = x;
        return std::string();
      },
      required);
}

void CommandLine::Number(const std::string& names, const std::string& metavar,
                         const std::string& help, std::optional<double>* value,
                         NumberCheck check) {
  Option(names, metavar, help, [value, check](const std::string& v) {
    double x = 0.0;
    if (!ParseNumber(v, &x)) return "got '" + v + "', expected a number";
    const std::string expected = check(x);
    if (!expected.empty()) return "got " + v + ", expected " + expected;
    *value = x;
    return std::string();
  });
}

void CommandLine::List(const std::string& names, const std::string& metavar,
                       const std::string& help,
                       std::vector<std::string>* value, bool required) {
  Option(
      names, metavar, help,
      [value](const std::string& v) {
        const std::vector<std::string> items = SplitCommas(v);
        for (const std::string& item : items) {
          if (item.empty()) {
            return "got '" + v +
                   "', expected items separated by single commas (no empty "
                   "item)";
          }
        }
        value->insert(value->end(), items.begin(), items.end());
        return std::string();
      },
      required);
}

void CommandLine::Out(std::string* value, const std::string& metavar,
                      const std::string& help) {
  Text("-o,--out", metavar, help, value, true);
}

void CommandLine::Quiet(bool* value) {
  Flag("-q,--quiet", "no progress lines on stderr", value);
}

void CommandLine::Report(bool* value) {
  Flag("--report",
       "also write DIR/report.html and DIR/plots/*.png, as 'hydrofit report "
       "DIR' does (plots need gnuplot)",
       value);
}

void CommandLine::Threads(int* value, const std::string& help) {
  Option("--threads", "N", help, [value](const std::string& v) {
    double x = 0.0;
    if (!ParseNumber(v, &x) || x != std::floor(x) || x < 1 || x > 1024) {
      return "got '" + v +
             "', expected a whole number of threads from 1 to 1024";
    }
    *value = static_cast<int>(x);
    return std::string();
  });
}

void CommandLine::Set(std::vector<KeyOverride>* value,
                      const std::string& file) {
  Impl::Slot* s = impl_->Add("--set", "KEY=VALUE");
  s->take = [value](const std::string& v) {
    KeyOverride o;
    std::string error;
    if (!ParseKeyOverride(v, &o, &error)) return error;
    value->push_back(o);
    return std::string();
  };
  s->option = impl_->app.add_option("--set", s->many)
                  ->expected(1)
                  ->allow_extra_args(false)
                  ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  arguments_.push_back(
      {"--set", "KEY=VALUE",
       "set a key of " + file +
           " (repeatable): a key path such as waves.height or members.0.cd "
           "and a YAML value (4.5, regular, [1, 2], {speed: 0.5}); an empty "
           "value removes the key. Applied on top of the file and its bases "
           "and checked like the file's own keys",
       false, false});
}

void CommandLine::Epilog(const std::string& text) { epilog_ = text; }

std::string CommandLine::Synopsis() const {
  std::string s = command_;
  for (const ArgumentHelp& a : arguments_) {
    if (a.positional) s += " " + a.names;
  }
  for (const auto& slot : impl_->slots) {
    if (slot->required) {
      s += " " + LongName(slot->names) +
           (slot->metavar.empty() ? "" : " " + slot->metavar);
    }
  }
  return s;
}

std::string CommandLine::Usage() const {
  std::string s = "hydrofit " + Synopsis();
  for (const auto& slot : impl_->slots) {
    if (slot->required) continue;
    s += " [" + LongName(slot->names) +
         (slot->metavar.empty() ? "" : " " + slot->metavar) + "]";
  }
  return s + " [--help]";
}

std::string CommandLine::WrappedUsage() const {
  // wrapped at the brackets, continued under the first argument
  const std::string usage = Usage();
  const size_t indent = std::string("usage: hydrofit ").size() +
                        command_.size() + 1;
  std::vector<std::string> parts;  // "[--x V]" kept whole
  size_t start = 0;
  while (start < usage.size()) {
    size_t end;
    if (usage[start] == '[') {
      end = usage.find(']', start) + 1;
    } else {
      end = usage.find(' ', start);
      if (end == std::string::npos) end = usage.size();
    }
    parts.push_back(usage.substr(start, end - start));
    start = end + 1;
  }
  std::string out, line = "usage: " + parts[0];
  for (size_t i = 1; i < parts.size(); ++i) {
    if (line.size() + 1 + parts[i].size() > 78) {
      out += line + "\n";
      line = std::string(indent, ' ') + parts[i];
    } else {
      line += " " + parts[i];
    }
  }
  return out + line + "\n";
}

std::string CommandLine::Help() const {
  std::string out = WrappedUsage();
  // the description, paragraph by paragraph
  std::string paragraph;
  std::istringstream lines(description_);
  std::string l;
  auto flush = [&] {
    if (!paragraph.empty()) out += "\n" + Wrap(paragraph, 76, 0) + "\n";
    paragraph.clear();
  };
  while (std::getline(lines, l)) {
    if (l.empty()) {
      flush();
    } else {
      paragraph += (paragraph.empty() ? "" : " ") + l;
    }
  }
  flush();
  out += "\narguments:\n";
  constexpr size_t kColumn = 24;
  for (const ArgumentHelp& a : arguments_) {
    std::string head =
        "  " + a.names + (a.metavar.empty() ? "" : " " + a.metavar);
    const std::string text = Wrap(a.help, 78, kColumn, kColumn).substr(kColumn);
    if (head.size() + 1 < kColumn) {
      out += head + std::string(kColumn - head.size(), ' ') + text + "\n";
    } else {
      out += head + "\n" + std::string(kColumn, ' ') + text + "\n";
    }
  }
  out += "  -h, --help" + std::string(kColumn - 12, ' ') + "this help\n";
  if (!epilog_.empty()) out += "\n" + epilog_;
  if (!out.empty() && out.back() != '\n') out += "\n";
  return out;
}

std::string CommandLine::Markdown() const {
  // the wrapped usage without its "usage: " (and 7 columns less indent)
  std::string usage = WrappedUsage().substr(7);
  for (size_t at = usage.find("\n       "); at != std::string::npos;
       at = usage.find("\n       ", at + 1)) {
    usage.erase(at + 1, 7);
  }
  std::string out = "```text\n" + usage + "```\n\n";
  out += "| argument | meaning |\n|---|---|\n";
  for (const ArgumentHelp& a : arguments_) {
    std::string names;
    if (a.positional) {
      names = "`" + a.names + "`";
    } else {
      // each spelling with its value: `-o DIR`, `--out DIR`
      std::string rest = a.names;
      size_t start = 0;
      while (start <= rest.size()) {
        size_t comma = rest.find(", ", start);
        const std::string name = rest.substr(
            start, comma == std::string::npos ? std::string::npos
                                              : comma - start);
        if (!names.empty()) names += ", ";
        names += "`" + name + (a.metavar.empty() ? "" : " " + a.metavar) + "`";
        if (comma == std::string::npos) break;
        start = comma + 2;
      }
    }
    out += "| " + MarkdownCell(names) + " | " +
           MarkdownCell((a.required ? "**required.** " : "") + a.help) +
           " |\n";
  }
  out += "| `-h`, `--help` | this help, on stdout |\n";
  return out;
}

std::optional<int> CommandLine::Parse(const std::vector<std::string>& args) {
  if (inspector != nullptr) {
    (*inspector)(*this);
    return 0;
  }
  impl_->app.add_flag("-h,--help", impl_->help);
  const std::string see = "; see 'hydrofit " + command_ + " --help'";
  auto fail = [&](const std::string& message) {
    std::fprintf(stderr, "hydrofit %s: %s\n", command_.c_str(),
                 message.c_str());
    return std::optional<int>(1);
  };
  // every spelling of every option ("-o", "--out", ...)
  std::vector<std::string> option_names = {"-h", "--help"};
  for (const auto& slot : impl_->slots) {
    for (const std::string& n : SplitCommas(slot->names)) option_names.push_back(n);
  }
  auto is_option = [&](const std::string& word) {
    return std::find(option_names.begin(), option_names.end(), word) !=
           option_names.end();
  };
  // "-o=DIR" as "--out=DIR" (CLI11 reads it as "-o" with the value "=DIR")
  std::vector<std::string> given;
  for (const std::string& a : args) {
    const bool short_option = a.size() > 2 && a[0] == '-' && a[1] != '-' &&
                              a[2] == '=' && is_option(a.substr(0, 2));
    if (short_option) {
      given.push_back(a.substr(0, 2));
      given.push_back(a.substr(3));
    } else {
      given.push_back(a);
    }
  }
  std::vector<std::string> reversed(given.rbegin(), given.rend());
  try {
    impl_->app.parse(reversed);
  } catch (const CLI::ParseError& e) {
    // a value missing: find which from the text
    const std::string what = e.what();
    const std::string name = what.substr(0, what.find(':'));
    for (const auto& slot : impl_->slots) {
      const std::string long_name = LongName(slot->names);
      const std::vector<std::string> names = SplitCommas(slot->names);
      if (std::find(names.begin(), names.end(), name) == names.end()) continue;
      return fail(long_name + " needs a value" +
                  (slot->metavar.empty() ? "" : " (" + slot->metavar + ")") +
                  see);
    }
    return fail(what + see);
  }
  if (impl_->help) {
    std::fputs(Help().c_str(), stdout);
    return 0;
  }
  for (const std::string& extra : impl_->app.remaining()) {
    if (extra == "--") continue;
    if (!extra.empty() && extra[0] == '-') {
      std::vector<std::string> names = {"--help"};
      for (const auto& slot : impl_->slots) names.push_back(LongName(slot->names));
      const std::string word = extra.substr(0, extra.find('='));
      const std::string guess = io_internal::Suggest(word, names);
      return fail("unknown option '" + extra + "'" +
                  (guess.empty() ? "" : " (did you mean '" + guess + "'?)") +
                  see);
    }
    return fail("unexpected argument '" + extra + "' (the " +
                impl_->positional_noun + " is '" + impl_->positional_raw +
                "')" + see);
  }
  // what is missing, all at once: "expected a case file and --out DIR"
  std::vector<std::string> missing;
  if (impl_->positional != nullptr && impl_->positional_raw.empty()) {
    missing.push_back(Article(impl_->positional_noun));
  }
  for (const auto& slot : impl_->slots) {
    if (slot->required && slot->option->count() == 0) {
      missing.push_back(LongName(slot->names) +
                        (slot->metavar.empty() ? "" : " " + slot->metavar));
    }
  }
  if (!missing.empty()) {
    std::string list;
    for (size_t i = 0; i < missing.size(); ++i) {
      list += (i == 0 ? "" : i + 1 == missing.size() ? " and " : ", ") +
              missing[i];
    }
    return fail("expected " + list + see);
  }
  if (impl_->positional != nullptr) *impl_->positional = impl_->positional_raw;
  // CLI11 takes the word after an option as its value even when it is
  // another option ('--out --help'): an option left without its value
  for (const auto& slot : impl_->slots) {
    if (slot->flag || slot->option->count() == 0) continue;
    for (const std::string& v : slot->many) {
      if (is_option(v.substr(0, v.find('=')))) {
        return fail(LongName(slot->names) + " needs a value" +
                    (slot->metavar.empty() ? "" : " (" + slot->metavar + ")") +
                    "; got the option '" + v + "' instead" + see);
      }
    }
  }
  for (const auto& slot : impl_->slots) {
    if (slot->flag || slot->option->count() == 0) continue;
    for (const std::string& v : slot->many) {
      const std::string error = slot->take(v);
      if (!error.empty()) return fail(LongName(slot->names) + ": " + error);
    }
  }
  return std::nullopt;
}

}  // namespace cli
}  // namespace hydrofit
