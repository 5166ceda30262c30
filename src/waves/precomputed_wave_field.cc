// The sea as data: the linear wave field tabulated once per heading on a
// lattice in (xi, ze, t) and interpolated (waves.h, PrecomputedWaveField).
//
// Per heading beta the field depends on x, y only through
// xi = x cos(beta) + y sin(beta), so a lattice of (xi, ze) columns holds it
// whole. Stored per lattice point and time (float, before the ramp):
//   U  = sum a w C(ze) cos(theta)        horizontal velocity along beta
//   W  = sum a w S(ze) sin(theta)        vertical velocity
//   Ah = sum a w^2 C(ze) sin(theta)      horizontal acceleration along beta
//   Az = -sum a w^2 S(ze) cos(theta)     vertical acceleration
//   P  = sum a P(ze) cos(theta)          dynamic pressure / (rho g)
// theta = k xi - w t + eps, with C, S, P the depth functions of
// depth_functions.h (those of the direct sum); and per xi column the
// elevation eta = sum a cos and the ze-derivatives of the five at ze = 0
// (for extrapolation stretching).
// A query finds the evaluation height from the (interpolated) surface by
// the same rules as LinearWaveField::Kinematics, then interpolates each
// heading's lattice by cubic Lagrange weights in xi, ze and t.
//
// Tiles of kTile x kTile lattice points (xi columns x levels, every time)
// are filled on first use, so a fit's runs share them: by a time recurrence
// of each component's phase (renewed exactly every kRenewSteps samples), or,
// when the frequencies are commensurate (omega_n = j_n d_omega) and it is
// the cheaper, by an inverse real FFT (FFTW, single precision) per lattice
// point and quantity over the sea's period 2 pi / d_omega, the time step
// shortened to divide it (SeaFill).

#include <fftw3.h>
#include <glog/logging.h>
#include <sys/mman.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <complex>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <new>
#include <map>
#include <set>
#include <memory>
#include <mutex>
#include <thread>

#include "hydrofit/waves.h"
#include "waves/depth_functions.h"

namespace hydrofit {

namespace {

constexpr int kTile = 8;  // lattice points per tile side
constexpr int kRenewSteps = 128;
constexpr int kTimeGhost = 1;  // samples before t = 0
// AutomaticResolution: the resolution for a single component, and the
// coarsest allowed
constexpr double kBaseResolution = 0.25;
constexpr double kMaxResolution = 0.6;
constexpr int kQ = 5;          // U, W, Ah, Az, P
constexpr int kS = 6;          // eta, and the ze-derivatives of the five at 0

// cubic Lagrange weights on nodes -1, 0, 1, 2 at fraction f in [0, 1), and
// their derivatives with respect to f
inline void Weights(double f, double w[4], double d[4]) {
  constexpr double kSixth = 1.0 / 6.0;  // multiplications: no divides
  const double fm = f - 1.0, fp = f + 1.0, f2 = f - 2.0;
  w[0] = -f * fm * f2 * kSixth;
  w[1] = fp * fm * f2 * 0.5;
  w[2] = -fp * f * f2 * 0.5;
  w[3] = fp * f * fm * kSixth;
  if (d == nullptr) return;
  const double ff = f * f;
  d[0] = -(3.0 * ff - 6.0 * f + 2.0) * kSixth;
  d[1] = (3.0 * ff - 4.0 * f - 1.0) * 0.5;
  d[2] = -(3.0 * ff - 2.0 * f - 2.0) * 0.5;
  d[3] = (3.0 * ff - 1.0) * kSixth;
}

// Tile storage: 2 MB-aligned and, where the kernel allows it on request
// (transparent_hugepage = madvise), backed by huge pages: a time slice
// reads a few KB from each of many tiles, and with 4 KB pages every tile
// read was a TLB miss whose cost depended on where the allocator put it
// (the same warm TLP run took 1.15 or 1.5 s).
struct TileFree {
  void operator()(float* p) const { std::free(p); }
};
float* AllocateTile(size_t floats) {
  constexpr size_t kHuge = size_t{2} << 20;
  const size_t bytes = floats * sizeof(float);
  void* p = nullptr;
  if (bytes < kHuge) {
    p = std::malloc(bytes);  // a surface tile: small
    if (p == nullptr) throw std::bad_alloc();
    return static_cast<float*>(p);
  }
  if (posix_memalign(&p, kHuge, bytes) != 0) throw std::bad_alloc();
#ifdef MADV_HUGEPAGE
  madvise(p, bytes, MADV_HUGEPAGE);  // advice only: failure is harmless
#endif
  return static_cast<float*>(p);
}

// four floats in one vector register (GCC's and Clang's vector extension:
// element-wise arithmetic, a scalar operand broadcast)
typedef float F4 __attribute__((vector_size(16)));
inline double Sum(const F4& v) {
  return static_cast<double>(v[0] + v[1]) + static_cast<double>(v[2] + v[3]);
}

// a float factor, with what would be a denormal (a component decayed to
// nothing at depth) flushed to zero: denormals would slow the fill manyfold
inline float Factor(double x) {
  return std::abs(x) < 1e-30 ? 0.0f : static_cast<float>(x);
}

// the second derivatives of Weights' weights with respect to f
inline void SecondWeights(double f, double d2[4]) {
  d2[0] = -(f - 1.0);
  d2[1] = (3.0 * f - 2.0);
  d2[2] = -(3.0 * f - 1.0);
  d2[3] = f;
}

inline bool Locate(double x, double x0, double inv_h, int n, int* first,
                   double* f) {
  const double u = (x - x0) * inv_h;
  if (!(u >= 1.0 && u < n - 2.0)) return false;  // also rejects NaN
  const int i = static_cast<int>(u);
  *first = i - 1;
  *f = u - i;
  return true;
}

// The time stencil of one call.
struct TimeStencil {
  int first = 0;  // sample of node -1
  double w[4] = {0, 0, 0, 0};
};

// The FFT fill: at most this many samples per period (a buffer of M floats
// per series of a column), and its cost per series, kFftCost M log2 M in
// units of the recurrence's per sample and component (perf of JS's tiles,
// M = 3969 and 210 components: the FFT fill's arithmetic about a sixth of
// the recurrence's, kFftCost ~ 3; 4 leans to the recurrence)
constexpr double kMaxFftSamples = 1 << 22;
constexpr double kFftCost = 4.0;
// the largest phase drift, over the served times, of a component whose
// frequency is taken as its whole multiple of d_omega [rad]
constexpr double kPhaseTolerance = 1e-6;

// FFTW's planner is not thread-safe (its execute functions are)
std::mutex& FftwPlannerMutex() {
  static std::mutex m;
  return m;
}

// the smallest 2^a 3^b 5^c 7^d >= n (FFTW's fast sizes)
int NextSmooth(int n) {
  for (int m = std::max(n, 1);; ++m) {
    int r = m;
    for (int p : {2, 3, 5, 7}) {
      while (r % p == 0) r /= p;
    }
    if (r == 1) return m;
  }
}

// d_omega > 0 such that every component's frequency is a whole multiple of
// it within kPhaseTolerance of drift over [0, t_end] (a DFT's bins, measured
// waves, HydroDyn's WaveMod 2 seas); 0 when the smallest gap between
// distinct frequencies is not such a spacing (random frequencies in bins)
double CommonFrequencySpacing(const std::vector<WaveComponent>& components,
                              double t_end) {
  std::vector<double> w;
  for (const WaveComponent& c : components) w.push_back(c.omega);
  std::sort(w.begin(), w.end());
  if (!(w.front() > 0.0)) return 0.0;
  double gap = w.front();  // one frequency: its own spacing
  for (size_t i = 1; i < w.size(); ++i) {
    const double d = w[i] - w[i - 1];
    if (d > 1e-9 * w[i]) gap = std::min(gap, d);
  }
  // the spacing fitted to all (least squares over the multiples): a gap
  // between two rounded frequencies is off by their rounding, and the
  // largest multiple would carry that many times it
  double num = 0.0, den = 0.0;
  for (double omega : w) {
    const double j = std::round(omega / gap);
    if (j < 1.0) return 0.0;
    num += j * omega;
    den += j * j;
  }
  gap = num / den;
  const double span = std::max(t_end, 1.0);
  for (double omega : w) {
    const double j = std::round(omega / gap);
    if (j < 1.0 || std::abs(omega - j * gap) * span > kPhaseTolerance) {
      return 0.0;
    }
  }
  return gap;
}

}  // namespace

struct PrecomputedWaveField::Impl {
  // A tile: kTile x kTile lattice points (xi columns x levels), every time,
  // or (surface tiles) kTile columns at the surface. Filled once under its
  // mutex; `ready` is the fast check.
  struct Tile {
    std::atomic<bool> ready{false};
    std::mutex mutex;
    // time-major, so that one time's points (what a time slice reads) are
    // contiguous: vol [time][column][kQ][level] (a column's levels of one
    // quantity adjacent, as a slice holds them), surf [time][column][kS]
    std::unique_ptr<float[], TileFree> data;
  };
  struct Heading {
    double cb = 1.0, sb = 0.0;
    std::vector<WaveComponent> components;
    double xi0 = 0.0;  // xi of column 0
    int n_xi = 0;
    int n_xt = 0;      // tiles along xi
    // per component and level, the factors of cos(theta) (U, Az, P) and of
    // sin(theta) (W, Ah): coef_c[(n * n_z + j) * 3 + q], coef_s[... * 2 + q]
    std::vector<float> coef_c, coef_s;
    // per component, the surface factors of cos (eta, Uz, Azz, Pz) and of
    // sin (Wz, Ahz)
    std::vector<double> surf_c, surf_s;
    // with the field's horizontal acceleration factors R_n only: the cos
    // part Im R_n of Ah per component and level (coef_ahc[n * n_z + j]) and
    // of Ahz (surf_ahc[n]); Re R_n is folded into coef_s and surf_s
    bool has_factors = false;
    std::vector<std::complex<double>> factors;  // per component
    std::vector<float> coef_ahc;
    std::vector<double> surf_ahc;
    // per component, its FFT bin j_n (omega_n = j_n d_omega); FFT fill only
    std::vector<int> bins;
    std::vector<std::unique_ptr<Tile>> vol;   // [xt * n_zt + zt]
    std::vector<std::unique_ptr<Tile>> surf;  // [xt]
    int vol_base = 0, surf_base = 0;          // their first slice ids
  };

