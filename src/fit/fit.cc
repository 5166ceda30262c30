// The identification layer: parameters into the model, simulated channels at
// record times, the Ceres problem and the uncertainty of its solution.

#include "hydrofit/fit.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>
#include <mutex>
#include <random>
#include <sstream>
#include <thread>
#include <chrono>
#include <functional>

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <ceres/ceres.h>
#include <ceres/dynamic_autodiff_cost_function.h>
#include <ceres/dynamic_numeric_diff_cost_function.h>
#include <ceres/evaluation_callback.h>
#include <glog/logging.h>

#include "hydrofit/errors.h"
#include "io/json.h"
#include "util/format.h"

namespace hydrofit {

std::vector<double> ParameterScales(const std::vector<FitParameter>& parameters) {
  std::vector<double> s;
  for (const FitParameter& p : parameters) {
    double v = p.scale > 0.0 ? p.scale : std::abs(p.start);
    if (!(v > 0.0)) v = 1.0;
    s.push_back(v);
  }
  return s;
}


namespace {

bool AppliesTo(const FitParameter& p, int record) {
  return p.records.empty() ||
         std::find(p.records.begin(), p.records.end(), record) !=
             p.records.end();
}

template <typename T>
T QuantityValue(const Model& model, const StepRecord<T>& r,
                const QuantitySpec& q) {
  static const char* kNames[] = {"surge", "sway", "heave", "roll", "pitch",
                                 "yaw"};
  for (int i = 0; i < 6; ++i) {
    if (q.name == kNames[i]) {
      return i < 3 ? r.state(kPos + i) - model.cog_g(i) : r.state(kAngle + i - 3);
    }
    if (q.name == std::string(kNames[i]) + "_vel" && i < 3) {
      return r.state(kVel + i);
    }
  }
  for (int i = 0; i < 3; ++i) {
    if (q.name == std::string(kNames[i]) + "_acc") return r.details.acceleration(i);
  }
  if (q.name == "accelerometer") {
    const Matrix3<T> rot_t =
        RotationMatrix<T>(r.state.template segment<3>(kAngle)).transpose();
    const Vector3<T> omega_b = r.state.template segment<3>(kOmega);
    const Vector3<T> alpha_b = r.details.acceleration.template tail<3>();
    const Vector3<T> rb = q.point_b.cast<T>();
    Vector3<T> a_b = rot_t * Vector3<T>(r.details.acceleration.template head<3>()) +
                     alpha_b.cross(rb) + omega_b.cross(omega_b.cross(rb));
    if (q.gravity) {
      const Vector3<T> up(T(0.0), T(0.0), T(model.sea.gravity));
      a_b += rot_t * up - up;
    }
    return q.axis_b.cast<T>().dot(a_b);
  }
  if (q.name == "tendon_tension") {
    CHECK_GE(q.tendon, 0);
    CHECK_LT(q.tendon, static_cast<int>(r.details.tendon_tension.size()));
    return r.details.tendon_tension[q.tendon];
  }
  if (q.name == "load") {
    CHECK_GE(q.load_kind, 0);
    CHECK_LT(q.load_kind, static_cast<int>(kNumLoadKinds));
    CHECK_GE(q.component, 0);
    CHECK_LT(q.component, 6);
    return r.details.loads[q.load_kind](q.component);
  }
  LOG(FATAL) << "unknown quantity " << q.name;
  return T(0.0);
}

// The residual of one record as a Ceres functor over all parameter blocks
// (one scalar each, scaled: value = x * scale).
// A robust loss applied residual by residual: r -> sign(r) sqrt(rho(r^2)),
// so that the sum of squares is sum rho(r^2) (Ceres' LossFunction would act
// on a whole record's squared norm instead). rho(s) = s near 0, so the
// transform is smooth there. Huber: rho = s for s <= a^2, 2 a sqrt(s) - a^2
// beyond; Cauchy: rho = a^2 log(1 + s / a^2).
struct RobustTransform {
  std::string loss = "none";
  double scale = 1.0;
  template <typename T>
  T operator()(const T& r) const {
    using std::log;
    using std::sqrt;
    if (loss == "none") return r;
    const T s = r * r;
    const double a2 = scale * scale;
    T rho;
    if (loss == "huber") {
      rho = Value(s) <= a2 ? s : T(2.0 * scale) * sqrt(s) - a2;
    } else {
      rho = a2 * log(1.0 + s / a2);
    }
    const T out = sqrt(rho + 1e-300);
    return Value(r) >= 0.0 ? out : T(-out);
  }
};

// Progress inside a solver iteration: a line on stderr at most every 5 s
// (the first after 5 s) naming the record being simulated and how far, so
// that a long iteration does not look hung. Shared by the records' residuals
// (which may run on several threads).
class EvaluationTicker {
 public:
  EvaluationTicker() : start_(Clock::now()), last_ms_(0) {}
  void Tick(const std::string& record, const char* what, double t,
            double duration) {
    const long long now = std::chrono::duration_cast<std::chrono::milliseconds>(
                              Clock::now() - start_)
                              .count();
    long long last = last_ms_.load();
    if (now - last < 5000) return;
    if (!last_ms_.compare_exchange_strong(last, now)) return;
    std::fprintf(stderr, "fit:   ... record '%s' (%s): t = %.0f of %.0f s\n",
                 record.c_str(), what, t, duration);
  }

 private:
  using Clock = std::chrono::steady_clock;
  Clock::time_point start_;
  std::atomic<long long> last_ms_;
};

class RecordResidual {
 public:
  RecordResidual(const FitRecord* record, int index,
                 const std::vector<FitParameter>* parameters,
                 std::vector<double> scales, RobustTransform robust = {},
                 EvaluationTicker* ticker = nullptr)
      : record_(record),
        index_(index),
        parameters_(parameters),
        scales_(std::move(scales)),
        robust_(std::move(robust)),
        ticker_(ticker) {}

  int NumResiduals() const { return NumRecordResiduals(*record_); }

  template <typename T>
  bool operator()(T const* const* x, T* residuals) const {
    const size_t n = parameters_->size();
    std::vector<T> values(n);
    for (size_t i = 0; i < n; ++i) values[i] = x[i][0] * scales_[i];
    const Model& model = *record_->model;
    Parameters<T> p = Parameters<T>::FromModel(model);
    ApplyFitParameters(model, *parameters_, values, index_, &p);
    std::vector<std::vector<T>> sim;
    const T shift = RecordTimeShift(*parameters_, values, index_);
    const char* what = kIsJet<T> ? "values and derivatives" : "values";
    const double duration = model.n_steps * model.time_step;
    const std::function<void(double)> progress = [&](double t) {
      ticker_->Tick(record_->name, what, t, duration);
    };
    try {
      SimulateChannels(model, p, record_->channels, &sim, shift,
                       ticker_ != nullptr ? &progress : nullptr);
    } catch (const DivergenceError& e) {
      if (!diverged_logged_.exchange(true)) {
        std::fprintf(stderr,
                     "fit: record '%s': the simulation diverged at trial "
                     "parameters; the solver will step back (%s). Shown "
                     "once.\n",
                     record_->name.c_str(), e.what());
      }
      return false;
    }
    std::vector<T> r;
    RecordResiduals(*record_, sim, &r);
    for (size_t k = 0; k < r.size(); ++k) {
      residuals[k] = robust_(r[k]);
      if (!std::isfinite(Value(residuals[k]))) return false;
    }
    return true;
  }

 private:
  const FitRecord* record_;
  int index_;
  const std::vector<FitParameter>* parameters_;
  std::vector<double> scales_;
  RobustTransform robust_;
  EvaluationTicker* ticker_;
  mutable std::atomic<bool> diverged_logged_{false};
};

// (x - mean) / std in solver units.
struct PriorResidual {
  double mean, std, scale;
  template <typename T>
  bool operator()(const T* x, T* r) const {
    r[0] = (x[0] * scale - mean) / std;
    return true;
  }
};

std::vector<double> Scales(const std::vector<FitParameter>& parameters) {
  return ParameterScales(parameters);
}

// The last evaluation of a record, kept by its exact parameter values. Each
// evaluation is a whole simulation, and Ceres' Levenberg-Marquardt with
// bounds asks for the same point up to three times: its projected line
// search (values and, for the cubic interpolation, the Jacobian), the
// candidate's cost (values), and, the step accepted, the Jacobian; the
// uncertainty then wants the Jacobian at the solution once more. A repeat is
// answered from here, bit for bit what the simulation would give.
class CachingCostFunction final : public ceres::CostFunction {
 public:
  explicit CachingCostFunction(ceres::CostFunction* inner) : inner_(inner) {
    set_num_residuals(inner->num_residuals());
    *mutable_parameter_block_sizes() = inner->parameter_block_sizes();
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const std::vector<int32_t>& sizes = parameter_block_sizes();
    bool want_jacobian = false;
    if (jacobians != nullptr) {
      for (size_t i = 0; i < sizes.size(); ++i) {
        if (jacobians[i] != nullptr) want_jacobian = true;
      }
    }
    return Lookup(parameters, want_jacobian, residuals, jacobians);
  }

  /// Evaluates at `parameters` into the cache (every block's Jacobian when
  /// `jacobian`), so that the solver's Evaluate there is a hit.
  void Prefetch(double const* const* parameters, bool jacobian) const {
    Lookup(parameters, jacobian, nullptr, nullptr);
  }

  /// Puts an evaluation made elsewhere (another rank's) into the cache:
  /// the residuals and, when given (one block after another, m values
  /// each), every block's Jacobian.
  void Store(double const* const* parameters, const double* residuals,
             const double* jacobian) const {
    const std::vector<int32_t>& sizes = parameter_block_sizes();
    const size_t m = static_cast<size_t>(num_residuals());
    std::lock_guard<std::mutex> lock(mutex_);
    x_.clear();
    for (size_t i = 0; i < sizes.size(); ++i) {
      x_.insert(x_.end(), parameters[i], parameters[i] + sizes[i]);
    }
    residuals_.assign(residuals, residuals + m);
    has_jacobian_ = jacobian != nullptr;
    if (has_jacobian_) {
      jacobian_.resize(sizes.size());
      size_t at = 0;
      for (size_t i = 0; i < sizes.size(); ++i) {
        const size_t k = m * static_cast<size_t>(sizes[i]);
        jacobian_[i].assign(jacobian + at, jacobian + at + k);
        at += k;
      }
    }
    valid_ = true;
  }

