// Template bodies of dynamics.h. Included only by the instantiation files
// src/core/instantiate_double.cc and src/core/instantiate_jet<N>.cc.

#ifndef HYDROFIT_CORE_DYNAMICS_INL_H_
#define HYDROFIT_CORE_DYNAMICS_INL_H_

#include <algorithm>
#include <atomic>
#include <chrono>
#include <climits>
#include <cmath>
#include <exception>
#include <memory>
#include <sstream>
#include <thread>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <glog/logging.h>

#include "core/waterplane_cut.h"
#include "hydrofit/dynamics.h"
#include "hydrofit/errors.h"

namespace hydrofit {

namespace internal {

// The infinitesimal part of a position: p minus its value. Zero for double.
template <typename T>
Vector3<T> Infinitesimal(const Vector3<T>& p) {
  Vector3<T> dp;
  for (int i = 0; i < 3; ++i) dp(i) = p(i) - T(Value(p(i)));
  return dp;
}

// A double field quantity evaluated at the double part of a T position,
// carried to first order to the T position with its gradient, so that the
// derivatives of the position flow through the (double) sea.
template <typename T>
T Lift(double value, const Eigen::Vector3d& gradient, const Vector3<T>& dp) {
  if constexpr (kIsJet<T>) {
    return T(value) + gradient(0) * dp(0) + gradient(1) * dp(1) +
           gradient(2) * dp(2);
  } else {
    return value;
  }
}

// The diffraction force at the CG's displacement d from rest (its
// horizontal part moves each component's phase by k . d), ramped by ramp:
// the sum in double with its horizontal gradient, lifted onto d's
// derivatives for a Jet.
template <typename T>
Vector6<T> DiffractionAt(const PotentialModel& pm, double t,
                         const Vector3<T>& d, double ramp) {
  const double dx = Value(d(0)), dy = Value(d(1));
  Vector6d f = Vector6d::Zero(), f_x = Vector6d::Zero(),
           f_y = Vector6d::Zero();
  for (size_t n = 0; n < pm.diffraction_re.size(); ++n) {
    const double theta = pm.diffraction_kx[n] * dx + pm.diffraction_ky[n] * dy -
                         pm.diffraction_omega[n] * t + pm.diffraction_phase[n];
    const double c = std::cos(theta), s = std::sin(theta);
    const Vector6d& re = pm.diffraction_re[n];
    const Vector6d& im = pm.diffraction_im[n];
    f += c * re - s * im;
    if constexpr (kIsJet<T>) {
      // d/dtheta of Re{(re + i im) e^{i theta}}
      const Vector6d df = -s * re - c * im;
      f_x += pm.diffraction_kx[n] * df;
      f_y += pm.diffraction_ky[n] * df;
    }
  }
  Vector6<T> out;
  for (int i = 0; i < 6; ++i) {
    if constexpr (kIsJet<T>) {
      out(i) = Lift<T>(ramp * f(i), Eigen::Vector3d(ramp * f_x(i),
                                                    ramp * f_y(i), 0.0),
                       Infinitesimal(d));
    } else {
      out(i) = ramp * f(i);
    }
  }
  return out;
}

template <typename T>
Vector3<T> Lift(const Eigen::Vector3d& value, const Eigen::Matrix3d& gradient,
                const Vector3<T>& dp) {
  if constexpr (kIsJet<T>) {
    Vector3<T> out;
    for (int i = 0; i < 3; ++i) {
      out(i) = T(value(i)) + gradient(i, 0) * dp(0) + gradient(i, 1) * dp(1) +
               gradient(i, 2) * dp(2);
    }
    return out;
  } else {
    return value;
  }
}

// Moment about the CG (g) of a force f (g) applied at r (g, from the CG).
template <typename T>
void AddForce(const Vector3<T>& r, const Vector3<T>& f, Vector6<T>* load) {
  load->template head<3>() += f;
  load->template tail<3>() += r.cross(f);
}

// Adds c q q^T, q = (e, r x e), to the upper triangle of the generalised
// added mass on (dv/dt, domega/dt) in g, for the
// point tensor c e e^T: [[m, -m [r]x], [[r]x m, -[r]x m [r]x]] with m = c e e^T
// equals c q q^T, at a fraction of the cost under Jets. The lower
// triangle is filled by SymmetrizeUpper.
template <typename T>
void AddRankOneAddedMass(const Vector3<T>& r, const Vector3<T>& e, const T& c,
                         Matrix6<T>* a) {
  Vector6<T> q;
  q.template head<3>() = e;
  q.template tail<3>() = r.cross(e);
  for (int i = 0; i < 6; ++i) {
    const T cq = c * q(i);
    for (int j = i; j < 6; ++j) (*a)(i, j) += cq * q(j);
  }
}

template <typename T>
void SymmetrizeUpper(Matrix6<T>* a) {
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < i; ++j) (*a)(i, j) = (*a)(j, i);
  }
}

}  // namespace internal

template <typename T>
Matrix3<T> RotationMatrix(const Vector3<T>& angles) {
  using std::cos;
  using std::sin;
  const T cr = cos(angles(0)), sr = sin(angles(0));
  const T cp = cos(angles(1)), sp = sin(angles(1));
  const T cy = cos(angles(2)), sy = sin(angles(2));
  Matrix3<T> r;
  r << cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,  //
      sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,   //
      -sp, cp * sr, cp * cr;
  return r;
}

template <typename T>
Vector3<T> EulerRates(const Vector3<T>& angles, const Vector3<T>& omega_b) {
  using std::cos;
  using std::sin;
  const T cr = cos(angles(0)), sr = sin(angles(0));
  const T cp = cos(angles(1)), sp = sin(angles(1));
  const T& p = omega_b(0);
  const T& q = omega_b(1);
  const T& r = omega_b(2);
  const T a = q * sr + r * cr;
  Vector3<T> rates;
  rates(0) = p + a * sp / cp;
  rates(1) = q * cr - r * sr;
  rates(2) = a / cp;
  return rates;
}

// omega_b = B(roll, pitch) d(angles)/dt (THEORY.md sect. 1).
template <typename T>
Vector3<T> BodyRates(const Vector3<T>& angles, const Vector3<T>& rates) {
  using std::cos;
  using std::sin;
  const T cr = cos(angles(0)), sr = sin(angles(0));
  const T cp = cos(angles(1)), sp = sin(angles(1));
  Vector3<T> w;
  w(0) = rates(0) - sp * rates(2);
  w(1) = cr * rates(1) + sr * cp * rates(2);
  w(2) = -sr * rates(1) + cr * cp * rates(2);
  return w;
}

template <typename T>
Dynamics<T>::Dynamics(const Model& model, const Parameters<T>& params)
    : model_(model), params_(params), with_gradient_(kIsJet<T>) {
  CHECK(model_.waves != nullptr);
  if (model_.still_water != nullptr) {
    still_water_ = std::make_unique<Dynamics<T>>(*model_.still_water, params_);
  }
  CHECK_EQ(params_.cd.size(), model_.members.size());
  const size_t n = model_.nodes_b.size();
  node_g_.resize(n);
  xy_.resize(n);
  depth_.resize(n);
  // the Morison added mass in b of a fully wet element per unit C_a (along
  // e1 and e2) and of each end face per unit end C_a: rho V q q^T with
  // q = (e, r x e), r from the CG in b, upper triangles
  const double rho = model_.sea.density;
  auto unit = [](const Eigen::Vector3d& r, const Eigen::Vector3d& e,
                 double c, std::array<double, 21>* out) {
    Eigen::Matrix<double, 6, 1> q;
    q.head<3>() = e;
    q.tail<3>() = r.cross(e);
    int k = 0;
    for (int i = 0; i < 6; ++i) {
      for (int j = i; j < 6; ++j) (*out)[k++] = c * q(i) * q(j);
    }
  };
  const size_t n_members = model_.members.size();
  for (size_t mi = 0; mi < n_members; ++mi) {
    const MemberModel& mem = model_.members[mi];
    const double dl = mem.length / mem.n_elements;
    for (int e = 0; e < mem.n_elements; ++e) {
      const int j0 = mem.first_node + e;
      const Eigen::Vector3d r =
          0.5 * (model_.nodes_b[j0] + model_.nodes_b[j0 + 1]);
      std::array<std::array<double, 21>, 2> u;
      unit(r, mem.e1_b, rho * mem.area * dl, &u[0]);
      unit(r, mem.e2_b, rho * mem.area * dl, &u[1]);
      element_added_mass_b_.push_back(u);
    }
    for (int end = 0; end < 2; ++end) {
      const int j = mem.first_node + (end == 0 ? 0 : mem.n_elements);
      unit(model_.nodes_b[j], mem.axis_b, rho * mem.end_volume,
           &end_added_mass_b_.emplace_back());
    }
  }
  wet_sums_.resize(n_members);
}

