// Explicit instantiation of the physics core for the Jet scalar of 2
// derivative slots (include/hydrofit/scalar.h: one file per width, so the
// widths compile in parallel).

#include "core/dynamics-inl.h"

namespace hydrofit {

template class StateSpaceState<JetN<2>>;
template Vector6<JetN<2>> ConvolutionMemory(
    const PotentialModel&, double, const JetN<2>&,
    const RadiationHistory<JetN<2>>&, double, const Vector6<JetN<2>>&);
template Vector6<JetN<2>> StateSpaceMemory(const PotentialModel&, double,
                                            const StateSpaceState<JetN<2>>&,
                                            double, const Vector6<JetN<2>>&);
template class Dynamics<JetN<2>>;
template class Simulator<JetN<2>>;
template Vector3<JetN<2>> EulerRates(const Vector3<JetN<2>>&,
                                     const Vector3<JetN<2>>&);
template Matrix3<JetN<2>> RotationMatrix(const Vector3<JetN<2>>&);

}  // namespace hydrofit
