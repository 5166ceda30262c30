// Explicit instantiation of the physics core for the Jet scalar of 8
// derivative slots (include/hydrofit/scalar.h: one file per width, so the
// widths compile in parallel).

#include "core/dynamics-inl.h"

HYDROFIT_INSTANTIATE_CORE_JET(8)