  // A thread's time slices at one time: per tile it used, the lattice
  // points it used interpolated to that time (room for kTile x kTile x kQ
  // floats, or kTile x kS for a surface tile; a point is interpolated on its
  // first use, so a body that touches a corner of a tile pays for that
  // corner). All the evaluations of a step at one time (RK4's two middle
  // stages, and a step's last stage with the next step's first) share them,
  // so each lattice point is interpolated in time once per time, not once
  // per query.
  struct Slices {
    unsigned long long owner = 0;  // the Impl's uid
    double t = 0.0;
    TimeStencil ts;
    std::vector<int> slot;  // per slice id: index into buffers, or -1
    std::vector<int> used;  // ids sliced at t
    std::vector<std::unique_ptr<float[]>> buffers;
    // per buffer: its tile, and which of its points (bit p: point p, a
    // volume tile's column * kTile + level, or a surface tile's column) are
    // interpolated to t yet; a point is interpolated on its first use
    std::vector<const Tile*> tiles;
    std::vector<unsigned long long> done;
    size_t next = 0;  // buffers in use at t
  };
  int n_slice_ids = 0;
  // unique per field ever made (an address may be reused by a later one)
  const unsigned long long uid = NextUid();
  static unsigned long long NextUid() {
    static std::atomic<unsigned long long> next{1};
    return next++;
  }

  std::vector<Heading> headings;
  double z0 = 0.0;  // height of level 0
  int n_z = 0;      // levels (a multiple of kTile)
  int n_zt = 0;     // tiles along z
  int n_t = 0;
  double ramp_time = 0.0;
  double rho_g = 0.0;
  double grid_dt = 0.0, grid_dx = 0.0;
  double inv_dt = 0.0, inv_dx = 0.0;  // 1 / grid_dt, 1 / grid_dx
  mutable std::atomic<int> tiles_filled{0};
  mutable std::atomic<long long> bytes{0};
  mutable std::atomic<long long> fill_microseconds{0};
  mutable std::atomic<long long> fallback_points{0};

  // the FFT fill: samples per period (0: the recurrence fills), the plans
  // of one column's series (kTile levels x kQ, or kS at the surface)
  int fft_m = 0;
  double fft_period = 0.0;
  fftwf_plan vol_plan = nullptr, surf_plan = nullptr;
  ~Impl();

  // Kinematics' queries at the slices' time (inside the lattice's times)
  template <bool kGradient>
  void KinematicsOn(const LinearWaveField& direct,
                    const PrecomputedSeaGrid& grid, Slices& sl, double t,
                    double ramp, const std::vector<Eigen::Vector3d>& points,
                    std::vector<WaveKinematics>* out) const;

  // fills tile (xt, zt), or surface tile xt for zt < 0
  void Fill(const Heading& h, int xt, int zt, Tile* out) const;
  // the FFT's part of Fill: writes every time of the tile into data
  void FillByFft(const Heading& h, int xt, int zt, float* data) const;
  void FillByRecurrence(const Heading& h, int xt, int zt, float* data) const;

  // the stencil of a heading's lattice columns at one point
  struct Column {
    int c0 = 0;  // first column
    double wx[4], dx[4];
  };
  // at (x, y): each heading's column stencil (cols, one per heading) and
  // the elevation summed over headings, with its horizontal gradient
  // unless eta_x is null (then the stencils' derivative weights are not
  // set either) and, given curvature, its second derivatives xx, xy, yy;
  // before the ramp; false outside the lattice
  bool SurfaceAt(Slices& sl, double x, double y, Column* cols, double* eta,
                 double* eta_x, double* eta_y,
                 double* curvature = nullptr) const {
    const bool slope = eta_x != nullptr;
    *eta = 0.0;
    if (slope) *eta_x = *eta_y = 0.0;
    if (curvature != nullptr) curvature[0] = curvature[1] = curvature[2] = 0.0;
    for (size_t g = 0; g < headings.size(); ++g) {
      const Heading& hd = headings[g];
      const double xi = x * hd.cb + y * hd.sb;
      double f;
      if (!Locate(xi, hd.xi0, inv_dx, hd.n_xi, &cols[g].c0, &f)) {
        return false;
      }
      Weights(f, cols[g].wx, slope ? cols[g].dx : nullptr);
      double e = 0.0, de = 0.0, dde = 0.0;
      double d2[4] = {0, 0, 0, 0};
      if (curvature != nullptr) SecondWeights(f, d2);
      const bool one_tile = cols[g].c0 % kTile <= kTile - 4;
      const float* first = Surf(sl, hd, cols[g].c0, one_tile ? 4 : 1);
      for (int a = 0; a < 4; ++a) {
        // consecutive columns of one tile are kS apart in its slice
        const double v =
            (one_tile ? first + a * kS : Surf(sl, hd, cols[g].c0 + a))[0];
        e += cols[g].wx[a] * v;
        if (slope) de += cols[g].dx[a] * v;
        if (curvature != nullptr) dde += d2[a] * v;
      }
      *eta += e;
      if (slope) {
        de *= inv_dx;
        *eta_x += de * hd.cb;
        *eta_y += de * hd.sb;
      }
      if (curvature != nullptr) {
        dde *= inv_dx * inv_dx;
        curvature[0] += dde * hd.cb * hd.cb;
        curvature[1] += dde * hd.cb * hd.sb;
        curvature[2] += dde * hd.sb * hd.sb;
      }
    }
    return true;
  }

