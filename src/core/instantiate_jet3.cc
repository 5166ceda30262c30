// Explicit instantiation of the physics core for the Jet scalar of 3
// derivative slots (include/hydrofit/scalar.h: one file per width, so the
// widths compile in parallel).

#include "core/dynamics-inl.h"

namespace hydrofit {

template class StateSpaceState<JetN<3>>;
template Vector6<JetN<3>> ConvolutionMemory(
    const PotentialModel&, double, const JetN<3>&,
    const RadiationHistory<JetN<3>>&, double, const Vector6<JetN<3>>&);
template Vector6<JetN<3>> StateSpaceMemory(const PotentialModel&, double,
                                            const StateSpaceState<JetN<3>>&,
                                            double, const Vector6<JetN<3>>&);
template class Dynamics<JetN<3>>;
template class Simulator<JetN<3>>;
template Vector3<JetN<3>> EulerRates(const Vector3<JetN<3>>&,
                                     const Vector3<JetN<3>>&);
template Matrix3<JetN<3>> RotationMatrix(const Vector3<JetN<3>>&);

}  // namespace hydrofit