template <typename T>
State<T> Dynamics<T>::InitialState() const {
  return StateOfRecord(0.0);
}

template <typename T>
State<T> Dynamics<T>::StateOfRecord(double t) const {
  State<T> y = State<T>::Zero();
  const Vector6<T>& d = params_.initial_displacement;
  const Vector6<T>& v = params_.initial_velocity;
  Vector6<T> disp = d, vel = v;
  for (int i = 0; i < 6; ++i) {  // prescribed: the record at t
    if (!model_.prescribed[i]) continue;
    double value, rate, accel;
    model_.motion[i].Evaluate(t, &value, &rate, &accel);
    disp(i) = T(value);
    vel(i) = T(rate);
  }
  for (int i = 0; i < 3; ++i) {
    y(kPos + i) = T(model_.cog_g(i)) + disp(i);
    y(kVel + i) = vel(i);
    y(kAngle + i) = disp(3 + i);
  }
  const Vector3<T> angles = disp.template tail<3>();
  const Vector3<T> rates = vel.template tail<3>();
  y.template segment<3>(kOmega) = BodyRates<T>(angles, rates);
  return y;
}

template <typename T>
void Dynamics<T>::AddWaterplaneCuts(const Matrix3<T>& rot) {
  // Per element whose section reaches the surface: the local surface plane
  // (the nodes' depths along the axis, the mean of their surface slopes
  // across it), and the exact part of the prism below it against the strip
  // cut's. A member's elements are summed into one cut with one query for
  // the wave's acceleration: the elements' differences each bend where the
  // axis's crossing passes a node, and only their sum is smooth, so they
  // must share the acceleration they are multiplied by.
  const Model& m = model_;
  cuts_.clear();
  for (size_t mi = 0; mi < m.members.size(); ++mi) {
    const MemberModel& mem = m.members[mi];
    const Vector3<T> e1 = rot * mem.e1_b, e2 = rot * mem.e2_b;
    const double a1 = mem.half_extent[0], a2 = mem.half_extent[1];
    const double dl = mem.length / mem.n_elements;
    const double volume_scale = mem.area * dl;
    const Vector3<T>& p_a = node_g_[mem.first_node];
    bool any = false;
    WaterplaneCut sum;  // its moment about end A for now
    for (int e = 0; e < mem.n_elements; ++e) {
      const int j0 = mem.first_node + e;
      const T& d0 = depth_[j0];
      const T& d1 = depth_[j0 + 1];
      // far from the surface (|c| <= |slope| + 1 for unit section axes):
      // wholly wet or dry, without computing the plane
      const Eigen::Vector2d slope_value =
          0.5 * (surface_[j0].gradient + surface_[j0 + 1].gradient);
      const double reach = (slope_value.norm() + 1.0) *
                           (mem.circular ? a1 : a1 + a2);
      if (std::min(Value(d0), Value(d1)) >= reach ||
          std::max(Value(d0), Value(d1)) <= -reach) {
        continue;
      }
      // the mean of the nodes' surface slopes, carried with the nodes
      // (their derivatives through the surface's curvature)
      Eigen::Matrix<T, 2, 1> slope = Eigen::Matrix<T, 2, 1>::Zero();
      for (int j : {j0, j0 + 1}) {
        const Vector3<T> dp = internal::Infinitesimal(node_g_[j]);
        const Eigen::Matrix2d& h = surface_[j].curvature;
        for (int i = 0; i < 2; ++i) {
          slope(i) += T(0.5) * internal::Lift<T>(
                                   surface_[j].gradient(i),
                                   Eigen::Vector3d(h(i, 0), h(i, 1), 0.0), dp);
        }
      }
      // depth below the plane rises by slope . dx_h - dz per metre moved
      const T c1 = slope(0) * e1(0) + slope(1) * e1(1) - e1(2);
      const T c2 = slope(0) * e2(0) + slope(1) * e2(1) - e2(2);
      const double extent = internal::SectionExtent(
          Value(c1), Value(c2), mem.circular, a1, a2);
      if (std::min(Value(d0), Value(d1)) >= extent) continue;  // all wet
      if (std::max(Value(d0), Value(d1)) <= -extent) continue;  // all dry
      const internal::PrismCut<T> exact =
          internal::CutPrism(d0, d1, c1, c2, mem.circular, a1, a2);
      T len, q_axis;  // the strip cut's
      internal::WetLine(d0, d1, T(0.0), &len, &q_axis);
      const T volume = volume_scale * (exact.volume - len);
      const Vector3<T> axis_dl = node_g_[j0 + 1] - node_g_[j0];
      // first moment about the element's node 0, then about end A
      const Vector3<T> moment_0 =
          volume_scale * ((exact.axial - q_axis) * axis_dl +
                          exact.lateral1 * e1 + exact.lateral2 * e2);
      sum.volume += volume;
      sum.moment += moment_0 + volume * (node_g_[j0] - p_a);
      any = true;
    }
    if (!any) continue;
    // The query: where the axis meets the surface (its first crossing),
    // else at the end nearer to it (lowered to the surface plane if dry),
    // then a quarter of the section's half-width deeper, so that it is
    // below the surface itself too (a query on the surface would switch
    // between the wave's value and zero on round-off). It moves
    // continuously with the body while the axis crosses the surface.
    const int j_a = mem.first_node, j_b = mem.first_node + mem.n_elements;
    Vector3<T> p;
    T depth;
    bool crossing = false;
    for (int j = j_a; j < j_b && !crossing; ++j) {
      const T& d0 = depth_[j];
      const T& d1 = depth_[j + 1];
      if ((Value(d0) >= 0.0) != (Value(d1) >= 0.0)) {
        const T s = d0 / (d0 - d1);
        p = node_g_[j] + s * (node_g_[j + 1] - node_g_[j]);
        depth = T(0.0);
        crossing = true;
      }
    }
    if (!crossing) {
      const int j =
          std::abs(Value(depth_[j_a])) <= std::abs(Value(depth_[j_b])) ? j_a
                                                                       : j_b;
      p = node_g_[j];
      depth = depth_[j];
    }
    Query q;
    q.member = static_cast<int>(mi);
    q.kind = 3;
    q.cut = static_cast<int>(cuts_.size());
    q.p_g = p;
    if (Value(depth) < 0.0) q.p_g(2) += depth;  // down to the plane
    q.p_g(2) -= 0.25 * std::max(a1, a2);
    sum.moment -= sum.volume * (q.p_g - p_a);  // about the query
    cuts_.push_back(sum);
    queries_.push_back(q);
  }
}

