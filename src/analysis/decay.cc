// Free-decay analysis (include/hydrofit/decay.h): the stages in order are
// window, noise estimate, equilibrium, crossings of the equilibrium with a
// hysteresis band, one refined extremum per complete half cycle, the
// amplitude threshold, the decrement table, the p-q fit, the dimensional
// damping, the warnings.

#include "hydrofit/decay.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "hydrofit/errors.h"
#include "util/format.h"

namespace hydrofit {
namespace {

constexpr double kPi = 3.14159265358979323846;

using util::Num;

double Median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  const size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + mid, v.end());
  double m = v[mid];
  if (v.size() % 2 == 0) {
    m = 0.5 * (m + *std::max_element(v.begin(), v.begin() + mid));
  }
  return m;
}

// Noise standard deviation from the 4th differences of the samples: for
// white noise of std s their std is sqrt(70) s, while a sinusoid's 4th
// difference is (2 sin(w dt / 2))^4 times its amplitude, negligible when the
// oscillation is sampled finely. The median absolute value (x 1.4826) keeps
// the estimate robust.
double EstimateNoiseStd(const std::vector<double>& x) {
  if (x.size() < 5) return 0.0;
  std::vector<double> d(x.size() - 4);
  for (size_t i = 0; i + 4 < x.size(); ++i) {
    d[i] = std::abs(x[i] - 4.0 * x[i + 1] + 6.0 * x[i + 2] - 4.0 * x[i + 3] +
                    x[i + 4]);
  }
  return 1.4826 * Median(d) / std::sqrt(70.0);
}

// A crossing of the level 0 by y, found with a Schmitt trigger of band
// +-h: the signal must go from below -h to above +h (or back). Its time is
// the zero of a least-squares line through the samples of that transit
// (from the last sample beyond one side to the first beyond the other),
// which is linear interpolation when the transit has two samples.
struct Crossing {
  double time = 0.0;
  int direction = 0;  // +1 upward, -1 downward
  size_t index = 0;   // first sample beyond the band after the crossing
};

std::vector<Crossing> FindCrossings(const std::vector<double>& t,
                                    const std::vector<double>& y,
                                    size_t begin, size_t end, double h) {
  std::vector<Crossing> out;
  int state = 0;
  size_t last_beyond = begin;  // last sample beyond the band on `state` side
  for (size_t i = begin; i < end; ++i) {
    const int side = y[i] > h ? 1 : (y[i] < -h ? -1 : 0);
    if (side == 0) continue;
    if (side == state) {
      last_beyond = i;
      continue;
    }
    if (state != 0) {
      // Transit from last_beyond to i.
      const size_t j0 = last_beyond, j1 = i;
      double st = 0, sy = 0, stt = 0, sty = 0;
      const double t_ref = t[j0];
      const double n = static_cast<double>(j1 - j0 + 1);
      for (size_t j = j0; j <= j1; ++j) {
        const double tj = t[j] - t_ref;
        st += tj;
        sy += y[j];
        stt += tj * tj;
        sty += tj * y[j];
      }
      const double den = n * stt - st * st;
      double tc = std::nan("");
      if (den > 0.0) {
        const double b = (n * sty - st * sy) / den;
        const double a = (sy - b * st) / n;
        if (b * side > 0.0) tc = t_ref - a / b;
      }
      if (!(tc >= t[j0] && tc <= t[j1])) {
        // Fallback: the last sign change inside the transit.
        for (size_t j = j1; j > j0; --j) {
          if ((y[j - 1] <= 0.0) != (y[j] <= 0.0)) {
            tc = t[j - 1] + (0.0 - y[j - 1]) / (y[j] - y[j - 1]) *
                                (t[j] - t[j - 1]);
            break;
          }
        }
      }
      out.push_back({tc, side, i});
    }
    state = side;
    last_beyond = i;
  }
  return out;
}