  // this thread's slices at time t, or null when t is outside the lattice
  // (the caller then sums directly)
  Slices* SlicesFor(double t, double dt) const {
    TimeStencil ts;
    double tf;
    if (!Locate(t, -kTimeGhost * dt, inv_dt, n_t, &ts.first, &tf)) {
      return nullptr;
    }
    Weights(tf, ts.w, nullptr);
    return &SlicesAt(t, ts);
  }

  // this thread's slices at time t (stencil ts), emptied when t changes
  Slices& SlicesAt(double t, const TimeStencil& ts) const {
    thread_local Slices sl;
    if (sl.owner != uid) {
      sl.owner = uid;
      sl.slot.assign(n_slice_ids, -1);
      sl.used.clear();
      sl.next = 0;
      sl.t = t;
      sl.ts = ts;
    } else if (sl.t != t) {
      for (int id : sl.used) sl.slot[id] = -1;
      sl.used.clear();
      sl.next = 0;
      sl.t = t;
      sl.ts = ts;
    }
    return sl;
  }
  // the buffer of slice id at the slices' time, made (empty) on first use
  int SliceSlot(Slices& sl, int id, const Tile* tile) const {
    if (sl.slot[id] >= 0) return sl.slot[id];
    if (sl.next == sl.buffers.size()) {
      sl.buffers.emplace_back(new float[kTile * kTile * kQ]);
      sl.tiles.push_back(nullptr);
      sl.done.push_back(0);
    }
    sl.slot[id] = static_cast<int>(sl.next);
    sl.tiles[sl.next] = tile;
    sl.done[sl.next] = 0;
    sl.used.push_back(id);
    return static_cast<int>(sl.next++);
  }
  // a volume tile's slice: its slot (the tile filled first if need be)
  int VolSlot(Slices& sl, const Heading& h, int xt, int zt) const {
    const int id = h.vol_base + xt * n_zt + zt;
    if (sl.slot[id] >= 0) return sl.slot[id];
    Tile* t = h.vol[static_cast<size_t>(xt) * n_zt + zt].get();
    if (!t->ready.load(std::memory_order_acquire)) Fill(h, xt, zt, t);
    return SliceSlot(sl, id, t);
  }
  // interpolates to the slices' time the points of `need` (bits of local
  // points) of a volume slice that are not done yet, by quads (4 levels of
  // a column: one float vector per quantity and time; a point already done
  // in a quad is recomputed to the same value)
  void VolPoints(Slices& sl, int slot, unsigned long long need) const {
    const unsigned long long missing = need & ~sl.done[slot];
    if (missing == 0) return;
    // bit 4k set: quad k has a missing point
    const unsigned long long m1 = missing | (missing >> 1);
    unsigned long long quads = (m1 | (m1 >> 2)) & 0x1111111111111111ull;
    sl.done[slot] |= quads * 0xF;  // the quads' points
    const float* data = sl.tiles[slot]->data.get();
    float* out = sl.buffers[slot].get();
    const float w0 = static_cast<float>(sl.ts.w[0]);
    const float w1 = static_cast<float>(sl.ts.w[1]);
    const float w2 = static_cast<float>(sl.ts.w[2]);
    const float w3 = static_cast<float>(sl.ts.w[3]);
    constexpr int kStride = kTile * kTile * kQ;  // one time's points
    const float* at = data + static_cast<size_t>(sl.ts.first) * kStride;
    while (quads != 0) {
      const int p = __builtin_ctzll(quads);  // the quad's first point
      quads &= quads - 1;
      // tile and slice alike: (column, q, level)
      const int first = (p / kTile) * kQ * kTile + p % kTile;
      for (int q = 0; q < kQ; ++q) {
        const int i = first + q * kTile;
        F4 r0, r1, r2, r3;
        std::memcpy(&r0, at + i, sizeof(F4));
        std::memcpy(&r1, at + kStride + i, sizeof(F4));
        std::memcpy(&r2, at + 2 * kStride + i, sizeof(F4));
        std::memcpy(&r3, at + 3 * kStride + i, sizeof(F4));
        const F4 r = w0 * r0 + w1 * r1 + w2 * r2 + w3 * r3;
        std::memcpy(out + i, &r, sizeof(F4));
      }
    }
  }
  // A volume slice holds its points by (column, quantity, level): the kQ
  // values of lattice point (column, level) at the slices' time are
  // Vol(...)[q kTile], q = 0..kQ-1, and the next levels of the same tile
  // follow each one directly (4 levels of a quantity: 4 adjacent floats).
  static int SliceIndex(int column, int level) {
    return (column % kTile) * kQ * kTile + level % kTile;
  }
  // The points (column + a, level + c), a < columns, c < levels, all in one
  // tile, interpolated to the slices' time: returns Vol of the first; column
  // + a is a kQ kTile further, level + c is c further.
  const float* Vol(Slices& sl, const Heading& h, int column, int level,
                   int columns = 1, int levels = 1) const {
    const int slot = VolSlot(sl, h, column / kTile, level / kTile);
    const int local = (column % kTile) * kTile + level % kTile;
    const unsigned long long run = ((1ull << levels) - 1) << local;
    unsigned long long need = 0;
    for (int a = 0; a < columns; ++a) need |= run << (a * kTile);
    VolPoints(sl, slot, need);
    return sl.buffers[slot].get() + SliceIndex(column, level);
  }
  // the kS surface values of `count` consecutive columns from `column`, all
  // in one tile, at the slices' time (the next kS apart)
  const float* Surf(Slices& sl, const Heading& h, int column,
                    int count = 1) const {
    const int xt = column / kTile;
    const int id = h.surf_base + xt;
    const int local = column % kTile;
    int slot = sl.slot[id];
    if (slot < 0) {
      Tile* t = h.surf[xt].get();
      if (!t->ready.load(std::memory_order_acquire)) Fill(h, xt, -1, t);
      slot = SliceSlot(sl, id, t);
    }
    float* out = sl.buffers[slot].get();
    unsigned long long missing =
        (((1ull << count) - 1) << local) & ~sl.done[slot];
    if (missing != 0) {
      sl.done[slot] |= missing;
      const float* data = sl.tiles[slot]->data.get();
      while (missing != 0) {
        const int c = __builtin_ctzll(missing);
        missing &= missing - 1;
        const float* v =
            data + (static_cast<size_t>(sl.ts.first) * kTile + c) * kS;
        for (int q = 0; q < kS; ++q) {
          double x = 0.0;
          for (int b = 0; b < 4; ++b) x += sl.ts.w[b] * v[b * kTile * kS + q];
          out[c * kS + q] = static_cast<float>(x);
        }
      }
    }
    return out + local * kS;
  }
};

namespace {
double Seconds(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() -
                                       start)
      .count();
}
}  // namespace

