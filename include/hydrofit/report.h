// `hydrofit report DIR`: plots and one self-contained report.html for the
// output directory of any hydrofit command (docs/report.md).
//
// The report is post-processing only: it reads the files that simulate, irf,
// fit, spectrum, decay and sensitivity wrote into DIR, draws PNG figures with
// gnuplot (found at run time; optional) and writes DIR/report.html with the
// figures embedded as data URIs, tables of parameters and statistics and the
// inputs as text. A missing gnuplot is not an error: the report is then
// written with its tables and a note in place of the figures.
//
// The building blocks below (a small JSON reader, a tolerant CSV reader, the
// figure description and its gnuplot renderer) are public so that they can be
// tested on their own and reused by a new section (src/report/sections.cc
// lists the sections; docs/report.md says how to add one).

#ifndef HYDROFIT_REPORT_H_
#define HYDROFIT_REPORT_H_

#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace hydrofit {

// ---------------------------------------------------------------------------
// The job.

/// Options of RunReportJob().
struct ReportOptions {
  /// The report file; "" means DIR/report.html. The figures go into the
  /// folder `plots/` beside it.
  std::string out_path;
  /// The page title; "" derives one from what DIR holds.
  std::string title;
  /// false (--no-plots): no figures, no gnuplot run.
  bool plots = true;
  /// The gnuplot program; "" means the environment variable HYDROFIT_GNUPLOT
  /// when set, else `gnuplot` on PATH.
  std::string gnuplot;
  /// Width of the figures [px] (--width); heights scale with it.
  int width_px = 900;
};

/// What RunReportJob() wrote.
struct ReportResult {
  std::string report_path;  ///< the report.html written
  std::string plots_dir;    ///< the folder of the PNG files
  /// The outputs recognised in DIR, in report order: "simulate", "irf",
  /// "fit", "spectrum", "decay", "sensitivity".
  std::vector<std::string> sections;
  /// The PNG files written, in report order (one per embedded figure).
  std::vector<std::string> figures;
  /// Figures described but not drawn (plots off or gnuplot missing).
  int figures_skipped = 0;
  /// Why figures were not drawn: "" when they were, else a one-line message
  /// ("plots skipped: gnuplot not found; install gnuplot-nox").
  std::string plots_note;
  /// Notes about the inputs (a companion file missing, a figure left out).
  std::vector<std::string> notes;
};

/// Reads the outputs in `dir`, draws the figures and writes the report.
/// Throws InputError when `dir` holds no hydrofit outputs or a file in it is
/// malformed (naming the file, line or key, value and what was expected),
/// and std::runtime_error when gnuplot fails (with its messages) or a file
/// cannot be written.
ReportResult RunReportJob(const std::string& dir, const ReportOptions& options);

namespace report {

// ---------------------------------------------------------------------------
// JSON: any valid JSON (RFC 8259), parsed by nlohmann::json.

/// A JSON value. Objects keep their members in file order.
class JsonValue {
 public:
  enum class Type { kNull, kBool, kNumber, kString, kArray, kObject };

  JsonValue() = default;
  static JsonValue Bool(bool b);
  static JsonValue Number(double x);
  static JsonValue String(std::string s);
  static JsonValue Array(std::vector<JsonValue> items);
  static JsonValue Object(
      std::vector<std::pair<std::string, JsonValue>> members);

  Type type() const { return type_; }
  bool is_null() const { return type_ == Type::kNull; }
  bool is_number() const { return type_ == Type::kNumber; }
  bool is_string() const { return type_ == Type::kString; }
  bool is_array() const { return type_ == Type::kArray; }
  bool is_object() const { return type_ == Type::kObject; }

  bool bool_value() const { return bool_; }
  double number() const { return number_; }
  const std::string& string() const { return string_; }
  const std::vector<JsonValue>& items() const { return items_; }
  const std::vector<std::pair<std::string, JsonValue>>& members() const {
    return members_;
  }