// The extremum of y over the samples with time in (t_a, t_b), of sign
// `sign`, refined by a least-squares parabola over +-w samples about the
// extreme sample (w = max(1, fraction x samples in the half cycle)), kept
// inside the half cycle. Falls back to the sample when the parabola does not
// open the right way or its vertex leaves the fitted span.
bool RefineExtremum(const std::vector<double>& t, const std::vector<double>& y,
                    size_t begin, size_t end, double t_a, double t_b,
                    int sign, double fraction, double noise_std,
                    double* t_ext, double* y_ext) {
  // the samples with t in (t_a, t_b), by bisection of the sorted times (a
  // scan of the whole window per half cycle made the analysis quadratic in
  // the number of cycles: 42,000 half cycles took 694 s)
  const size_t first = static_cast<size_t>(
      std::upper_bound(t.begin() + begin, t.begin() + end, t_a) - t.begin());
  const size_t stop = static_cast<size_t>(
      std::lower_bound(t.begin() + first, t.begin() + end, t_b) - t.begin());
  if (first >= stop) return false;
  const size_t last = stop - 1;
  size_t best = first;
  for (size_t i = first; i <= last; ++i) {
    if (sign * y[i] > sign * y[best]) best = i;
  }
  *t_ext = t[best];
  *y_ext = y[best];
  const size_t count = last - first + 1;
  const size_t w = std::max<size_t>(
      1, static_cast<size_t>(std::lround(fraction * static_cast<double>(count))));
  const size_t lo = best >= first + w ? best - w : first;
  const size_t hi = std::min(last, best + w);
  if (hi - lo + 1 < 3 || best == first || best == last) return true;
  // Normal equations of y = c0 + c1 u + c2 u^2, u = (t - t_best) / scale.
  const double scale = std::max(t[hi] - t[best], t[best] - t[lo]);
  double s[5] = {0, 0, 0, 0, 0}, r[3] = {0, 0, 0};
  for (size_t i = lo; i <= hi; ++i) {
    const double u = (t[i] - t[best]) / scale;
    double p = 1.0;
    for (int k = 0; k < 5; ++k) {
      s[k] += p;
      if (k < 3) r[k] += p * y[i];
      p *= u;
    }
  }
  // Solve the 3x3 system by Cramer's rule (well conditioned for u in
  // [-1, 1]).
  const double a[3][3] = {{s[0], s[1], s[2]}, {s[1], s[2], s[3]},
                          {s[2], s[3], s[4]}};
  auto det3 = [](const double m[3][3]) {
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
           m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  };
  const double d = det3(a);
  if (!(std::abs(d) > 0.0)) return true;
  double c[3];
  for (int k = 0; k < 3; ++k) {
    double m[3][3];
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) m[i][j] = j == k ? r[i] : a[i][j];
    }
    c[k] = det3(m) / d;
  }
  if (!(c[2] * sign < 0.0)) return true;
  const double u_star = -c[1] / (2.0 * c[2]);
  const double u_lo = (t[lo] - t[best]) / scale, u_hi = (t[hi] - t[best]) / scale;
  if (!(u_star >= u_lo && u_star <= u_hi)) return true;
  *t_ext = t[best] + u_star * scale;
  *y_ext = c[0] + c[1] * u_star + c[2] * u_star * u_star;
  // Noise bias: the vertex value c0 - c1^2 / (4 c2) overshoots by
  // Var(c1) / (4 |c2|) on average, Var(c1) = s^2 (S^-1)_11 from the normal
  // matrix S. Relative to the amplitude it grows as s^2 / X, so left alone
  // it flattens the decrement of the small cycles (lower p, higher q).
  const double inv11 = (a[0][0] * a[2][2] - a[0][2] * a[2][0]) / d;
  const double bias = noise_std * noise_std * inv11 / (4.0 * std::abs(c[2]));
  if (bias > 0.0 && bias < 0.1 * std::abs(*y_ext)) *y_ext -= sign * bias;
  return true;
}

// Ordinary least squares y = a + b x with standard errors from the residual
// variance (n - 2 degrees of freedom).
struct LineFit {
  double a = 0, b = 0, se_a = 0, se_b = 0, rms = 0;
};