template <typename T>
void Dynamics<T>::ComputeLoads(double t, const State<T>& y, Details<T>* d,
                               Matrix6<T>* added_mass_g) {
  using std::abs;
  using std::cos;
  using std::pow;
  using std::sin;
  using std::sqrt;
  const Model& m = model_;
  const double rho = m.sea.density;
  const double g = m.sea.gravity;
  const double h = m.sea.depth;

  for (auto& l : d->loads) l.setZero();
  added_mass_g->setZero();
  d->wetted_volume = T(0.0);

  const Vector3<T> x = y.template segment<3>(kPos);
  const Vector3<T> v = y.template segment<3>(kVel);
  const Vector3<T> angles = y.template segment<3>(kAngle);
  const Vector3<T> omega_b = y.template segment<3>(kOmega);
  const Matrix3<T> rot = RotationMatrix<T>(angles);
  const Vector3<T> omega_g = rot * omega_b;

  // node positions and the wetted surface above each
  const size_t n_nodes = m.nodes_b.size();
  for (size_t j = 0; j < n_nodes; ++j) {
    node_g_[j] = x + rot * m.nodes_b[j];
    xy_[j] = Eigen::Vector2d(Value(node_g_[j](0)), Value(node_g_[j](1)));
  }
  // with its slope always: the waterplane cut below needs it
  m.waves->WettedSurface(t, xy_, true, &surface_);
  for (size_t j = 0; j < n_nodes; ++j) {
    const Vector3<T> dp = internal::Infinitesimal(node_g_[j]);
    const Eigen::Vector3d grad(surface_[j].gradient(0),
                               surface_[j].gradient(1), 0.0);
    depth_[j] = internal::Lift<T>(surface_[j].height, grad, dp) -
                node_g_[j](2);
  }

  // wetted part of each element (one quadrature point at its midpoint) and
  // the submerged end faces
  queries_.clear();
  query_points_.clear();
  for (size_t mi = 0; mi < m.members.size(); ++mi) {
    const MemberModel& mem = m.members[mi];
    for (int e = 0; e < mem.n_elements; ++e) {
      const int j0 = mem.first_node + e;
      const T& d0 = depth_[j0];
      const T& d1 = depth_[j0 + 1];
      const bool wet0 = Value(d0) >= 0.0;
      const bool wet1 = Value(d1) >= 0.0;
      if (!wet0 && !wet1) continue;
      Query q;
      q.member = static_cast<int>(mi);
      q.kind = 0;
      q.element = j0 - static_cast<int>(mi);  // nodes: n_elements + 1 a member
      if (wet0 && wet1) {
        q.s_lo = T(0.0);
        q.s_hi = T(1.0);
      } else {
        const T s = d0 / (d0 - d1);
        q.s_lo = wet0 ? T(0.0) : s;
        q.s_hi = wet0 ? s : T(1.0);
      }
      if (!(Value(q.s_hi) > Value(q.s_lo))) continue;
      const T s_mid = T(0.5) * (q.s_lo + q.s_hi);
      q.p_g = node_g_[j0] + s_mid * (node_g_[j0 + 1] - node_g_[j0]);
      queries_.push_back(q);
    }
    for (int end = 0; end < 2; ++end) {
      if (!mem.end_loads[end]) continue;
      const int j = mem.first_node + (end == 0 ? 0 : mem.n_elements);
      if (!(Value(depth_[j]) > 0.0)) continue;
      Query q;
      q.member = static_cast<int>(mi);
      q.kind = 1 + end;
      q.p_g = node_g_[j];
      queries_.push_back(q);
    }
  }
  AddWaterplaneCuts(rot);
  for (const Query& q : queries_) {
    query_points_.emplace_back(Value(q.p_g(0)), Value(q.p_g(1)),
                               Value(q.p_g(2)));
  }
  m.waves->Kinematics(t, query_points_, with_gradient_, &kinematics_);
  // MacCamy-Fuchs members: their elements' horizontal acceleration (and its
  // gradient) from the sea diffracted by their diameter; velocity, vertical
  // acceleration and pressure stay the incident wave's
  for (size_t s = 0; s < m.mac_camy_fuchs_seas.size(); ++s) {
    diffracted_index_.clear();
    diffracted_points_.clear();
    for (size_t qi = 0; qi < queries_.size(); ++qi) {
      const Query& q = queries_[qi];
      if (q.kind != 0 ||
          m.members[q.member].mac_camy_fuchs_sea != static_cast<int>(s)) {
        continue;
      }
      diffracted_index_.push_back(qi);
      diffracted_points_.push_back(query_points_[qi]);
    }
    if (diffracted_index_.empty()) continue;
    m.mac_camy_fuchs_seas[s].field->Kinematics(
        t, diffracted_points_, with_gradient_, &diffracted_kinematics_);
    for (size_t i = 0; i < diffracted_index_.size(); ++i) {
      WaveKinematics& k = kinematics_[diffracted_index_[i]];
      const WaveKinematics& dk = diffracted_kinematics_[i];
      k.acceleration.head<2>() = dk.acceleration.head<2>();
      if (with_gradient_) {
        k.d_acceleration.topRows<2>() = dk.d_acceleration.topRows<2>();
      }
    }
  }

  // current: the surface speed scaled by the profile, ramped like the waves
  const double ramp = RampFactor(t, m.ramp_time);
  const Vector3<T> current_dir(cos(params_.current_direction),
                               sin(params_.current_direction), T(0.0));
  auto current_at = [&](const T& z) -> Vector3<T> {
    T speed = params_.current_speed * ramp;
    if (m.current_profile == CurrentProfile::kPowerLaw && Value(z) < 0.0) {
      T frac = (z + h) / h;
      if (Value(frac) < 1e-6) frac = T(1e-6);
      speed = speed * pow(frac, m.current_exponent);
    }
    return current_dir * speed;
  };

  const bool potential = m.potential.enabled;
  // potential.hydrostatics database: no members' pressure (the linear
  // restoring below replaces it)
  const bool member_pressure = !(potential && m.potential.linear_hydrostatics);
  // conventions (HydroDyn's): hydrostatics of the still-water plane from
  // the still-water model below, only the dynamic pressure here; the axes
  // at rest for the projections
  const bool still_water = still_water_ != nullptr;
  const bool undisplaced = m.undisplaced_axes;
  const Vector3<T> e_z(T(0.0), T(0.0), T(1.0));
  Vector6<T>& f_fk = d->loads[kFroudeKrylov];
  Vector6<T>& f_in = d->loads[kInertia];
  Vector6<T>& f_dr = d->loads[kDrag];
  const double eps2 = m.drag_smoothing * m.drag_smoothing;

  // the members' axes in g, once per member
  member_axes_.resize(m.members.size());
  for (size_t mi = 0; mi < m.members.size(); ++mi) {
    if (undisplaced) {
      // b = g at rest: the axes as given
      member_axes_[mi][0] = m.members[mi].axis_b.cast<T>();
      member_axes_[mi][1] = m.members[mi].e1_b.cast<T>();
      member_axes_[mi][2] = m.members[mi].e2_b.cast<T>();
    } else {
      member_axes_[mi][0] = rot * m.members[mi].axis_b;
      member_axes_[mi][1] = rot * m.members[mi].e1_b;
      member_axes_[mi][2] = rot * m.members[mi].e2_b;
    }
  }
  // the members' added mass in b, upper triangle (mirrored below): fully
  // wet elements and end faces through double sums per member of their unit
  // matrices, times the member's C_a after the loop; cut elements (whose
  // wetted length and midpoint carry derivatives) directly
  Matrix6<T> members_added_mass = Matrix6<T>::Zero();
  for (WetSums& w : wet_sums_) w.touched = false;

  for (size_t qi = 0; qi < queries_.size(); ++qi) {
    const Query& q = queries_[qi];
    const MemberModel& mem = m.members[q.member];
    const WaveKinematics& k = kinematics_[qi];
    const Vector3<T> dp = internal::Infinitesimal(q.p_g);
    const Vector3<T> u_w = internal::Lift<T>(k.velocity, k.d_velocity, dp);
    const Vector3<T> a_w =
        internal::Lift<T>(k.acceleration, k.d_acceleration, dp);
    const Vector3<T>& axis = member_axes_[q.member][0];
    const Vector3<T> r = q.p_g - x;
    const Vector3<T> v_body = v + omega_g.cross(r);
    const Vector3<T> centripetal = omega_g.cross(omega_g.cross(r));
    const Vector3<T> u_rel = u_w + current_at(q.p_g(2)) - v_body;

    if (q.kind == 3) {
      // the waterplane cut: hydrostatic and Froude-Krylov pressure on the
      // exact wet part minus the strip cut's, by the divergence theorem
      // (p = 0 on the surface plane): rho (du/dt + g e_z) over the volume
      // difference, with its first moment
      const WaterplaneCut& cut = cuts_[q.cut];
      d->wetted_volume += cut.volume;
      // still_water: the hydrostatics is cut by z = 0 below, and the
      // dynamic pressure stays on the strips
      if (!member_pressure || still_water) continue;
      const Vector3<T> a_fk = a_w + g * e_z;
      internal::AddForce<T>(r, (rho * cut.volume) * a_fk, &f_fk);
      f_fk.template tail<3>() += rho * cut.moment.cross(a_fk);
      continue;
    }
    if (q.kind == 0) {
      const T wet_length = (q.s_hi - q.s_lo) * (mem.length / mem.n_elements);
      const T mass_per_area = rho * mem.area * wet_length;  // rho A dl
      d->wetted_volume += mem.area * wet_length;
      // Froude-Krylov + hydrostatic on the lateral surface: the normal part of
      // rho A dl (du/dt + g e_z)
      // (conventions: the dynamic part normal to the axis the convention
      // says, the hydrostatic part always to the displaced one, or, with
      // still_water hydrostatics, from the still-water model)
      if (member_pressure && !still_water && !undisplaced) {
        Vector3<T> a_fk = a_w + g * e_z;
        a_fk -= axis.dot(a_fk) * axis;
        internal::AddForce<T>(r, mass_per_area * a_fk, &f_fk);
      } else if (member_pressure) {
        Vector3<T> a_fk = a_w - axis.dot(a_w) * axis;
        if (!still_water) {
          const Vector3<T> displaced = rot * mem.axis_b;
          a_fk += g * (e_z - displaced(2) * displaced);
        }
        internal::AddForce<T>(r, mass_per_area * a_fk, &f_fk);
      }

      // added mass along the section axes, on the relative acceleration; the
      // body-acceleration part is linear in dv/dt, domega/dt and goes to the
      // left-hand side; the centripetal part stays here
      // (off in the potential method: radiation supplies the added mass)
      const Vector3<T>& e1 = member_axes_[q.member][1];
      const Vector3<T>& e2 = member_axes_[q.member][2];
      if (!potential) {
        // m_el = rho A dl (ca1 e1 e1^T + ca2 e2 e2^T), applied by directions
        const T c1 = mass_per_area * params_.ca[q.member][0];
        const T c2 = mass_per_area * params_.ca[q.member][1];
        const Vector3<T> a_rel = a_w - centripetal;
        internal::AddForce<T>(
            r, (c1 * e1.dot(a_rel)) * e1 + (c2 * e2.dot(a_rel)) * e2, &f_in);
        if (undisplaced) {
          // the axes at rest are rot^T e in b, so no sums of constant
          // unit matrices in b
          const int j0 = q.element + q.member;
          const Vector3<T> r_b =
              m.nodes_b[j0] + (T(0.5) * (q.s_lo + q.s_hi)) *
                                  (m.nodes_b[j0 + 1] - m.nodes_b[j0]);
          internal::AddRankOneAddedMass<T>(
              r_b, Vector3<T>(rot.transpose() * e1), c1, &members_added_mass);
          internal::AddRankOneAddedMass<T>(
              r_b, Vector3<T>(rot.transpose() * e2), c2, &members_added_mass);
        } else if (Value(q.s_lo) == 0.0 && Value(q.s_hi) == 1.0) {
          WetSums& w = TouchWetSums(q.member);
          const auto& u = element_added_mass_b_[q.element];
          for (int k = 0; k < 21; ++k) {
            w.e1[k] += u[0][k];
            w.e2[k] += u[1][k];
          }
        } else {
          const int j0 = q.element + q.member;  // the element's first node
          const Vector3<T> r_b =
              m.nodes_b[j0] + (T(0.5) * (q.s_lo + q.s_hi)) *
                                  (m.nodes_b[j0 + 1] - m.nodes_b[j0]);
          const Vector3<T> e1_b = mem.e1_b.cast<T>();
          const Vector3<T> e2_b = mem.e2_b.cast<T>();
          internal::AddRankOneAddedMass<T>(r_b, e1_b, c1, &members_added_mass);
          internal::AddRankOneAddedMass<T>(r_b, e2_b, c2, &members_added_mass);
        }
      }

      // drag on the normal relative velocity
      const T u1 = u_rel.dot(e1), u2 = u_rel.dot(e2);
      const T speed = sqrt(u1 * u1 + u2 * u2 + eps2);
      const T half_rho_dl = 0.5 * rho * wet_length;
      const Vector3<T> f_drag =
          half_rho_dl * speed *
          (params_.cd[q.member][0] * mem.drag_width[0] * u1 * e1 +
           params_.cd[q.member][1] * mem.drag_width[1] * u2 * e2);
      internal::AddForce<T>(r, f_drag, &f_dr);
    } else {
      // a submerged end face: pressure on the area, and the axial
      // coefficients; the outward normal is -axis at end A, +axis at end B
      if (member_pressure) {
        const T p_d = internal::Lift<T>(
            k.dynamic_pressure, k.d_dynamic_pressure, dp);
        const double sign = q.kind == 1 ? 1.0 : -1.0;
        if (!still_water && !undisplaced) {
          const T pressure = -rho * g * q.p_g(2) + p_d;
          internal::AddForce<T>(r, (sign * mem.area) * pressure * axis, &f_fk);
        } else {
          // the dynamic pressure along the convention's axis, the
          // hydrostatic (unless from the still-water model) along the
          // displaced one
          Vector3<T> f = (sign * mem.area * p_d) * axis;
          if (!still_water) {
            f += (sign * mem.area * (-rho * g * q.p_g(2))) *
                 Vector3<T>(rot * mem.axis_b);
          }
          internal::AddForce<T>(r, f, &f_fk);
        }
      }
      const T end_ca = params_.end_ca[q.member];
      // skipped at zero only for double: a Jet keeps the derivative
      if (!potential && (kIsJet<T> || Value(end_ca) != 0.0)) {
        const T c_end = (rho * mem.end_volume) * end_ca;
        internal::AddForce<T>(
            r, (c_end * axis.dot(Vector3<T>(a_w - centripetal))) * axis, &f_in);
        if (undisplaced) {
          const int j = mem.first_node + (q.kind == 1 ? 0 : mem.n_elements);
          internal::AddRankOneAddedMass<T>(
              Vector3<T>(m.nodes_b[j].cast<T>()),
              Vector3<T>(rot.transpose() * axis), c_end, &members_added_mass);
        } else {
          WetSums& w = TouchWetSums(q.member);
          const auto& u = end_added_mass_b_[2 * q.member + (q.kind - 1)];
          for (int k = 0; k < 21; ++k) w.ends[k] += u[k];
        }
      }
      const T end_cd = params_.end_cd[q.member];
      if (kIsJet<T> || Value(end_cd) != 0.0) {
        const T u_ax = u_rel.dot(axis);
        const T speed = sqrt(u_ax * u_ax + eps2);
        internal::AddForce<T>(
            r, (0.5 * rho * mem.area) * end_cd * speed * u_ax * axis, &f_dr);
      }
    }
  }

  for (size_t mi = 0; mi < wet_sums_.size(); ++mi) {
    const WetSums& w = wet_sums_[mi];
    if (!w.touched) continue;
    const T& ca1 = params_.ca[mi][0];
    const T& ca2 = params_.ca[mi][1];
    const T& ca_end = params_.end_ca[mi];
    int k = 0;
    for (int i = 0; i < 6; ++i) {
      for (int j = i; j < 6; ++j, ++k) {
        members_added_mass(i, j) += ca1 * w.e1[k] + ca2 * w.e2[k];
        if (w.ends[k] != 0.0) members_added_mass(i, j) += ca_end * w.ends[k];
      }
    }
  }
  internal::SymmetrizeUpper(&members_added_mass);
  // to g: blockdiag(R, R) A_b blockdiag(R, R)^T
  if (!potential) {
    for (int bi = 0; bi < 2; ++bi) {
      for (int bj = 0; bj < 2; ++bj) {
        const Matrix3<T> block = members_added_mass.template block<3, 3>(
            3 * bi, 3 * bj);
        added_mass_g->template block<3, 3>(3 * bi, 3 * bj) +=
            rot * block * rot.transpose();
      }
    }
  }

  // potential.hydrostatics database: the members' load at rest plus the
  // .hst's -C xi about the reference point (xi: its displacement from rest
  // and the Euler angles), the moment moved to the CG over the rotated arm
  if (!member_pressure) {
    const PotentialModel& pm = m.potential;
    const Vector3<T> arm = rot * pm.reference_arm.cast<T>();
    Vector6<T> xi;
    xi.template head<3>() = x + arm - (m.cog_g + pm.reference_arm);
    xi.template tail<3>() = angles;
    const Vector6<T> f_ref = pm.hydrostatic_rest_load.cast<T>() -
                             pm.database_hydrostatic_stiffness.cast<T>() * xi;
    f_fk.template head<3>() = f_ref.template head<3>();
    f_fk.template tail<3>() =
        f_ref.template tail<3>() +
        arm.cross(Vector3<T>(f_ref.template head<3>()));
  }

  // still_water: the displaced members' hydrostatics cut by z = 0, from the
  // still-water model (its own conventions: the pressure integrated over
  // the exact wetted part, displaced axes)
  if (still_water) {
    still_water_->ComputeLoads(t, y, &still_water_details_,
                               &still_water_added_mass_);
    f_fk += still_water_details_.loads[kFroudeKrylov];
  }

  // weight
  d->loads[kGravity](2) = T(-m.mass * g);

  // tendons: tension along the fairlead-to-anchor line, never negative
  const size_t n_tendons = m.tendons.size();
  d->tendon_tension.resize(n_tendons);
  d->tendon_slack.resize(n_tendons);
  for (size_t i = 0; i < n_tendons; ++i) {
    const TendonModel& td = m.tendons[i];
    const Vector3<T> r = rot * td.fairlead_b;
    const Vector3<T> to_anchor = td.anchor_g - (x + r);
    const T length = to_anchor.norm();
    T tension = td.pretension + td.stiffness * (length - td.rest_length);
    const bool slack = Value(tension) < 0.0;
    if (slack) tension = T(0.0);
    d->tendon_tension[i] = tension;
    d->tendon_slack[i] = slack;
    internal::AddForce<T>(r, (tension / length) * to_anchor,
                          &d->loads[kTendon]);
  }

  // linear stiffness on the displacement from rest, damping on (v, omega_g)
  Vector6<T> xi;
  xi.template head<3>() = x - m.cog_g;
  xi.template tail<3>() = angles;
  d->loads[kStiffness] = -(m.stiffness * xi);
  Vector6<T> nu;
  nu.template head<3>() = v;
  nu.template tail<3>() = omega_g;
  Vector6<T> nu_abs_nu;
  for (int i = 0; i < 6; ++i) nu_abs_nu(i) = abs(nu(i)) * nu(i);
  d->loads[kDamping] =
      -(params_.linear_damping * nu) - params_.quadratic_damping * nu_abs_nu;
  d->loads[kConstant] = m.constant_force.cast<T>();

  // potential method: infinite-frequency added mass (to the left-hand side),
  // radiation memory and the diffraction force (potential.constant: the
  // constant A in place of A_inf, -B V in place of the memory)
  radiation_added_mass_g_.setZero();
  if (potential) {
    const PotentialModel& pm = m.potential;
    Matrix6<T> a_inf;
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 6; ++j) {
        a_inf(i, j) = pm.added_mass_infinite(i, j) *
                      sqrt(params_.added_mass_scale(i) *
                           params_.added_mass_scale(j));
      }
    }
    const Vector6<T> v_now = RadiationVelocity(y);
    Vector6<T> f_rad = -MemoryForce(v_now);
    // constant coefficients: the damping is a delta kernel, -B V now (B is
    // data, multiplied straight into the scalar)
    if (pm.constant_coefficients) f_rad -= pm.radiation_damping * v_now;
    if (pm.radiation == RadiationFormulation::kBodyFrame) {
      // in b: a_b = (R^T dv/dt - omega_b x v_b, domega_b/dt); the known
      // part of -A_inf a_b stays here, forces and moments rotate to g
      Vector6<T> known = Vector6<T>::Zero();
      known.template head<3>() =
          omega_b.cross(Vector3<T>(v_now.template head<3>()));
      f_rad += a_inf * known;
      Matrix6<T> rb = Matrix6<T>::Zero();
      rb.template block<3, 3>(0, 0) = rot;
      rb.template block<3, 3>(3, 3) = rot;
      f_rad = rb * f_rad;
      radiation_added_mass_g_ = rb * a_inf * rb.transpose();
    } else {
      radiation_added_mass_g_ = a_inf;
    }
    d->loads[kRadiation] = f_rad;
    *added_mass_g += radiation_added_mass_g_;
    if (pm.diffraction_follows_body) {
      if (!pm.diffraction_re.empty()) {
        d->loads[kDiffraction] = internal::DiffractionAt<T>(
            pm, t, x - m.cog_g, RampFactor(t, m.ramp_time));
      }
    } else if (!pm.diffraction.empty()) {
      const double x = t / pm.kernel_dt;
      const int last = static_cast<int>(pm.diffraction.size()) - 1;
      const int i0 = std::min(std::max(static_cast<int>(std::floor(x)), 0),
                              std::max(last - 1, 0));
      const double f = std::min(std::max(x - i0, 0.0), 1.0);
      const Vector6d fd =
          last == 0 ? pm.diffraction[0]
                    : ((1.0 - f) * pm.diffraction[i0] +
                       f * pm.diffraction[i0 + 1]).eval();
      d->loads[kDiffraction] = fd.cast<T>();
    }
  }
}

