// Explicit instantiation of the physics core for the Jet scalar of 1
// derivative slots (include/hydrofit/scalar.h: one file per width, so the
// widths compile in parallel).

#include "core/dynamics-inl.h"

namespace hydrofit {

template class StateSpaceState<JetN<1>>;
template Vector6<JetN<1>> ConvolutionMemory(
    const PotentialModel&, double, const JetN<1>&,
    const RadiationHistory<JetN<1>>&, double, const Vector6<JetN<1>>&);
template Vector6<JetN<1>> StateSpaceMemory(const PotentialModel&, double,
                                            const StateSpaceState<JetN<1>>&,
                                            double, const Vector6<JetN<1>>&);
template class Dynamics<JetN<1>>;
template class Simulator<JetN<1>>;
template Vector3<JetN<1>> EulerRates(const Vector3<JetN<1>>&,
                                     const Vector3<JetN<1>>&);
template Matrix3<JetN<1>> RotationMatrix(const Vector3<JetN<1>>&);

}  // namespace hydrofit