LineFit FitLine(const std::vector<double>& x, const std::vector<double>& y,
                const std::vector<double>& w) {
  LineFit f;
  const double n = static_cast<double>(x.size());
  double sw = 0, mx = 0, my = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    sw += w[i];
    mx += w[i] * x[i];
    my += w[i] * y[i];
  }
  mx /= sw;
  my /= sw;
  double sxx = 0, sxy = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    sxx += w[i] * (x[i] - mx) * (x[i] - mx);
    sxy += w[i] * (x[i] - mx) * (y[i] - my);
  }
  f.b = sxx > 0.0 ? sxy / sxx : 0.0;
  f.a = my - f.b * mx;
  double rss = 0, rss_w = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    const double e = y[i] - f.a - f.b * x[i];
    rss += e * e;
    rss_w += w[i] * e * e;
  }
  f.rms = std::sqrt(rss / n);
  if (x.size() > 2 && sxx > 0.0) {
    const double s2 = rss_w / (n - 2.0);
    f.se_b = std::sqrt(s2 / sxx);
    f.se_a = std::sqrt(s2 * (1.0 / sw + mx * mx / sxx));
  }
  return f;
}

// Curvature of y(x): the coefficient c2 of y = c0 + c1 x + c2 x^2 by least
// squares and its standard error (x centred and scaled for conditioning).
// Returns false when there are too few points.
bool FitCurvature(const std::vector<double>& x, const std::vector<double>& y,
                  double* c2, double* se_c2) {
  const size_t n = x.size();
  if (n < 5) return false;
  double mx = 0;
  for (double v : x) mx += v;
  mx /= static_cast<double>(n);
  double sc = 0;
  for (double v : x) sc = std::max(sc, std::abs(v - mx));
  if (!(sc > 0.0)) return false;
  double s[5] = {0, 0, 0, 0, 0}, r[3] = {0, 0, 0};
  for (size_t i = 0; i < n; ++i) {
    const double u = (x[i] - mx) / sc;
    double p = 1.0;
    for (int k = 0; k < 5; ++k) {
      s[k] += p;
      if (k < 3) r[k] += p * y[i];
      p *= u;
    }
  }
  // Inverse of the normal matrix by cofactors.
  const double a[3][3] = {{s[0], s[1], s[2]}, {s[1], s[2], s[3]},
                          {s[2], s[3], s[4]}};
  const double det = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
                     a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
                     a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
  if (!(std::abs(det) > 0.0)) return false;
  double inv[3][3];
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const int i1 = (j + 1) % 3, i2 = (j + 2) % 3;
      const int j1 = (i + 1) % 3, j2 = (i + 2) % 3;
      inv[i][j] = (a[i1][j1] * a[i2][j2] - a[i1][j2] * a[i2][j1]) / det;
    }
  }
  double c[3];
  for (int i = 0; i < 3; ++i) {
    c[i] = inv[i][0] * r[0] + inv[i][1] * r[1] + inv[i][2] * r[2];
  }
  double rss = 0;
  for (size_t i = 0; i < n; ++i) {
    const double u = (x[i] - mx) / sc;
    const double e = y[i] - c[0] - c[1] * u - c[2] * u * u;
    rss += e * e;
  }
  const double s2 = rss / static_cast<double>(n - 3);
  *c2 = c[2] / (sc * sc);
  *se_c2 = std::sqrt(std::max(0.0, s2 * inv[2][2])) / (sc * sc);
  return true;
}

void MeanStd(const std::vector<double>& v, double* mean, double* std) {
  double m = 0;
  for (double x : v) m += x;
  m /= static_cast<double>(v.size());
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  *mean = m;
  *std = v.size() > 1 ? std::sqrt(s / static_cast<double>(v.size() - 1)) : 0.0;
}

}  // namespace

const char* DecrementBasisName(DecrementBasis basis) {
  return basis == DecrementBasis::kHalfCycle ? "half_cycle" : "full_cycle";
}