template <typename T>
Vector6<T> Dynamics<T>::RadiationVelocity(const State<T>& y) const {
  const Vector3<T> v = y.template segment<3>(kVel);
  const Vector3<T> omega_b = y.template segment<3>(kOmega);
  const Matrix3<T> rot = RotationMatrix<T>(y.template segment<3>(kAngle));
  Vector6<T> out;
  if (model_.potential.radiation == RadiationFormulation::kBodyFrame) {
    out.template head<3>() = rot.transpose() * v;
    out.template tail<3>() = omega_b;
  } else {
    out.template head<3>() = v;
    out.template tail<3>() = rot * omega_b;
  }
  return out;
}

namespace internal {

// *acc += s x, in place (no Jet temporaries).
template <typename T>
inline void AddScaled(double s, const T& x, T* acc) {
  if constexpr (kIsJet<T>) {
    acc->a += s * x.a;
    acc->v += s * x.v;
  } else {
    *acc += s * x;
  }
}

// *out += w (K x), K double data: for double Eigen's (vectorised) product,
// the same expression as before; for a Jet accumulated in place, row by row,
// with no Jet temporaries (2.6x faster than the Jet product and its
// temporaries on the TLP's kernel), over the kernel's non-zero entries only
// when they are given (the skipped terms are exact zeros, so the values are
// those of the full sum).
template <typename T>
inline void AddKernelProduct(double w, const Matrix6d& k, const Vector6<T>& x,
                             const std::vector<std::array<int, 2>>& entries,
                             Vector6<T>* out) {
  if constexpr (kIsJet<T>) {
    if (entries.empty()) {
      for (int i = 0; i < 6; ++i) {
        T s = T(0.0);
        for (int c = 0; c < 6; ++c) AddScaled(k(i, c), x(c), &s);
        AddScaled(w, s, &(*out)(i));
      }
      return;
    }
    const size_t n = entries.size();
    for (size_t e = 0; e < n;) {
      const int i = entries[e][0];
      T s = T(0.0);
      for (; e < n && entries[e][0] == i; ++e) {
        AddScaled(k(i, entries[e][1]), x(entries[e][1]), &s);
      }
      AddScaled(w, s, &(*out)(i));
    }
  } else {
    out->noalias() += w * (k * x);
  }
}

}  // namespace internal

