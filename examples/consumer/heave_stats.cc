// heave_stats CASE.yaml [KEY.PATH=VALUE ...]: runs a case through the
// library (with `--set`-style overrides) and prints the heave channel's
// samples, mean, min, max and last value, as timeseries.csv holds them.
#include <algorithm>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include <hydrofit/case_io.h>
#include <hydrofit/dynamics.h>
#include <hydrofit/errors.h>
#include <hydrofit/simulate.h>

int main(int argc, char** argv) {
  if (argc < 2) return std::fprintf(stderr, "usage: heave_stats CASE.yaml\n"), 2;
  try {
    std::vector<hydrofit::KeyOverride> overrides(argc - 2);
    for (int i = 2; i < argc; ++i) {
      std::string error;
      if (!hydrofit::ParseKeyOverride(argv[i], &overrides[i - 2], &error)) {
        throw hydrofit::InputError(error);
      }
    }
    const hydrofit::Model model =
        hydrofit::BuildModel(hydrofit::ReadCase(argv[1], overrides));
    hydrofit::Simulator<double> simulator(
        model, hydrofit::Parameters<double>::FromModel(model));
    const std::vector<hydrofit::Channel> channels =
        hydrofit::TimeSeriesChannels(model);
    const size_t k = std::find_if(channels.begin(), channels.end(),
                                  [](const hydrofit::Channel& c) {
                                    return c.name == "heave";
                                  }) - channels.begin();
    std::vector<double> values, heave;
    simulator.Run([&](const hydrofit::StepRecord<double>& record) {
      hydrofit::ChannelValues(model, record, &values);
      heave.push_back(values[k]);  // [m], at every output step
    });
    double sum = 0.0;
    for (double z : heave) sum += z;
    std::printf("samples %zu\nheave_mean %.9g\nheave_min %.9g\nheave_max %.9g\n"
                "heave_last %.9g\n", heave.size(), sum / heave.size(),
                *std::min_element(heave.begin(), heave.end()),
                *std::max_element(heave.begin(), heave.end()), heave.back());
  } catch (const std::exception& e) {  // InputError, DivergenceError
    return std::fprintf(stderr, "%s\n", e.what()), 1;
  }
  return 0;
}
