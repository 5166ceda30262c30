// `hydrofit scale`: Froude scaling of a case or a record between model and
// full scale (include/hydrofit/froude.h, docs/scaling.md).

#include <cmath>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "cli/cli_util.h"
#include "cli/command_line.h"
#include "cli/command_registry.h"
#include "hydrofit/froude.h"

namespace {

hydrofit::cli::NumberCheck FinitePositive() {
  return [](double x) {
    return x > 0.0 ? std::string() : std::string("a finite number > 0");
  };
}

int Scale(const std::vector<std::string>& args) {
  hydrofit::cli::CommandLine cl(
      "scale",
      "Froude scaling (docs/scaling.md) of a case or a record between a "
      "model test and full scale: lengths x LAMBDA, times and velocities x "
      "LAMBDA^(1/2), masses and forces x LAMBDA^3 rho_full/rho_model, "
      "moments x LAMBDA^4 rho_full/rho_model, angles and coefficients kept "
      "(inverse factors with --to model). Drag coefficients are kept: "
      "Reynolds-number effects are not scaled.\n"
      "\n"
      "A case's water_density must equal the density of the scale it is "
      "scaled from, and becomes the other one.");
  std::string input, output, to;
  bool quiet = false;
  hydrofit::FroudeScale scale;
  std::vector<hydrofit::KeyOverride> overrides;
  cl.Positional("INPUT", "input",
                "a case (.yaml, .yml) or a record (CSV/TSV/blank separated "
                "with 'name [unit]' headers, OpenFAST .out, either possibly "
                ".xz-compressed)",
                &input);
  cl.Number("--factor", "LAMBDA", "L_full / L_model (> 0; 50 for a 1:50 model)",
            &scale.factor, FinitePositive(), true);
  cl.Option("--to", "full|model", "the scale to write",
            [&to](const std::string& v) {
              if (v != "full" && v != "model") {
                return "got '" + v + "', expected full or model";
              }
              to = v;
              return std::string();
            }, true);
  cl.Out(&output, "OUTPUT",
         "the file written (its folder is created if missing): the scaled "
         "case (YAML, every default filled in; a potential case's database "
         "scaled beside it as OUTPUT-stem.bem.1, .3, .3sc, .hst), or the "
         "scaled record as CSV in the input's units");
  cl.Set(&overrides, "a case INPUT (before it is scaled)");
  cl.Number("--rho-model", "RHO",
            "model-scale water density [kg/m^3] (1000)", &scale.rho_model,
            FinitePositive());
  cl.Number("--rho-full", "RHO", "full-scale water density [kg/m^3] (1025)",
            &scale.rho_full, FinitePositive());
  cl.Quiet(&quiet);
  if (const auto status = cl.Parse(args)) return *status;
  if (hydrofit::cli::OutputIsTheInput("scale", output, input, "INPUT")) {
    return 1;
  }
  scale.direction = to == "full" ? hydrofit::ScaleDirection::kToFull
                                 : hydrofit::ScaleDirection::kToModel;
  const hydrofit::ScaleResult r =
      hydrofit::RunScale(input, output, scale, overrides);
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
     "Froude scaling of a case or record between\nmodel and full scale",
     Scale}};

}  // namespace