// The memory integral int_0^tau_max w(tau) L(tau) V(t - tau) dtau by the
// trapezoidal rule on the history's step points, the stage at t = t_n + c dt:
// nodes tau = 0 (the stage velocity), then c dt + j dt (history point j; for
// c = 0 the history's own points j >= 1). The kernel is sampled every dt / 2,
// so node tau = c dt + j dt is kernel index 2 j + 2 c. Weights: h0 / 2 at
// tau = 0 (h0 = dt for c = 0, else c dt, the first interval), (h0 + dt) / 2 at
// the first history node, dt after.
template <typename T>
Vector6<T> ConvolutionMemory(const PotentialModel& pm, double dt,
                             const T& tau_max,
                             const RadiationHistory<T>& history, double c,
                             const Vector6<T>& v_now) {
  using std::cos;
  Vector6<T> out = Vector6<T>::Zero();
  if (pm.kernel.empty()) return out;
  const T tau_taper = (1.0 - pm.taper_fraction) * tau_max;
  const double tau_taper_value = Value(tau_taper);
  const double tau_max_value = Value(tau_max);
  const double pi = 3.14159265358979323846;
  const int c2 = static_cast<int>(std::lround(2.0 * c));
  const double h0 = c2 == 0 ? dt : 0.5 * c2 * dt;  // first interval
  const int kernel_size = static_cast<int>(pm.kernel.size());
  // node 0: tau = 0, the stage velocity
  internal::AddKernelProduct(0.5 * h0, pm.kernel[0], v_now, pm.kernel_entries,
                             &out);
  const int first = c2 == 0 ? 1 : 0;
  const Vector6<T>* v = history.data();
  const int n = history.size();
  for (int j = first; j < n; ++j) {
    const int m = 2 * j + c2;
    if (m >= kernel_size) break;
    const double tau = m * pm.kernel_dt;
    if (tau >= tau_max_value) break;
    const double width = (j == first) ? 0.5 * (h0 + dt) : dt;
    if (tau <= tau_taper_value) {
      // taper weight 1: double data straight into the sum
      internal::AddKernelProduct(width, pm.kernel[m], v[j], pm.kernel_entries,
                                 &out);
    } else {
      // the taper (a T when tau_max is fitted)
      const T weight =
          0.5 * (1.0 + cos(pi * (tau - tau_taper) / (tau_max - tau_taper)));
      Vector6<T> s = Vector6<T>::Zero();
      internal::AddKernelProduct(1.0, pm.kernel[m], v[j], pm.kernel_entries,
                                 &s);
      const T f = weight * width;
      for (int i = 0; i < 6; ++i) out(i) += f * s(i);
    }
  }
  return out;
}

template <typename T>
StateSpaceState<T>::StateSpaceState(const KernelRealization& realization)
    : realization_(&realization) {
  int total = 0;
  for (const RealizedEntry& e : realization.entries) {
    offset_.push_back(total);
    total += e.order;
  }
  x_.assign(total, T(0.0));
  next_.assign(total, T(0.0));
}

template <typename T>
void StateSpaceState<T>::Push(const Vector6<T>& v) {
  if (realization_ != nullptr && has_newest_) {
    // x <- A^2 x + b V_j(t_n), V(t_n) the previous newest
    const std::vector<RealizedEntry>& entries = realization_->entries;
    for (size_t e = 0; e < entries.size(); ++e) {
      const RealizedEntry& en = entries[e];
      const int r = en.order;
      const T* x = x_.data() + offset_[e];
      T* y = next_.data() + offset_[e];
      const T& u = newest_(en.col);
      for (int a = 0; a < r; ++a) {
        T acc = T(0.0);
        internal::AddScaled(en.b(a), u, &acc);
        for (int k = 0; k < r; ++k) internal::AddScaled(en.a2(a, k), x[k], &acc);
        y[a] = acc;
      }
    }
    x_.swap(next_);
  }
  newest_ = v;
  has_newest_ = true;
}

