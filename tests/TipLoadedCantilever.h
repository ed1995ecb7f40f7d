#ifndef FLEXBEAM_TESTS_TIP_LOADED_CANTILEVER_H
#define FLEXBEAM_TESTS_TIP_LOADED_CANTILEVER_H
// The large-deflection statics case shared by test_floating_frames and
// validation/floating_frames_validation: a cantilever (L = 1 m, EI = 1 N m^2,
// rho = 1 kg/m) clamped to a welded base, split into @p pieces floating
// frames, with a small body carried at its tip loaded by a dead force P
// along y_Ground, in equilibrium by BeamSubsystem::solveStaticEquilibrium.
// Compare with reference/Elastica.h at PL^2/EI = P.

#include "flexbeam/flexbeam.h"

namespace flexbeam::test {

struct TipLoadedEquilibrium {
    double deflection = 0; ///< v(L) along the load, m (= v/L)
    double shortening = 0; ///< L - x(L), m
    double angle = 0;      ///< tip rotation, rad
    BeamSubsystem::StaticSolution solution;
};

inline TipLoadedEquilibrium solveTipLoadedCantilever(double load, int pieces, int elements) {
    using SimTK::MobilizedBody;
    using SimTK::Transform;
    using SimTK::Vec3;
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter(system);
    SimTK::GeneralForceSubsystem forces(system);
    BeamSubsystem beams(system);
    MobilizedBody::Weld base(
        matter.Ground(), Transform(),
        SimTK::Body::Rigid(SimTK::MassProperties(1, Vec3(0), SimTK::Inertia(1))), Transform());
    BeamSection section;
    section.massPerLength = 1;
    section.bendingStiffness = 1;
    section.axialStiffness = 1e4; // unused: no axial DOFs
    BeamOptions o;
    o.length = 1;
    o.numElements = elements;
    o.floatingFrames = pieces;
    o.divergenceLimit = 10; // the unsplit beam deflects as the linear one
    Beam beam(beams, base, Transform(), section, o);
    MobilizedBody::Free tip(
        matter.Ground(), Transform(Vec3(1, 0, 0)),
        SimTK::Body::Rigid(SimTK::MassProperties(0.1, Vec3(0), SimTK::Inertia(1e-3))),
        Transform());
    beam.carry(tip, 1.0);
    SimTK::Force::ConstantForce(forces, tip, Vec3(0), Vec3(0, load, 0));
    SimTK::State s = system.realizeTopology();
    TipLoadedEquilibrium r;
    r.solution = beams.solveStaticEquilibrium(s);
    system.realize(s, SimTK::Stage::Position);
    r.deflection = beam.getTipDeflection(s);
    r.shortening = -beam.getTipAxialDisplacement(s);
    r.angle = beam.getTipSlope(s);
    return r;
}

} // namespace flexbeam::test
#endif