  int hits() const { return hits_; }
  int misses() const { return misses_; }

 private:
  // The cached evaluation at `parameters` (made on a miss), copied out to
  // residuals and the requested jacobians when they are given.
  bool Lookup(double const* const* parameters, bool want_jacobian,
              double* residuals, double** jacobians) const {
    const std::vector<int32_t>& sizes = parameter_block_sizes();
    const int m = num_residuals();
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<double> x;
    for (size_t i = 0; i < sizes.size(); ++i) {
      x.insert(x.end(), parameters[i], parameters[i] + sizes[i]);
    }
    const bool hit = valid_ && x == x_ && (!want_jacobian || has_jacobian_);
    if (!hit) {
      residuals_.resize(m);
      std::vector<double*> blocks;
      if (want_jacobian) {
        // every block's, so that a later request for any of them is a hit
        jacobian_.resize(sizes.size());
        for (size_t i = 0; i < sizes.size(); ++i) {
          jacobian_[i].resize(static_cast<size_t>(m) * sizes[i]);
          blocks.push_back(jacobian_[i].data());
        }
      }
      valid_ = false;
      if (!inner_->Evaluate(parameters, residuals_.data(),
                            want_jacobian ? blocks.data() : nullptr)) {
        return false;  // not kept: a failed point is not asked again
      }
      x_ = std::move(x);
      valid_ = true;
      has_jacobian_ = want_jacobian;
    }
    if (residuals == nullptr) return true;  // a prefetch
    std::copy(residuals_.begin(), residuals_.end(), residuals);
    if (want_jacobian && jacobians != nullptr) {
      for (size_t i = 0; i < sizes.size(); ++i) {
        if (jacobians[i] != nullptr) {
          std::copy(jacobian_[i].begin(), jacobian_[i].end(), jacobians[i]);
        }
      }
    }
    ++(hit ? hits_ : misses_);
    return true;
  }

  std::unique_ptr<ceres::CostFunction> inner_;
  mutable std::mutex mutex_;
  mutable bool valid_ = false;
  mutable bool has_jacobian_ = false;
  mutable std::vector<double> x_;
  mutable std::vector<double> residuals_;
  mutable std::vector<std::vector<double>> jacobian_;
  mutable int hits_ = 0;
  mutable int misses_ = 0;
};

// The records' simulations on several threads, deterministically: before
// each of the solver's evaluations (Ceres' EvaluationCallback, called with
// the point in the parameter blocks), every record's cost is evaluated into
// its cache, the records shared out among `threads` threads; the solver,
// on one thread, then reads the caches and sums the cost and gradient in
// the records' order. So a fit on any number of threads is a serial fit to
// the last bit (Ceres' own threads sum per thread, in whichever order the
// blocks fell to them). An evaluation that fails (a divergence) is not
// kept, so the solver's own call meets it again and steps back as it would
// serially.
class ParallelRecords final : public ceres::EvaluationCallback {
 public:
  ParallelRecords(const std::vector<double*>& blocks, int threads)
      : blocks_(blocks.begin(), blocks.end()), threads_(threads) {}
  void Add(const CachingCostFunction* cost) { costs_.push_back(cost); }
  long received() const { return received_; }
  /// Shares the records among the ranks of `ranks` too: `request(x,
  /// jacobian)` is the message that asks the others for their records.
  void ShareAmong(FitRanks* ranks,
                  std::function<std::string(const std::vector<double>&, bool)>
                      request) {
    ranks_ = ranks != nullptr && ranks->size() > 1 ? ranks : nullptr;
    request_ = std::move(request);
  }

  void PrepareForEvaluation(bool jacobians, bool new_point) override {
    const int size = ranks_ != nullptr ? ranks_->size() : 1;
    if (ranks_ != nullptr) {
      std::vector<double> x;
      for (const double* b : blocks_) x.push_back(*b);
      ranks_->Broadcast(request_(x, jacobians));
    }
    // this rank's records (all of them without ranks)
    std::vector<size_t> own;
    for (size_t r = 0; r < costs_.size(); ++r) {
      if (r % static_cast<size_t>(size) == 0) own.push_back(r);
    }
    const size_t workers =
        std::min(own.size(), static_cast<size_t>(std::max(threads_, 1)));
    if (workers >= 2 || ranks_ != nullptr) {
      std::atomic<size_t> next{0};
      std::mutex mutex;
      std::exception_ptr error;
      auto work = [&]() {
        for (size_t k; (k = next.fetch_add(1)) < own.size();) {
          try {
            costs_[own[k]]->Prefetch(blocks_.data(), jacobians);
          } catch (...) {
            std::lock_guard<std::mutex> lock(mutex);
            if (!error) error = std::current_exception();
          }
        }
      };
      std::vector<std::thread> pool;
      for (size_t t = 1; t < workers; ++t) pool.emplace_back(work);
      work();
      for (std::thread& t : pool) t.join();
      // the others' records, as they come (a failed one is left for the
      // solver's own call, which meets the failure again)
      if (ranks_ != nullptr) {
        for (size_t k = own.size(); k < costs_.size(); ++k) {
          const std::string bytes = ranks_->ReceiveAny();
          std::int64_t r = -1;
          double ok = 0.0;
          CHECK_GE(bytes.size(), 16u);
          std::memcpy(&r, bytes.data(), 8);
          std::memcpy(&ok, bytes.data() + 8, 8);
          CHECK(r >= 0 && static_cast<size_t>(r) < costs_.size());
          if (ok == 0.0) continue;
          const size_t m =
              static_cast<size_t>(costs_[r]->num_residuals());
          const size_t doubles = (bytes.size() - 16) / sizeof(double);
          CHECK(doubles == m || doubles == m * (1 + blocks_.size()));
          std::vector<double> copy(doubles);
          std::memcpy(copy.data(), bytes.data() + 16, doubles * sizeof(double));
          costs_[r]->Store(blocks_.data(), copy.data(),
                           doubles > m ? copy.data() + m : nullptr);
          ++received_;
        }
      }
      if (error) std::rethrow_exception(error);
    }
  }

 private:
  std::vector<const double*> blocks_;
  int threads_;
  std::vector<const CachingCostFunction*> costs_;
  FitRanks* ranks_ = nullptr;
  std::function<std::string(const std::vector<double>&, bool)> request_;
  long received_ = 0;  // results from the other ranks
};

ceres::CostFunction* MakeCost(const FitRecord* record, int index,
                              const std::vector<FitParameter>* parameters,
                              const std::vector<double>& scales, bool numeric,
                              RobustTransform robust = {},
                              EvaluationTicker* ticker = nullptr) {
  auto* functor = new RecordResidual(record, index, parameters, scales,
                                     std::move(robust), ticker);
  const int m = functor->NumResiduals();
  if (numeric) {
    auto* cost = new ceres::DynamicNumericDiffCostFunction<RecordResidual,
                                                           ceres::CENTRAL>(
        functor);
    for (size_t i = 0; i < parameters->size(); ++i) cost->AddParameterBlock(1);
    cost->SetNumResiduals(m);
    return cost;
  }
  // the stride: the narrowest compiled Jet with a slot per parameter (8, in
  // several passes, beyond)
  return WithJetWidth(
      static_cast<int>(parameters->size()),
      [&](auto width) -> ceres::CostFunction* {
        auto* cost = new ceres::DynamicAutoDiffCostFunction<
            RecordResidual, decltype(width)::value>(functor);
        for (size_t i = 0; i < parameters->size(); ++i) {
          cost->AddParameterBlock(1);
        }
        cost->SetNumResiduals(m);
        return cost;
      });
}

// Prints each iteration (numbered across the solver's rounds), honours a
// stop request, and watches the bounds: a free parameter that has rested on
// one of its bounds for kHeldAfter successful iterations in a row ends the
// round, so that the next round holds it there (see Fit).
class ProgressCallback : public ceres::IterationCallback {
 public:
  static constexpr int kHeldAfter = 3;

  ProgressCallback(bool print,
                   const std::function<void(int, double)>& on_iteration,
                   const std::atomic<bool>* stop,
                   const std::vector<double>* x,
                   const std::vector<double>* lower,
                   const std::vector<double>* upper)
      : print_(print),
        on_iteration_(on_iteration),
        stop_(stop),
        x_(x),
        lower_(lower),
        upper_(upper),
        streak_(x->size(), 0) {}
  bool stopped() const { return stopped_; }

  // Before a round: its first iteration's number, and which parameters the
  // round holds (they are not watched).
  void StartRound(int first_iteration, const std::vector<bool>& held) {
    offset_ = first_iteration;
    held_ = held;
    std::fill(streak_.begin(), streak_.end(), 0);
    to_hold_.clear();
  }
  // The parameters that ended the round by resting on a bound.
  const std::vector<int>& to_hold() const { return to_hold_; }

  ceres::CallbackReturnType operator()(
      const ceres::IterationSummary& s) override {
    if (stop_ != nullptr && stop_->load()) {
      stopped_ = true;
      return ceres::SOLVER_TERMINATE_SUCCESSFULLY;
    }
    if (s.iteration > 0 || offset_ == 0) {
      if (print_) {
        std::fprintf(stderr,
                     "fit: iteration %3d  cost %.6e  |gradient| %.3e  |step| "
                     "%.3e  %s\n",
                     s.iteration + offset_, s.cost, s.gradient_max_norm,
                     s.step_norm,
                     s.step_is_successful ? "" : "(step rejected)");
      }
      if (on_iteration_) on_iteration_(s.iteration + offset_, s.cost);
    }
    if (s.iteration == 0 || !s.step_is_successful) return ceres::SOLVER_CONTINUE;
    for (size_t i = 0; i < x_->size(); ++i) {
      if (held_[i]) continue;
      const double v = (*x_)[i];
      const bool on_bound = v == (*lower_)[i] || v == (*upper_)[i];
      streak_[i] = on_bound ? streak_[i] + 1 : 0;
      if (streak_[i] >= kHeldAfter) to_hold_.push_back(static_cast<int>(i));
    }
    return to_hold_.empty() ? ceres::SOLVER_CONTINUE
                            : ceres::SOLVER_TERMINATE_SUCCESSFULLY;
  }