template <typename T>
Vector6<T> StateSpaceMemory(const PotentialModel& pm, double dt,
                            const StateSpaceState<T>& state, double c,
                            const Vector6<T>& v_now) {
  Vector6<T> out = Vector6<T>::Zero();
  if (pm.kernel.empty() || state.realization() == nullptr) return out;
  const int c2 = static_cast<int>(std::lround(2.0 * c));
  const double h0 = c2 == 0 ? dt : 0.5 * c2 * dt;  // first interval
  // node 0: tau = 0, the stage velocity (as the convolution: L(0) untapered)
  internal::AddKernelProduct(0.5 * h0, pm.kernel[0], v_now, pm.kernel_entries,
                             &out);
  // c > 0: the first interval's node tau = c dt on the newest point, with the
  // tapered kernel sample itself
  if (c2 > 0) {
    internal::AddKernelProduct(0.5 * (h0 + dt), pm.tapered_kernel_head[c2],
                               state.newest(), pm.kernel_entries, &out);
  }
  // nodes tau = c dt + k dt, k >= 1: dt c A^(1 + c2) x
  const std::vector<RealizedEntry>& entries = state.realization()->entries;
  for (size_t e = 0; e < entries.size(); ++e) {
    const RealizedEntry& en = entries[e];
    const Eigen::RowVectorXd& row = en.c_stage[c2];
    const T* x = state.state(static_cast<int>(e));
    T s = T(0.0);
    for (int k = 0; k < en.order; ++k) internal::AddScaled(row(k), x[k], &s);
    internal::AddScaled(dt, s, &out(en.row));
  }
  return out;
}

template <typename T>
Vector6<T> Dynamics<T>::MemoryForce(const Vector6<T>& v_now) const {
  const PotentialModel& pm = model_.potential;
  if (pm.memory == RadiationMemory::kStateSpace) {
    if (state_space_ == nullptr) return Vector6<T>::Zero();
    return StateSpaceMemory(pm, model_.time_step, *state_space_,
                            stage_offset_, v_now);
  }
  if (history_ == nullptr) return Vector6<T>::Zero();
  return ConvolutionMemory(pm, model_.time_step, params_.tau_max, *history_,
                           stage_offset_, v_now);
}

template <typename T>
Vector6<T> Dynamics<T>::ExternalLoads(double t, const State<T>& y) {
  Details<T> d;
  Matrix6<T> a;
  ComputeLoads(t, y, &d, &a);
  Vector6<T> total = Vector6<T>::Zero();
  for (const auto& l : d.loads) total += l;
  return total;
}

// The accelerations under platform.restrained, by Lagrange multipliers:
//   lhs acc = rhs + C^T lambda,   C acc = c,
// one row of C per restrained degree of freedom: e_i for a translation (its
// velocity, zero from the start, stays zero), and for an Euler angle j the
// row E_j of d(angles)/dt = E(angles) omega_b, with c_j = -(dE_j/dt) omega_b,
// so that its rate stays zero. C^T lambda is the restraint's generalised
// force (force in g, moment in b), returned in *restraint.
template <typename T>
Vector6<T> Dynamics<T>::RestrainedAccelerations(double t, const Matrix6<T>& lhs,
                                                const Vector6<T>& rhs,
                                                const Vector3<T>& angles,
                                                const Vector3<T>& omega_b,
                                                Vector6<T>* restraint) const {
  using std::cos;
  using std::sin;
  const T cr = cos(angles(0)), sr = sin(angles(0));
  const T cp = cos(angles(1)), sp = sin(angles(1));
  const T tp = sp / cp;
  const Vector3<T> rates = EulerRates<T>(angles, omega_b);
  const T a = omega_b(1) * sr + omega_b(2) * cr;  // yaw rate times cos(pitch)
  int n_c = 0;
  for (bool r : model_.restrained) n_c += r ? 1 : 0;
  using Kkt = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic, 0, 12, 12>;
  using KktVector = Eigen::Matrix<T, Eigen::Dynamic, 1, 0, 12, 1>;
  Kkt k = Kkt::Zero(6 + n_c, 6 + n_c);
  KktVector b = KktVector::Zero(6 + n_c);
  k.template topLeftCorner<6, 6>() = lhs;
  b.template head<6>() = rhs;
  int row = 6;
  for (int i = 0; i < 6; ++i) {
    if (!model_.restrained[i]) continue;
    Vector6<T> c = Vector6<T>::Zero();
    T c_rhs = T(0.0);
    if (i < 3) {
      c(i) = T(1.0);
    } else if (i == 3) {  // roll rate = p + (q sr + r cr) tan(pitch)
      c(3) = T(1.0);
      c(4) = sr * tp;
      c(5) = cr * tp;
      c_rhs = -(tp * rates(0) * rates(1) + rates(1) * a / (cp * cp));
    } else if (i == 4) {  // pitch rate = q cr - r sr
      c(4) = cr;
      c(5) = -sr;
      c_rhs = rates(0) * a;
    } else {  // yaw rate = (q sr + r cr) / cos(pitch)
      c(4) = sr / cp;
      c(5) = cr / cp;
      c_rhs = -(rates(0) * rates(1) + tp * rates(1) * a) / cp;
    }
    if (model_.prescribed[i]) {  // the record's acceleration instead of 0
      double value, rate, accel;
      model_.motion[i].Evaluate(t, &value, &rate, &accel);
      c_rhs += accel;
    }
    for (int j = 0; j < 6; ++j) {
      k(row, j) = c(j);
      k(j, row) = -c(j);
    }
    b(row) = c_rhs;
    ++row;
  }
  const KktVector x = k.partialPivLu().solve(b);
  Vector6<T> acc = x.template head<6>();
  restraint->setZero();
  row = 6;
  for (int i = 0; i < 6; ++i) {
    if (!model_.restrained[i]) continue;
    for (int j = 0; j < 6; ++j) (*restraint)(j) -= k(j, row) * x(row);
    ++row;
  }
  return acc;
}

template <typename T>
void Dynamics<T>::Evaluate(double t, const State<T>& y, State<T>* ydot,
                           Details<T>* details) {
  thread_local Details<T> scratch;
  Details<T>& d = details != nullptr ? *details : scratch;
  Matrix6<T> a_g;
  ComputeLoads(t, y, &d, &a_g);

  Vector6<T> total = Vector6<T>::Zero();
  for (const auto& l : d.loads) total += l;

  const Vector3<T> v = y.template segment<3>(kVel);
  const Vector3<T> angles = y.template segment<3>(kAngle);
  const Vector3<T> omega_b = y.template segment<3>(kOmega);
  const Matrix3<T> rot = RotationMatrix<T>(angles);
  const Matrix3<T> rot_t = rot.transpose();

  // the 6x6 system on (dv/dt in g, domega/dt in b), THEORY.md sect. 2
  Matrix6<T> added;
  added.template block<3, 3>(0, 0) = a_g.template block<3, 3>(0, 0);
  added.template block<3, 3>(0, 3) = a_g.template block<3, 3>(0, 3) * rot;
  added.template block<3, 3>(3, 0) = rot_t * a_g.template block<3, 3>(3, 0);
  added.template block<3, 3>(3, 3) =
      rot_t * a_g.template block<3, 3>(3, 3) * rot;
  Matrix6<T> lhs = added;
  for (int i = 0; i < 3; ++i) lhs(i, i) += model_.mass;
  lhs.template block<3, 3>(3, 3) += model_.inertia_b;

  const Vector3<T> i_omega = model_.inertia_b * omega_b;
  Vector6<T> rhs;
  rhs.template head<3>() = total.template head<3>();
  rhs.template tail<3>() =
      rot_t * total.template tail<3>() - omega_b.cross(i_omega);
  Vector6<T> acc;
  Vector6<T> restraint_b = Vector6<T>::Zero();  // force in g, moment in b
  if (!model_.AnyRestrained()) {
    acc = lhs.partialPivLu().solve(rhs);
  } else {
    acc = RestrainedAccelerations(t, lhs, rhs, angles, omega_b, &restraint_b);
  }

  ydot->template segment<3>(kPos) = v;
  ydot->template segment<3>(kVel) = acc.template head<3>();
  ydot->template segment<3>(kAngle) = EulerRates<T>(angles, omega_b);
  ydot->template segment<3>(kOmega) = acc.template tail<3>();
  // held exactly, or following the record (the constrained solve leaves
  // round-off)
  for (int i = 0; i < 6; ++i) {
    if (!model_.restrained[i]) continue;
    double value = 0.0, rate = 0.0, accel = 0.0;
    if (model_.prescribed[i]) model_.motion[i].Evaluate(t, &value, &rate, &accel);
    if (i < 3) {
      (*ydot)(kPos + i) = T(rate);
      (*ydot)(kVel + i) = T(accel);
    } else {
      (*ydot)(kAngle + i - 3) = T(rate);
    }
  }
  if (model_.restrained[3] && model_.restrained[4] && model_.restrained[5] &&
      !model_.prescribed[3] && !model_.prescribed[4] && !model_.prescribed[5]) {
    ydot->template segment<3>(kOmega).setZero();  // omega stays zero
  }

  if (details != nullptr) {
    Vector6<T> acc_g;
    acc_g.template head<3>() = acc.template head<3>();
    acc_g.template tail<3>() = rot * acc.template tail<3>();
    d.loads[kInertia] -= (a_g - radiation_added_mass_g_) * acc_g;
    d.loads[kRadiation] -= radiation_added_mass_g_ * acc_g;
    d.loads[kRestraint].template head<3>() = restraint_b.template head<3>();
    d.loads[kRestraint].template tail<3>() =
        rot * restraint_b.template tail<3>();
    d.added_mass = added;
    d.acceleration = acc;
  }
}