  /// The member `key` of an object, or nullptr (also when not an object).
  const JsonValue* Find(const std::string& key) const;
  /// Follows a path of object keys, "a.b.c"; nullptr where it ends.
  const JsonValue* At(const std::string& dotted_path) const;
  /// The number at `dotted_path`, or NaN when it is missing, null or not a
  /// number.
  double NumberAt(const std::string& dotted_path) const;
  /// The string at `dotted_path`, or `fallback`.
  std::string StringAt(const std::string& dotted_path,
                       const std::string& fallback = "") const;
  /// A short text form for tables: numbers with 6 significant digits, null
  /// as "null", strings as they are, arrays and objects as compact JSON.
  std::string ToText() const;

 private:
  Type type_ = Type::kNull;
  bool bool_ = false;
  double number_ = 0.0;
  std::string string_;
  std::vector<JsonValue> items_;
  std::vector<std::pair<std::string, JsonValue>> members_;
};

/// Parses one JSON document. `source` names it in messages. Throws
/// InputError "SOURCE: line L, column C: ..." on a syntax error, saying what
/// was found and what was expected, and on nesting deeper than 200 levels.
/// Duplicate keys keep the last value.
JsonValue ParseJson(const std::string& text, const std::string& source);

/// Reads and parses a JSON file; InputError naming the file when it cannot
/// be read or parsed.
JsonValue ReadJsonFile(const std::string& path);

// ---------------------------------------------------------------------------
// CSV: comma-separated numbers under one header row of `name [unit]` cells.

/// A numeric table read from a CSV file.
struct CsvTable {
  std::string path;                   ///< the file read
  std::vector<std::string> comments;  ///< leading `#` lines, without the `#`
  std::vector<std::string> names;     ///< header names, without the unit
  std::vector<std::string> units;     ///< the units in brackets ("" if none)
  /// columns[j][i]: row i of column j. `nan`, `null` and empty cells read as
  /// NaN.
  std::vector<std::vector<double>> columns;

