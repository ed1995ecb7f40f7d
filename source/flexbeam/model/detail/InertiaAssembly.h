#ifndef FLEXBEAM_DETAIL_INERTIA_ASSEMBLY_H
#define FLEXBEAM_DETAIL_INERTIA_ASSEMBLY_H
// The second-order kinetic energy (SecondOrderInertia.h) of a beam's parts,
// assembled banded on its mesh. Not public API.

#include "flexbeam/model/BeamMesh.h"
#include "flexbeam/model/MassMoments.h"
#include "flexbeam/model/SectionProfile.h"
#include "flexbeam/model/detail/SecondOrderInertia.h"

#include <Eigen/Core>
#include <vector>

namespace flexbeam::detail {

/** T2 of the mass distribution on the centroid whose moments are @p mm
(line density and point masses, field u = (w1 + w_c, w2, w3)). */
SecondOrderInertia<BandMatrix> translationalInertia(const MassMoments& mm);

/** Adds the sections' rotational inertia to @p t: per unit length, the
principal moments j(x) = (rho I_p, rho I_y, rho I_z) of @p profile (kg m,
about the section's own axis and its two principal axes, parallel to F's
axes at rest), integrated between the nodes and the profile's breaks. The
sections turn with the twist and, if @p withSlopes (rotary inertia in
bending), with the slopes too (RigidAttachment.h). Only the sections at
x > @p from count (the part of the beam beyond a cut). Exact (Gauss). */
void addSectionRotaryInertia(SecondOrderInertia<BandMatrix>& t, const BeamMesh& mesh,
                             const SectionProfile& profile, bool withSlopes,
                             double from = 0);

/** The drag "inertias" of the part x >= @p from of the beam: T2 of the unit
line density (linear drag: its momentum times -beta1 is the drag force) into
@p unitLine if @p o.linearDrag > 0, and of the @p numStations hat densities
of the quadratic drag's speed factor (eq. 41) into @p hats if
@p o.quadraticDrag > 0; each left empty otherwise. */
void assembleDragInertia(const BeamMesh& mesh, const BeamOptions& o, int numStations,
                         double from, SecondOrderInertia<BandMatrix>& unitLine,
                         std::vector<SecondOrderInertia<BandMatrix>>& hats);

} // namespace flexbeam::detail
#endif