void PrecomputedWaveField::Impl::Fill(const Heading& h, int xt, int zt,
                                      Tile* out) const {
  std::lock_guard<std::mutex> lock(out->mutex);
  if (out->ready.load(std::memory_order_relaxed)) return;
  const auto start = std::chrono::steady_clock::now();
  const bool surface = zt < 0;
  // one time's values of the tile (time-major: see Tile)
  const size_t time_size = surface ? static_cast<size_t>(kTile) * kS
                                   : static_cast<size_t>(kTile) * kTile * kQ;
  const size_t total = time_size * n_t;
  // every entry is written below (columns past the lattice's end, never
  // read, are zeroed)
  std::unique_ptr<float[], TileFree> data(AllocateTile(total));
  const int last_column = std::min(kTile, h.n_xi - xt * kTile);
  if (last_column < kTile) std::fill(data.get(), data.get() + total, 0.0f);
  if (fft_m > 0) {
    FillByFft(h, xt, zt, data.get());
  } else {
    FillByRecurrence(h, xt, zt, data.get());
  }
  out->data = std::move(data);
  bytes.fetch_add(static_cast<long long>(total * sizeof(float)));
  tiles_filled.fetch_add(1);
  fill_microseconds.fetch_add(static_cast<long long>(Seconds(start) * 1e6));
  out->ready.store(true, std::memory_order_release);
}

void PrecomputedWaveField::Impl::FillByRecurrence(const Heading& h, int xt,
                                                  int zt, float* data) const {
  const bool surface = zt < 0;
  const int n_c = static_cast<int>(h.components.size());
  const int j0 = surface ? 0 : zt * kTile;
  const size_t time_size = surface ? static_cast<size_t>(kTile) * kS
                                   : static_cast<size_t>(kTile) * kTile * kQ;
  const double dt = grid_dt;
  std::vector<double> c(n_c), s(n_c), rc(n_c), rs(n_c);
  for (int n = 0; n < n_c; ++n) {
    rc[n] = std::cos(h.components[n].omega * dt);
    rs[n] = std::sin(h.components[n].omega * dt);
  }
  // float sums: each term is below 6e-8 relative, far inside the lattice's
  // interpolation error, and twice as many fit a vector register
  float acc_c[3 * kTile], acc_s[2 * kTile];
  for (int l = 0; l < kTile; ++l) {
    const int column = xt * kTile + l;
    if (column >= h.n_xi) break;
    const double xi = h.xi0 + column * grid_dx;
    // column l's values at time m: col + m * time_size
    float* col = data +
                 l * (surface ? static_cast<size_t>(kS)
                              : static_cast<size_t>(kTile) * kQ);
    for (int m = 0; m < n_t; ++m) {
      const double t = (m - kTimeGhost) * dt;
      if (m % kRenewSteps == 0) {
        for (int n = 0; n < n_c; ++n) {
          const WaveComponent& wc = h.components[n];
          const double theta = wc.k * xi - wc.omega * t + wc.phase;
          c[n] = std::cos(theta);
          s[n] = std::sin(theta);
        }
      }
      if (surface) {
        double sc[4] = {0, 0, 0, 0}, ss[2] = {0, 0};
        for (int n = 0; n < n_c; ++n) {
          for (int q = 0; q < 4; ++q) sc[q] += h.surf_c[4 * n + q] * c[n];
          for (int q = 0; q < 2; ++q) ss[q] += h.surf_s[2 * n + q] * s[n];
        }
        if (h.has_factors) {
          for (int n = 0; n < n_c; ++n) ss[1] += h.surf_ahc[n] * c[n];
        }
        float* sf = col + static_cast<size_t>(m) * time_size;
        sf[0] = static_cast<float>(sc[0]);  // eta
        sf[1] = static_cast<float>(sc[1]);  // Uz
        sf[2] = static_cast<float>(ss[0]);  // Wz
        sf[3] = static_cast<float>(ss[1]);  // Ahz
        sf[4] = static_cast<float>(sc[2]);  // Azz
        sf[5] = static_cast<float>(sc[3]);  // Pz
      } else {
        // in float vectors of 4 (the compiler left part of these loops
        // scalar): element by element the same products and sums
        constexpr int kC = 3 * kTile / 4, kSn = 2 * kTile / 4;
        F4 vc[kC], vs[kSn];
        for (F4& v : vc) v = F4{0, 0, 0, 0};
        for (F4& v : vs) v = F4{0, 0, 0, 0};
        for (int n = 0; n < n_c; ++n) {
          const float cn = static_cast<float>(c[n]);
          const float sn = static_cast<float>(s[n]);
          const float* pc =
              h.coef_c.data() + (static_cast<size_t>(n) * n_z + j0) * 3;
          const float* ps =
              h.coef_s.data() + (static_cast<size_t>(n) * n_z + j0) * 2;
          for (int k = 0; k < kC; ++k) {
            F4 p;
            std::memcpy(&p, pc + 4 * k, sizeof(p));
            vc[k] += p * cn;
          }
          for (int k = 0; k < kSn; ++k) {
            F4 p;
            std::memcpy(&p, ps + 4 * k, sizeof(p));
            vs[k] += p * sn;
          }
        }
        std::memcpy(acc_c, vc, sizeof(vc));
        std::memcpy(acc_s, vs, sizeof(vs));
        if (h.has_factors) {
          // the cos part of the factored Ah, level by level
          for (int n = 0; n < n_c; ++n) {
            const float cn = static_cast<float>(c[n]);
            const float* pa =
                h.coef_ahc.data() + static_cast<size_t>(n) * n_z + j0;
            for (int j = 0; j < kTile; ++j) acc_s[2 * j + 1] += pa[j] * cn;
          }
        }
        float* v = col + static_cast<size_t>(m) * time_size;
        for (int j = 0; j < kTile; ++j) {
          v[0 * kTile + j] = acc_c[3 * j + 0];  // U
          v[1 * kTile + j] = acc_s[2 * j + 0];  // W
          v[2 * kTile + j] = acc_s[2 * j + 1];  // Ah
          v[3 * kTile + j] = acc_c[3 * j + 1];  // Az
          v[4 * kTile + j] = acc_c[3 * j + 2];  // P
        }
      }
      // theta decreases by omega dt per sample
      for (int n = 0; n < n_c; ++n) {
        const double cn = c[n] * rc[n] + s[n] * rs[n];
        s[n] = s[n] * rc[n] - c[n] * rs[n];
        c[n] = cn;
      }
    }
  }
}

