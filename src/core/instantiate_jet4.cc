// Explicit instantiation of the physics core for the Jet scalar of 4
// derivative slots (include/hydrofit/scalar.h: one file per width, so the
// widths compile in parallel).

#include "core/dynamics-inl.h"

namespace hydrofit {

template class StateSpaceState<JetN<4>>;
template Vector6<JetN<4>> ConvolutionMemory(
    const PotentialModel&, double, const JetN<4>&,
    const RadiationHistory<JetN<4>>&, double, const Vector6<JetN<4>>&);
template Vector6<JetN<4>> StateSpaceMemory(const PotentialModel&, double,
                                            const StateSpaceState<JetN<4>>&,
                                            double, const Vector6<JetN<4>>&);
template class Dynamics<JetN<4>>;
template class Simulator<JetN<4>>;
template Vector3<JetN<4>> EulerRates(const Vector3<JetN<4>>&,
                                     const Vector3<JetN<4>>&);
template Matrix3<JetN<4>> RotationMatrix(const Vector3<JetN<4>>&);

}  // namespace hydrofit