template <typename T>
Simulator<T>::Simulator(const Model& model, const Parameters<T>& params)
    : model_(model),
      params_(params),
      dynamics_(model, params_),  // the copy: Dynamics keeps a reference
      history_(!model.potential.enabled ? 0
               : model.potential.memory == RadiationMemory::kStateSpace
                   ? 1
                   : static_cast<int>(std::ceil(
                         model.potential.kernel.size() / 2.0)) + 2) {
  if (model.potential.enabled &&
      model.potential.memory == RadiationMemory::kStateSpace) {
    state_space_ = StateSpaceState<T>(model.potential.realization);
  }
}

namespace internal {
inline std::string FormatNumber(double x) {
  std::ostringstream os;
  os.precision(6);
  os << x;
  return os.str();
}
}  // namespace internal

template <typename T>
void Simulator<T>::CheckState(double t, const State<T>& y,
                              const State<T>& ydot) const {
  static const char* kDof[6] = {"surge", "sway", "heave",
                                "roll",  "pitch", "yaw"};
  const DivergenceLimits& lim = model_.limits;
  const double dt = model_.time_step;
  std::string what;
  for (int i = 0; i < 12 && what.empty(); ++i) {
    static const char* kNames[12] = {
        "surge",      "sway",      "heave",     "surge velocity",
        "sway velocity", "heave velocity", "roll", "pitch", "yaw",
        "roll rate",  "pitch rate", "yaw rate"};
    // the rate of each state: velocity, acceleration, angular rate,
    // angular acceleration
    static const char* kRates[12] = {
        "surge velocity",     "sway velocity",     "heave velocity",
        "surge acceleration", "sway acceleration", "heave acceleration",
        "roll rate",          "pitch rate",        "yaw rate",
        "roll acceleration",  "pitch acceleration", "yaw acceleration"};
    if (!std::isfinite(Value(y(i)))) {
      what = std::string(kNames[i]) + " is not finite (" +
             internal::FormatNumber(Value(y(i))) + ")";
    } else if (!std::isfinite(Value(ydot(i)))) {
      // the state is finite but its rate is not: a load or an inertia
      // overflowed, not the integration
      what = std::string(kRates[i]) + " is not finite (" +
             internal::FormatNumber(Value(ydot(i))) + ", with " + kNames[i] +
             " " + internal::FormatNumber(Value(y(i))) +
             "): a load or the mass matrix overflowed or is singular";
    }
  }
  for (int i = 0; i < 3 && what.empty(); ++i) {
    const double dx = Value(y(kPos + i)) - model_.cog_g(i);
    if (std::abs(dx) > lim.max_translation) {
      what = std::string(kDof[i]) + " = " + internal::FormatNumber(dx) +
             " m exceeds the limit " +
             internal::FormatNumber(lim.max_translation) +
             " m (simulation.max_translation)";
      // a DOF without restoring that moves at a modest speed has drifted
      // there (a current, a mean wave force): not a numerical blow-up, and
      // a smaller time step would not help
      const double speed = Value(y(kVel + i));
      const double k = model_.natural_periods.stiffness(i, i);
      if (model_.prescribed[i]) {
        // the motion record itself goes there: neither a drift nor a
        // blow-up
        std::ostringstream msg;
        msg << "simulation stopped at t = " << internal::FormatNumber(t)
            << " s: " << what << ": " << kDof[i]
            << " is prescribed (motion.dofs), so the motion record itself "
            << "goes past the limit; raise simulation.max_translation to "
            << "run it";
        throw DivergenceError(msg.str(), t);
      }
      if (!(std::abs(k) > 0.0) && std::abs(speed) < 0.1 * lim.max_speed) {
        std::ostringstream msg;
        msg << "simulation stopped at t = " << internal::FormatNumber(t)
            << " s: " << what << ", moving at "
            << internal::FormatNumber(speed) << " m/s: a drift, not a "
            << "numerical blow-up. " << kDof[i] << " has no restoring at "
            << "rest (stiffness 0: no tendon, mooring or spring acts in "
            << kDof[i] << "), so a steady force (a current, the mean wave "
            << "drift) carries the body away. Add restoring "
            << "(restoring.stiffness, tendons), hold the DOF "
            << "(platform.restrained), shorten simulation.duration, or "
            << "raise simulation.max_translation";
        throw DivergenceError(msg.str(), t);
      }
    }
  }
  for (int i = 0; i < 2 && what.empty(); ++i) {
    const double a = Value(y(kAngle + i));
    if (std::abs(a) > lim.max_angle) {
      what = std::string(kDof[3 + i]) + " = " +
             internal::FormatNumber(a * 180.0 / M_PI) +
             " deg exceeds the limit " +
             internal::FormatNumber(lim.max_angle * 180.0 / M_PI) +
             " deg (simulation.max_angle_deg)";
    }
  }
  for (int i = 0; i < 3 && what.empty(); ++i) {
    const double s = Value(y(kVel + i));
    if (std::abs(s) > lim.max_speed) {
      what = std::string(kDof[i]) + " velocity = " +
             internal::FormatNumber(s) + " m/s exceeds " +
             internal::FormatNumber(lim.max_speed) + " m/s";
    }
    const double w = Value(y(kOmega + i));
    if (what.empty() && std::abs(w) > lim.max_angular_rate) {
      what = std::string(kDof[3 + i]) + " rate = " +
             internal::FormatNumber(w * 180.0 / M_PI) + " deg/s exceeds " +
             internal::FormatNumber(lim.max_angular_rate * 180.0 / M_PI) +
             " deg/s";
    }
  }
  if (what.empty()) return;
  std::ostringstream msg;
  msg << "simulation diverged at t = " << internal::FormatNumber(t)
      << " s: " << what
      << ". Likely causes: the time step (simulation.time_step = "
      << internal::FormatNumber(dt)
      << " s) is too large for the fastest dynamics of the model (try "
      << internal::FormatNumber(dt / 2)
      << " s or smaller), or unstable coefficients (negative or huge "
         "damping or stiffness, coefficients far from physical values, a "
         "tendon going slack)";
  throw DivergenceError(msg.str(), t);
}

template <typename T>
void Simulator<T>::PrefetchSea(bool free_dof, int threads) const {
  // A precomputed sea fills on every core now, rather than one tile at a
  // time as the run reaches them, the tiles around the nodes: at rest for a
  // free body (whose path is not known yet), along the record's path when
  // no DOF is free (sampled every second: a tile spans metres).
  const int every = std::max(
      1, static_cast<int>(std::lround(1.0 / model_.time_step)));
  std::vector<Eigen::Vector3d> points;
  for (int step = 0;; step += every) {
    Eigen::Vector3d x = model_.cog_g;
    Eigen::Matrix3d rot = Eigen::Matrix3d::Identity();
    if (!free_dof) {
      const State<T> y = dynamics_.StateOfRecord(
          std::min(step, model_.n_steps) * model_.time_step);
      for (int i = 0; i < 3; ++i) x(i) = Value(y(kPos + i));
      rot = RotationMatrix<double>(Eigen::Vector3d(
          Value(y(kAngle)), Value(y(kAngle + 1)), Value(y(kAngle + 2))));
    }
    for (const Eigen::Vector3d& p : model_.nodes_b) points.push_back(x + rot * p);
    if (free_dof || step >= model_.n_steps) break;
  }
  model_.waves->Prefetch(points, threads);
  // the MacCamy-Fuchs members' seas around all the nodes (a tile spans
  // several members' widths)
  for (const DiffractedSea& ds : model_.mac_camy_fuchs_seas) {
    ds.field->Prefetch(points, threads);
  }
}

template <typename T>
void Simulator<T>::OutputRecord(Dynamics<T>& dyn, int step, const State<T>& y,
                                StepRecord<T>* rec) const {
  const double t = step * model_.time_step;
  State<T> ydot;
  dyn.Evaluate(t, y, &ydot, &rec->details);
  CheckState(t, y, ydot);
  SetRecordState(step, y, rec);
}

template <typename T>
void Simulator<T>::SetRecordState(int step, const State<T>& y,
                                  StepRecord<T>* rec) const {
  const double t = step * model_.time_step;
  rec->time = t;
  rec->state = y;
  std::vector<SurfaceSample> eta;
  model_.waves->Elevation(t, {model_.cog_g.head<2>()}, false, &eta);
  rec->wave_elevation = eta[0].height;
  rec->probe_elevation.clear();
  if (!model_.probes.empty()) {
    model_.waves->Elevation(t, model_.probes, false, &eta);
    for (const SurfaceSample& e : eta) rec->probe_elevation.push_back(e.height);
  }
}

