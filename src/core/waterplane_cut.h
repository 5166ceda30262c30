// The part of one member element below a plane surface, exactly: its volume
// and first moments, for circular and rectangular sections. The strip
// loads cut an element across its axis where the axis meets the surface;
// the difference between that cut and the exact one (the wedge of a tilted
// member's slanted waterplane, the section of a horizontal member lying in
// the surface, a surface crossing an end face) is what the hydrostatic and
// Froude-Krylov correction of Dynamics::ComputeLoads applies
// (docs/physics.md, "The waterplane").
//
// Templated on the scalar so that Jets carry the derivatives through the
// cut's position and slope.

#ifndef HYDROFIT_CORE_WATERPLANE_CUT_H_
#define HYDROFIT_CORE_WATERPLANE_CUT_H_

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include "hydrofit/scalar.h"

namespace hydrofit {
namespace internal {

/// An element prism: from node 0 (s = 0) to node 1 (s = 1) along its axis,
/// section coordinates (r1, r2) along the section axes e1, e2. A point's
/// depth below the surface plane is d0 + s (d1 - d0) + c1 r1 + c2 r2.
/// The section is a circle of radius a1 (a2 unused) or a rectangle
/// |r1| <= a1, |r2| <= a2.
template <typename T>
struct PrismCut {
  /// Per unit A dl (section area times element length): the wet volume, its
  /// axial moment int s dV, and its lateral moments int r1 dV, int r2 dV.
  T volume = T(0.0), axial = T(0.0), lateral1 = T(0.0), lateral2 = T(0.0);
};

/// The wet fraction of the line at section offset with xi = c1 r1 + c2 r2
/// (len) and its int s ds (q): for the strip loads' cut, xi = 0.
template <typename T>
void WetLine(const T& d0, const T& d1, const T& xi, T* len, T* q) {
  const T a = d0 + xi, b = d1 + xi;  // depths at s = 0 and s = 1
  const bool wet_a = Value(a) >= 0.0, wet_b = Value(b) >= 0.0;
  if (wet_a && wet_b) {
    *len = T(1.0);
    *q = T(0.5);
  } else if (!wet_a && !wet_b) {
    *len = T(0.0);
    *q = T(0.0);
  } else {
    const T s = a / (a - b);  // where the line meets the plane
    if (wet_a) {
      *len = s;
      *q = T(0.5) * s * s;
    } else {
      *len = T(1.0) - s;
      *q = T(0.5) * (T(1.0) - s * s);
    }
  }
}

/// Largest |c1 r1 + c2 r2| over the section: outside [-extent, extent] of
/// the line depths, every line of the prism is wholly wet or wholly dry.
inline double SectionExtent(double c1, double c2, bool circular, double a1,
                            double a2) {
  if (circular) return a1 * std::sqrt(c1 * c1 + c2 * c2);
  return a1 * std::abs(c1) + a2 * std::abs(c2);
}

template <typename T>
PrismCut<T> CutPrismPieces(const T& d0, const T& d1, const T& c1,
                           const T& c2, bool circular, double a1, double a2);

/// The prism's part below the plane, exactly: when the plane crosses the
/// lateral surface only, by the closed form (linear in the slope, so smooth
/// through a vertical member in still water); otherwise by closed forms on
/// a circle's pieces and Gauss-Legendre on the polynomial pieces of a
/// rectangle.
template <typename T>
PrismCut<T> CutPrism(const T& d0, const T& d1, const T& c1, const T& c2,
                     bool circular, double a1, double a2) {
  PrismCut<T> out;
  const double extent =
      SectionExtent(Value(c1), Value(c2), circular, a1, a2);
  const double v0 = Value(d0), v1 = Value(d1);
  const bool wet_at_0 = v0 >= extent && -v1 > extent;
  const bool wet_at_1 = v1 >= extent && -v0 > extent;
  if (wet_at_0 || wet_at_1) {
    // Every line meets the plane inside the prism, at s* = (d0 + xi) /
    // (d0 - d1): len = s* (or 1 - s*) is linear in the section point, so
    // the volume is the axis's and the moments are the section's second
    // moments J / A (R^2 / 4 on a circle, a_i^2 / 3 on a rectangle) times
    // c / (d0 - d1).
    const T delta = d0 - d1;
    const double j1 = circular ? 0.25 * a1 * a1 : a1 * a1 / 3.0;
    const double j2 = circular ? 0.25 * a1 * a1 : a2 * a2 / 3.0;
    const T s0 = d0 / delta;
    const T quad = (j1 * c1 * c1 + j2 * c2 * c2) / (delta * delta);
    const double sign = wet_at_0 ? 1.0 : -1.0;
    out.volume = wet_at_0 ? s0 : T(1.0) - s0;
    out.axial = wet_at_0 ? T(0.5) * (s0 * s0 + quad)
                         : T(0.5) * (T(1.0) - s0 * s0 - quad);
    out.lateral1 = sign * j1 * c1 / delta;
    out.lateral2 = sign * j2 * c2 / delta;
    return out;
  }
  if (!(extent > 1e-12 * std::max(1.0, std::abs(v0) + std::abs(v1)))) {
    T len, q;  // every line alike: the axis's cut
    WetLine(d0, d1, T(0.0), &len, &q);
    out.volume = len;
    out.axial = q;
    return out;
  }
  if (std::abs(v0 - v1) <= 1e-6 * (std::abs(v0) + std::abs(v1) + extent)) {
    // Lying along the plane: the pieces' polynomials in s* would divide by
    // d0 - d1. To first order in d0 - d1 (an error of order its square),
    // the volume and lateral moments are those at the mean depth (they are
    // symmetric in d0, d1), and the axial moment is half the volume at
    // (d0 + 2 d1) / 3 (its derivatives weigh d0 and d1 by 1/6 and 1/3).
    const T mean = T(0.5) * (d0 + d1);
    const T third = (d0 + 2.0 * d1) / 3.0;
    out = CutPrismPieces(mean, mean, c1, c2, circular, a1, a2);
    out.axial = T(0.5) * CutPrismPieces(third, third, c1, c2, circular, a1,
                                        a2).volume;
    return out;
  }
  return CutPrismPieces(d0, d1, c1, c2, circular, a1, a2);
}

/// CutPrism's general case: the section cut into pieces where the lines'
/// wet state changes, each piece integrated exactly.
template <typename T>
PrismCut<T> CutPrismPieces(const T& d0, const T& d1, const T& c1,
                           const T& c2, bool circular, double a1,
                           double a2) {
  using std::abs;
  using std::asin;
  using std::cos;
  using std::sin;
  using std::sqrt;
  PrismCut<T> out;
  T volume(0.0), axial(0.0), lat1(0.0), lat2(0.0);
  if (!circular) {
    // A rectangle, in its own coordinates: for each r1 the line's wet state
    // changes at r2 = (-d_k - c1 r1) / c2, so the inner integral over r2 is
    // exact on its pieces; as a function of r1 it is then polynomial between
    // the r1 where those points cross r2 = +-a2. 3-point Gauss-Legendre
    // (exact to degree 5) on every piece of both is exact. (Integrating along
    // (c1, c2) instead would put a piece edge on the boundary when c1 or c2
    // is zero, where a Jet's one-sided derivative is wrong.)
    static const double kX[3] = {-0.7745966692414834, 0.0,
                                 0.7745966692414834};
    static const double kW[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
    // sorted piece edges of [-limit, limit] at the points inside it
    auto pieces = [](const T* points, int n, double limit,
                     std::array<T, 6>* e) {
      (*e)[0] = T(-limit);
      int m = 1;
      for (int i = 0; i < n; ++i) {
        if (!(Value(points[i]) > -limit && Value(points[i]) < limit)) continue;
        int k = m++;
        while (k > 1 && Value((*e)[k - 1]) > Value(points[i])) {
          (*e)[k] = (*e)[k - 1];
          --k;
        }
        (*e)[k] = points[i];
      }
      (*e)[m++] = T(limit);
      return m;
    };
    const bool c1_zero = Value(c1) == 0.0, c2_zero = Value(c2) == 0.0;
    std::array<T, 4> outer_points;
    int n_outer = 0;
    if (!c1_zero) {
      for (const T* d : {&d0, &d1}) {
        for (double side : {-1.0, 1.0}) {
          outer_points[n_outer++] = (-*d - side * a2 * c2) / c1;
        }
      }
    }
    std::array<T, 6> outer;
    const int n_outer_edges =
        pieces(outer_points.data(), n_outer, a1, &outer);
    for (int i = 0; i + 1 < n_outer_edges; ++i) {
      const T half1 = T(0.5) * (outer[i + 1] - outer[i]);
      const T mid1 = T(0.5) * (outer[i + 1] + outer[i]);
      for (int k1 = 0; k1 < 3; ++k1) {
        const T r1 = mid1 + kX[k1] * half1;
        std::array<T, 2> inner_points;
        int n_inner = 0;
        if (!c2_zero) {
          inner_points[n_inner++] = (-d0 - c1 * r1) / c2;
          inner_points[n_inner++] = (-d1 - c1 * r1) / c2;
        }
        std::array<T, 6> inner;
        const int n_inner_edges =
            pieces(inner_points.data(), n_inner, a2, &inner);
        T v(0.0), q_sum(0.0), r2_sum(0.0);
        for (int j = 0; j + 1 < n_inner_edges; ++j) {
          const T half2 = T(0.5) * (inner[j + 1] - inner[j]);
          const T mid2 = T(0.5) * (inner[j + 1] + inner[j]);
          for (int k2 = 0; k2 < 3; ++k2) {
            const T r2 = mid2 + kX[k2] * half2;
            T len, q;
            WetLine(d0, d1, c1 * r1 + c2 * r2, &len, &q);
            const T w = kW[k2] * half2;
            v += w * len;
            q_sum += w * q;
            r2_sum += w * len * r2;
          }
        }
        const T w = kW[k1] * half1;
        volume += w * v;
        axial += w * q_sum;
        lat1 += w * r1 * v;
        lat2 += w * r2_sum;
      }
    }
    const double area = 4.0 * a1 * a2;
    out.volume = volume / area;
    out.axial = axial / area;
    out.lateral1 = lat1 / area;
    out.lateral2 = lat2 / area;
    return out;
  }
  const T cn = sqrt(c1 * c1 + c2 * c2);
  // A circle. u: the section coordinate along (c1, c2) / cn, xi = cn u;
  // the lines' wet state changes at xi = -d0 and xi = -d1
  const T n1 = c1 / cn, n2 = c2 / cn;
  const T u_max = T(a1);
  std::array<T, 4> cuts;
  int n_cuts = 0;
  auto add_cut = [&](const T& u) {
    if (n_cuts < 4 && Value(u) > -Value(u_max) && Value(u) < Value(u_max)) {
      cuts[n_cuts++] = u;
    }
  };
  add_cut(-d0 / cn);
  add_cut(-d1 / cn);
  // the piece edges in order (insertion of at most 4)
  std::array<T, 6> edges;
  edges[0] = -u_max;
  int n_edges = 1;
  for (int i = 0; i < n_cuts && i < 4; ++i) {
    int k = n_edges++;
    while (k > 1 && Value(edges[k - 1]) > Value(cuts[i])) {
      edges[k] = edges[k - 1];
      --k;
    }
    edges[k] = cuts[i];
  }
  edges[n_edges++] = u_max;

  T lat_u(0.0);
  {
    // On a piece the line's len and q are polynomials in u (degree 1 and
    // 2), and the chord is 2 sqrt(R^2 - u^2): the integrals of u^k times
    // the chord have closed forms in phi = asin(u / R).
    const double r = a1;
    auto phi_of = [&](int i) -> T {
      if (i == 0) return T(-M_PI / 2);
      if (i == n_edges - 1) return T(M_PI / 2);
      T x = edges[i] / r;
      return asin(x);
    };
    // G_k(phi) = int 2 u^k sqrt(R^2 - u^2) du, k = 0, 1, 2
    auto g = [&](const T& phi, T* g0, T* g1, T* g2) {
      const T s = sin(phi), c = cos(phi);
      *g0 = (r * r) * (s * c + phi);
      *g1 = (-2.0 / 3.0 * r * r * r) * (c * c * c);
      *g2 = (0.25 * r * r * r * r) * (s * (2.0 * s * s - 1.0) * c + phi);
    };
    T phi_lo = phi_of(0);
    T g0_lo, g1_lo, g2_lo;
    g(phi_lo, &g0_lo, &g1_lo, &g2_lo);
    for (int i = 0; i + 1 < n_edges; ++i) {
      const T phi_hi = phi_of(i + 1);
      T g0_hi, g1_hi, g2_hi;
      g(phi_hi, &g0_hi, &g1_hi, &g2_hi);
      const T i0 = g0_hi - g0_lo, i1 = g1_hi - g1_lo, i2 = g2_hi - g2_lo;
      // the piece's state at its middle, and its polynomials in u
      const T u_mid = T(0.5) * (edges[i] + edges[i + 1]);
      const T a = d0 + cn * u_mid, b = d1 + cn * u_mid;
      const bool wet_a = Value(a) >= 0.0, wet_b = Value(b) >= 0.0;
      if (wet_a && wet_b) {
        volume += i0;
        axial += 0.5 * i0;
        lat_u += i1;
      } else if (wet_a != wet_b) {
        // s* = sigma0 + sigma1 u, where the line meets the plane
        const T sigma0 = d0 / (d0 - d1), sigma1 = cn / (d0 - d1);
        if (wet_a) {  // wet on [0, s*]: len = s*, q = s*^2 / 2
          volume += sigma0 * i0 + sigma1 * i1;
          axial += 0.5 * (sigma0 * sigma0 * i0 + 2.0 * sigma0 * sigma1 * i1 +
                          sigma1 * sigma1 * i2);
          lat_u += sigma0 * i1 + sigma1 * i2;
        } else {  // wet on [s*, 1]: len = 1 - s*, q = (1 - s*^2) / 2
          volume += (1.0 - sigma0) * i0 - sigma1 * i1;
          axial += 0.5 * ((1.0 - sigma0 * sigma0) * i0 -
                          2.0 * sigma0 * sigma1 * i1 -
                          sigma1 * sigma1 * i2);
          lat_u += (1.0 - sigma0) * i1 - sigma1 * i2;
        }
      }
      phi_lo = phi_hi;
      g0_lo = g0_hi;
      g1_lo = g1_hi;
      g2_lo = g2_hi;
    }
    const double area = M_PI * r * r;
    out.volume = volume / area;
    out.axial = axial / area;
    out.lateral1 = lat_u * n1 / area;
    out.lateral2 = lat_u * n2 / area;
  }
  return out;
}

}  // namespace internal
}  // namespace hydrofit

#endif  // HYDROFIT_CORE_WATERPLANE_CUT_H_
