#ifndef FLEXBEAM_TESTS_TIP_LOADED_CANTILEVER_H
#define FLEXBEAM_TESTS_TIP_LOADED_CANTILEVER_H
// The large-deflection statics case shared by test_floating_frames and
// validation/floating_frames_validation: a cantilever (L = 1 m, EI = 1 N m^2,
// rho = 1 kg/m) clamped to a welded base, split into @p pieces floating
// frames, with a small body carried at its tip loaded by a dead force P
// along y_Ground, in equilibrium by BeamSubsystem::solveStaticEquilibrium.
// Compare with reference/Elastica.h at PL^2/EI = P. And the heavy
// cantilever (the same beam under its own weight, q = rho g L^3 / EI, from
// a Force::Gravity), against reference/HeavyElastica.h.

#include "flexbeam/flexbeam.h"

#include <limits>

namespace flexbeam::test {

struct TipLoadedEquilibrium {
    double deflection = 0; ///< v(L) along the load, m (= v/L)
    double shortening = 0; ///< L - x(L), m
    double angle = 0;      ///< tip rotation, rad
    BeamSubsystem::StaticSolution solution;
};

inline TipLoadedEquilibrium solveTipLoadedCantilever(
    double load, int pieces, int elements,
    double rangeLimit = std::numeric_limits<double>::infinity()) {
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
    o.rangeLimit = rangeLimit; // default: beyond it on purpose, no warning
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

struct HeavyEquilibrium {
    SimTK::Vec3 tip; ///< the tip's position in Ground, m (the root at the origin, along x)
    BeamSubsystem::StaticSolution solution;
};

inline HeavyEquilibrium solveHeavyCantilever(double q, int pieces, int elements) {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter(system);
    SimTK::GeneralForceSubsystem forces(system);
    SimTK::Force::Gravity(forces, matter, SimTK::Vec3(0, -q, 0));
    BeamSubsystem beams(system);
    SimTK::MobilizedBody::Weld base(
        matter.Ground(), SimTK::Transform(),
        SimTK::Body::Rigid(SimTK::MassProperties(1, SimTK::Vec3(0), SimTK::Inertia(1))),
        SimTK::Transform());
    BeamSection section;
    section.massPerLength = 1;
    section.bendingStiffness = 1;
    BeamOptions o;
    o.length = 1;
    o.numElements = elements;
    o.floatingFrames = pieces;
    o.rangeLimit = std::numeric_limits<double>::infinity(); // beyond it on purpose: no warning
    o.divergenceLimit = 100; // the unsplit beam deflects as the linear one, far beyond L
    Beam beam(beams, base, SimTK::Transform(), section, o);
    SimTK::State s = system.realizeTopology();
    HeavyEquilibrium r;
    r.solution = beams.solveStaticEquilibrium(s);
    system.realize(s, SimTK::Stage::Position);
    r.tip = beam.findPointLocationInGround(s, 1.0);
    return r;
}

} // namespace flexbeam::test
#endif
