// BuildModel: from a CaseConfig to the immutable Model, with the checks that
// need the physics.

#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>

#include <Eigen/Geometry>
#include <sstream>

#include "hydrofit/dynamics.h"
#include "hydrofit/errors.h"
#include "hydrofit/fit_config.h"
#include "hydrofit/model.h"
#include "hydrofit/parameters.h"
#include "hydrofit/signal.h"
#include "util/format.h"

namespace hydrofit {

namespace {

constexpr double kPi = 3.14159265358979323846;

// Number formatting for messages.
// Sizes derived from input numbers, bounded so that they neither overflow
// nor exhaust the memory: elements of one member, and time steps of a run.
constexpr double kMaxElementsPerMember = 10000;
// Elements of all members together (each `elements` may be up to 1e6 on
// its own): about 750 bytes each, so this bounds the model at under 1 GB
// before the sea; ten members of 1e6 elements took 7.5 GB and 95 s to
// build. A detailed jacket of 2000 members of 50 elements is 100,000.
constexpr double kMaxElements = 1e6;
constexpr double kMaxSteps = 1e9;

using util::Num;

// "file:line" of a case key, for messages.
std::string Where(const CaseConfig& c, int line) {
  std::string where = c.source_file.empty() ? "<case>" : c.source_file;
  if (line > 0) where += ":" + std::to_string(line);
  return where;
}

[[noreturn]] void Fail(const CaseConfig& c, int line, const std::string& key,
                       const std::string& message) {
  throw InputError(Where(c, line) + ": " + key + ": " + message);
}

// A column of a record file, by name (waves.<key> names it in messages).
const std::vector<double>& RecordColumn(const CaseConfig& c,
                                        const RecordTable& t,
                                        const std::string& name,
                                        const std::string& key,
                                        int line = -1) {
  for (size_t i = 0; i < t.names.size(); ++i) {
    if (t.names[i] == name) return t.columns[i];
  }
  std::string names;
  for (const std::string& n : t.names) names += (names.empty() ? "" : ", ") + n;
  Fail(c, line >= 0 ? line : c.waves.line,
       key.rfind("motion.", 0) == 0 ? key : "waves." + key,
       "no column '" + name + "' in " + t.source + "; expected one of " +
           names);
}

// waves type measured: the record's window decomposed into components
// (waves.h, DecomposeElevation), with the checks at the probe and, when
// given, at the second probe.
std::vector<WaveComponent> MeasuredWaves(const CaseConfig& c, Model* model) {
  const WavesConfig& w = c.waves;
  const RecordTable table = ReadRecord(w.record);
  const std::vector<double>& time = RecordColumn(c, table, w.time_column, "time_column");
  // the channel map (signal.h) over the whole record, for each column
  const std::string what = Where(c, c.waves.line) + ": waves";
  const std::vector<double> eta = signal::ApplyChannelMap(
      w.map, time, RecordColumn(c, table, w.column, "column"), what);
  std::vector<double> check_all;
  if (!w.check_column.empty()) {
    check_all = signal::ApplyChannelMap(
        w.map, time, RecordColumn(c, table, w.check_column, "check_column"),
        what);
  }
  size_t first = 0, last = time.size();
  if (w.window) {
    while (first < time.size() && time[first] < (*w.window)[0]) ++first;
    last = first;
    while (last < time.size() && time[last] <= (*w.window)[1]) ++last;
  }
  if (last - first < 8) {
    Fail(c, c.waves.line, "waves.window",
         std::to_string(last - first) + " samples of " + w.record +
             " in the window; expected at least 8");
  }
  std::vector<double> t(time.begin() + first, time.begin() + last);
  std::vector<double> e(eta.begin() + first, eta.begin() + last);
  std::vector<double> chk;
  if (!check_all.empty()) {
    chk.assign(check_all.begin() + first, check_all.begin() + last);
  }
  // uneven sampling (a camera's or logger's jitter): the FFT needs a uniform
  // grid, so the window is resampled linearly at its mean step
  bool uneven = false;
  try {
    signal::UniformTimeStep(t, 1e-2, w.record);
  } catch (const InputError&) {
    uneven = true;
  }
  if (uneven) {
    double step_min = t[1] - t[0], step_max = step_min;
    for (size_t i = 1; i < t.size(); ++i) {
      step_min = std::min(step_min, t[i] - t[i - 1]);
      step_max = std::max(step_max, t[i] - t[i - 1]);
    }
    if (!(step_min > 0.0)) {
      Fail(c, c.waves.line, "waves.time_column",
           "the times of " + w.record + " column '" + w.time_column +
               "' do not increase in the window; expected strictly "
               "increasing times");
    }
    std::vector<std::vector<double>> columns = {e};
    if (!chk.empty()) columns.push_back(chk);
    const signal::UniformRecord u =
        signal::ResampleLinear(t, columns, 0.0, w.record);
    t = u.time;
    e = u.channels[0];
    if (!chk.empty()) chk = u.channels[1];
    model->warnings.push_back(
        "waves: the record " + w.record + " is unevenly sampled in the "
        "window (steps " + Num(step_min) + " to " + Num(step_max) +
        " s); it was resampled linearly at the mean step " + Num(u.dt) +
        " s before the FFT");
  }
  MeasuredElevationOptions o;
  o.probe = w.probe;
  o.heading = w.heading_rad;
  o.taper_fraction = w.taper_fraction;
  o.omega_max = w.omega_max;
  MeasuredElevationInfo& info = model->measured_info;
  std::vector<WaveComponent> out;
  try {
    out = DecomposeElevation(t, e, o, c.environment.water_depth,
                             c.environment.gravity, &info);
  } catch (const std::invalid_argument& ex) {
    Fail(c, c.waves.line, "waves.record",
         w.record + " column '" + w.column + "': " + ex.what());
  }
  model->measured_sea = true;
  model->measured_time_origin = t.front();
  if (info.probe_rms_error > 0.01) {
    model->warnings.push_back(
        "waves: the components reproduce the record at the probe with an RMS "
        "error of " + Num(100.0 * info.probe_rms_error) +
        " % over the untapered window (above 1 %): raise waves.omega_max "
        "(now " + Num(info.omega_max) + " rad/s)");
  }
  if (!chk.empty()) {
    const int n = static_cast<int>(t.size());
    const int m = static_cast<int>(std::floor(w.taper_fraction * n));
    double mean = 0.0;
    for (int i = 0; i < n; ++i) mean += chk[i] / n;
    // the periodic extension of the window wraps around for the time a wave
    // needs from one probe to the other: leave out 1.2 times that, at the
    // group velocity of the frequency below which 99 % of the variance lies
    // (the slowest that matters), at both ends
    const double distance =
        std::abs((w.check_probe - w.probe).dot(
            Eigen::Vector2d(std::cos(w.heading_rad), std::sin(w.heading_rad))));
    const double h = c.environment.water_depth;
    const double om = info.omega_99;
    const double k = om > 0.0 ? WaveNumber(om, h, c.environment.gravity) : 0.0;
    const double cg =
        k > 0.0 ? 0.5 * om / k * (1.0 + 2.0 * k * h / std::sinh(2.0 * k * h))
                : 0.0;
    // (in double first: a probe far away would overflow an int)
    const double skip_samples =
        cg > 0.0 ? std::ceil(1.2 * distance / cg / info.time_step) : 0.0;
    if (!(2.0 * skip_samples + 2.0 * m < n)) {
      Fail(c, c.waves.line, "waves.check_probe",
           "the check probe is " + Num(distance) +
               " m from the probe along the heading; the waves need 1.2 x " +
               Num(distance / cg) + " s to cross it, left out at both ends "
               "of the " + Num(n * info.time_step) +
               " s window (with the tapers), which leaves nothing to "
               "compare; expected a check probe nearer the probe, or a "
               "longer window");
    }
    const int skip = static_cast<int>(skip_samples);
    model->measured_check_excluded = skip * info.time_step;
    const LinearWaveField field(out, model->sea, Stretching::kNone, 0.0);
    const std::vector<Eigen::Vector2d> at = {w.check_probe};
    std::vector<SurfaceSample> surface;
    double err = 0.0, ref = 0.0;
    for (int i = m + skip; i < n - m - skip; ++i) {
      const double rec = chk[i] - mean;
      field.Elevation(t[i] - t.front(), at, false, &surface);
      const double d = surface[0].height - rec;
      err += d * d;
      ref += rec * rec;
    }
    model->measured_check_rms_error = ref > 0.0 ? std::sqrt(err / ref) : 0.0;
  }
  return out;
}

// motion: the prescribed degrees of freedom's splines.
void BuildMotion(const CaseConfig& c, Model* model) {
  static const char* kDofs[6] = {"surge", "sway", "heave",
                                 "roll",  "pitch", "yaw"};
  const MotionConfig& mc = c.motion;
  const RecordTable table = ReadRecord(mc.record);
  const std::vector<double>& time = RecordColumn(
      c, table, mc.time_column, "motion.time_column", mc.line);
  for (int i = 0; i < 6; ++i) {
    if (mc.dofs[i].empty()) continue;
    const std::string key = std::string("motion.dofs.") + kDofs[i];
    if (c.platform.restrained[i]) {
      Fail(c, mc.line, key,
           std::string("prescribed, and also listed in platform.restrained; "
                       "expected one of the two for ") + kDofs[i]);
    }
    // the channel map: the displacement with all of it, the rate and the
    // acceleration with its scale and low-pass (an offset is a position's)
    const std::string what =
        Where(c, mc.line) + ": " + key + " ('" + mc.dofs[i] + "')";
    const std::vector<double> x = signal::ApplyChannelMap(
        mc.maps[i], time, RecordColumn(c, table, mc.dofs[i], key, mc.line),
        what);
    signal::ChannelMap derivative_map = mc.maps[i];
    derivative_map.offset = 0.0;
    derivative_map.offset_calm.reset();
    std::vector<double> rate, accel;
    if (!mc.velocities[i].empty()) {
      rate = signal::ApplyChannelMap(
          derivative_map, time,
          RecordColumn(c, table, mc.velocities[i], key + ".velocity", mc.line),
          what);
    }
    if (!mc.accelerations[i].empty()) {
      accel = signal::ApplyChannelMap(
          derivative_map, time,
          RecordColumn(c, table, mc.accelerations[i], key + ".acceleration",
                       mc.line),
          what);
    }
    try {
      if (rate.empty() && accel.empty()) {
        model->motion[i].Fit(time, x);
      } else {
        if (rate.empty()) {  // the spline's rates, the given accelerations
          model->motion[i].Fit(time, x);
          rate = model->motion[i].RatesAtKnots();
        }
        model->motion[i].FitHermite(time, x, std::move(rate), std::move(accel));
      }
    } catch (const std::invalid_argument& e) {
      Fail(c, mc.line, key, mc.record + " column '" + mc.dofs[i] + "': " +
                                e.what());
    }
    model->prescribed[i] = true;
    model->restrained[i] = true;
    if (time.front() > 0.0 || time.back() < c.simulation.duration) {
      Fail(c, mc.line, "motion.record",
           "the record " + mc.record + " covers t = " + Num(time.front()) +
               " .. " + Num(time.back()) + " s; expected it to cover the "
               "simulation, 0 .. " + Num(c.simulation.duration) + " s");
    }
    if (c.simulation.initial_displacement(i) != 0.0 ||
        c.simulation.initial_velocity(i) != 0.0) {
      Fail(c, mc.line, key,
           std::string("prescribed, so its initial displacement and velocity "
                       "come from the record; expected no ") +
               "simulation.initial_displacement / initial_velocity entry for " +
               kDofs[i]);
    }
  }
}

std::vector<WaveComponent> BuildWaves(const CaseConfig& c, Model* model) {
  const WavesConfig& w = c.waves;
  const double h = c.environment.water_depth;
  const double g = c.environment.gravity;
  std::vector<WaveComponent> out;
  auto add = [&](double height, double period, double phase, double heading) {
    WaveComponent wc;
    wc.amplitude = 0.5 * height;
    wc.omega = 2.0 * kPi / period;
    wc.k = WaveNumber(wc.omega, h, g);
    wc.phase = phase;
    wc.heading = heading;
    out.push_back(wc);
  };
  switch (w.type) {
    case WaveType::kNone:
      break;
    case WaveType::kRegular:
      add(w.height, w.period, w.phase_rad, w.heading_rad);
      break;
    case WaveType::kBichromatic:
    case WaveType::kComponents:
      for (const WaveComponentConfig& wc : w.components) {
        add(wc.height, wc.period, wc.phase_rad,
            wc.heading_rad.value_or(w.heading_rad));
      }
      break;
    case WaveType::kIrregular: {
      IrregularSeaOptions o;
      o.spectrum.type = w.spectrum;
      o.spectrum.hs = w.hs;
      o.spectrum.tp = w.tp;
      o.spectrum.gamma = w.gamma;
      o.n_components = w.n_components;
      o.omega_min = w.omega_min;
      o.omega_max = w.omega_max;
      o.seed = w.seed;
      o.heading = w.heading_rad;
      // the automatic band limits depend on the peak: check the resolved range
      const double tp = w.spectrum == SpectrumType::kPiersonMoskowitz
                            ? PiersonMoskowitzPeakPeriod(w.hs, g)
                            : w.tp;
      const double wp = 2.0 * kPi / tp;
      const double lo = w.omega_min > 0.0 ? w.omega_min : 0.5 * wp;
      const double hi = w.omega_max > 0.0 ? w.omega_max : 4.0 * wp;
      if (!(hi > lo)) {
        Fail(c, 0, w.omega_min > 0.0 ? "waves.omega_min" : "waves.omega_max",
             "empty frequency band: omega_min = " + Num(lo) +
                 " rad/s, omega_max = " + Num(hi) + " rad/s (" +
                 (w.omega_min > 0.0 ? "omega_max" : "omega_min") +
                 " is automatic: " +
                 (w.omega_min > 0.0 ? "4 omega_p" : "0.5 omega_p") +
                 ", omega_p = " + Num(wp) +
                 " rad/s); expected omega_min < omega_max: give both limits");
      }
      out = DiscretiseSpectrum(o, h, g, &model->irregular_info);
      model->irregular_sea = true;
      break;
    }
    case WaveType::kMeasured:
      out = MeasuredWaves(c, model);
      break;
  }
  return out;
}

}  // namespace

std::shared_ptr<const PrecomputedWaveField> MakePrecomputedSea(
    const Model& m) {
  // the box the nodes can reach: their rest positions, moved by up to the
  // divergence limit on translation plus what the angle limit swings them
  // through (tiles are filled only where a node goes, so a wide box costs
  // nothing until it is used)
  Eigen::Vector2d lo(INFINITY, INFINITY), hi(-INFINITY, -INFINITY);
  double reach = 0.0, z_low = 0.0;
  for (const Eigen::Vector3d& p_b : m.nodes_b) {
    const Eigen::Vector3d p = m.cog_g + p_b;
    lo = lo.cwiseMin(p.head<2>());
    hi = hi.cwiseMax(p.head<2>());
    reach = std::max(reach, p_b.norm());
    z_low = std::min(z_low, p.z());
  }
  lo = lo.cwiseMin(m.cog_g.head<2>());
  hi = hi.cwiseMax(m.cog_g.head<2>());
  const double swing =
      m.limits.max_translation + reach * std::sin(m.limits.max_angle);
  lo.array() -= swing;
  hi.array() += swing;
  // heights: below the lowest node by a tenth of the body's reach, and with
  // Wheeler stretching by four standard deviations of the elevation (the
  // evaluation height under a crest); deeper points are summed directly
  const LinearWaveField& field = *m.linear_waves;
  double variance = 0.0;
  for (const WaveComponent& w : field.components()) {
    variance += 0.5 * w.amplitude * w.amplitude;
  }
  double margin = 0.1 * reach + 1.0;
  if (field.stretching() == Stretching::kWheeler) {
    margin += 4.0 * std::sqrt(variance);
  }
  const double t_end = m.n_steps * m.time_step;
  PrecomputedSeaGrid grid =
      AutomaticSeaGrid(field, m.config.simulation.kinematics_resolution, t_end,
                       lo, hi, z_low - margin);
  return std::make_shared<PrecomputedWaveField>(m.linear_waves, grid);
}

Model CalmWaterCopy(const Model& model) {
  Model calm = model;
  calm.linear_waves = std::make_shared<LinearWaveField>(
      std::vector<WaveComponent>{}, model.sea, model.waves->stretching(), 0.0);
  calm.waves = calm.linear_waves;
  for (DiffractedSea& ds : calm.mac_camy_fuchs_seas) {
    ds.direct = calm.linear_waves;
    ds.field = calm.linear_waves;
  }
  calm.config.current.speed = 0.0;
  calm.potential.diffraction.clear();
  calm.potential.diffraction_kx.clear();
  calm.potential.diffraction_ky.clear();
  calm.potential.diffraction_omega.clear();
  calm.potential.diffraction_phase.clear();
  calm.potential.diffraction_re.clear();
  calm.potential.diffraction_im.clear();
  return calm;
}

const char* LoadKindName(int kind) {
  static const char* kNames[kNumLoadKinds] = {
      "fk", "inertia", "drag", "tendon", "damping", "stiffness", "constant",
      "radiation", "diffraction", "gravity", "restraint"};
  return kNames[kind];
}

std::vector<int> OutputLoadKinds(const Model& model) {
  std::vector<int> kinds = {kFroudeKrylov, kInertia,   kDrag,    kTendon,
                            kDamping,      kStiffness, kConstant};
  if (model.potential.enabled) {
    kinds.push_back(kRadiation);
    kinds.push_back(kDiffraction);
  }
  if (model.AnyRestrained()) kinds.push_back(kRestraint);
  return kinds;
}

Vector6d StaticImbalance(const Model& model) {
  const Model calm = CalmWaterCopy(model);
  Parameters<double> p = Parameters<double>::FromModel(calm);
  p.initial_displacement.setZero();
  p.initial_velocity.setZero();
  Dynamics<double> dyn(calm, p);
  // at rest: the CG at its rest position, no rotation and no velocity,
  // whatever a motion record says at t = 0 (InitialState would take it)
  State<double> rest = State<double>::Zero();
  rest.segment<3>(kPos) = model.cog_g;
  return dyn.ExternalLoads(0.0, rest);
}

Model BuildModel(const CaseConfig& c) {
  Model m;
  m.config = c;
  m.sea.depth = c.environment.water_depth;
  m.sea.density = c.environment.water_density;
  m.sea.gravity = c.environment.gravity;
  if (!(m.sea.depth > 0.0)) {
    Fail(c, 0, "environment.water_depth",
         "must be positive; got " + Num(m.sea.depth) + ", expected a depth > 0 [m]");
  }

  // sea
  std::vector<WaveComponent> components = BuildWaves(c, &m);
  m.ramp_time = c.simulation.ramp_time;
  m.linear_waves = std::make_shared<LinearWaveField>(
      components, m.sea, c.waves.stretching, m.ramp_time);
  m.waves = m.linear_waves;
  m.current_profile = c.current.profile;
  m.current_exponent = c.current.exponent;

  // body
  m.mass = c.platform.mass;
  m.cog_g = c.platform.cog;
  m.restrained = c.platform.restrained;
  if (c.motion.Any()) BuildMotion(c, &m);
  if (c.platform.inertia) {
    m.inertia_b = *c.platform.inertia;
  } else if (c.platform.radii_of_gyration) {
    const Eigen::Vector3d& r = *c.platform.radii_of_gyration;
    m.inertia_b = (m.mass * r.cwiseProduct(r)).asDiagonal();
  } else {
    Fail(c, 0, "platform",
         "missing the inertia; expected radii_of_gyration [m] or inertia "
         "[kg m^2]");
  }

  // members
  if (c.members.empty()) {
    Fail(c, 0, "members", "no members; expected at least one member");
  }
  double total_elements = 0.0;
  for (size_t i = 0; i < c.members.size(); ++i) {
    const MemberConfig& mc = c.members[i];
    const std::string key = "members[" + std::to_string(i) + "] ('" +
                            mc.name + "')";
    MemberModel mm;
    mm.name = mc.name;
    mm.group = mc.group;
    auto it = std::find(m.groups.begin(), m.groups.end(), mc.group);
    mm.group_index = static_cast<int>(it - m.groups.begin());
    if (it == m.groups.end()) m.groups.push_back(mc.group);

    const Eigen::Vector3d ab = mc.end_b - mc.end_a;
    mm.length = ab.norm();
    if (!(mm.length > 0.0)) {
      Fail(c, mc.line, key, "end_a and end_b coincide; expected two distinct "
           "end points [m]");
    }
    if (mc.end_a.z() >= 0.0 && mc.end_b.z() >= 0.0) {
      // taken, as HydroDyn takes it: a deck brace or an upper pontoon wets
      // in a crest or a large motion
      m.warnings.push_back(
          Where(c, mc.line) + ": " + key +
          " is dry at rest (end_a z = " + Num(mc.end_a.z()) +
          " m, end_b z = " + Num(mc.end_b.z()) +
          " m, both at or above the still-water level): it carries loads "
          "only where waves or the motion wet it");
    }
    mm.axis_b = ab / mm.length;
    Eigen::Vector3d up;
    if (mc.up) {
      up = *mc.up;
    } else {
      up = std::abs(mm.axis_b.z()) > 0.999 ? Eigen::Vector3d::UnitX()
                                           : Eigen::Vector3d::UnitZ();
    }
    Eigen::Vector3d z_l = up - up.dot(mm.axis_b) * mm.axis_b;
    if (!(z_l.norm() > 1e-6 * up.norm())) {
      Fail(c, mc.line, key + ".up",
           "parallel to the member axis; expected a vector not parallel to "
           "end_b - end_a");
    }
    z_l.normalize();
    mm.e2_b = z_l;
    mm.e1_b = z_l.cross(mm.axis_b);
    if (mc.section == SectionType::kCircular) {
      mm.area = 0.25 * kPi * mc.diameter * mc.diameter;
      mm.drag_width = {mc.diameter, mc.diameter};
      mm.circular = true;
      mm.half_extent = {0.5 * mc.diameter, 0.5 * mc.diameter};
    } else {
      mm.area = mc.width * mc.height;
      mm.drag_width = {mc.height, mc.width};
      mm.circular = false;
      mm.half_extent = {0.5 * mc.width, 0.5 * mc.height};
    }
    const double r_eq = std::sqrt(mm.area / kPi);
    mm.end_volume = 2.0 / 3.0 * kPi * r_eq * r_eq * r_eq;
    mm.end_loads = mc.end_loads;
    if (mc.elements <= 0) {
      // in double first: element_length 1e-9 m overflowed an int and
      // silently made one element
      const double count = std::ceil(mm.length / mc.element_length - 1e-9);
      if (!(count <= kMaxElementsPerMember)) {
        Fail(c, mc.line, key + ".element_length",
             "got " + Num(mc.element_length) + " m, which cuts the " +
                 Num(mm.length) + " m member into " + Num(count) +
                 " elements; expected at most " +
                 Num(kMaxElementsPerMember) + " (element_length >= " +
                 Num(mm.length / kMaxElementsPerMember) + " m)");
      }
      mm.n_elements = std::max(1, static_cast<int>(count));
    } else {
      mm.n_elements = mc.elements;
    }
    total_elements += mm.n_elements;
    if (!(total_elements <= kMaxElements)) {
      Fail(c, mc.line, key + (mc.elements > 0 ? ".elements" : ".element_length"),
           "its " + Num(mm.n_elements) + " elements bring the members to " +
               Num(total_elements) + " elements in all; expected at most " +
               Num(kMaxElements) + " (fewer or longer elements)");
    }
    mm.first_node = static_cast<int>(m.nodes_b.size());
    const Eigen::Vector3d a_b = mc.end_a - m.cog_g;
    mm.p_a_b = a_b;
    mm.p_b_b = mc.end_b - m.cog_g;
    for (int k = 0; k <= mm.n_elements; ++k) {
      m.nodes_b.push_back(a_b + (static_cast<double>(k) / mm.n_elements) * ab);
    }
    if (mc.mac_camy_fuchs) {
      // a vertical circular cylinder in the Morison method
      if (c.method != Method::kMorison) {
        Fail(c, mc.line, key + ".mac_camy_fuchs",
             "true with method: potential; expected it with method: morison "
             "only (the potential method's diffraction comes from the "
             "database)");
      }
      if (mc.section != SectionType::kCircular) {
        Fail(c, mc.line, key + ".mac_camy_fuchs",
             "true for a rectangular section; expected a circular member "
             "(MacCamy-Fuchs is the diffraction of a circular cylinder)");
      }
      constexpr double kMaxTiltDeg = 1.0;
      const double tilt = std::acos(std::min(1.0, std::abs(mm.axis_b.z()))) *
                          180.0 / kPi;
      if (tilt > kMaxTiltDeg) {
        Fail(c, mc.line, key + ".mac_camy_fuchs",
             "true for a member " + Num(tilt) +
                 " deg from vertical; expected a vertical member (within " +
                 Num(kMaxTiltDeg) +
                 " deg: MacCamy-Fuchs is the diffraction of a vertical "
                 "cylinder)");
      }
      int index = -1;
      for (size_t s = 0; s < m.mac_camy_fuchs_seas.size(); ++s) {
        if (m.mac_camy_fuchs_seas[s].diameter == mc.diameter) {
          index = static_cast<int>(s);
        }
      }
      if (index < 0) {
        index = static_cast<int>(m.mac_camy_fuchs_seas.size());
        m.mac_camy_fuchs_seas.push_back({mc.diameter, nullptr, nullptr});
      }
      mm.mac_camy_fuchs_sea = index;
    }
    m.members.push_back(mm);
  }

  // tendons
  int n_auto = 0;
  for (size_t i = 0; i < c.tendons.size(); ++i) {
    const TendonConfig& tc = c.tendons[i];
    const std::string key = "tendons[" + std::to_string(i) + "] ('" + tc.name + "')";
    TendonModel t;
    t.name = tc.name;
    t.fairlead_b = tc.fairlead - m.cog_g;
    t.anchor_g = tc.anchor;
    t.rest_length = (tc.fairlead - tc.anchor).norm();
    if (!(t.rest_length > 0.0)) {
      Fail(c, tc.line, key, "fairlead and anchor coincide; expected a tendon "
           "of positive length [m]");
    }
    if (tc.stiffness) {
      t.stiffness = *tc.stiffness;
    } else if (tc.ea) {
      t.stiffness = *tc.ea / t.rest_length;
    } else {
      Fail(c, tc.line, key, "missing the axial stiffness; expected stiffness "
           "[N/m] or ea [N]");
    }
    t.pretension = tc.pretension;
    if (tc.pretension_auto) ++n_auto;
    m.tendons.push_back(t);
  }
  m.pretension_auto = n_auto > 0;

  m.stiffness = c.restoring.stiffness;
  m.constant_force = c.restoring.constant_force;

  // time stepping
  const SimulationConfig& s = c.simulation;
  m.time_step = s.time_step;
  m.duration = s.duration;
  if (!(s.time_step > 0.0) || !(s.duration > 0.0)) {
    Fail(c, 0, "simulation", "duration and time_step must be positive; got "
         "duration " + Num(s.duration) + " s, time_step " + Num(s.time_step) +
         " s");
  }
  // in double first: more than 2^31 steps overflowed into a negative count
  const double steps = std::ceil(s.duration / s.time_step - 1e-9);
  if (!(steps <= kMaxSteps)) {
    Fail(c, 0, "simulation.time_step",
         "duration " + Num(s.duration) + " s at time_step " + Num(s.time_step) +
             " s is " + Num(steps) + " steps; expected at most " +
             Num(kMaxSteps) + " (a longer time_step, or a shorter duration)");
  }
  m.n_steps = static_cast<int>(steps);
  m.output_every =
      s.output_step > 0.0
          ? std::max(1, static_cast<int>(std::lround(s.output_step / s.time_step)))
          : 1;
  const double omega_max = m.waves->MaxOmega();
  if (omega_max > 0.0) {
    // RK4 needs ~10 steps per period of the fastest forcing for a phase and
    // amplitude error of the order of 1e-3 per cycle.
    const double t_min = 2.0 * kPi / omega_max;
    if (s.time_step > t_min / 10.0) {
      Fail(c, 0, "simulation.time_step",
           "too large for the shortest wave period in the sea; got " +
               Num(s.time_step) + " s, expected at most T_min / 10 = " +
               Num(t_min / 10.0) + " s (T_min = " + Num(t_min) +
               " s). Reduce time_step, or lower waves.omega_max for an "
               "irregular sea");
    }
  }
  if (m.measured_sea && s.duration > m.measured_info.window * (1.0 + 1e-9)) {
    Fail(c, c.waves.line, "simulation.duration",
         "longer than the measured window: got " + Num(s.duration) +
             " s, expected at most " + Num(m.measured_info.window) +
             " s (the record's window, after which the decomposed sea "
             "repeats): shorten the simulation or widen waves.window");
  }
  if (m.irregular_sea && m.irregular_info.repetition_period < s.duration) {
    m.warnings.push_back(
        "waves: the band width " + Num(m.irregular_info.delta_omega) +
        " rad/s gives a nominal repetition period of " +
        Num(m.irregular_info.repetition_period) + " s, shorter than the " +
        Num(s.duration) + " s simulated; the random frequency offsets inside "
        "the bands break an exact repeat, but more components "
        "(waves.n_components) make the record truly non-repeating");
  }
  m.probes = s.probes;
  m.limits.max_translation =
      s.max_translation > 0.0 ? s.max_translation : m.sea.depth;
  m.limits.max_angle = s.max_angle_rad;

  // potential method: database, kernel, diffraction force
  BuildPotentialModel(&m);

  // conventions: HydroDyn's axes at rest; its still-water hydrostatics from
  // a calm copy of the members with hydrofit's own conventions (their exact
  // pressure over the part below z = 0 at the displaced position)
  m.undisplaced_axes = c.conventions.undisplaced_axes;
  if (c.conventions.still_water_hydrostatics) {
    if (m.potential.linear_hydrostatics) {
      Fail(c, c.conventions.line, "conventions.hydrostatics",
           "still_water with potential.hydrostatics: database; expected one "
           "of them (the database's linear hydrostatics leaves the members "
           "no pressure to integrate)");
    }
    Model calm = CalmWaterCopy(m);
    calm.potential = PotentialModel();
    calm.undisplaced_axes = false;
    calm.still_water = nullptr;
    calm.mac_camy_fuchs_seas.clear();
    // each member a closed body, as HydroDyn's member hydrostatics takes
    // it: faces that meet cancel, and a face tilted against its neighbour
    // (rounded end points) adds no horizontal force
    for (MemberModel& mm : calm.members) {
      mm.mac_camy_fuchs_sea = -1;
      mm.end_loads = {true, true};
    }
    m.still_water = std::make_shared<const Model>(std::move(calm));
  }

  // pretension "auto": the tendons share the vertical imbalance at rest
  if (m.pretension_auto) {
    for (TendonModel& t : m.tendons) t.pretension = 0.0;
    const Vector6d f = StaticImbalance(m);
    if (!(f(2) > 0.0)) {
      Fail(c, c.tendons.front().line, "tendons[*].pretension",
           "'auto' needs buoyancy above weight at rest; got a net vertical "
           "force of " + Num(f(2)) + " N without tendons, expected > 0 (the "
           "platform would sink onto slack tendons)");
    }
    double vertical = 0.0;  // sum of the tendons' vertical unit components
    for (const TendonModel& t : m.tendons) {
      vertical += (t.fairlead_b + m.cog_g - t.anchor_g).z() / t.rest_length;
    }
    for (TendonModel& t : m.tendons) t.pretension = f(2) / vertical;
  }

  // the time step against the model's own fastest dynamics: RK4 is unstable
  // for w dt > 2.83 (dt > 0.45 T) and loses accuracy well before
  m.natural_periods = ComputeNaturalPeriods(m);
  double t_fast = 0.0;
  std::string which;
  static const char* kDof[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
  for (int i = 0; i < 6; ++i) {
    const double t_i = m.natural_periods.uncoupled(i);
    if (t_i > 0.0 && (t_fast == 0.0 || t_i < t_fast)) {
      t_fast = t_i;
      which = std::string(kDof[i]) + " natural period";
    }
  }
  for (double t_i : m.natural_periods.coupled) {
    if (t_i > 0.0 && t_i < t_fast) {
      t_fast = t_i;
      which = "shortest coupled natural period";
    }
  }
  for (int i = 0; i < 6; ++i) {
    if (m.natural_periods.stiffness(i, i) < 0.0 && !m.restrained[i]) {
      m.warnings.push_back(
          std::string("the ") + kDof[i] + " stiffness at rest is negative (" +
          Num(m.natural_periods.stiffness(i, i)) +
          "): the rest position is statically unstable in " + kDof[i] +
          " (check restoring.stiffness_matrix, the CG height and the "
          "tendons)");
    }
  }
  if (t_fast > 0.0) {
    if (s.time_step > t_fast / 4.0) {
      Fail(c, 0, "simulation.time_step",
           "too large for the model's " + which + " of " + Num(t_fast) +
               " s (RK4 is unstable above 0.45 T and inaccurate well before); "
               "got " + Num(s.time_step) + " s, expected at most T / 4 = " +
               Num(t_fast / 4.0) + " s, better T / 20 = " +
               Num(t_fast / 20.0) + " s");
    } else if (s.time_step > t_fast / 10.0) {
      m.warnings.push_back(
          "simulation.time_step = " + Num(s.time_step) + " s is more than a "
          "tenth of the " + which + " (" + Num(t_fast) + " s): RK4 damps and "
          "shifts that mode noticeably; T / 20 = " + Num(t_fast / 20.0) +
          " s is safer");
    }
  }
  const int n_components =
      static_cast<int>(m.linear_waves->components().size());
  if (n_components > 0 &&
      (s.kinematics == KinematicsMethod::kPrecomputed ||
       (s.kinematics == KinematicsMethod::kAuto &&
        n_components >= kPrecomputeFromComponents))) {
    m.waves = MakePrecomputedSea(m);
  }
  // the MacCamy-Fuchs members' seas: served as the model's (the same
  // lattice when it is precomputed)
  const auto* precomputed =
      dynamic_cast<const PrecomputedWaveField*>(m.waves.get());
  for (DiffractedSea& ds : m.mac_camy_fuchs_seas) {
    std::vector<std::complex<double>> factors;
    for (const WaveComponent& wc : m.linear_waves->components()) {
      factors.push_back(MacCamyFuchsFactor(0.5 * wc.k * ds.diameter));
    }
    ds.direct = m.linear_waves->WithHorizontalAccelerationFactors(
        std::move(factors));
    ds.field = precomputed != nullptr
                   ? std::shared_ptr<const WaveField>(
                         std::make_shared<PrecomputedWaveField>(
                             ds.direct, precomputed->grid()))
                   : std::shared_ptr<const WaveField>(ds.direct);
  }
  return m;
}

}  // namespace hydrofit