// The FFT fill of one tile, column by column. A cos-type quantity of factor
// f_n, f_n cos(theta_n) with theta_n = k_n xi + eps_n - j_n d_omega t, is
// at t = m' T / M the real inverse transform's 2 Re sum Y_j e^{2 pi i j m'/M}
// with Y_{j_n} = f_n e^{-i phi_n} / 2, phi_n = k_n xi + eps_n; a sin-type
// one has Y_{j_n} = i f_n e^{-i phi_n} / 2. Components sharing a bin add.
// Tile sample m is time (m - kTimeGhost) dt, so m' = (m - kTimeGhost) mod M
// (the sea repeats with its period).
void PrecomputedWaveField::Impl::FillByFft(const Heading& h, int xt, int zt,
                                           float* data) const {
  const bool surface = zt < 0;
  const int n_c = static_cast<int>(h.components.size());
  const int j0 = surface ? 0 : zt * kTile;
  const int n_series = surface ? kS : kTile * kQ;  // per column
  const size_t time_size = static_cast<size_t>(kTile) * n_series;
  const int m = fft_m, n_half = fft_m / 2 + 1;
  struct FftFree {
    void operator()(void* p) const { fftwf_free(p); }
  };
  std::unique_ptr<fftwf_complex[], FftFree> spectrum(
      fftwf_alloc_complex(static_cast<size_t>(n_series) * n_half));
  std::unique_ptr<float[], FftFree> series(
      fftwf_alloc_real(static_cast<size_t>(n_series) * m));
  if (spectrum == nullptr || series == nullptr) throw std::bad_alloc();
  for (int l = 0; l < kTile; ++l) {
    const int column = xt * kTile + l;
    if (column >= h.n_xi) break;
    const double xi = h.xi0 + column * grid_dx;
    std::memset(spectrum.get(), 0,
                sizeof(fftwf_complex) * static_cast<size_t>(n_series) * n_half);
    for (int n = 0; n < n_c; ++n) {
      const WaveComponent& wc = h.components[n];
      const double phi = wc.k * xi + wc.phase;
      // half of e^{-i phi}, and of i e^{-i phi}
      const double er = 0.5 * std::cos(phi), ei = -0.5 * std::sin(phi);
      const int j = h.bins[n];
      auto add = [&](int series_index, double f, bool sine) {
        fftwf_complex& y = spectrum[static_cast<size_t>(series_index) * n_half + j];
        if (sine) {
          y[0] += static_cast<float>(-f * ei);
          y[1] += static_cast<float>(f * er);
        } else {
          y[0] += static_cast<float>(f * er);
          y[1] += static_cast<float>(f * ei);
        }
      };
      if (surface) {
        // stored: eta, Uz, Wz, Ahz, Azz, Pz (see Fill by recurrence)
        const double* c = &h.surf_c[4 * n];
        const double* sn = &h.surf_s[2 * n];
        add(0, c[0], false);
        add(1, c[1], false);
        add(2, sn[0], true);
        add(3, sn[1], true);
        if (h.has_factors) add(3, h.surf_ahc[n], false);
        add(4, c[2], false);
        add(5, c[3], false);
      } else {
        for (int jj = 0; jj < kTile; ++jj) {
          const float* pc =
              &h.coef_c[(static_cast<size_t>(n) * n_z + j0 + jj) * 3];
          const float* ps =
              &h.coef_s[(static_cast<size_t>(n) * n_z + j0 + jj) * 2];
          // stored per column as U, W, Ah, Az, P, each over the levels
          add(0 * kTile + jj, pc[0], false);
          add(1 * kTile + jj, ps[0], true);
          add(2 * kTile + jj, ps[1], true);
          if (h.has_factors) {
            add(2 * kTile + jj,
                h.coef_ahc[static_cast<size_t>(n) * n_z + j0 + jj], false);
          }
          add(3 * kTile + jj, pc[1], false);
          add(4 * kTile + jj, pc[2], false);
        }
      }
    }
    fftwf_execute_dft_c2r(surface ? surf_plan : vol_plan, spectrum.get(),
                          series.get());
    float* col = data + static_cast<size_t>(l) * n_series;
    const float* x = series.get();
    for (int t = 0; t < n_t; ++t) {
      int mp = (t - kTimeGhost) % m;
      if (mp < 0) mp += m;
      float* v = col + static_cast<size_t>(t) * time_size;
      for (int q = 0; q < n_series; ++q) {
        v[q] = x[static_cast<size_t>(q) * m + mp];
      }
    }
  }
}

double AutomaticResolution(const LinearWaveField& field) {
  // W: the share of the lattice's worst-case error the sea sees, weighting
  // each component's relative error (omega / omega_max)^4 by its
  // acceleration variance (a omega^2)^2: 1 for one component, ~0.1 for a
  // broad spectrum whose short waves carry little
  double omega_max = 0.0;
  for (const WaveComponent& c : field.components()) {
    omega_max = std::max(omega_max, c.omega);
  }
  if (!(omega_max > 0.0)) return kBaseResolution;
  double num = 0.0, den = 0.0;
  for (const WaveComponent& c : field.components()) {
    const double x = c.omega / omega_max;
    const double w = std::pow(c.amplitude * c.omega * c.omega, 2);
    num += w * x * x * x * x;
    den += w;
  }
  const double share = den > 0.0 ? num / den : 1.0;
  return std::min(kMaxResolution,
                  kBaseResolution / std::pow(std::max(share, 1e-6), 0.25));
}

PrecomputedSeaGrid AutomaticSeaGrid(const LinearWaveField& field,
                                    double resolution, double t_end,
                                    const Eigen::Vector2d& box_min,
                                    const Eigen::Vector2d& box_max,
                                    double z_min) {
  if (!(resolution > 0.0)) resolution = AutomaticResolution(field);
  double omega_max = 0.0, k_max = 0.0;
  for (const WaveComponent& c : field.components()) {
    omega_max = std::max(omega_max, c.omega);
    k_max = std::max(k_max, c.k);
  }
  PrecomputedSeaGrid g;
  g.resolution = resolution;
  g.dt = omega_max > 0.0 ? resolution / omega_max : 1.0;
  g.dx = k_max > 0.0 ? resolution / k_max : 1.0;
  g.dz = g.dx;
  g.t_end = t_end;
  g.box_min = box_min;
  g.box_max = box_max;
  g.z_min = std::max(z_min, -field.sea().depth);
  return g;
}

