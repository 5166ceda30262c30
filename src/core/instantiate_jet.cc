// Explicit instantiation of the physics core for the Jet scalar.

#include "core/dynamics-inl.h"

namespace hydrofit {

template class StateSpaceState<Jet>;
template Vector6<Jet> ConvolutionMemory(const PotentialModel&, double,
                                       const Jet&, const RadiationHistory<Jet>&,
                                       double, const Vector6<Jet>&);
template Vector6<Jet> StateSpaceMemory(const PotentialModel&, double,
                                      const StateSpaceState<Jet>&, double,
                                      const Vector6<Jet>&);
template class Dynamics<Jet>;
template class Simulator<Jet>;
template Vector3<Jet> EulerRates(const Vector3<Jet>&, const Vector3<Jet>&);
template Matrix3<Jet> RotationMatrix(const Vector3<Jet>&);

}  // namespace hydrofit