  size_t rows() const { return columns.empty() ? 0 : columns[0].size(); }
  /// Index of column `name`, or -1.
  int Find(const std::string& name) const;
  /// Column `name`; throws InputError naming the file and listing the
  /// columns when it is missing.
  const std::vector<double>& Column(const std::string& name) const;
};

/// Reads a CSV table with the record reader's rules (ReadRecord), except
/// that any unit is accepted (no conversion), an empty, nan or null cell is
/// NaN, and a header without rows is allowed; leading lines starting with
/// `#` are comments, blank lines are skipped. Throws InputError
/// "FILE:LINE: column K 'NAME': ..." on a cell that is not a number or a
/// row of the wrong length.
CsvTable ReadCsvTable(const std::string& path);

// ---------------------------------------------------------------------------
// Figures, described as data and drawn by gnuplot.

/// One curve of a panel.
struct Series {
  std::string label;  ///< legend entry ("" for none)
  std::vector<double> x, y;
  /// "lines", "points", "linespoints", "dashed" (a dashed line) or "bars"
  /// (horizontal bars from 0; x is the bar value, y its position).
  std::string style = "lines";
  /// Index into the palette of eight colours; -1 takes the series' index in
  /// its panel (so that a curve and its dashed companion can share one).
  int colour = -1;
};

/// One set of axes.
struct Panel {
  std::string title, x_label, y_label;
  std::vector<Series> series;
  bool log_x = false, log_y = false;
  /// Where the legend goes, in gnuplot's words ("top left", "outside right
  /// top", "below").
  std::string key = "top right";
  /// Tick labels on the y axis at y = 0, 1, ... ("bars" panels).
  std::vector<std::string> y_tick_labels;
  /// A linear y axis whose values all lie within noise_floor of zero, or
  /// vary by less than 1e-9 of their size (round-off on a constant), is
  /// drawn flat about 0 (or the constant) and labelled so, instead of
  /// autoscaled as if the round-off were a signal. In the y axis's unit.
  double noise_floor = 0.0;
};

/// A matrix drawn as a heat map with its values written in the cells.
struct HeatMap {
  std::vector<std::string> labels;          ///< n row and column names
  std::vector<std::vector<double>> values;  ///< n x n
  double min = -1.0, max = 1.0;             ///< the colour range
};

/// One PNG figure: panels on a grid, or a heat map.
struct Figure {
  std::string file;     ///< file name in the plots folder ("motions.png")
  std::string caption;  ///< what it shows, for the report
  std::vector<Panel> panels;
  int columns = 1;  ///< panels per row
  bool has_heat_map = false;
  HeatMap heat_map;
  int width_px = 0;   ///< 0: 900 px
  int height_px = 0;  ///< 0: 60 px + 250 px per row of panels, at least 380
};

/// The gnuplot program to use: `requested` if not empty, else
/// $HYDROFIT_GNUPLOT if set, else `gnuplot` searched on PATH. Returns "" when
/// that program is not an executable file (a name without '/' is looked up on
/// PATH).
std::string FindGnuplot(const std::string& requested);

/// Writes the data files of `figures` into the folder `work_dir` and returns
/// the gnuplot script that draws them into PNG files of the same folder
/// (`work_dir`/Figure::file). Exposed for tests.
/// Sizes are multiplied by `scale` (the report's --width over 900 px).
std::string WriteGnuplotInputs(const std::vector<Figure>& figures,
                               const std::string& work_dir, double scale = 1.0);

/// Draws `figures` into `out_dir` (created if missing) with one run of
/// `gnuplot`, from a script and data files in a temporary folder (removed
/// afterwards); each PNG is written under a temporary name and renamed.
/// Throws std::runtime_error with gnuplot's exit status and messages when it
/// fails or does not produce a PNG.
void RenderFigures(const std::vector<Figure>& figures,
                   const std::string& gnuplot, const std::string& out_dir,
                   double scale = 1.0);

// ---------------------------------------------------------------------------
// The page.

/// The report page as it is built: sections of headings, text, tables,
/// preformatted inputs and figures, in order. A section function
/// (src/report/sections.cc) adds to it; RunReportJob() then draws the
/// figures and calls Html().
class ReportPage {
 public:
  /// Starts a section: an <h2> with the anchor `id`, listed in the contents.
  void Section(const std::string& id, const std::string& title);
  /// An <h3> heading.
  void Subheading(const std::string& text);
  /// A paragraph of text (escaped).
  void Paragraph(const std::string& text);
  /// A highlighted note (escaped); also returned by notes().
  void Note(const std::string& text);
  /// A bulleted list; `empty_text` in its place when `items` is empty.
  void List(const std::vector<std::string>& items,
            const std::string& empty_text);
  /// A table with a caption; cells are text (escaped). Rows shorter than the
  /// header are padded.
  void Table(const std::string& caption, const std::vector<std::string>& header,
             const std::vector<std::vector<std::string>>& rows);
  /// Preformatted text in a <details> element titled `summary`.
  void Preformatted(const std::string& summary, const std::string& text,
                    bool open = false);
  /// A figure, drawn later; its caption is Figure::caption.
  void AddFigure(Figure figure);

  const std::vector<Figure>& figures() const { return figures_; }
  const std::vector<std::string>& notes() const { return notes_; }
  bool empty() const { return blocks_.empty(); }

  /// The whole page. `png[k]` holds the bytes of figure k, embedded as a
  /// data URI; an empty string puts `missing` in its place instead.
  /// `plots_folder` is the folder name shown with each figure's file name;
  /// `top_note` (may be empty) is shown above the contents; `footer` at the
  /// end (escaped).
  std::string Html(const std::string& title,
                   const std::vector<std::string>& png,
                   const std::string& missing, const std::string& plots_folder,
                   const std::string& top_note,
                   const std::string& footer) const;

 private:
  struct Block {
    enum class Kind { kHtml, kFigure } kind;
    std::string html;  ///< kHtml
    size_t figure;     ///< kFigure: index into figures_
  };
  std::vector<Block> blocks_;
  std::vector<Figure> figures_;
  std::vector<std::string> notes_;
  std::vector<std::pair<std::string, std::string>> contents_;  // id, title
};

// ---------------------------------------------------------------------------
// HTML helpers.

/// Escapes &, <, >, " and ' for HTML text and attributes.
std::string HtmlEscape(const std::string& s);
/// Standard base64 (RFC 4648) with padding.
std::string Base64(const std::string& bytes);

}  // namespace report
}  // namespace hydrofit

#endif  // HYDROFIT_REPORT_H_