 private:
  bool print_;
  std::function<void(int, double)> on_iteration_;
  const std::atomic<bool>* stop_;
  const std::vector<double>* x_;
  const std::vector<double>* lower_;
  const std::vector<double>* upper_;
  std::vector<int> streak_;
  std::vector<bool> held_;
  std::vector<int> to_hold_;
  int offset_ = 0;
  bool stopped_ = false;
};

std::string Num(double x) { return util::Num(x, 4); }

}  // namespace

template <typename T>
void ApplyFitParameters(const Model& model,
                        const std::vector<FitParameter>& parameters,
                        const std::vector<T>& values, int record,
                        Parameters<T>* p) {
  for (size_t k = 0; k < parameters.size(); ++k) {
    const FitParameter& f = parameters[k];
    if (!AppliesTo(f, record)) continue;
    const T& v = values[k];
    switch (f.kind) {
      case FitParameterKind::kDrag:
      case FitParameterKind::kAddedMass:
        for (size_t i = 0; i < model.members.size(); ++i) {
          if (model.members[i].group != f.group) continue;
          auto& c = f.kind == FitParameterKind::kDrag ? p->cd[i] : p->ca[i];
          if (f.direction < 0 || f.direction == 0) c[0] = v;
          if (f.direction < 0 || f.direction == 1) c[1] = v;
        }
        break;
      case FitParameterKind::kLinearDamping:
        p->linear_damping(f.row, f.col) = v;
        break;
      case FitParameterKind::kQuadraticDamping:
        p->quadratic_damping(f.row, f.col) = v;
        break;
      case FitParameterKind::kCurrentSpeed:
        p->current_speed = v;
        break;
      case FitParameterKind::kCurrentDirection:
        p->current_direction = v;
        break;
      case FitParameterKind::kTauMax:
        p->tau_max = v;
        break;
      case FitParameterKind::kAddedMassScale:
        for (int i = 0; i < 6; ++i) {
          if (f.row < 0 || f.row == i) p->added_mass_scale(i) = v;
        }
        break;
      case FitParameterKind::kInitialDisplacement:
        p->initial_displacement(f.row) = v;
        break;
      case FitParameterKind::kTimeShift:
        break;  // applied to the record times (RecordTimeShift)
    }
  }
}

template <typename T>
void SimulateChannels(const Model& model, const Parameters<T>& p,
                      const std::vector<RecordChannel>& channels,
                      std::vector<std::vector<T>>* simulated,
                      const T& time_shift,
                      const std::function<void(double)>* progress) {
  std::vector<double> times;
  std::vector<std::vector<T>> samples(channels.size());
  Simulator<T> sim(model, p);
  sim.Run(
      [&](const StepRecord<T>& r) {
        times.push_back(r.time);
        for (size_t c = 0; c < channels.size(); ++c) {
          samples[c].push_back(QuantityValue(model, r, channels[c].quantity));
        }
      },
      progress != nullptr ? *progress : std::function<void(double)>());
  simulated->assign(channels.size(), {});
  for (size_t c = 0; c < channels.size(); ++c) {
    std::vector<T>& out = (*simulated)[c];
    out.reserve(channels[c].time.size());
    for (double t_record : channels[c].time) {
      // the simulation at t + shift, linear between output samples (clamped
      // to the simulated span)
      T t = T(t_record) + time_shift;
      if (Value(t) < times.front()) t = T(times.front());
      if (Value(t) > times.back()) t = T(times.back());
      size_t i = std::upper_bound(times.begin(), times.end(), Value(t)) -
                 times.begin();
      i = std::min(std::max<size_t>(i, 1), times.size() - 1);
      const T f = (t - times[i - 1]) / (times[i] - times[i - 1]);
      out.push_back(samples[c][i - 1] + f * (samples[c][i] - samples[c][i - 1]));
    }
  }
}

template void ApplyFitParameters(const Model&, const std::vector<FitParameter>&,
                                 const std::vector<double>&, int,
                                 Parameters<double>*);
template void SimulateChannels(const Model&, const Parameters<double>&,
                               const std::vector<RecordChannel>&,
                               std::vector<std::vector<double>>*,
                               const double&,
                               const std::function<void(double)>*);
#define HYDROFIT_INSTANTIATE_SIMULATE(N)                                      \
  template void ApplyFitParameters(const Model&,                              \
                                   const std::vector<FitParameter>&,          \
                                   const std::vector<JetN<N>>&, int,          \
                                   Parameters<JetN<N>>*);                     \
  template void SimulateChannels(const Model&, const Parameters<JetN<N>>&,    \
                                 const std::vector<RecordChannel>&,           \
                                 std::vector<std::vector<JetN<N>>>*,          \
                                 const JetN<N>&,                              \
                                 const std::function<void(double)>*);
HYDROFIT_FOR_EACH_JET_WIDTH(HYDROFIT_INSTANTIATE_SIMULATE)
#undef HYDROFIT_INSTANTIATE_SIMULATE

namespace {

// Band powers of a uniformly sampled signal: Hann-tapered periodogram
// summed over the DFT bins inside each band (mean removed). Constant factors
// are left out: they cancel in the residuals.
template <typename T>
std::vector<T> BandPowers(const std::vector<double>& time,
                          const std::vector<T>& x,
                          const std::vector<std::pair<double, double>>& bands) {
  using std::cos;
  const size_t n = x.size();
  T mean = T(0.0);
  for (const T& v : x) mean += v;
  mean /= static_cast<double>(n);
  const double dt = (time.back() - time.front()) / (n - 1);
  const double pi = 3.14159265358979323846;
  std::vector<double> taper(n);
  for (size_t i = 0; i < n; ++i) {
    taper[i] = 0.5 * (1.0 - std::cos(2.0 * pi * i / (n - 1)));
  }
  std::vector<T> out;
  for (const auto& [lo, hi] : bands) {
    T power = T(0.0);
    const int k0 = std::max(1, static_cast<int>(std::ceil(lo * n * dt / (2 * pi))));
    for (int k = k0;; ++k) {
      const double w = 2.0 * pi * k / (n * dt);
      if (w >= hi || k > static_cast<int>(n / 2)) break;
      if (w < lo) continue;
      T re = T(0.0), im = T(0.0);
      for (size_t i = 0; i < n; ++i) {
        const double phase = w * (time[i] - time.front());
        const double c = taper[i] * std::cos(phase);
        const double s = taper[i] * std::sin(phase);
        const T v = x[i] - mean;
        re += c * v;
        im -= s * v;
      }
      power += re * re + im * im;
    }
    out.push_back(power);
  }
  return out;
}

}  // namespace

int NumRecordResiduals(const FitRecord& record) {
  int m = 0;
  for (const RecordChannel& c : record.channels) {
    switch (record.kind) {
      case FitResidualKind::kTimeSeries:
        m += static_cast<int>(c.time.size());
        break;
      case FitResidualKind::kSpectrum:
        m += static_cast<int>(record.bands.size());
        break;
      case FitResidualKind::kStatistics:
        m += static_cast<int>(record.statistics.size());
        break;
    }
  }
  return m;
}

template <typename T>
void RecordResiduals(const FitRecord& record,
                     const std::vector<std::vector<T>>& sim,
                     std::vector<T>* residuals) {
  using std::log;
  using std::sqrt;
  residuals->clear();
  for (size_t c = 0; c < record.channels.size(); ++c) {
    const RecordChannel& ch = record.channels[c];
    const std::vector<T>& s = sim[c];
    switch (record.kind) {
      case FitResidualKind::kTimeSeries:
        for (size_t i = 0; i < ch.time.size(); ++i) {
          residuals->push_back(ch.weight * (s[i] - ch.value[i]));
        }
        break;
      case FitResidualKind::kSpectrum: {
        const std::vector<T> ps = BandPowers(ch.time, s, record.bands);
        const std::vector<double> pm = BandPowers(ch.time, ch.value, record.bands);
        for (size_t b = 0; b < ps.size(); ++b) {
          residuals->push_back(record.log_spectrum
                                   ? ch.weight * log(ps[b] / pm[b])
                                   : ch.weight * (ps[b] - pm[b]) / pm[b]);
        }
        break;
      }
      case FitResidualKind::kStatistics: {
        auto stats = [](const auto& v, const std::string& what) {
          using V = std::decay_t<decltype(v[0])>;
          V mean = V(0.0);
          for (const auto& x : v) mean += x;
          mean /= static_cast<double>(v.size());
          if (what == "mean") return mean;
          if (what == "std") {
            V var = V(0.0);
            for (const auto& x : v) var += (x - mean) * (x - mean);
            using std::sqrt;
            return V(sqrt(var / static_cast<double>(v.size())));
          }
          size_t best = 0;
          for (size_t i = 1; i < v.size(); ++i) {
            const bool better = what == "max" ? Value(v[i]) > Value(v[best])
                                              : Value(v[i]) < Value(v[best]);
            if (better) best = i;
          }
          return v[best];
        };
        for (const std::string& what : record.statistics) {
          residuals->push_back(ch.weight *
                               (stats(s, what) - stats(ch.value, what)));
        }
        break;
      }
    }
  }
}

template void RecordResiduals(const FitRecord&,
                              const std::vector<std::vector<double>>&,
                              std::vector<double>*);
#define HYDROFIT_INSTANTIATE_RESIDUALS(N)                                     \
  template void RecordResiduals(const FitRecord&,                             \
                                const std::vector<std::vector<JetN<N>>>&,     \
                                std::vector<JetN<N>>*);
HYDROFIT_FOR_EACH_JET_WIDTH(HYDROFIT_INSTANTIATE_RESIDUALS)
#undef HYDROFIT_INSTANTIATE_RESIDUALS

namespace {

// The records' Jacobian (rows: their residuals in turn; columns: the
// parameters, per SI unit) from their cost functions at x, in solver units.
Eigen::MatrixXd JacobianOfCosts(
    const std::vector<const ceres::CostFunction*>& costs,
    const std::vector<double>& x, const std::vector<double>& scales) {
  const size_t n = x.size();
  std::vector<const double*> blocks(n);
  for (size_t i = 0; i < n; ++i) blocks[i] = &x[i];
  int m = 0;
  for (const ceres::CostFunction* cost : costs) m += cost->num_residuals();
  Eigen::MatrixXd jac(m, n);
  int row = 0;
  for (const ceres::CostFunction* cost : costs) {
    const int mr = cost->num_residuals();
    std::vector<double> res(mr);
    std::vector<std::vector<double>> jb(n, std::vector<double>(mr));
    std::vector<double*> jp(n);
    for (size_t i = 0; i < n; ++i) jp[i] = jb[i].data();
    if (!cost->Evaluate(blocks.data(), res.data(), jp.data())) {
      throw DivergenceError("fit: the simulation failed at the solution", 0.0);
    }
    for (size_t i = 0; i < n; ++i) {
      for (int k = 0; k < mr; ++k) jac(row + k, i) = jb[i][k] / scales[i];
    }
    row += mr;
  }
  return jac;
}

}  // namespace

Eigen::MatrixXd FitJacobian(const std::vector<FitRecord>& records,
                            const std::vector<FitParameter>& parameters,
                            const std::vector<double>& values, bool numeric) {
  const std::vector<double> scales = Scales(parameters);
  const size_t n = parameters.size();
  std::vector<double> x(n);
  for (size_t i = 0; i < n; ++i) x[i] = values[i] / scales[i];
  std::vector<std::unique_ptr<ceres::CostFunction>> owned;
  std::vector<const ceres::CostFunction*> costs;
  for (size_t r = 0; r < records.size(); ++r) {
    owned.emplace_back(MakeCost(&records[r], static_cast<int>(r), &parameters,
                                scales, numeric));
    costs.push_back(owned.back().get());
  }
  return JacobianOfCosts(costs, x, scales);
}

namespace {

// Bartlett bandwidth by Andrews' (1991) AR(1) plug-in for a series x:
// L = floor(1.1447 (a n)^(1/3)), a = 4 rho^2 / ((1 - rho)^2 (1 + rho)^2),
// rho its lag-1 coefficient held within +-0.97; at most n / 2.
int AndrewsBandwidth(const Eigen::VectorXd& x) {
  const int n = static_cast<int>(x.size());
  const double lag0 = n > 2 ? x.head(n - 1).squaredNorm() : 0.0;
  if (lag0 <= 0.0) return 0;
  const double rho =
      std::clamp(x.tail(n - 1).dot(x.head(n - 1)) / lag0, -0.97, 0.97);
  const double a = 4.0 * rho * rho /
                   ((1.0 - rho) * (1.0 - rho) * (1.0 + rho) * (1.0 + rho));
  return std::min(static_cast<int>(std::floor(1.1447 * std::cbrt(a * n))),
                  n / 2);
}

// The Bartlett-weighted long-run sum of the columns of u:
// G_0 + sum_{l=1..L} (1 - l / (L + 1)) (G_l + G_l^T), G_l = sum_t u_t u_{t-l}^T.
Eigen::MatrixXd BartlettSum(const Eigen::MatrixXd& u, int band) {
  const int n = static_cast<int>(u.cols());
  Eigen::MatrixXd s = u * u.transpose();
  for (int l = 1; l <= band; ++l) {
    const double w = 1.0 - static_cast<double>(l) / (band + 1);
    const Eigen::MatrixXd gl = u.rightCols(n - l) * u.leftCols(n - l).transpose();
    s += w * (gl + gl.transpose());
  }
  return s;
}

}  // namespace

Eigen::MatrixXd HacCovariance(const Eigen::MatrixXd& jacobian,
                              const Eigen::VectorXd& residuals,
                              const std::vector<std::pair<int, int>>& segments,
                              int* lags) {
  const int n = static_cast<int>(jacobian.cols());
  CHECK_EQ(jacobian.rows(), residuals.size());
  Eigen::MatrixXd s = Eigen::MatrixXd::Zero(n, n);
  int largest = 0;
  for (const auto& [first, size] : segments) {
    if (size <= 0) continue;
    CHECK(first >= 0 && first + size <= jacobian.rows());
    if (size < 3) {
      // scores g_t = J_t^T e_t, one column each
      const Eigen::MatrixXd g =
          jacobian.middleRows(first, size).transpose() *
          residuals.segment(first, size).asDiagonal();
      s += g * g.transpose();
      continue;
    }
    // prewhitening of the residuals by an AR(1), e_t = phi e_{t-1} + v_t
    // (v_1 = e_1), phi their lag-1 coefficient held within +-0.97. Then
    // exactly sum_t J_t e_t = sum_s Jf_s v_s with the filtered Jacobian
    // Jf_s = J_s + phi Jf_{s+1} (zero past the segment's end): the scores
    // h_s = Jf_s v_s carry the AR(1) part of the correlation in Jf, whatever
    // the shape of J, and Newey-West covers only what the AR(1) leaves in
    // v. (Prewhitening the scores J_t e_t by a VAR(1) instead, as Andrews
    // and Monahan do, misreads a Jacobian that oscillates within a few
    // samples, as in a wave record, as correlation: 50 % too large there.)
    const Eigen::VectorXd e = residuals.segment(first, size);
    const double lag0 = e.head(size - 1).squaredNorm();
    const double phi =
        lag0 > 0.0 ? std::clamp(e.tail(size - 1).dot(e.head(size - 1)) / lag0,
                                -0.97, 0.97)
                   : 0.0;
    Eigen::VectorXd v(size);
    v(0) = e(0);
    v.tail(size - 1) = e.tail(size - 1) - phi * e.head(size - 1);
    Eigen::MatrixXd h(n, size);
    Eigen::VectorXd filtered = Eigen::VectorXd::Zero(n);
    for (int t = size - 1; t >= 0; --t) {
      filtered = jacobian.row(first + t).transpose() + phi * filtered;
      h.col(t) = filtered * v(t);
    }
    const int band = AndrewsBandwidth(v);
    largest = std::max(largest, band);
    s += BartlettSum(h, band);
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(jacobian, Eigen::ComputeThinV);
  const Eigen::VectorXd sv = svd.singularValues();
  const double tol = 1e-8 * (sv.size() > 0 ? sv(0) : 0.0);
  Eigen::VectorXd inv_sv2 = Eigen::VectorXd::Zero(sv.size());
  for (int i = 0; i < sv.size(); ++i) {
    if (sv(i) > tol) inv_sv2(i) = 1.0 / (sv(i) * sv(i));
  }
  const Eigen::MatrixXd pinv =
      svd.matrixV() * inv_sv2.asDiagonal() * svd.matrixV().transpose();
  if (lags != nullptr) *lags = largest;
  return pinv * s * pinv;
}

namespace {

// The records with the weights of a solution (FitResult::weights) held:
// no channel estimates its noise any more.
std::vector<FitRecord> WithWeights(
    std::vector<FitRecord> records,
    const std::vector<std::vector<double>>& weights) {
  for (size_t r = 0; r < records.size(); ++r) {
    for (size_t c = 0; c < records[r].channels.size(); ++c) {
      records[r].channels[c].weight = weights[r][c];
      records[r].channels[c].estimate_noise = false;
    }
  }
  return records;
}

// The weighted residuals of record r at `values` (SI): one double run.
std::vector<double> ResidualsAt(const std::vector<FitRecord>& records, int r,
                                const std::vector<FitParameter>& parameters,
                                const std::vector<double>& values) {
  const Model& model = *records[r].model;
  Parameters<double> p = Parameters<double>::FromModel(model);
  ApplyFitParameters(model, parameters, values, r, &p);
  std::vector<std::vector<double>> sim;
  SimulateChannels(model, p, records[r].channels, &sim,
                   RecordTimeShift(parameters, values, r));
  std::vector<double> res;
  RecordResiduals(records[r], sim, &res);
  return res;
}

// One solve with the records' weights as they are (Fit without the noise
// passes). Parameters marked in `fixed` (empty: none) stay at their start
// values (a profile's held parameter).
FitResult FitOnce(const std::vector<FitRecord>& records,
                  const std::vector<FitParameter>& parameters,
                  const FitOptions& options,
                  const std::vector<bool>& fixed = {}) {
  const size_t n = parameters.size();
  auto is_fixed = [&](size_t i) { return i < fixed.size() && fixed[i]; };
  CHECK_GT(n, 0u);
  const std::vector<double> scales = Scales(parameters);
  std::vector<double> x(n);
  for (size_t i = 0; i < n; ++i) x[i] = parameters[i].start / scales[i];

  std::vector<double*> blocks(n);
  for (size_t i = 0; i < n; ++i) blocks[i] = &x[i];
  // the records on options.threads threads, summed in their order
  ParallelRecords parallel(
      blocks, options.threads > 0
                  ? options.threads
                  : static_cast<int>(
                        std::max(1u, std::thread::hardware_concurrency())));
  ceres::Problem::Options problem_options;
  problem_options.evaluation_callback = &parallel;
  ceres::Problem problem(problem_options);
  // the bounds in solver units (+-inf where none)
  std::vector<double> lower(n, -std::numeric_limits<double>::infinity());
  std::vector<double> upper(n, std::numeric_limits<double>::infinity());
  for (size_t i = 0; i < n; ++i) {
    problem.AddParameterBlock(blocks[i], 1);
    if (parameters[i].lower > -1e299) {
      lower[i] = parameters[i].lower / scales[i];
      problem.SetParameterLowerBound(blocks[i], 0, lower[i]);
    }
    if (parameters[i].upper < 1e299) {
      upper[i] = parameters[i].upper / scales[i];
      problem.SetParameterUpperBound(blocks[i], 0, upper[i]);
    }
  }
  int m = 0;
  EvaluationTicker ticker;
  std::vector<const ceres::CostFunction*> record_costs;
  for (size_t r = 0; r < records.size(); ++r) {
    auto* cost = new CachingCostFunction(MakeCost(
        &records[r], static_cast<int>(r), &parameters, scales,
        options.numeric_derivatives,
        RobustTransform{options.loss, options.loss_scale},
        options.progress ? &ticker : nullptr));
    record_costs.push_back(cost);
    parallel.Add(cost);
    m += cost->num_residuals();
    problem.AddResidualBlock(cost, nullptr, blocks);
  }
  for (size_t i = 0; i < n; ++i) {
    const FitParameter& p = parameters[i];
    if (p.prior_mean && p.prior_std) {
      problem.AddResidualBlock(
          new ceres::AutoDiffCostFunction<PriorResidual, 1, 1>(
              new PriorResidual{*p.prior_mean, *p.prior_std, scales[i]}),
          nullptr, blocks[i]);
    }
  }
  // under MPI, what the other ranks need to simulate their records at a
  // point: it, the scales, the records' weights and the loss
  if (options.ranks != nullptr) {
    json::Json weights = json::Json::array();
    for (const FitRecord& r : records) {
      json::Json w = json::Json::array();
      for (const RecordChannel& ch : r.channels) w.push_back(ch.weight);
      weights.push_back(w);
    }
    json::Json base = {{"op", "evaluate"},
                       {"scales", scales},
                       {"weights", weights},
                       {"loss", options.loss},
                       {"loss_scale", options.loss_scale},
                       {"numeric", options.numeric_derivatives},
                       {"records", records.size()}};
    parallel.ShareAmong(options.ranks,
                        [base](const std::vector<double>& at, bool jacobian) {
                          json::Json request = base;
                          request["x"] = at;
                          request["jacobian"] = jacobian;
                          return request.dump();
                        });
  }

  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.function_tolerance = options.function_tolerance;
  so.gradient_tolerance = options.gradient_tolerance;
  so.parameter_tolerance = options.parameter_tolerance;
  so.trust_region_strategy_type =
      options.dogleg ? ceres::DOGLEG : ceres::LEVENBERG_MARQUARDT;
  so.initial_trust_region_radius = options.initial_trust_region_radius;
  // The bounded solver's projected line search: by the cost alone
  // (quadratic interpolation: plain runs, not runs with derivatives as the
  // cubic default asks), its first trial the candidate's run (kept), and at
  // most 4 trials. A few backtracks help where the projected step hardly
  // shrinks with the trust region (fit_joint: 6 iterations with them, 11
  // without); Ceres' default 20 spends a run per trial in vain when no
  // point along the step is better (the flume fit's three rejected steps:
  // 14 s against 9.5 s, the same minimum).
  so.line_search_interpolation_type = ceres::QUADRATIC;
  so.max_num_line_search_step_size_iterations = 4;
  so.minimizer_progress_to_stdout = false;
  so.logging_type = ceres::SILENT;
  ProgressCallback progress(options.progress, options.on_iteration,
                            options.stop, &x, &lower,
                            &upper);
  so.callbacks.push_back(&progress);
  so.update_state_every_iteration = true;
  // one thread: the records run in parallel in `parallel`, before Ceres
  // reads them
  so.num_threads = 1;

  // Rounds of the solver. Ceres projects each step onto the bounds, which
  // converges only linearly once the cost pushes a parameter against its
  // bound: each step's other components are computed as if that parameter
  // could still move (the flume example crawled 45 iterations for 1e-6 of
  // its cost). So a parameter that rests on a bound for a few successful
  // iterations ends the round and is held on it in the next, which solves
  // for the others alone; when a round converges, a held parameter whose
  // gradient points back into the box is freed and the solve goes on. The
  // point reached is the bound-constrained minimum (the Karush-Kuhn-Tucker
  // point) the projected steps approach.
  FitResult out;
  std::vector<bool> held(n, false);
  auto say_held = [&](size_t i) {
    if (!options.progress) return;
    std::fprintf(stderr,
                 "fit: holding %s at its %s bound %s, where the cost presses "
                 "it; solving for the others\n",
                 parameters[i].name.c_str(),
                 x[i] == lower[i] ? "lower" : "upper",
                 Num(x[i] * scales[i]).c_str());
  };
  for (size_t i = 0; i < n; ++i) {
    if (is_fixed(i)) problem.SetParameterBlockConstant(blocks[i]);
  }
  ceres::Solver::Summary summary;
  int used = 0;
  for (int round = 0; round < 2 * static_cast<int>(n) + 2; ++round) {
    so.max_num_iterations = std::max(0, options.max_iterations - used);
    progress.StartRound(used, held);
    ceres::Solve(so, &problem, &summary);
    if (round == 0) out.initial_cost = summary.initial_cost;
    for (const ceres::IterationSummary& it : summary.iterations) {
      if (round > 0 && it.iteration == 0) continue;  // the same point
      FitResult::Iteration h;
      h.iteration = it.iteration + used;
      h.cost = it.cost;
      h.cost_change = it.cost_change;
      h.gradient_max_norm = it.gradient_max_norm;
      h.step_norm = it.step_norm;
      h.trust_region_radius = it.trust_region_radius;
      h.step_is_successful = it.step_is_successful;
      out.history.push_back(h);
    }
    used += std::max(0, static_cast<int>(summary.iterations.size()) - 1);
    if (progress.stopped() || summary.termination_type == ceres::FAILURE ||
        summary.termination_type == ceres::NO_CONVERGENCE) {
      break;
    }
    if (!progress.to_hold().empty()) {
      for (int i : progress.to_hold()) {
        held[i] = true;
        problem.SetParameterBlockConstant(blocks[i]);
        say_held(i);
      }
      continue;
    }
    // The round converged: where it stopped, every parameter on a bound is
    // held if the cost falls outward (its gradient points out of the box)
    // and freed if it falls inward (the projected step can stall there: a
    // step whose every component points out of the box projects to zero).
    // A change of the held set means another round. One run with
    // derivatives, usually the last accepted step's, kept.
    bool any_on_bound = false;
    for (size_t i = 0; i < n; ++i) {
      if (!is_fixed(i) && (x[i] == lower[i] || x[i] == upper[i])) {
        any_on_bound = true;
      }
    }
    if (!any_on_bound) break;
    // (every block variable for the gradient, so that it has n entries)
    for (size_t i = 0; i < n; ++i) {
      if (held[i] || is_fixed(i)) problem.SetParameterBlockVariable(blocks[i]);
    }
    std::vector<double> gradient;
    double cost = 0.0;
    if (!problem.Evaluate(ceres::Problem::EvaluateOptions(), &cost, nullptr,
                          &gradient, nullptr)) {
      throw DivergenceError("fit: the simulation failed at the solution", 0.0);
    }
    for (size_t i = 0; i < n; ++i) {
      if (is_fixed(i)) problem.SetParameterBlockConstant(blocks[i]);
    }
    bool changed = false;
    for (size_t i = 0; i < n; ++i) {
      if (is_fixed(i)) continue;
      const bool on_lower = x[i] == lower[i], on_upper = x[i] == upper[i];
      bool hold = held[i];
      if (on_lower && gradient[i] > 0.0) hold = true;
      if (on_upper && gradient[i] < 0.0) hold = true;
      if ((on_lower && gradient[i] < 0.0) || (on_upper && gradient[i] > 0.0) ||
          !(on_lower || on_upper)) {
        hold = false;
      }
      if (hold != held[i]) {
        changed = true;
        if (hold) {
          say_held(i);
        } else if (options.progress) {
          std::fprintf(stderr,
                       "fit: freeing %s: the cost now falls away from its "
                       "bound\n",
                       parameters[i].name.c_str());
        }
      }
      held[i] = hold;
      if (hold) problem.SetParameterBlockConstant(blocks[i]);
    }
    if (!changed) break;
  }
  for (size_t i = 0; i < n; ++i) {
    if (held[i]) problem.SetParameterBlockVariable(blocks[i]);
  }

  for (size_t i = 0; i < n; ++i) {
    out.names.push_back(parameters[i].name);
    out.start.push_back(parameters[i].start);
    out.value.push_back(x[i] * scales[i]);
    out.at_bound.push_back(x[i] == lower[i] ? -1 : x[i] == upper[i] ? 1 : 0);
  }
  out.termination = ceres::TerminationTypeToString(summary.termination_type) +
                    std::string(": ") + summary.message;
  out.iterations = used;
  out.final_cost = summary.final_cost;
  out.residuals = m;
  out.interrupted = progress.stopped();

  // uncertainty from the data Jacobian at the solution (in solver units)
  // (without a robust loss, the solver's own residuals: the Jacobian at the
  // solution is the one its last accepted step evaluated)
  const Eigen::MatrixXd jac_si =
      options.loss == "none"
          ? JacobianOfCosts(record_costs, x, scales)
          : FitJacobian(records, parameters, out.value,
                        options.numeric_derivatives);
  Eigen::MatrixXd jac = jac_si;
  for (size_t i = 0; i < n; ++i) jac.col(i) *= scales[i];
  double data_cost = 0.0;
  // the data residuals at the solution (solver units, the Jacobian's rows)
  // and their segments: each time-series channel's samples, every other
  // residual alone
  std::vector<double> all_residuals;
  std::vector<std::pair<int, int>> segments;
  {
    // the cost of the data residuals alone (priors excluded)
    std::vector<double> values = out.value;
    for (size_t r = 0; r < records.size(); ++r) {
      const std::vector<double> res =
          ResidualsAt(records, static_cast<int>(r), parameters, values);
      for (double e : res) data_cost += 0.5 * e * e;
      const int first = static_cast<int>(all_residuals.size());
      out.weights.emplace_back();
      out.noise_std.emplace_back();
      for (const RecordChannel& ch : records[r].channels) {
        out.weights.back().push_back(ch.weight);
        out.noise_std.back().push_back(std::numeric_limits<double>::quiet_NaN());
      }
      if (records[r].kind == FitResidualKind::kTimeSeries) {
        int at = first;
        for (size_t c = 0; c < records[r].channels.size(); ++c) {
          const RecordChannel& ch = records[r].channels[c];
          const int count = static_cast<int>(ch.time.size());
          segments.emplace_back(at, count);
          // the channel's share of the degrees of freedom, n_c (m - n) / m
          double rss = 0.0;
          for (int i = 0; i < count; ++i) {
            const double e = res[at - first + i] / ch.weight;
            rss += e * e;
          }
          const double dof_c =
              count * static_cast<double>(m - static_cast<int>(n)) / m;
          if (dof_c > 0.0) out.noise_std.back()[c] = std::sqrt(rss / dof_c);
          at += count;
        }
      } else {
        for (size_t i = 0; i < res.size(); ++i) {
          segments.emplace_back(first + static_cast<int>(i), 1);
        }
      }
      all_residuals.insert(all_residuals.end(), res.begin(), res.end());
    }
  }
  const int dof = m - static_cast<int>(n);
  const double s2 = dof > 0 ? 2.0 * data_cost / dof : 0.0;
  out.residual_variance = s2;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(jac,
                                        Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd sv = svd.singularValues();
  const double tol = 1e-8 * (sv.size() > 0 ? sv(0) : 0.0);
  out.rank = 0;
  Eigen::VectorXd inv_sv2 = Eigen::VectorXd::Zero(sv.size());
  for (int i = 0; i < sv.size(); ++i) {
    if (sv(i) > tol) {
      ++out.rank;
      inv_sv2(i) = 1.0 / (sv(i) * sv(i));
    }
  }
  const Eigen::MatrixXd v = svd.matrixV();
  Eigen::MatrixXd cov = s2 * v * inv_sv2.asDiagonal() * v.transpose();
  // back to SI
  for (size_t i = 0; i < n; ++i) {
    for (size_t j = 0; j < n; ++j) cov(i, j) *= scales[i] * scales[j];
  }
  out.correlation = Eigen::MatrixXd::Identity(n, n);
  for (size_t i = 0; i < n; ++i) {
    out.std_error.push_back(std::sqrt(std::max(cov(i, i), 0.0)));
  }
  // the same, robust to serially correlated residuals
  if (static_cast<Eigen::Index>(all_residuals.size()) == jac.rows()) {
    const Eigen::MatrixXd hac = HacCovariance(
        jac, Eigen::Map<const Eigen::VectorXd>(all_residuals.data(),
                                               all_residuals.size()),
        segments, &out.robust_lags);
    for (size_t i = 0; i < n; ++i) {
      out.std_error_robust.push_back(
          std::sqrt(std::max(hac(i, i), 0.0)) * scales[i]);
    }
  } else {
    out.std_error_robust.assign(n, std::numeric_limits<double>::quiet_NaN());
  }
  for (size_t i = 0; i < n; ++i) {
    for (size_t j = 0; j < n; ++j) {
      const double d = out.std_error[i] * out.std_error[j];
      out.correlation(i, j) = d > 0.0 ? cov(i, j) / d : (i == j ? 1.0 : 0.0);
    }
  }

  // A parameter with a component along an undetermined direction has no
  // standard error (its variance is unbounded) and no correlation with the
  // others: the pseudo-inverse's values would describe the determined
  // directions only (with the sign of the determined combination, not of
  // the trade-off). They become NaN (null in fit.json).
  if (out.rank < static_cast<int>(n)) {
    for (size_t i = 0; i < n; ++i) {
      double null_part = 0.0;
      for (int k = out.rank; k < v.cols(); ++k) null_part += v(i, k) * v(i, k);
      if (std::sqrt(null_part) <= 1e-3) continue;
      out.std_error[i] = std::numeric_limits<double>::quiet_NaN();
      out.std_error_robust[i] = std::numeric_limits<double>::quiet_NaN();
      for (size_t j = 0; j < n; ++j) {
        if (j == i) continue;
        out.correlation(i, j) = out.correlation(j, i) =
            std::numeric_limits<double>::quiet_NaN();
      }
    }
  }

  // what the data do determine when they cannot determine everything: the
  // combinations along the determined singular directions, in SI
  if (out.rank < static_cast<int>(n)) {
    for (int k = 0; k < out.rank; ++k) {
      FitResult::Combination comb;
      double largest = 0.0;
      for (size_t i = 0; i < n; ++i) {
        // v_k . x in scaled units = sum_i (v_ik / scale_i) value_i
        comb.coefficients.push_back(v(i, k) / scales[i]);
        largest = std::max(largest, std::abs(comb.coefficients.back()));
      }
      // sign: the largest coefficient positive
      double sign = 1.0;
      for (size_t i = 0; i < n; ++i) {
        if (std::abs(comb.coefficients[i]) == largest) {
          sign = comb.coefficients[i] > 0.0 ? 1.0 : -1.0;
          break;
        }
      }
      const double norm = sign / largest;
      for (double& c : comb.coefficients) c *= norm;
      for (size_t i = 0; i < n; ++i) {
        comb.value += comb.coefficients[i] * out.value[i];
      }
      // var(v_k . x) = s^2 / sigma_k^2 in scaled units, times norm^2
      comb.std_error = std::sqrt(s2) / sv(k) * std::abs(norm);
      std::ostringstream os;
      os << "the records determine";
      for (size_t i = 0; i < n; ++i) {
        const double c = comb.coefficients[i];
        if (std::abs(c) < 0.05) continue;
        os << " " << (c >= 0 ? "+" : "-") << Num(std::abs(c)) << " "
           << parameters[i].name;
      }
      os << " = " << Num(comb.value) << " +- " << Num(comb.std_error)
         << " (SI; fit.json determined_combinations)";
      out.warnings.push_back(os.str());
      out.determined.push_back(comb);
    }
  }
  // what the data cannot determine, in words
  if (out.rank < static_cast<int>(n)) {
    for (int k = out.rank; k < sv.size(); ++k) {
      std::ostringstream os;
      os << "the records cannot determine the combination";
      for (size_t i = 0; i < n; ++i) {
        if (std::abs(v(i, k)) > 0.05) {
          os << " " << (v(i, k) >= 0 ? "+" : "-") << Num(std::abs(v(i, k)))
             << " " << parameters[i].name;
        }
      }
      os << " (in scaled units): the Jacobian is rank deficient ("
         << out.rank << " of " << n
         << "); fix one of these parameters or add a record that separates "
            "them; their standard errors and correlations are left out "
            "(null in fit.json)";
      out.warnings.push_back(os.str());
    }
  }
  for (size_t i = 0; i < n; ++i) {
    for (size_t j = i + 1; j < n; ++j) {
      if (std::abs(out.correlation(i, j)) > 0.95) {
        out.warnings.push_back(
            parameters[i].name + " and " + parameters[j].name +
            " are correlated (" + Num(out.correlation(i, j)) +
            "): the records hardly tell them apart; their individual values "
            "are uncertain even where their standard errors look small");
      }
    }
    if (out.at_bound[i] != 0) {
      out.warnings.push_back(
          parameters[i].name + " = " + Num(out.value[i]) + " rests on its " +
          (out.at_bound[i] < 0 ? "lower" : "upper") +
          " bound: the best fit inside the bounds is on the bound (the "
          "records alone would take it further); its standard error and "
          "interval are computed as if it were free");
    }
    if (2.0 * 1.96 * out.std_error[i] > std::abs(out.value[i])) {
      out.warnings.push_back(
          parameters[i].name + " = " + Num(out.value[i]) +
          ": its 95 % interval (+-" + Num(1.96 * out.std_error[i]) +
          ") is wider than the value: the records do not determine it well");
    }
  }
  if (summary.termination_type == ceres::NO_CONVERGENCE) {
    out.warnings.push_back("the solver stopped at its iteration limit (" +
                           std::to_string(options.max_iterations) +
                           ") before converging");
  }
  out.results_from_other_ranks = parallel.received();
  return out;
}

// The solver's cost at `values` (SI): 0.5 sum of rho(r^2) over the
// weighted data residuals (rho the robust loss), plus the priors' 0.5 r^2.
double SolverCost(const std::vector<FitRecord>& records,
                  const std::vector<FitParameter>& parameters,
                  const std::vector<double>& values, const FitOptions& options) {
  const RobustTransform robust{options.loss, options.loss_scale};
  double cost = 0.0;
  for (size_t r = 0; r < records.size(); ++r) {
    for (double e :
         ResidualsAt(records, static_cast<int>(r), parameters, values)) {
      const double t = robust(e);
      cost += 0.5 * t * t;
    }
  }
  for (size_t i = 0; i < parameters.size(); ++i) {
    const FitParameter& p = parameters[i];
    if (p.prior_mean && p.prior_std) {
      const double e = (values[i] - *p.prior_mean) / *p.prior_std;
      cost += 0.5 * e * e;
    }
  }
  return cost;
}

// One solve with the noise passes (see Fit), from the parameters' starts.
FitResult FitWithNoise(const std::vector<FitRecord>& records,
                       const std::vector<FitParameter>& parameters,
                       const FitOptions& options) {
  bool any = false, all = true;
  for (const FitRecord& r : records) {
    for (const RecordChannel& ch : r.channels) {
      any = any || ch.estimate_noise;
      all = all && ch.estimate_noise;
    }
  }
  if (!any) return FitOnce(records, parameters, options);
  bool priors = false;
  for (const FitParameter& p : parameters) {
    priors = priors || (p.prior_mean && p.prior_std);
  }
  // a common factor on every weight moves neither the minimum nor the
  // covariance s^2 (J^T J)^-1 (s^2 and J^T J scale inversely)
  const bool scale_free = all && !priors && options.loss == "none";

  std::vector<FitRecord> work = records;
  std::vector<FitParameter> params = parameters;
  FitResult out;
  std::vector<FitResult::Iteration> history;
  int iterations = 0;
  double initial_cost = 0.0;
  for (int pass = 0; pass < kMaxNoisePasses; ++pass) {
    FitOptions o = options;
    o.max_iterations = options.max_iterations - iterations;
    if (pass > 0 && o.max_iterations <= 0) break;  // out: the last pass's
    out = FitOnce(work, params, o);
    if (pass == 0) initial_cost = out.initial_cost;
    // (a later pass's iteration 0 is the previous pass's last point, costed
    // with the new weights: kept, under the same iteration number)
    for (FitResult::Iteration h : out.history) {
      h.iteration += iterations;
      h.pass = pass;
      history.push_back(h);
    }
    iterations += out.iterations;
    out.noise_passes = pass + 1;
    if (out.interrupted || out.termination.rfind("FAILURE", 0) == 0 ||
        out.termination.rfind("NO_CONVERGENCE", 0) == 0) {
      break;
    }
    // the new weights, and how far they move: relative to their common
    // factor when that is free, else as they are
    std::vector<double> ratios;
    for (size_t r = 0; r < work.size(); ++r) {
      for (size_t c = 0; c < work[r].channels.size(); ++c) {
        const RecordChannel& ch = work[r].channels[c];
        if (!ch.estimate_noise) continue;
        const double sigma = out.noise_std[r][c];
        // a noise-free channel: no more than 1e6 of its first weight
        // (1 / std of the signal), so that round-off sets no weight
        const double floor = 1e-6 / records[r].channels[c].weight;
        ratios.push_back(std::isfinite(sigma)
                             ? 1.0 / std::max(sigma, floor) / ch.weight
                             : 1.0);
      }
    }
    double common = 1.0;
    if (scale_free) {
      double log_sum = 0.0;
      for (double q : ratios) log_sum += std::log(q);
      common = std::exp(log_sum / ratios.size());
    }
    double moved = 0.0;
    for (double q : ratios) moved = std::max(moved, std::abs(q / common - 1.0));
    if (moved <= kNoiseWeightTolerance) {
      if (scale_free && std::abs(common - 1.0) > kNoiseWeightTolerance) {
        // apply the common factor without another solve: the costs and s^2
        // scale by its square, the minimum and the covariance do not move
        const double c2 = common * common;
        out.final_cost *= c2;
        out.residual_variance *= c2;
        for (FitResult::Iteration& h : history) {
          if (h.pass == pass) h.cost *= c2;
        }
        if (pass == 0) initial_cost *= c2;
        for (size_t r = 0; r < work.size(); ++r) {
          for (size_t c = 0; c < work[r].channels.size(); ++c) {
            out.weights[r][c] *= common;
            work[r].channels[c].weight *= common;
          }
        }
      }
      out.noise_converged = true;
      break;
    }
    out.noise_converged = false;
    if (pass + 1 == kMaxNoisePasses) break;
    int k = 0;
    for (size_t r = 0; r < work.size(); ++r) {
      for (RecordChannel& ch : work[r].channels) {
        if (ch.estimate_noise) ch.weight *= ratios[k++];
      }
    }
    for (size_t i = 0; i < params.size(); ++i) params[i].start = out.value[i];
    if (options.progress) {
      std::fprintf(stderr,
                   "fit: noise pass %d: channel weights moved by up to %.0f "
                   "%%; solving again with the noise-based weights\n",
                   pass + 1, 100.0 * moved);
    }
  }
  out.start.clear();
  for (const FitParameter& p : parameters) out.start.push_back(p.start);
  out.history = history;
  out.iterations = iterations;
  out.initial_cost = initial_cost;
  if (out.noise_passes > 1) {
    // the cost at the start values with the final weights, so that the
    // costs before and after compare
    out.initial_cost = SolverCost(work, parameters, out.start, options);
  }
  if (!out.noise_converged && !out.interrupted) {
    out.warnings.push_back(
        "the noise-based weights did not settle within " +
        std::to_string(kMaxNoisePasses) +
        " solves (they still moved by more than 2 %); the standard errors "
        "use the last pass's weights");
  }
  return out;
}

// "name = value, name = value" for a warning.
std::string ValuesText(const std::vector<FitParameter>& parameters,
                       const std::vector<double>& values) {
  std::string s;
  for (size_t i = 0; i < parameters.size(); ++i) {
    s += (i ? ", " : "") + parameters[i].name + " = " + Num(values[i]);
  }
  return s;
}

}  // namespace

FitResult Fit(const std::vector<FitRecord>& records,
              const std::vector<FitParameter>& parameters,
              const FitOptions& options) {
  // the start values must run: a simulation that diverges there is the
  // fit file's problem, not a trial step the solver can step back from
  {
    std::vector<double> starts;
    std::string named;
    for (const FitParameter& p : parameters) {
      starts.push_back(p.start);
      named += (named.empty() ? "" : ", ") + p.name + " = " + Num(p.start);
    }
    for (size_t r = 0; r < records.size(); ++r) {
      try {
        ResidualsAt(records, static_cast<int>(r), parameters, starts);
      } catch (const DivergenceError& e) {
        throw DivergenceError(
            "fit: record '" + records[r].name +
                "': the simulation diverged at the start values (" + named +
                "): " + e.what() +
                ". The solver needs start values it can run: choose ones "
                "nearer the physical values (the case's own), and check the "
                "case with them by 'hydrofit simulate'",
            e.time());
      }
    }
  }
  if (options.starts <= 1) return FitWithNoise(records, parameters, options);
  const size_t n = parameters.size();
  const int starts = options.starts;
  if (options.progress) {
    std::fprintf(stderr, "fit: start 1 of %d, from the parameters' start "
                 "values\n", starts);
  }
  FitResult first = FitWithNoise(records, parameters, options);
  FitResult::StartRun run0;
  for (const FitParameter& p : parameters) run0.start.push_back(p.start);
  run0.value = first.value;
  run0.cost = first.final_cost;
  run0.termination = first.termination;
  std::vector<FitResult::StartRun> runs = {run0};
  if (first.interrupted) {
    first.start_runs = runs;
    return first;
  }
  // the other starts with the first solution's weights held, so that their
  // costs compare with its cost
  const std::vector<FitRecord> fixed = WithWeights(records, first.weights);
  // a Latin hypercube over the ranges: per parameter, one point in each of
  // starts - 1 equal slices, the slices shuffled
  const std::vector<double> scales = Scales(parameters);
  std::mt19937_64 gen(options.start_seed);
  auto uniform = [&]() { return ((gen() >> 11) + 0.5) * 0x1.0p-53; };
  const int m = starts - 1;
  std::vector<std::vector<double>> points(m, std::vector<double>(n));
  for (size_t i = 0; i < n; ++i) {
    const FitParameter& p = parameters[i];
    const double lo = p.lower > -1e299 ? p.lower : p.start - 2.0 * scales[i];
    const double hi = p.upper < 1e299 ? p.upper : p.start + 2.0 * scales[i];
    std::vector<int> slice(m);
    for (int k = 0; k < m; ++k) slice[k] = k;
    for (int k = m - 1; k > 0; --k) {
      std::swap(slice[k], slice[static_cast<int>(uniform() * (k + 1)) % (k + 1)]);
    }
    for (int k = 0; k < m; ++k) {
      points[k][i] = lo + (slice[k] + uniform()) / m * (hi - lo);
    }
  }
  // The other starts side by side, each on its share of the threads: a
  // start's solve is the same whichever thread runs it and however many
  // its records have (ParallelRecords), so the runs are a serial
  // multi-start's. Side by side, a line per start says where it began and
  // where it ended (their iterations would interleave).
  const int threads =
      options.threads > 0
          ? options.threads
          : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  // (under MPI one at a time: each start's evaluations use every rank)
  const int pool =
      options.ranks != nullptr ? 1 : std::max(1, std::min(m, threads));
  FitOptions start_options = options;
  start_options.threads = std::max(1, threads / pool);
  if (pool > 1) {
    start_options.progress = false;
    start_options.on_iteration = nullptr;
  }
  std::vector<FitResult::StartRun> extra(m);
  std::vector<char> ran(m, 0);
  std::atomic<int> next{0};
  std::atomic<bool> interrupted{false};
  std::mutex mutex;  // progress lines, error
  std::exception_ptr error;
  auto solve = [&](int k) {
    std::vector<FitParameter> from = parameters;
    for (size_t i = 0; i < n; ++i) from[i].start = points[k][i];
    if (options.progress) {
      std::lock_guard<std::mutex> lock(mutex);
      std::fprintf(stderr, "fit: start %d of %d, from %s\n", k + 2, starts,
                   ValuesText(parameters, points[k]).c_str());
    }
    FitResult::StartRun& run = extra[k];
    run.start = points[k];
    try {
      const FitResult r = FitWithNoise(fixed, from, start_options);
      run.value = r.value;
      run.cost = r.final_cost;
      run.termination = r.termination;
      if (r.interrupted) interrupted = true;
    } catch (const DivergenceError& e) {
      // a start where the model blows up is recorded and the others go on
      run.value = points[k];
      run.cost = std::numeric_limits<double>::infinity();
      run.termination = std::string("FAILURE: ") + e.what();
    }
    ran[k] = 1;
    if (options.progress && pool > 1) {
      std::lock_guard<std::mutex> lock(mutex);
      std::fprintf(stderr, "fit: start %d of %d ended at %s, cost %s (%s)\n",
                   k + 2, starts, ValuesText(parameters, run.value).c_str(),
                   Num(run.cost).c_str(), run.termination.c_str());
    }
  };
  auto work = [&]() {
    for (int k; !interrupted && (k = next.fetch_add(1)) < m;) {
      if (options.stop != nullptr && options.stop->load()) {
        interrupted = true;
        return;
      }
      try {
        solve(k);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!error) error = std::current_exception();
        interrupted = true;  // no new start
      }
    }
  };
  std::vector<std::thread> workers;
  for (int t = 1; t < pool; ++t) workers.emplace_back(work);
  work();
  for (std::thread& t : workers) t.join();
  if (error) std::rethrow_exception(error);
  // in the starts' order, those that ran (an interruption leaves the rest)
  for (int k = 0; k < m; ++k) {
    if (ran[k]) runs.push_back(extra[k]);
  }
  // the distinct minima, lowest cost first
  std::vector<int> order(runs.size());
  for (size_t k = 0; k < runs.size(); ++k) order[k] = static_cast<int>(k);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return runs[a].cost < runs[b].cost;
  });
  std::vector<FitResult::Minimum> minima;
  for (int k : order) {
    if (!std::isfinite(runs[k].cost)) {
      runs[k].minimum = -1;
      continue;
    }
    int found = -1;
    for (size_t q = 0; q < minima.size() && found < 0; ++q) {
      bool same = true;
      for (size_t i = 0; i < n; ++i) {
        const double se = first.std_error[i];
        const double tol = std::max(std::isfinite(se) ? 2.0 * se : 0.0,
                                    1e-3 * scales[i]);
        same = same && std::abs(runs[k].value[i] - minima[q].value[i]) <= tol;
      }
      if (same) found = static_cast<int>(q);
    }
    if (found < 0) {
      FitResult::Minimum mm;
      mm.value = runs[k].value;
      mm.cost = runs[k].cost;
      minima.push_back(mm);
      found = static_cast<int>(minima.size()) - 1;
    }
    ++minima[found].runs;
    runs[k].minimum = found;
  }
  // the result: the first start's solve, or the lowest minimum's solved
  // again with its own noise passes
  FitResult out = first;
  if (!interrupted && runs[0].minimum != 0 && !minima.empty()) {
    std::vector<FitParameter> from = parameters;
    for (size_t i = 0; i < n; ++i) from[i].start = minima[0].value[i];
    if (options.progress) {
      std::fprintf(stderr, "fit: solving again from the lowest minimum, %s\n",
                   ValuesText(parameters, minima[0].value).c_str());
    }
    out = FitWithNoise(records, from, options);
    out.start.clear();
    for (const FitParameter& p : parameters) out.start.push_back(p.start);
    // the cost at the parameters' own start values, with the final weights
    out.initial_cost = SolverCost(WithWeights(records, out.weights),
                                  parameters, out.start, options);
    out.warnings.push_back(
        "the parameters' own start values led to a higher minimum (cost " +
        Num(runs[0].cost) + " at " + ValuesText(parameters, runs[0].value) +
        ") than start " + std::to_string(order[0] + 1) + " of " +
        std::to_string(starts) + " (cost " + Num(minima[0].cost) +
        "); the lower one is reported, solved again from there (its "
        "iteration history begins at that minimum)");
  }
  out.interrupted = out.interrupted || interrupted;
  out.start_runs = runs;
  out.minima = minima;
  if (minima.size() > 1) {
    std::string list;
    for (size_t q = 0; q < minima.size() && q < 5; ++q) {
      list += (q ? "; " : "") + std::string("cost ") + Num(minima[q].cost) +
              " (" + std::to_string(minima[q].runs) + " start" +
              (minima[q].runs == 1 ? "" : "s") + ") at " +
              ValuesText(parameters, minima[q].value);
    }
    if (minima.size() > 5) list += "; ...";
    out.warnings.push_back(
        std::to_string(runs.size()) + " starts found " +
        std::to_string(minima.size()) + " distinct minima: " + list +
        ". The lowest is reported; a higher one is where a fit from a poorer "
        "start would stop (fit.json multi_start)");
  }
  int failed = 0;
  for (const FitResult::StartRun& r : runs) failed += !std::isfinite(r.cost);
  if (failed > 0) {
    out.warnings.push_back(
        std::to_string(failed) + " of " + std::to_string(runs.size()) +
        " starts diverged (the simulation blew up there: fit.json "
        "multi_start.runs)");
  }
  return out;
}