PrecomputedWaveField::PrecomputedWaveField(
    std::shared_ptr<const LinearWaveField> direct,
    const PrecomputedSeaGrid& grid)
    : direct_(std::move(direct)), grid_(grid), impl_(new Impl) {
  CHECK(direct_ != nullptr);
  CHECK(grid_.dt > 0.0 && grid_.dx > 0.0 && grid_.dz > 0.0)
      << "PrecomputedWaveField: spacings must be positive";
  CHECK(std::isfinite(grid_.t_end) && grid_.t_end >= 0.0);
  CHECK(std::isfinite(grid_.z_min) && grid_.z_min <= 0.0);
  CHECK((grid_.box_max.array() >= grid_.box_min.array()).all());
  Impl& im = *impl_;
  // the FFT fill when the frequencies are commensurate and it is cheaper:
  // dt shortened to divide the period into a 7-smooth number of samples
  if (grid_.fill != SeaFill::kRecurrence && !direct_->components().empty()) {
    const double d_omega =
        CommonFrequencySpacing(direct_->components(), grid_.t_end);
    if (d_omega > 0.0) {
      const double period = 2.0 * M_PI / d_omega;
      const double samples = std::ceil(period / grid_.dt * (1.0 - 1e-12));
      if (samples <= kMaxFftSamples) {
        const int m = NextSmooth(static_cast<int>(samples));
        const double dt = period / m;
        // highest bin below Nyquist
        const bool resolved = direct_->MaxOmega() * dt < 0.9 * M_PI;
        std::set<long long> headings;
        for (const WaveComponent& c : direct_->components()) {
          headings.insert(
              std::llround(std::remainder(c.heading, 2.0 * M_PI) * 1e12));
        }
        // per series: the recurrence's n_t n_c products against the FFT's
        // ~ kFftCost M log2 M per heading (measured, see kFftCost)
        const double n_t = grid_.t_end / dt;
        const double recurrence_cost =
            n_t * static_cast<double>(direct_->components().size());
        const double fft_cost = kFftCost * static_cast<double>(headings.size()) *
                                m * std::log2(static_cast<double>(m));
        if (resolved &&
            (grid_.fill == SeaFill::kFft || fft_cost < recurrence_cost)) {
          im.fft_m = m;
          im.fft_period = period;
          grid_.dt = dt;
        }
      }
    }
  }
  im.grid_dt = grid_.dt;
  im.grid_dx = grid_.dx;
  im.inv_dt = 1.0 / grid_.dt;
  im.inv_dx = 1.0 / grid_.dx;
  const SeaProperties& sea = direct_->sea();
  const double h = sea.depth;
  im.ramp_time = direct_->ramp_time();
  im.rho_g = sea.density * sea.gravity;
  // levels z0 + j dz from one below z_min to two above the SWL
  im.z0 = grid_.z_min - grid_.dz;
  im.n_zt = (static_cast<int>(std::ceil((2.0 * grid_.dz - im.z0) / grid_.dz)) +
             2 + kTile - 1) / kTile;
  im.n_z = im.n_zt * kTile;
  im.n_t = static_cast<int>(std::ceil(grid_.t_end / grid_.dt)) + kTimeGhost + 4;
  if (im.fft_m > 0) {
    // one column's series at a time: kTile levels x kQ (kS at the surface)
    // spectra of m / 2 + 1 bins in, m samples out, each contiguous
    std::lock_guard<std::mutex> lock(FftwPlannerMutex());
    const int m = im.fft_m, n_half = m / 2 + 1;
    auto plan = [&](int n_series) {
      fftwf_complex* in =
          fftwf_alloc_complex(static_cast<size_t>(n_series) * n_half);
      float* out = fftwf_alloc_real(static_cast<size_t>(n_series) * m);
      CHECK(in != nullptr && out != nullptr);
      int n[1] = {m};
      // FFTW_ESTIMATE leaves the arrays untouched; the plan runs on others
      // of the same alignment (fftwf_alloc_*)
      fftwf_plan p = fftwf_plan_many_dft_c2r(1, n, n_series, in, nullptr, 1,
                                             n_half, out, nullptr, 1, m,
                                             FFTW_ESTIMATE);
      fftwf_free(in);
      fftwf_free(out);
      CHECK(p != nullptr) << "PrecomputedWaveField: no FFTW plan for " << m;
      return p;
    };
    im.vol_plan = plan(kTile * kQ);
    im.surf_plan = plan(kS);
  }

  // one lattice per distinct heading (to 1e-12 rad)
  std::map<long long, int> by_heading;
  const std::vector<std::complex<double>>& factors =
      direct_->horizontal_acceleration_factors();
  for (size_t n = 0; n < direct_->components().size(); ++n) {
    const WaveComponent& c = direct_->components()[n];
    const double beta = std::remainder(c.heading, 2.0 * M_PI);
    const long long key = std::llround(beta * 1e12);
    auto it = by_heading.find(key);
    if (it == by_heading.end()) {
      it = by_heading.emplace(key, static_cast<int>(im.headings.size())).first;
      im.headings.emplace_back();
      im.headings.back().cb = std::cos(beta);
      im.headings.back().sb = std::sin(beta);
    }
    im.headings[it->second].components.push_back(c);
    if (!factors.empty()) {
      im.headings[it->second].has_factors = true;
      im.headings[it->second].factors.push_back(factors[n]);
    }
  }
  for (Impl::Heading& hd : im.headings) {
    // the xi range of the box's corners, two ghost columns each side
    double lo = INFINITY, hi = -INFINITY;
    for (double x : {grid_.box_min.x(), grid_.box_max.x()}) {
      for (double y : {grid_.box_min.y(), grid_.box_max.y()}) {
        const double xi = x * hd.cb + y * hd.sb;
        lo = std::min(lo, xi);
        hi = std::max(hi, xi);
      }
    }
    hd.xi0 = lo - 2.0 * grid_.dx;
    hd.n_xi = static_cast<int>(std::ceil((hi - lo) / grid_.dx)) + 5;
    hd.n_xt = (hd.n_xi + kTile - 1) / kTile;
    hd.vol_base = im.n_slice_ids;
    hd.surf_base = hd.vol_base + hd.n_xt * im.n_zt;
    im.n_slice_ids = hd.surf_base + hd.n_xt;
    for (int i = 0; i < hd.n_xt; ++i) {
      hd.surf.push_back(std::make_unique<Impl::Tile>());
      for (int j = 0; j < im.n_zt; ++j) {
        hd.vol.push_back(std::make_unique<Impl::Tile>());
      }
    }
    // the factors of each component at each level
    const int n_c = static_cast<int>(hd.components.size());
    if (im.fft_m > 0) {
      const double d_omega = 2.0 * M_PI / im.fft_period;
      for (const WaveComponent& c : hd.components) {
        hd.bins.push_back(static_cast<int>(std::llround(c.omega / d_omega)));
      }
    }
    hd.coef_c.assign(static_cast<size_t>(n_c) * im.n_z * 3, 0.0);
    hd.coef_s.assign(static_cast<size_t>(n_c) * im.n_z * 2, 0.0);
    hd.surf_c.assign(static_cast<size_t>(n_c) * 4, 0.0);
    hd.surf_s.assign(static_cast<size_t>(n_c) * 2, 0.0);
    if (hd.has_factors) {
      hd.coef_ahc.assign(static_cast<size_t>(n_c) * im.n_z, 0.0f);
      hd.surf_ahc.assign(n_c, 0.0);
    }
    for (int n = 0; n < n_c; ++n) {
      // Ah = a w^2 C (Re R sin + Im R cos) with a factor R
      const double f_re = hd.has_factors ? hd.factors[n].real() : 1.0;
      const double f_im = hd.has_factors ? hd.factors[n].imag() : 0.0;
      const WaveComponent& c = hd.components[n];
      const double a = c.amplitude, w = c.omega, aw = a * w, k = c.k;
      const internal::DepthFactors df = internal::DepthFactorsOf(k, h);
      for (int j = 0; j < im.n_z; ++j) {
        const internal::DepthValues d =
            internal::DepthFunctions(k, im.z0 + j * grid_.dz, df);
        float* pc = &hd.coef_c[(static_cast<size_t>(n) * im.n_z + j) * 3];
        float* ps = &hd.coef_s[(static_cast<size_t>(n) * im.n_z + j) * 2];
        pc[0] = Factor(aw * d.c);       // U
        pc[1] = Factor(-w * aw * d.s);  // Az
        pc[2] = Factor(a * d.p);        // P
        ps[0] = Factor(aw * d.s);       // W
        ps[1] = Factor(f_re * w * aw * d.c);   // Ah
        if (hd.has_factors) {
          hd.coef_ahc[static_cast<size_t>(n) * im.n_z + j] =
              Factor(f_im * w * aw * d.c);
        }
      }
      // at ze = 0 (for extrapolation stretching)
      const internal::DepthValues d0 = internal::DepthFunctions(k, 0.0, df);
      const double fc0 = d0.c, fs0 = d0.s, fp_z0 = d0.p_z;
      hd.surf_c[4 * n + 0] = a;                   // eta
      hd.surf_c[4 * n + 1] = aw * k * fs0;        // Uz
      hd.surf_c[4 * n + 2] = -w * aw * k * fc0;   // Azz
      hd.surf_c[4 * n + 3] = a * fp_z0;           // Pz
      hd.surf_s[2 * n + 0] = aw * k * fc0;        // Wz
      hd.surf_s[2 * n + 1] = f_re * w * aw * k * fs0;  // Ahz
      if (hd.has_factors) hd.surf_ahc[n] = f_im * w * aw * k * fs0;
    }
  }
}

PrecomputedWaveField::~PrecomputedWaveField() = default;

PrecomputedWaveField::Impl::~Impl() {
  std::lock_guard<std::mutex> lock(FftwPlannerMutex());
  if (vol_plan != nullptr) fftwf_destroy_plan(vol_plan);
  if (surf_plan != nullptr) fftwf_destroy_plan(surf_plan);
}

PrecomputedSeaStats PrecomputedWaveField::stats() const {
  const Impl& im = *impl_;
  PrecomputedSeaStats s;
  s.headings = static_cast<int>(im.headings.size());
  for (const Impl::Heading& h : im.headings) {
    s.xi_points += h.n_xi;
    s.tiles_total += static_cast<int>(h.vol.size() + h.surf.size());
  }
  s.z_levels = im.n_z;
  s.time_samples = im.n_t;
  s.tiles_filled = im.tiles_filled.load();
  s.memory_mb = im.bytes.load() / 1e6;
  s.fill_seconds = im.fill_microseconds.load() * 1e-6;
  s.fallback_points = im.fallback_points.load();
  s.fft_fill = im.fft_m > 0;
  s.fft_samples = im.fft_m;
  s.fft_period = im.fft_period;
  return s;
}

