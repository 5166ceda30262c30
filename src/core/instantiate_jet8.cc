// Explicit instantiation of the physics core for the Jet scalar of 8
// derivative slots (include/hydrofit/scalar.h: one file per width, so the
// widths compile in parallel).

#include "core/dynamics-inl.h"

namespace hydrofit {

template class StateSpaceState<JetN<8>>;
template Vector6<JetN<8>> ConvolutionMemory(
    const PotentialModel&, double, const JetN<8>&,
    const RadiationHistory<JetN<8>>&, double, const Vector6<JetN<8>>&);
template Vector6<JetN<8>> StateSpaceMemory(const PotentialModel&, double,
                                            const StateSpaceState<JetN<8>>&,
                                            double, const Vector6<JetN<8>>&);
template class Dynamics<JetN<8>>;
template class Simulator<JetN<8>>;
template Vector3<JetN<8>> EulerRates(const Vector3<JetN<8>>&,
                                     const Vector3<JetN<8>>&);
template Matrix3<JetN<8>> RotationMatrix(const Vector3<JetN<8>>&);

}  // namespace hydrofit