ProfileInterval ProfileParameter(const std::vector<FitRecord>& records,
                                 const std::vector<FitParameter>& parameters,
                                 const FitResult& fit, int index,
                                 const FitOptions& options) {
  constexpr double kLimit = 3.84;  // chi^2_1, 95 %
  const size_t n = parameters.size();
  CHECK(index >= 0 && static_cast<size_t>(index) < n);
  const std::vector<FitRecord> fixed_weights = WithWeights(records, fit.weights);
  const double s2 = fit.residual_variance > 0.0 ? fit.residual_variance : 1.0;
  const double c_min = fit.final_cost;
  const std::vector<double> scales = Scales(parameters);
  const FitParameter& p = parameters[index];
  FitOptions o = options;
  o.progress = false;
  o.starts = 1;
  std::vector<bool> fixed(n, false);
  fixed[index] = true;

  ProfileInterval out;
  out.parameter = index;
  // D at t, the others solved from `from` (updated to where they end)
  auto profile = [&](double t, std::vector<double>* from) {
    std::vector<FitParameter> held = parameters;
    for (size_t i = 0; i < n; ++i) held[i].start = (*from)[i];
    held[index].start = t;
    double cost;
    if (n == 1) {
      cost = SolverCost(fixed_weights, held, {t}, o);
    } else {
      const FitResult r = FitOnce(fixed_weights, held, o, fixed);
      cost = r.final_cost;
      *from = r.value;
    }
    const double d = 2.0 * (cost - c_min) / s2;
    out.points.emplace_back(t, d);
    out.least = std::min(out.least, d);
    if (options.progress) {
      std::fprintf(stderr, "fit: profile of %s: at %s, 2 delta cost / s^2 = "
                   "%.3g\n", p.name.c_str(), Num(t).c_str(), d);
    }
    return d;
  };
  const double value = fit.value[index];
  const double se = fit.std_error[index];
  const double first_step =
      std::isfinite(se) && se > 0.0 ? 1.96 * se : 0.1 * scales[index];
  for (int side : {-1, 1}) {
    const double bound = side < 0 ? p.lower : p.upper;
    const bool has_bound = side < 0 ? bound > -1e299 : bound < 1e299;
    std::vector<double> from = fit.value;
    double t_in = value, d_in = 0.0;  // inside the interval
    double t_out = value, d_out = 0.0;
    bool bracketed = false, at_bound = false;
    double step = first_step;
    for (int k = 0; k < 12 && !bracketed && !at_bound; ++k) {
      double t = value + side * step;
      if (has_bound && side * (t - bound) >= 0.0) {
        t = bound;
        at_bound = true;
      }
      const double d = profile(t, &from);
      if (std::abs(d - kLimit) < 0.05) {
        // the bracketing step landed on the limit
        bracketed = true;
        at_bound = false;
        t_out = t;
        d_out = d;
      } else if (d >= kLimit) {
        bracketed = true;
        at_bound = false;
        t_out = t;
        d_out = d;
      } else {
        t_in = t;
        d_in = d;
      }
      step *= 2.0;
    }
    // no bracket and no bound: the profile never reaches the limit on this
    // side within 2^12 steps, the interval is open there
    double end = bracketed || at_bound
                     ? t_in
                     : side * std::numeric_limits<double>::infinity();
    if (bracketed && std::abs(d_out - kLimit) < 0.05) {
      end = t_out;  // the bracketing step landed on the limit
    } else if (bracketed) {
      // refine on sqrt(D), linear in t for a quadratic cost
      for (int k = 0; k < 6; ++k) {
        const double a = std::sqrt(std::max(d_in, 0.0)), b = std::sqrt(d_out);
        const double f = (std::sqrt(kLimit) - a) / (b - a);
        const double t = t_in + std::min(std::max(f, 0.05), 0.95) * (t_out - t_in);
        const double d = profile(t, &from);
        if (std::abs(d - kLimit) < 0.05) {
          end = t;
          break;
        }
        if (d < kLimit) {
          t_in = t;
          d_in = d;
        } else {
          t_out = t;
          d_out = d;
        }
        end = t_in + (std::sqrt(kLimit) - std::sqrt(std::max(d_in, 0.0))) /
                         (std::sqrt(d_out) - std::sqrt(std::max(d_in, 0.0))) *
                         (t_out - t_in);
      }
    }
    if (side < 0) {
      out.lower = end;
      out.lower_at_bound = at_bound;
    } else {
      out.upper = end;
      out.upper_at_bound = at_bound;
    }
  }
  return out;
}

