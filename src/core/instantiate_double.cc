// Explicit instantiation of the physics core for double.

#include "core/dynamics-inl.h"

namespace hydrofit {

template class StateSpaceState<double>;
template Vector6<double> ConvolutionMemory(const PotentialModel&, double,
                                       const double&, const RadiationHistory<double>&,
                                       double, const Vector6<double>&);
template Vector6<double> StateSpaceMemory(const PotentialModel&, double,
                                      const StateSpaceState<double>&, double,
                                      const Vector6<double>&);
template class Dynamics<double>;
template class Simulator<double>;
template Vector3<double> EulerRates(const Vector3<double>&,
                                    const Vector3<double>&);
template Matrix3<double> RotationMatrix(const Vector3<double>&);

}  // namespace hydrofit
