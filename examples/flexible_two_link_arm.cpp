// flexible_two_link_arm: several beams on several bodies of a chain.
//
// A two-link arm moving in a vertical plane under gravity: link 1 on a pin at
// the shoulder, link 2 on a pin at the elbow 0.5 m along link 1. Each link
// carries a flexible beam (its "arm") clamped at the joint; the elbow body is
// a small rigid housing. The beam subsystem solves both beams' couplings to
// the rigid chain together. The program releases the arm from horizontal and
// checks that energy is conserved (no damping).
//
// Usage: flexible_two_link_arm [--visualize]
#include "flexbeam/flexbeam.h"

#include <Simbody.h>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iostream>

using namespace SimTK;

int main(int argc, char** argv) {
    try {
        const bool visualize = argc > 1 && std::strcmp(argv[1], "--visualize") == 0;
        const Vec3 gravity(0, -9.81, 0);

        MultibodySystem system;
        SimbodyMatterSubsystem matter(system);
        GeneralForceSubsystem forces(system);
        Force::Gravity(forces, matter, gravity);
        flexbeam::BeamSubsystem beams(system); // last force subsystem; feels the Force::Gravity

        const Body::Rigid housing(MassProperties(0.2, Vec3(0), Inertia(2e-4)));
        MobilizedBody::Pin shoulder(matter.Ground(), Transform(), housing, Transform());
        MobilizedBody::Pin elbow(shoulder, Transform(Vec3(0.5, 0, 0)), housing,
                                 Transform());

        flexbeam::BeamSection section;
        section.massPerLength = 0.3;   // kg/m
        section.bendingStiffness = 40; // N m^2
        flexbeam::BeamOptions options;
        options.length = 0.5;
        options.numElements = 4;
        flexbeam::Beam upper(beams, shoulder, Transform(), section, options);
        options.tipMass = 0.1; // a payload at the end of the forearm
        flexbeam::Beam fore(beams, elbow, Transform(), section, options);

        // A Visualizer if asked for; without a display it says why and the
        // simulation goes on without drawing.
        const Visualizer* viz =
            visualize ? flexbeam::openVisualizer(system, 1.0 / 30, &std::cerr) : nullptr;

        State state = system.realizeTopology();
        elbow.setAngle(state, 0.3);
        RungeKuttaMersonIntegrator integ(system);
        integ.setAccuracy(1e-7);
        TimeStepper ts(system, integ);
        if (viz)
            flexbeam::frameCamera(*viz, state);
        ts.initialize(state);
        auto energy = [&](const State& s) {
            system.realize(s, Stage::Dynamics);
            return system.calcKineticEnergy(s) + beams.calcKineticEnergy(s) +
                   system.calcPotentialEnergy(s);
        };
        const Real E0 = energy(ts.getState());
        Real maxDrift = 0;
        std::printf(
            "   t [s]  shoulder [rad]  elbow [rad]  upper tip [mm]  fore tip [mm]\n");
        for (int k = 1; k <= 20; ++k) {
            ts.stepTo(0.05 * k);
            const State& s = ts.getState();
            maxDrift = std::max(maxDrift, std::abs(energy(s) - E0));
            if (k % 2 == 0)
                std::printf("%8.2f %15.4f %12.4f %15.3f %14.3f\n", s.getTime(),
                            shoulder.getAngle(s), elbow.getAngle(s),
                            1000 * upper.getTipDeflection(s),
                            1000 * fore.getTipDeflection(s));
        }
        std::printf("calcAcceleration calls per realization: %d (no constraints: Phi = J "
                    "M^-1 J^T)\n",
                    beams.getNumForwardDynamicsCalls(ts.getState()));
        std::printf("max |E - E0| = %.2e J of %.4f J\n", maxDrift, std::abs(E0));
        // Energy is conserved to about the integrator accuracy.
        return maxDrift < 1e-5 * std::max(1.0, std::abs(E0)) ? 0 : 1;
    } catch (const std::exception& e) {
        std::cerr << "flexible_two_link_arm: " << e.what() << "\n";
        return 1;
    }
}