DecayResult AnalyseDecay(const std::vector<double>& time,
                         const std::vector<double>& signal,
                         const DecayOptions& options) {
  const std::string& src = options.source;
  // input checks
  if (time.size() != signal.size()) {
    throw InputError(src + ": time and signal differ in length; got " +
                     std::to_string(time.size()) + " and " +
                     std::to_string(signal.size()) +
                     " samples, expected the same number");
  }
  if (time.size() < 10) {
    throw InputError(src + ": too few samples; got " +
                     std::to_string(time.size()) +
                     ", expected at least 10 covering several cycles");
  }
  for (size_t i = 0; i < time.size(); ++i) {
    if (!std::isfinite(time[i]) || !std::isfinite(signal[i])) {
      throw InputError(src + ": sample " + std::to_string(i) +
                       " is not finite; got time " + Num(time[i]) +
                       ", value " + Num(signal[i]) + ", expected numbers");
    }
    // the fits square the amplitudes: a finite 1e308 gave p = -nan and
    // start: -nan in fit_seed.yaml
    if (std::abs(signal[i]) > 1e150) {
      throw InputError(src + ": sample " + std::to_string(i) + " is " +
                       Num(signal[i]) + ", too large to square; expected the "
                       "values of a physical record (check its units)");
    }
    if (i > 0 && !(time[i] > time[i - 1])) {
      throw InputError(src + ": time does not increase at sample " +
                       std::to_string(i) + "; got " + Num(time[i]) +
                       " s after " + Num(time[i - 1]) +
                       " s, expected strictly increasing times");
    }
  }
  if (!(options.tail_fraction > 0.0 && options.tail_fraction <= 1.0)) {
    throw InputError(src + ": tail fraction out of range; got " +
                     Num(options.tail_fraction) + ", expected 0 < f <= 1");
  }
  if (!(options.min_amplitude >= 0.0) || !std::isfinite(options.min_amplitude)) {
    throw InputError(src + ": minimum amplitude must be >= 0; got " +
                     Num(options.min_amplitude) +
                     ", expected an amplitude >= 0 (0: automatic)");
  }
  if (!(options.peak_fit_fraction >= 0.0 && options.peak_fit_fraction <= 0.5)) {
    throw InputError(src + ": peak fit fraction out of range; got " +
                     Num(options.peak_fit_fraction) +
                     ", expected 0 <= f <= 0.5 of a half cycle");
  }
  if (options.mass && !(*options.mass > 0.0 && std::isfinite(*options.mass))) {
    throw InputError(src + ": mass must be positive; got " +
                     Num(*options.mass) + ", expected M + A > 0");
  }
  if (options.stiffness &&
      !(*options.stiffness > 0.0 && std::isfinite(*options.stiffness))) {
    throw InputError(src + ": stiffness must be positive; got " +
                     Num(*options.stiffness) + ", expected C > 0");
  }

  // window
  DecayResult r;
  r.basis = options.basis;
  const double t_first = time.front(), t_last = time.back();
  const double t0 = options.t_start.value_or(t_first);
  const double t1 = options.t_end.value_or(t_last);
  const std::string window_text = "[" + Num(t0) + ", " + Num(t1) + "] s";
  if (!(t1 > t0)) {
    throw InputError(src + ": window " + window_text +
                     " is empty or reversed; expected start < end");
  }
  if (t0 >= t_last || t1 <= t_first) {
    throw InputError(src + ": window " + window_text +
                     " lies outside the signal (" + Num(t_first) + " to " +
                     Num(t_last) + " s); expected a window inside it");
  }
  const size_t begin =
      std::lower_bound(time.begin(), time.end(), t0) - time.begin();
  const size_t end =
      std::upper_bound(time.begin(), time.end(), t1) - time.begin();
  if (end - begin < 10) {
    throw InputError(src + ": only " + std::to_string(end - begin) +
                     " samples in the window " + window_text +
                     "; expected at least 10 covering several cycles");
  }
  r.window_start = time[begin];
  r.window_end = time[end - 1];
  r.samples = static_cast<long>(end - begin);

  // noise and crossing band
  std::vector<double> x(signal.begin() + begin, signal.begin() + end);
  r.noise_std = EstimateNoiseStd(x);
  r.hysteresis = 3.0 * r.noise_std;

  // crossings of an equilibrium and the extremum of each complete half cycle
  std::vector<double> y(signal.size(), 0.0);
  auto find_extrema = [&](double equilibrium) {
    for (size_t i = begin; i < end; ++i) y[i] = signal[i] - equilibrium;
    const std::vector<Crossing> crossings =
        FindCrossings(time, y, begin, end, r.hysteresis);
    std::vector<DecayExtremum> extrema;
    for (size_t k = 0; k + 1 < crossings.size(); ++k) {
      DecayExtremum e;
      e.crossing_before = crossings[k].time;
      e.crossing_after = crossings[k + 1].time;
      double te, ye;
      if (!RefineExtremum(time, y, begin, end, e.crossing_before,
                          e.crossing_after, crossings[k].direction,
                          options.peak_fit_fraction, r.noise_std, &te,
                          &ye)) {
        continue;
      }
      e.time = te;
      e.value = ye;
      e.amplitude = std::abs(ye);
      extrema.push_back(e);
    }
    return extrema;
  };

  // equilibrium
  const double t_tail =
      r.window_end - options.tail_fraction * (r.window_end - r.window_start);
  if (options.equilibrium) {
    r.equilibrium = *options.equilibrium;
    r.equilibrium_method = "given";
  } else {
    // First the plain mean of the tail; then the time mean over whole
    // cycles from one extremum to the last of the same sign in the tail (or
    // over the last whole cycle of the window when the tail holds fewer than
    // three extrema). Over a whole cycle between extrema the decay biases
    // the mean only by about zeta^2 X, against zeta X between crossings.
    const size_t tail =
        std::lower_bound(time.begin() + begin, time.begin() + end, t_tail) -
        time.begin();
    double mean = 0;
    for (size_t i = tail; i < end; ++i) mean += signal[i];
    mean /= static_cast<double>(end - tail);
    r.equilibrium = mean;
    r.equilibrium_method = "tail mean";
    const std::vector<DecayExtremum> e = find_extrema(mean);
    size_t ia = e.size();
    for (size_t k = 0; k < e.size(); ++k) {
      if (e[k].time >= t_tail) {
        ia = k;
        break;
      }
    }
    if (e.size() >= 3 && (ia == e.size() || e.size() - ia < 3)) {
      ia = e.size() - 3;
      r.equilibrium_method = "last whole cycle";
    } else if (ia < e.size()) {
      r.equilibrium_method = "tail whole cycles";
    }
    if (e.size() >= 3) {
      const size_t ib = ia + 2 * ((e.size() - 1 - ia) / 2);
      const double ta = e[ia].time, tb = e[ib].time;
      double area = 0, span = 0;
      for (size_t i = begin + 1; i < end; ++i) {
        const double lo = std::max(time[i - 1], ta);
        const double hi = std::min(time[i], tb);
        if (!(hi > lo)) continue;
        // the linear interpolant's integral over [lo, hi]
        const double h = time[i] - time[i - 1];
        const double xa = signal[i - 1] + (signal[i] - signal[i - 1]) *
                                              (lo - time[i - 1]) / h;
        const double xb = signal[i - 1] + (signal[i] - signal[i - 1]) *
                                              (hi - time[i - 1]) / h;
        area += 0.5 * (xa + xb) * (hi - lo);
        span += hi - lo;
      }
      if (span > 0.0) r.equilibrium = area / span;
    }
  }
  r.extrema = find_extrema(r.equilibrium);
  r.amplitude_threshold = options.min_amplitude > 0.0
                              ? options.min_amplitude
                              : 10.0 * r.noise_std;
  size_t n_used = 0;
  while (n_used < r.extrema.size() &&
         r.extrema[n_used].amplitude >= r.amplitude_threshold &&
         r.extrema[n_used].amplitude > 0.0) {
    r.extrema[n_used].used = true;
    ++n_used;
  }
  r.extrema_used = static_cast<int>(n_used);
  r.extrema_below_threshold = static_cast<int>(r.extrema.size() - n_used);

  // decrement table
  const size_t step = options.basis == DecrementBasis::kHalfCycle ? 1 : 2;
  for (size_t k = 0; k + step < n_used; ++k) {
    const DecayExtremum& a = r.extrema[k];
    const DecayExtremum& b = r.extrema[k + step];
    DecayCycle c;
    c.first = static_cast<int>(k);
    c.second = static_cast<int>(k + step);
    c.time = 0.5 * (a.time + b.time);
    c.amplitude_first = a.amplitude;
    c.amplitude_second = b.amplitude;
    const double ratio = std::log(a.amplitude / b.amplitude);
    // Logarithmic mean: exact for the envelope of pure quadratic damping,
    // dX/dt = -k X^2, under which 1/X grows linearly.
    c.amplitude = std::abs(ratio) > 1e-12
                      ? (a.amplitude - b.amplitude) / ratio
                      : 0.5 * (a.amplitude + b.amplitude);
    if (step == 1) {
      c.period_extrema = 2.0 * (b.time - a.time);
      c.period_crossings = b.crossing_after - a.crossing_before;
      c.log_decrement = 2.0 * ratio;
    } else {
      c.period_extrema = b.time - a.time;
      c.period_crossings = 0.5 * (b.crossing_after + b.crossing_before -
                                  a.crossing_after - a.crossing_before);
      c.log_decrement = ratio;
    }
    const double d = c.log_decrement;
    c.damping_ratio = d / std::sqrt(4.0 * kPi * kPi + d * d);
    c.natural_period =
        c.period_crossings *
        std::sqrt(std::max(0.0, 1.0 - c.damping_ratio * c.damping_ratio));
    r.cycles.push_back(c);
  }
  if (r.cycles.size() < 3) {
    std::ostringstream os;
    os << src << ": only " << r.cycles.size() << " decrement row"
       << (r.cycles.size() == 1 ? "" : "s") << " (" << DecrementBasisName(
              options.basis)
       << ") from " << n_used << " extrema above the amplitude threshold "
       << Num(r.amplitude_threshold) << " (" << r.extrema.size()
       << " complete half cycles found in the window " << window_text
       << ", equilibrium " << Num(r.equilibrium)
       << "); expected at least 3 cycles: a longer record or window, a lower "
          "minimum amplitude, or a signal that oscillates about its "
          "equilibrium";
    throw InputError(os.str());
  }

  // periods and the p-q fit
  std::vector<double> xs, zs, pc, pe, tn;
  for (const DecayCycle& c : r.cycles) {
    xs.push_back(c.amplitude);
    zs.push_back(c.damping_ratio);
    pc.push_back(c.period_crossings);
    pe.push_back(c.period_extrema);
    tn.push_back(c.natural_period);
  }
  MeanStd(pc, &r.damped_period, &r.damped_period_std);
  MeanStd(pe, &r.damped_period_extrema, &r.damped_period_extrema_std);
  double unused;
  MeanStd(zs, &r.damping_ratio_mean, &unused);
  MeanStd(tn, &r.natural_period, &unused);
  std::vector<double> weights(xs.size(), 1.0);
  if (options.weighted_fit) {
    for (size_t i = 0; i < xs.size(); ++i) weights[i] = xs[i] * xs[i];
  }
  const LineFit line = FitLine(xs, zs, weights);
  r.p = line.a;
  r.q = line.b;
  r.p_std_error = line.se_a;
  r.q_std_error = line.se_b;
  r.pq_rms_residual = line.rms;
  for (DecayCycle& c : r.cycles) {
    c.pq_residual = c.damping_ratio - (r.p + r.q * c.amplitude);
  }

  // dimensional damping
  const double w_n = 2.0 * kPi / r.natural_period;
  const double w_d = 2.0 * kPi / r.damped_period;
  if (options.mass || options.stiffness) {
    r.has_dimensional = true;
    if (options.mass) {
      r.mass = *options.mass;
    } else {
      r.mass = *options.stiffness / (w_n * w_n);
      r.mass_from_stiffness = true;
    }
    if (options.mass && options.stiffness) {
      r.model_natural_period =
          2.0 * kPi * std::sqrt(*options.mass / *options.stiffness);
    }
    r.b1 = 2.0 * r.mass * w_n * r.p;
    r.b1_std_error = 2.0 * r.mass * w_n * r.p_std_error;
    const double f2 = 3.0 * kPi * r.mass * w_n / (4.0 * w_d);
    r.b2 = f2 * r.q;
    r.b2_std_error = f2 * r.q_std_error;
  }

  // warnings
  auto warn = [&](const std::string& s) { r.warnings.push_back(s); };
  const double first_amplitude = r.extrema.front().amplitude;
  const size_t rows = r.cycles.size();
  if (rows < 6) {
    warn("only " + std::to_string(rows) +
         " decrement rows: p and q rest on few cycles and their standard "
         "errors are rough; use a longer record or a lower minimum amplitude");
  }
  if (r.noise_std > 0.01 * first_amplitude) {
    warn("noise: the estimated noise std " + Num(r.noise_std) + " is " +
         Num(100.0 * r.noise_std / first_amplitude) +
         " % of the first amplitude; the smallest cycles are the least "
         "certain (amplitude threshold " +
         Num(r.amplitude_threshold) + ")");
  }
  double zeta_max = 0;
  for (double z : zs) zeta_max = std::max(zeta_max, z);
  if (zeta_max > 0.1) {
    warn("heavy damping: a damping ratio of " + Num(zeta_max) +
         " exceeds 0.1; the equivalent linearisation behind p and q is first "
         "order in the damping and loses accuracy");
  }
  double c2, se_c2;
  if (FitCurvature(xs, zs, &c2, &se_c2)) {
    const double xmin = *std::min_element(xs.begin(), xs.end());
    const double xmax = *std::max_element(xs.begin(), xs.end());
    const double bow = std::abs(c2) * 0.25 * (xmax - xmin) * (xmax - xmin);
    if (std::abs(c2) > 3.0 * se_c2 && bow > 0.1 * r.damping_ratio_mean) {
      warn("strongly nonlinear: the damping ratio bends against amplitude "
           "(a quadratic term changes it by " +
           Num(bow) + " over the range, " + Num(100.0 * bow /
                                                  r.damping_ratio_mean) +
           " % of its mean), so the damping is not of the linear + quadratic "
           "form; check for amplitude-dependent stiffness or coupling");
    }
  }
  if (r.damped_period_std > 0.02 * r.damped_period) {
    warn("the period varies by " +
         Num(100.0 * r.damped_period_std / r.damped_period) +
         " % (std over the cycles): nonlinear stiffness, coupling with another "
         "degree of freedom, or crossings disturbed by noise");
  }
  if (r.p < 0.0) {
    warn("p = " + Num(r.p) +
         " < 0: a negative linear damping ratio is not physical; the fit "
         "extrapolates to X = 0 from few or noisy cycles, or the damping is "
         "not linear + quadratic");
  }
  if (r.q < 0.0 && std::abs(r.q) > 2.0 * r.q_std_error) {
    warn("q = " + Num(r.q) +
         " < 0: the damping ratio falls with amplitude, which quadratic "
         "damping cannot do");
  } else if (std::abs(r.q) <= 2.0 * r.q_std_error) {
    warn("q = " + Num(r.q) + " is within 2 standard errors (" +
         Num(r.q_std_error) +
         ") of 0: no measurable quadratic damping over the amplitudes " +
         Num(*std::min_element(xs.begin(), xs.end())) + " to " +
         Num(*std::max_element(xs.begin(), xs.end())));
  }
  if (r.model_natural_period > 0.0 &&
      std::abs(r.model_natural_period / r.natural_period - 1.0) > 0.05) {
    warn("the given mass and stiffness make a natural period of " +
         Num(r.model_natural_period) + " s, the decay's is " +
         Num(r.natural_period) +
         " s; B1 and B2 use the given mass and the measured period");
  }
  if (r.equilibrium_method == "tail mean") {
    double s = 0;
    long n = 0;
    for (size_t i = begin; i < end; ++i) {
      if (time[i] < t_tail) continue;
      s += y[i] * y[i];
      ++n;
    }
    const double tail_std = std::sqrt(s / std::max<long>(n, 1));
    if (tail_std > 0.1 * first_amplitude) {
      warn("equilibrium: the last part of the window holds less than a whole "
           "cycle but still oscillates (std " +
           Num(tail_std) + ", " + Num(100.0 * tail_std / first_amplitude) +
           " % of the first amplitude), so its mean may be off; give the "
           "equilibrium or a longer record");
    }
  }
  return r;
}

}  // namespace hydrofit