std::string ServeFitRanks(const std::vector<FitRecord>& records,
                          const std::vector<FitParameter>& parameters,
                          FitRanks* ranks, int threads) {
  const size_t size = static_cast<size_t>(ranks->size());
  const size_t rank = static_cast<size_t>(ranks->rank());
  const size_t n = parameters.size();
  std::vector<size_t> own;
  for (size_t r = 0; r < records.size(); ++r) {
    if (r % size == rank) own.push_back(r);
  }
  const int workers = std::max(
      1, std::min<int>(static_cast<int>(own.size()),
                       threads > 0 ? threads
                                   : static_cast<int>(std::max(
                                         1u, std::thread::hardware_concurrency()))));
  while (true) {
    const json::Json request = json::Json::parse(ranks->Broadcast(""));
    if (request.at("op") == "done") return request.value("outcome", "");
    const std::vector<double> x = request.at("x").get<std::vector<double>>();
    const std::vector<double> scales =
        request.at("scales").get<std::vector<double>>();
    const auto weights =
        request.at("weights").get<std::vector<std::vector<double>>>();
    const bool jacobian = request.at("jacobian").get<bool>();
    const RobustTransform robust{request.at("loss").get<std::string>(),
                                 request.at("loss_scale").get<double>()};
    const bool numeric = request.at("numeric").get<bool>();
    CHECK_EQ(x.size(), n);
    CHECK_EQ(request.at("records").get<size_t>(), records.size())
        << "the root fits another set of records than this rank read";
    std::vector<const double*> at(n);
    for (size_t i = 0; i < n; ++i) at[i] = &x[i];
    std::atomic<size_t> next{0};
    auto work = [&]() {
      for (size_t k; (k = next.fetch_add(1)) < own.size();) {
        const size_t r = own[k];
        FitRecord record = records[r];
        for (size_t c = 0; c < record.channels.size(); ++c) {
          record.channels[c].weight = weights[r][c];
          record.channels[c].estimate_noise = false;
        }
        std::unique_ptr<ceres::CostFunction> cost(MakeCost(
            &record, static_cast<int>(r), &parameters, scales, numeric,
            robust));
        const size_t m = static_cast<size_t>(cost->num_residuals());
        std::vector<double> out(jacobian ? m * (1 + n) : m);
        std::vector<double*> blocks(n);
        for (size_t i = 0; i < n; ++i) blocks[i] = out.data() + m * (1 + i);
        bool ok = false;
        try {
          ok = cost->Evaluate(at.data(), out.data(),
                              jacobian ? blocks.data() : nullptr);
        } catch (const std::exception&) {
          ok = false;  // the root's own call meets it again and reports it
        }
        std::string bytes(16 + (ok ? out.size() * sizeof(double) : 0), '\0');
        const std::int64_t index = static_cast<std::int64_t>(r);
        const double flag = ok ? 1.0 : 0.0;
        std::memcpy(bytes.data(), &index, 8);
        std::memcpy(bytes.data() + 8, &flag, 8);
        if (ok) {
          std::memcpy(bytes.data() + 16, out.data(),
                      out.size() * sizeof(double));
        }
        ranks->SendToRoot(bytes);
      }
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < workers; ++t) pool.emplace_back(work);
    work();
    for (std::thread& t : pool) t.join();
  }
}

void EndFitRanks(FitRanks* ranks, const std::string& outcome) {
  if (ranks == nullptr || ranks->size() < 2) return;
  ranks->Broadcast(json::Json({{"op", "done"}, {"outcome", outcome}}).dump());
}

}  // namespace hydrofit
