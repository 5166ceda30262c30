// Explicit instantiation of the physics core for the Jet scalar of 6
// derivative slots (include/hydrofit/scalar.h: one file per width, so the
// widths compile in parallel).

#include "core/dynamics-inl.h"

namespace hydrofit {

template class StateSpaceState<JetN<6>>;
template Vector6<JetN<6>> ConvolutionMemory(
    const PotentialModel&, double, const JetN<6>&,
    const RadiationHistory<JetN<6>>&, double, const Vector6<JetN<6>>&);
template Vector6<JetN<6>> StateSpaceMemory(const PotentialModel&, double,
                                            const StateSpaceState<JetN<6>>&,
                                            double, const Vector6<JetN<6>>&);
template class Dynamics<JetN<6>>;
template class Simulator<JetN<6>>;
template Vector3<JetN<6>> EulerRates(const Vector3<JetN<6>>&,
                                     const Vector3<JetN<6>>&);
template Matrix3<JetN<6>> RotationMatrix(const Vector3<JetN<6>>&);

}  // namespace hydrofit