void PrecomputedWaveField::Prefetch(const std::vector<Eigen::Vector3d>& points,
                                    int threads) const {
  const Impl& im = *impl_;
  // the tiles of the points' stencils at their heights
  std::vector<std::pair<const Impl::Heading*, int>> work;  // zt = -1: surface
  std::vector<char> seen;
  for (const Impl::Heading& h : im.headings) {
    seen.assign(h.vol.size() + h.surf.size(), 0);
    for (const Eigen::Vector3d& p : points) {
      const double xi = p.x() * h.cb + p.y() * h.sb;
      const int c = static_cast<int>(std::floor((xi - h.xi0) / grid_.dx));
      const int j = static_cast<int>(std::floor((p.z() - im.z0) / grid_.dz));
      if (c < 1 || j < 1) continue;
      for (int xt = (c - 1) / kTile; xt <= (c + 2) / kTile; ++xt) {
        if (xt < 0 || xt >= h.n_xt) continue;
        const size_t si = h.vol.size() + xt;
        if (!seen[si]) {
          seen[si] = 1;
          work.emplace_back(&h, -1 - xt);
        }
        for (int zt = (j - 1) / kTile; zt <= (j + 2) / kTile; ++zt) {
          if (zt < 0 || zt >= im.n_zt) continue;
          const size_t vi = static_cast<size_t>(xt) * im.n_zt + zt;
          if (seen[vi]) continue;
          seen[vi] = 1;
          work.emplace_back(&h, static_cast<int>(vi));
        }
      }
    }
  }
  std::atomic<size_t> next{0};
  auto worker = [&] {
    for (size_t i = next++; i < work.size(); i = next++) {
      const Impl::Heading& h = *work[i].first;
      const int w = work[i].second;
      if (w < 0) {
        Impl::Tile* t = h.surf[-1 - w].get();
        if (!t->ready.load(std::memory_order_acquire)) im.Fill(h, -1 - w, -1, t);
      } else {
        Impl::Tile* t = h.vol[w].get();
        if (!t->ready.load(std::memory_order_acquire)) {
          im.Fill(h, w / im.n_zt, w % im.n_zt, t);
        }
      }
    }
  };
  std::vector<std::thread> pool;
  const int n = std::min<int>(std::max(threads, 1), static_cast<int>(work.size()));
  for (int i = 1; i < n; ++i) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
}

void PrecomputedWaveField::Elevation(
    double t, const std::vector<Eigen::Vector2d>& points, bool with_gradient,
    std::vector<SurfaceSample>* out) const {
  CHECK(out != nullptr);
  const Impl& im = *impl_;
  const double ramp = RampFactor(t, im.ramp_time);
  if (direct_->components().empty() || ramp == 0.0) {
    out->assign(points.size(), SurfaceSample());
    return;
  }
  Impl::Slices* slices = im.SlicesFor(t, grid_.dt);
  if (slices == nullptr) {  // past the lattice's end
    im.fallback_points.fetch_add(static_cast<long long>(points.size()));
    direct_->Elevation(t, points, with_gradient, out);
    return;
  }
  Impl::Slices& sl = *slices;
  out->assign(points.size(), SurfaceSample());
  thread_local std::vector<Impl::Column> cols;
  cols.resize(im.headings.size());
  for (size_t i = 0; i < points.size(); ++i) {
    double eta, ex = 0.0, ey = 0.0, h[3];
    const bool inside =
        with_gradient
            ? im.SurfaceAt(sl, points[i].x(), points[i].y(), cols.data(),
                           &eta, &ex, &ey, h)
            : im.SurfaceAt(sl, points[i].x(), points[i].y(), cols.data(),
                           &eta, nullptr, nullptr);
    if (!inside) {
      im.fallback_points.fetch_add(1);
      std::vector<SurfaceSample> one_out;
      direct_->Elevation(t, {points[i]}, with_gradient, &one_out);
      (*out)[i] = one_out[0];
      continue;
    }
    (*out)[i].height = ramp * eta;
    if (with_gradient) {
      (*out)[i].gradient = ramp * Eigen::Vector2d(ex, ey);
      (*out)[i].curvature << h[0], h[1], h[1], h[2];
      (*out)[i].curvature *= ramp;
    }
  }
}

void PrecomputedWaveField::WettedSurface(
    double t, const std::vector<Eigen::Vector2d>& points, bool with_gradient,
    std::vector<SurfaceSample>* out) const {
  if (stretching() == Stretching::kNone) {
    CHECK(out != nullptr);
    out->assign(points.size(), SurfaceSample());
    return;
  }
  Elevation(t, points, with_gradient, out);
}

void PrecomputedWaveField::Kinematics(
    double t, const std::vector<Eigen::Vector3d>& points, bool with_gradient,
    std::vector<WaveKinematics>* out) const {
  CHECK(out != nullptr);
  const Impl& im = *impl_;
  const double ramp = RampFactor(t, im.ramp_time);
  if (direct_->components().empty() || ramp == 0.0) {
    out->assign(points.size(), WaveKinematics());
    return;
  }
  Impl::Slices* slices = im.SlicesFor(t, grid_.dt);
  if (slices == nullptr) {  // past the lattice's end
    im.fallback_points.fetch_add(static_cast<long long>(points.size()));
    direct_->Kinematics(t, points, with_gradient, out);
    return;
  }
  out->assign(points.size(), WaveKinematics());
  // one body per case, so that a double run's queries carry no gradient
  // work or branches
  if (with_gradient) {
    im.KinematicsOn<true>(*direct_, grid_, *slices, t, ramp, points, out);
  } else {
    im.KinematicsOn<false>(*direct_, grid_, *slices, t, ramp, points, out);
  }
}

