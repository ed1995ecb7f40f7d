#ifndef FLEXBEAM_SECTION_LOADS_H
#define FLEXBEAM_SECTION_LOADS_H
/** @file
Section forces of a beam: what the part of the beam beyond a station x
(the outboard part, (x, L]) exerts on the part before it through the section
at x, in the section frame S (origin at the deformed centroid, axes
Rz(psi) Ry(-chi) Rx(phi) from F's, x_S along the deformed axis). SI units.

Sign convention (the usual one of beam theory, cut at x, outboard part acting
on the inboard part):
    N   > 0   tension: the outboard part pulls along +x_S;
    V_y, V_z  force components along y_S, z_S;
    T   torque about x_S;
    M_y, M_z  bending moments about y_S, z_S.
With it, for small deformations, N = EA w1', V_y = -EI_z w2''', V_z =
-EI_y w3''', T = GJ phi', M_z = EI_z w2'' and M_y = -EI_y w3'' (a tip force
P along +y_F gives M_z(x) = P (L - x), V_y = P). At x = 0 the outboard part
is the whole beam: the section loads are the beam's load on its hub, in F at
F's origin. */

#include <limits>

namespace flexbeam {

/** How section loads are computed. */
enum class SectionLoadMethod {
    /** Sum the loads on the outboard part: gravity, drag, the carried
    bodies' port wrenches, minus the rate of its momentum (its second-order
    kinetic energy, consistent with the equations of motion). Exact for the
    model at any mesh, the accurate method; needs the accelerations. */
    ForceSummation,
    /** From the deformation alone: M = EI w'', V = -EI w''', N = EA w1',
    T = GJ phi'. Cheap (O(1)), needs no accelerations, but converges slowly
    under mesh refinement (w'' is linear and w''' constant in each Hermite
    element). An inextensible beam (no axial DOFs) has no elastic N: its N is
    then the force-summation one. */
    Displacement
};

/** Section loads at a station (see the file comment for frame and signs). */
struct SectionLoads {
    double N = 0;  ///< axial force, N (> 0: tension)
    double Vy = 0; ///< shear force along y_S, N
    double Vz = 0; ///< shear force along z_S, N
    double T = 0;  ///< torque about x_S, N m
    double My = 0; ///< bending moment about y_S, N m
    double Mz = 0; ///< bending moment about z_S, N m
};

/** Section data for stresses (all optional; NaN: not given). */
struct StressSection {
    /** Cross-section area A, m^2 (> 0). */
    double area = std::numeric_limits<double>::quiet_NaN();
    /** Elastic section modulus for M_z, W_z = I_z / c_y, m^3 (> 0): c_y is the
    largest distance of a fibre from the z axis. */
    double sectionModulusZ = std::numeric_limits<double>::quiet_NaN();
    /** Elastic section modulus for M_y, W_y = I_y / c_z, m^3 (> 0); needed
    only for a beam bending out of its plane. */
    double sectionModulusY = std::numeric_limits<double>::quiet_NaN();
};

/** The largest normal stress over the section's extreme fibres,
|N| / A + |M_z| / W_z + |M_y| / W_y, Pa (exact at the corners of a
rectangular section, an upper bound otherwise). Throws
std::invalid_argument if @p section lacks a value it needs (W_y only when
M_y != 0 or @p outOfPlane). */
double maxFibreStress(const SectionLoads& loads, const StressSection& section,
                      bool outOfPlane);

} // namespace flexbeam
#endif
