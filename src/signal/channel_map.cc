// The channel map of a record column (signal.h, ApplyChannelMap).

#include <sstream>
#include <string>
#include <vector>

#include "hydrofit/errors.h"
#include "hydrofit/signal.h"
#include "util/format.h"

namespace hydrofit {
namespace signal {

namespace {

using util::Num;

}  // namespace

std::vector<double> ApplyChannelMap(const ChannelMap& map,
                                    const std::vector<double>& time,
                                    std::vector<double> x,
                                    const std::string& what) {
  if (map.lowpass_hz) {
    double dt = 0.0;
    try {
      dt = UniformTimeStep(time, 1e-2, what);
    } catch (const InputError& e) {
      throw InputError(what + ".lowpass_hz: needs a uniformly sampled record: " +
                       e.what());
    }
    x = LowPassZeroPhase(x, dt, *map.lowpass_hz);
  }
  double offset = map.offset;
  if (map.offset_calm) {
    double sum = 0.0;
    int n = 0;
    for (size_t i = 0; i < time.size() && i < x.size(); ++i) {
      if (time[i] >= map.offset_calm->first - 1e-9 &&
          time[i] <= map.offset_calm->second + 1e-9) {
        sum += x[i];
        ++n;
      }
    }
    if (n == 0) {
      throw InputError(
          what + ".offset.calm: no sample of the record in [" +
          Num(map.offset_calm->first) + ", " + Num(map.offset_calm->second) +
          "] s; expected a window inside the record (" +
          (time.empty() ? std::string("no samples")
                        : Num(time.front()) + " to " + Num(time.back()) + " s") +
          ")");
    }
    offset = sum / n;
  }
  for (double& v : x) v = map.scale * (v - offset);
  return x;
}

}  // namespace signal
}  // namespace hydrofit