template <bool kGradient>
void PrecomputedWaveField::Impl::KinematicsOn(
    const LinearWaveField& direct, const PrecomputedSeaGrid& grid, Slices& sl,
    double t, double ramp, const std::vector<Eigen::Vector3d>& points,
    std::vector<WaveKinematics>* out) const {
  const Impl& im = *this;
  const double h = direct.sea().depth;
  const Stretching stretching = direct.stretching();
  const double inv_dx = 1.0 / grid.dx, inv_dz = 1.0 / grid.dz;
  constexpr bool with_gradient = kGradient;
  thread_local std::vector<Column> cols;
  cols.resize(headings.size());

  for (size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3d& point = points[i];
    const double z = point.z();
    auto fallback = [&] {
      im.fallback_points.fetch_add(1);
      std::vector<WaveKinematics> one_out;
      direct.Kinematics(t, {point}, with_gradient, &one_out);
      (*out)[i] = one_out[0];
    };

    // the surface of every heading at this point: eta, and its gradient
    // (for the chain factors of a gradient)
    double eta, eta_x = 0.0, eta_y = 0.0;
    const bool inside =
        kGradient ? im.SurfaceAt(sl, point.x(), point.y(), cols.data(), &eta,
                                 &eta_x, &eta_y)
                  : im.SurfaceAt(sl, point.x(), point.y(), cols.data(), &eta,
                                 nullptr, nullptr);
    if (!inside) {
      fallback();
      continue;
    }
    eta *= ramp;
    eta_x *= ramp;
    eta_y *= ramp;
    const double surface = stretching == Stretching::kNone ? 0.0 : eta;
    if (z > surface) continue;  // above the wetted surface: zeros

    // evaluation height and chain factors, the rule of the direct sum
    EvaluationHeight eh;
    if (!internal::StretchedHeightOf(stretching, z, h, eta, eta_x, eta_y,
                                     &eh)) {
      continue;
    }
    const double ze = eh.ze, dz = eh.dz;
    const double ze_x = eh.ze_x, ze_y = eh.ze_y, ze_z = eh.ze_z;
    int j0;
    double fz;
    if (!Locate(ze, im.z0, inv_dz, im.n_z, &j0, &fz)) {
      fallback();
      continue;
    }
    double wz[4], dwz[4] = {0, 0, 0, 0};
    Weights(fz, wz, kGradient ? dwz : nullptr);
    const bool taylor = dz != 0.0;

    // per heading: the five at (xi, ze), their xi- and ze-derivatives
    double vel[3] = {0, 0, 0}, acc[3] = {0, 0, 0}, pres = 0.0;
    Eigen::Matrix3d du = Eigen::Matrix3d::Zero(), da = Eigen::Matrix3d::Zero();
    Eigen::Vector3d dp = Eigen::Vector3d::Zero();
    Eigen::Vector3d u_ze = Eigen::Vector3d::Zero(),
                    a_ze = Eigen::Vector3d::Zero();
    double p_ze = 0.0;
    for (size_t g = 0; g < im.headings.size(); ++g) {
      const Impl::Heading& hd = im.headings[g];
      const Impl::Column& cl = cols[g];
      double val[kQ] = {0}, dxi[kQ] = {0}, dze[kQ] = {0};
      double sz[kQ] = {0}, dsz[kQ] = {0};  // ze-derivatives at 0 (taylor)
      // per stencil column a, its 4 levels of quantity q:
      // col[a][q * stride[a] + c], c = 0..3; straight from the slice when
      // they lie in one tile (one lookup for all 4 columns when they do
      // too), else gathered
      const bool one_tile = cl.c0 % kTile <= kTile - 4;
      const bool levels_in_tile = j0 % kTile <= kTile - 4;
      const float* col[4];
      int stride[4];
      float gathered[4][kQ * 4];
      const float* col_lo = nullptr;  // column 0's split levels, one_tile
      const float* col_hi = nullptr;
      for (int a = 0; a < 4; ++a) {
        const int column = cl.c0 + a;
        if (levels_in_tile) {
          stride[a] = kTile;
          if (a > 0 && one_tile) {
            col[a] = col[0] + a * kQ * kTile;
          } else if (a == 0 && one_tile) {
            col[a] = im.Vol(sl, hd, column, j0, 4, 4);
          } else {
            col[a] = im.Vol(sl, hd, column, j0, 1, 4);
          }
        } else {
          // levels j0 .. j0 + n1 - 1 in one tile, the rest in the next up
          stride[a] = 4;
          const int n1 = kTile - j0 % kTile;
          const float *lo, *hi;
          if (a > 0 && one_tile) {
            lo = col_lo + a * kQ * kTile;
            hi = col_hi + a * kQ * kTile;
          } else {
            const int columns = one_tile ? 4 : 1;
            lo = im.Vol(sl, hd, column, j0, columns, n1);
            hi = im.Vol(sl, hd, column, j0 + n1, columns, 4 - n1);
            col_lo = lo;
            col_hi = hi;
          }
          for (int q = 0; q < kQ; ++q) {
            for (int c = 0; c < n1; ++c) {
              gathered[a][q * 4 + c] = lo[q * kTile + c];
            }
            for (int c = n1; c < 4; ++c) {
              gathered[a][q * 4 + c] = hi[q * kTile + c - n1];
            }
          }
          col[a] = gathered[a];
        }
      }
      // the tensor-product sums, the 4 levels at a time in a float vector
      // (float: 16 terms lose about 1e-7, far below the interpolation error)
      const F4 wz4 = {static_cast<float>(wz[0]), static_cast<float>(wz[1]),
                      static_cast<float>(wz[2]), static_cast<float>(wz[3])};
      const F4 dwz4 = {static_cast<float>(dwz[0]), static_cast<float>(dwz[1]),
                       static_cast<float>(dwz[2]), static_cast<float>(dwz[3])};
      for (int q = 0; q < kQ; ++q) {
        F4 acc = {0, 0, 0, 0}, acc_x = {0, 0, 0, 0}, acc_z = {0, 0, 0, 0};
        for (int a = 0; a < 4; ++a) {
          F4 levels;
          std::memcpy(&levels, col[a] + q * stride[a], sizeof(levels));
          const F4 lw = levels * wz4;
          acc += static_cast<float>(cl.wx[a]) * lw;
          if constexpr (kGradient) {
            acc_x += static_cast<float>(cl.dx[a]) * lw;
            acc_z += static_cast<float>(cl.wx[a]) * (levels * dwz4);
          }
        }
        val[q] = Sum(acc);
        if constexpr (kGradient) {
          dxi[q] = Sum(acc_x);
          dze[q] = Sum(acc_z);
        }
      }
      if (taylor) {
        for (int a = 0; a < 4; ++a) {
          const float* s = im.Surf(sl, hd, cl.c0 + a) + 1;
          for (int q = 0; q < kQ; ++q) {
            sz[q] += cl.wx[a] * s[q];
            if constexpr (kGradient) dsz[q] += cl.dx[a] * s[q];
          }
        }
      }
      // stored order of the surface derivatives: Uz, Wz, Ahz, Azz, Pz
      for (int q = 0; q < kQ; ++q) {
        if (taylor) val[q] += dz * sz[q];  // f(0) + dz f'(0)
        if constexpr (kGradient) {
          dxi[q] *= inv_dx;
          dze[q] *= inv_dz;
          if (taylor) {
            // the z-derivative of f(0) + dz f'(0) is f'(0)
            dxi[q] += dz * dsz[q] * inv_dx;
            dze[q] = sz[q];
          }
        }
      }
      const double cb = hd.cb, sb = hd.sb;
      vel[0] += val[0] * cb;
      vel[1] += val[0] * sb;
      vel[2] += val[1];
      acc[0] += val[2] * cb;
      acc[1] += val[2] * sb;
      acc[2] += val[3];
      pres += val[4];
      if (!with_gradient) continue;
      // at fixed ze: d/dx = cb d/dxi, d/dy = sb d/dxi
      du(0, 0) += dxi[0] * cb * cb;
      du(0, 1) += dxi[0] * cb * sb;
      du(1, 0) += dxi[0] * sb * cb;
      du(1, 1) += dxi[0] * sb * sb;
      du(2, 0) += dxi[1] * cb;
      du(2, 1) += dxi[1] * sb;
      da(0, 0) += dxi[2] * cb * cb;
      da(0, 1) += dxi[2] * cb * sb;
      da(1, 0) += dxi[2] * sb * cb;
      da(1, 1) += dxi[2] * sb * sb;
      da(2, 0) += dxi[3] * cb;
      da(2, 1) += dxi[3] * sb;
      dp(0) += dxi[4] * cb;
      dp(1) += dxi[4] * sb;
      u_ze += Eigen::Vector3d(dze[0] * cb, dze[0] * sb, dze[1]);
      a_ze += Eigen::Vector3d(dze[2] * cb, dze[2] * sb, dze[3]);
      p_ze += dze[4];
    }

    WaveKinematics& kin = (*out)[i];
    kin.velocity = ramp * Eigen::Vector3d(vel[0], vel[1], vel[2]);
    kin.acceleration = ramp * Eigen::Vector3d(acc[0], acc[1], acc[2]);
    kin.dynamic_pressure = ramp * im.rho_g * pres;
    if (!with_gradient) continue;
    const Eigen::Vector3d chain(ze_x, ze_y, ze_z);
    du += u_ze * chain.transpose();
    da += a_ze * chain.transpose();
    dp += p_ze * chain;
    kin.d_velocity = ramp * du;
    kin.d_acceleration = ramp * da;
    kin.d_dynamic_pressure = (ramp * im.rho_g) * dp;
  }
}

}  // namespace hydrofit