template <typename T>
void Simulator<T>::RunRecordStates(
    const std::function<void(const StepRecord<T>&)>& observer,
    const std::function<void(double)>& progress, int progress_every,
    int threads) {
  // The output steps are cut into chunks of consecutive ones, taken in turn
  // by every thread (this one too) and evaluated into a buffer per chunk;
  // this thread passes finished chunks to the observer in time order between
  // its own. A chunk's radiation history is made by pushing the record's
  // velocities from as far back as the memory reaches (the convolution's
  // window; all of it for the state-space memory), so it holds the values
  // one thread's run would.
  const int n = model_.n_steps, every = model_.output_every;
  const int outputs = n / every + 1;
  const int per_chunk = std::max(16, outputs / (8 * threads));
  const int n_chunks = (outputs + per_chunk - 1) / per_chunk;
  struct Chunk {
    std::vector<StepRecord<T>> records;
    std::exception_ptr error;  // after records
    std::atomic<bool> done{false};
  };
  std::vector<Chunk> chunks(n_chunks);
  std::atomic<int> next{0};
  std::atomic<long> steps_done{0};
  // the first chunk that failed (INT_MAX: none): the chunks after it are
  // not evaluated, those before it are finished and passed on
  std::atomic<int> failed{INT_MAX};
  auto fail = [&](int c) {
    int f = failed.load();
    while (c < f && !failed.compare_exchange_weak(f, c)) {
    }
  };
  const bool potential = model_.potential.enabled;
  const bool state_space =
      potential && model_.potential.memory == RadiationMemory::kStateSpace;

  auto evaluate = [&](int c, Dynamics<T>& dyn) {
    Chunk& ch = chunks[c];
    const int first = c * per_chunk * every;
    const int last = std::min(n, ((c + 1) * per_chunk - 1) * every);
    try {
      RadiationHistory<T> history(history_.capacity());
      StateSpaceState<T> ss = state_space_;
      const int from =
          !potential ? first
          : state_space ? 0
                        : std::max(0, first - history.capacity());
      StepRecord<T> rec;
      // without a memory only the output steps are visited
      const int stride = potential ? 1 : every;
      for (int step = from; step <= last && c < failed.load();
           step += stride) {
        const State<T> y = dyn.StateOfRecord(step * model_.time_step);
        if (potential) {
          const Vector6<T> v_rad = dyn.RadiationVelocity(y);
          history.Push(v_rad);
          if (state_space) ss.Push(v_rad);
          dyn.SetRadiationStage(&history, 0.0, state_space ? &ss : nullptr);
        }
        if (step < first || step % every != 0) continue;
        OutputRecord(dyn, step, y, &rec);
        ch.records.push_back(rec);
        steps_done += every;
      }
    } catch (...) {
      ch.error = std::current_exception();
      fail(c);
    }
    ch.done.store(true, std::memory_order_release);
  };
  auto take = [&](Dynamics<T>& dyn) {  // false when none is left
    const int c = next++;
    if (c >= n_chunks) return false;
    if (c < failed.load()) {
      evaluate(c, dyn);
    } else {
      chunks[c].done.store(true, std::memory_order_release);
    }
    return true;
  };
  std::vector<std::unique_ptr<Dynamics<T>>> helpers;
  std::vector<std::thread> pool;
  for (int i = 1; i < threads && i < n_chunks; ++i) {
    helpers.push_back(std::make_unique<Dynamics<T>>(model_, params_));
    Dynamics<T>* dyn = helpers.back().get();
    pool.emplace_back([&take, dyn] {
      while (take(*dyn)) {
      }
    });
  }
  // this thread: pass on each chunk in order, evaluating chunks itself while
  // the next to pass on is not ready
  long reported = 0;
  auto report = [&] {
    const long done = steps_done.load();
    if (progress && progress_every > 0 &&
        done / progress_every > reported / progress_every) {
      progress(std::min<long>(done, n) * model_.time_step);
    }
    reported = done;
  };
  std::exception_ptr error;
  try {
    for (int c = 0; c < n_chunks && !error; ++c) {
      Chunk& ch = chunks[c];
      while (!ch.done.load(std::memory_order_acquire)) {
        if (!take(dynamics_)) {
          std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
        report();
      }
      for (const StepRecord<T>& r : ch.records) observer(r);
      std::vector<StepRecord<T>>().swap(ch.records);
      error = ch.error;
    }
  } catch (...) {  // from the observer
    error = std::current_exception();
  }
  fail(-1);  // the helpers stop
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

template <typename T>
void Simulator<T>::Run(
    const std::function<void(const StepRecord<T>&)>& observer,
    const std::function<void(double)>& progress, int progress_every) {
  const double dt = model_.time_step;
  const int n = model_.n_steps;
  // no free degree of freedom (every one prescribed or held): the state is
  // the record's, so nothing is integrated and the loads are evaluated at
  // the output steps only
  bool free_dof = false;
  for (bool r : model_.restrained) free_dof |= !r;
  const int cores =
      static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  PrefetchSea(free_dof, threads_ > 0 ? threads_ : cores);
  const int threads = threads_ > 0 ? threads_ : threads_ == 0 ? cores : 1;
  if (!free_dof && observer && threads > 1 &&
      n / model_.output_every + 1 >= 64) {
    RunRecordStates(observer, progress, progress_every, threads);
    return;
  }
  State<T> y = dynamics_.InitialState();
  State<T> k1, k2, k3, k4;
  StepRecord<T> rec;
  for (int step = 0; step <= n; ++step) {
    const double t = step * dt;
    const bool output = observer && (step % model_.output_every == 0);
    const bool potential = model_.potential.enabled;
    if (!free_dof) y = dynamics_.StateOfRecord(t);
    const StateSpaceState<T>* ss =
        potential && model_.potential.memory == RadiationMemory::kStateSpace
            ? &state_space_
            : nullptr;
    if (potential) {
      const Vector6<T> v_rad = dynamics_.RadiationVelocity(y);
      history_.Push(v_rad);
      if (ss != nullptr) state_space_.Push(v_rad);
      dynamics_.SetRadiationStage(&history_, 0.0, ss);
    }
    if (!free_dof && !output) {
      if (progress && progress_every > 0 && (step + 1) % progress_every == 0) {
        progress(t + dt);
      }
      continue;
    }
    if (!free_dof) {
      OutputRecord(dynamics_, step, y, &rec);
      observer(rec);
      if (step == n) break;
      if (progress && progress_every > 0 && (step + 1) % progress_every == 0) {
        progress(t + dt);
      }
      continue;
    }
    dynamics_.Evaluate(t, y, &k1, output ? &rec.details : nullptr);
    CheckState(t, y, k1);
    if (output) {
      SetRecordState(step, y, &rec);
      observer(rec);
    }
    if (step == n) break;
    if (potential) dynamics_.SetRadiationStage(&history_, 0.5, ss);
    dynamics_.Evaluate(t + 0.5 * dt, y + (0.5 * dt) * k1, &k2, nullptr);
    dynamics_.Evaluate(t + 0.5 * dt, y + (0.5 * dt) * k2, &k3, nullptr);
    if (potential) dynamics_.SetRadiationStage(&history_, 1.0, ss);
    dynamics_.Evaluate(t + dt, y + dt * k3, &k4, nullptr);
    y += (dt / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    if (progress && progress_every > 0 && (step + 1) % progress_every == 0) {
      progress(t + dt);
    }
  }
}

}  // namespace hydrofit

// The explicit instantiations of the core for one Jet width N (used once in
// each src/core/instantiate_jet<N>.cc).
#define HYDROFIT_INSTANTIATE_CORE_JET(N)                                      \
  namespace hydrofit {                                                        \
  template class StateSpaceState<JetN<N>>;                                    \
  template Vector6<JetN<N>> ConvolutionMemory(                                \
      const PotentialModel&, double, const JetN<N>&,                          \
      const RadiationHistory<JetN<N>>&, double, const Vector6<JetN<N>>&);     \
  template Vector6<JetN<N>> StateSpaceMemory(                                 \
      const PotentialModel&, double, const StateSpaceState<JetN<N>>&, double, \
      const Vector6<JetN<N>>&);                                               \
  template class Dynamics<JetN<N>>;                                           \
  template class Simulator<JetN<N>>;                                          \
  template Vector3<JetN<N>> EulerRates(const Vector3<JetN<N>>&,               \
                                       const Vector3<JetN<N>>&);              \
  template Matrix3<JetN<N>> RotationMatrix(const Vector3<JetN<N>>&);          \
  }

#endif  // HYDROFIT_CORE_DYNAMICS_INL_H_
