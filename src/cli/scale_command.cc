// `hydrofit scale`: Froude scaling of a case or a record between model and
// full scale (include/hydrofit/froude.h, docs/scaling.md).

#include <cmath>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "cli/cli_util.h"
#include "cli/command_registry.h"
#include "hydrofit/froude.h"

namespace {

const char kScaleHelp[] =
    "usage: hydrofit scale INPUT --factor LAMBDA --to full|model --out OUTPUT\n"
    "                      [--rho-model RHO] [--rho-full RHO]\n"
    "\n"
    "Froude scaling (docs/scaling.md) of a case or a record between a model\n"
    "test and full scale: lengths x LAMBDA, times and velocities x\n"
    "LAMBDA^(1/2), masses and forces x LAMBDA^3 rho_full/rho_model, moments\n"
    "x LAMBDA^4 rho_full/rho_model, angles and coefficients kept (inverse\n"
    "factors with --to model). Drag coefficients are kept: Reynolds-number\n"
    "effects are not scaled.\n"
    "\n"
    "arguments:\n"
    "  INPUT            a case (.yaml, .yml) or a record (CSV/TSV/blank\n"
    "                   separated with 'name [unit]' headers, OpenFAST .out,\n"
    "                   either possibly .xz-compressed)\n"
    "  --factor LAMBDA  L_full / L_model (> 0; 50 for a 1:50 model)\n"
    "  --to full|model  the scale to write\n"
    "  --out OUTPUT     the file written (its directory is created): the\n"
    "                   scaled case (YAML, every default filled in; a\n"
    "                   potential case's database scaled beside it as\n"
    "                   OUTPUT-stem.bem.1, .3, .3sc, .hst), or the scaled\n"
    "                   record as CSV in the input's units\n"
    "  --rho-model RHO  model-scale water density [kg/m^3] (1000)\n"
    "  --rho-full RHO   full-scale water density [kg/m^3] (1025)\n"
    "\n"
    "A case's water_density must equal the density of the scale it is\n"
    "scaled from, and becomes the other one.\n";

bool ParsePositive(const std::string& flag, const std::string& text,
                   double* x) {
  try {
    size_t used = 0;
    *x = std::stod(text, &used);
    if (used == text.size() && std::isfinite(*x) && *x > 0.0) return true;
  } catch (const std::exception&) {
  }
  std::fprintf(stderr,
               "hydrofit scale: %s: got '%s', expected a finite number > 0\n",
               flag.c_str(), text.c_str());
  return false;
}

int Scale(const std::vector<std::string>& args) {
  std::string input, output, to;
  bool have_factor = false;
  hydrofit::FroudeScale scale;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const bool has_value = i + 1 < args.size();
    if (a == "--help" || a == "-h") {
      std::fputs(kScaleHelp, stdout);
      return 0;
    } else if (a == "--out" && has_value) {
      output = args[++i];
    } else if (a == "--to" && has_value) {
      to = args[++i];
      if (to != "full" && to != "model") {
        std::fprintf(stderr,
                     "hydrofit scale: --to: got '%s', expected full or "
                     "model\n",
                     to.c_str());
        return 1;
      }
    } else if (a == "--factor" && has_value) {
      if (!ParsePositive(a, args[++i], &scale.factor)) return 1;
      have_factor = true;
    } else if (a == "--rho-model" && has_value) {
      if (!ParsePositive(a, args[++i], &scale.rho_model)) return 1;
    } else if (a == "--rho-full" && has_value) {
      if (!ParsePositive(a, args[++i], &scale.rho_full)) return 1;
    } else if (!hydrofit::cli::TakePositional("scale", a, "input", &input)) {
      return 1;
    }
  }
  if (input.empty() || output.empty() || to.empty() || !have_factor) {
    std::fprintf(stderr,
                 "hydrofit scale: expected INPUT, --factor LAMBDA, --to "
                 "full|model and --out OUTPUT; see 'hydrofit scale --help'\n");
    return 1;
  }
  if (hydrofit::cli::OutputIsTheInput("scale", output, input, "INPUT")) {
    return 1;
  }
  scale.direction = to == "full" ? hydrofit::ScaleDirection::kToFull
                                 : hydrofit::ScaleDirection::kToModel;
  const hydrofit::ScaleResult r = hydrofit::RunScale(input, output, scale);
  std::printf("hydrofit scale: %s scaled to %s scale (lengths x %.10g)\n",
              r.kind.c_str(), to.c_str(), r.length_factor);
  std::printf("  written:  %s\n", r.output.c_str());
  if (!r.database.empty()) {
    std::printf("  database: %s.* (the scaled copy the case names)\n",
                r.database.c_str());
  }
  for (const std::string& n : r.notes) {
    std::fprintf(stderr, "hydrofit scale: note: %s\n", n.c_str());
  }
  return 0;
}

const hydrofit::cli::Registrar kScale{
    {"scale",
     "scale INPUT --factor L --to full|model --out OUT",
     "Froude scaling of a case or record between\nmodel and full scale",
     Scale}};

}  // namespace
