// Moving frequency-domain coefficients to another reference point of the same
// rigid body.
//
// Motions of the old point O and the new point P = O + r (small rotations
// theta, the same for every point of the body):
//   u_O = u_P + theta x (O - P) = u_P + r x theta,   theta_O = theta_P,
// i.e. xi_O = T xi_P with T = [I S(r); 0 I], S(r) w = r x w. Generalised
// forces: F_P = F_O, M_P = M_O + (O - P) x F_O = M_O - r x F_O, i.e.
// f_P = T^T f_O (the power f . xi is the same about either point). A force
// f_O = -A_O xi''_O = -A_O T xi''_P about O is therefore
// f_P = -T^T A_O T xi''_P about P:
//   A_P = T^T A_O T,  B_P = T^T B_O T,  X_P = T^T X_O.

#include <Eigen/Core>
#include <vector>

#include "hydrofit/hydro_database.h"

namespace hydrofit {

Matrix6d RigidBodyTransfer(const Eigen::Vector3d& r) {
  Matrix6d t = Matrix6d::Identity();
  // S(r) = [0 -rz ry; rz 0 -rx; -ry rx 0]
  t(0, 4) = -r.z();
  t(0, 5) = r.y();
  t(1, 3) = r.z();
  t(1, 5) = -r.x();
  t(2, 3) = -r.y();
  t(2, 4) = r.x();
  return t;
}

HydroDatabase TransferToPoint(const HydroDatabase& db,
                              const Eigen::Vector3d& r) {
  const Matrix6d t = RigidBodyTransfer(r);
  const Matrix6d tt = t.transpose();
  HydroDatabase out = db;
  for (Matrix6d& a : out.added_mass) a = tt * a * t;
  for (Matrix6d& b : out.damping) b = tt * b * t;
  if (out.added_mass_zero) *out.added_mass_zero = tt * *out.added_mass_zero * t;
  if (out.added_mass_infinite) {
    *out.added_mass_infinite = tt * *out.added_mass_infinite * t;
  }
  const Eigen::Matrix<std::complex<double>, 6, 6> tt_c =
      tt.cast<std::complex<double>>();
  auto move_excitation = [&](std::vector<std::vector<Vector6cd>>* x) {
    for (std::vector<Vector6cd>& per_heading : *x) {
      for (Vector6cd& v : per_heading) v = tt_c * v;
    }
  };
  move_excitation(&out.excitation);
  if (out.excitation_froude_krylov) {
    move_excitation(&*out.excitation_froude_krylov);
  }
  if (out.excitation_scattering) move_excitation(&*out.excitation_scattering);

  // structural non-zeros: (T^T P T)_ij can be non-zero when some T_ki P_kl T_lj
  // is; likewise for the excitation modes
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      bool any = false;
      for (int k = 0; k < 6 && !any; ++k) {
        for (int l = 0; l < 6 && !any; ++l) {
          any = t(k, i) != 0.0 && db.pair_present[k][l] && t(l, j) != 0.0;
        }
      }
      out.pair_present[i][j] = any;
    }
    bool any = false;
    for (int k = 0; k < 6 && !any; ++k) {
      any = t(k, i) != 0.0 && db.excitation_modes[k];
    }
    out.excitation_modes[i] = any;
  }
  for (int i = 0; i < 6; ++i) {
    out.mode_present[i] = false;
    for (int j = 0; j < 6; ++j) {
      if (out.pair_present[i][j] || out.pair_present[j][i]) {
        out.mode_present[i] = true;
      }
    }
  }
  out.p_ref = db.p_ref + r;
  return out;
}

}  // namespace hydrofit
