// flexible_manipulator: a two-link robot arm with flexible links.
//
// The elbow motor rides on the tip of the flexible upper arm and the payload
// on the tip of the flexible forearm: both are ordinary Simbody bodies carried
// by the beams (Beam::carry()). Joint 2 sits on the elbow body, so the forearm
// moves with the upper arm's tip deflection and slope. The joints are held by
// stiff servo springs (Force::MobilityLinearSpring towards a set point); the
// arm starts undeformed at its set points in a vertical plane and gravity
// makes it sag, bounce and swing. No damping: the energy is conserved, and
// the program checks it.
//
// Usage: flexible_manipulator [--visualize]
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

        // Shoulder: a motor on a pin about z (rotor and gearbox reflected
        // inertia 0.2 kg m^2).
        MobilizedBody::Pin shoulder(
            matter.Ground(), Transform(),
            Body::Rigid(MassProperties(2.0, Vec3(0), Inertia(0.1, 0.1, 0.2))),
            Transform());
        Force::MobilityLinearSpring(forces, shoulder, 0, 300.0, 0.6); // servo to 0.6 rad

        // Upper arm: 1 m aluminium tube (1.5 kg/m, EI = 400 N m^2).
        flexbeam::BeamSection upperSection;
        upperSection.massPerLength = 1.5;
        upperSection.bendingStiffness = 400;
        flexbeam::BeamOptions upperOptions;
        upperOptions.length = 1.0;
        upperOptions.numElements = 4;
        flexbeam::Beam upper(beams, shoulder, Transform(Vec3(0.05, 0, 0)), upperSection,
                             upperOptions);

        // Elbow motor (1.5 kg), carried at the upper arm's tip. A Planar
        // mobilizer on the shoulder body follows the beam's plane.
        MobilizedBody::Planar elbowMotor(
            shoulder, Transform(Vec3(0.05, 0, 0)),
            Body::Rigid(MassProperties(1.5, Vec3(0.02, 0, 0), Inertia(2e-3, 2e-3, 3e-3))),
            Transform());
        upper.carry(elbowMotor, upperOptions.length);

        // Joint 2 on the elbow motor, servo to 0.8 rad relative to it.
        MobilizedBody::Pin elbow(elbowMotor, Transform(Vec3(0.04, 0, 0)),
                                 Body::Rigid(MassProperties(0.3, Vec3(0), Inertia(0.02))),
                                 Transform());
        Force::MobilityLinearSpring(forces, elbow, 0, 80.0, 0.8);

        // Forearm: 0.8 m (1.0 kg/m, EI = 150 N m^2) and a 0.5 kg payload.
        flexbeam::BeamSection foreSection;
        foreSection.massPerLength = 1.0;
        foreSection.bendingStiffness = 150;
        flexbeam::BeamOptions foreOptions;
        foreOptions.length = 0.8;
        foreOptions.numElements = 4;
        flexbeam::Beam forearm(beams, elbow, Transform(Vec3(0.03, 0, 0)), foreSection,
                               foreOptions);
        MobilizedBody::Planar payload(
            elbow, Transform(Vec3(0.03, 0, 0)),
            Body::Rigid(MassProperties(0.5, Vec3(0), Inertia(5e-4, 5e-4, 5e-4))),
            Transform());
        forearm.carry(payload, foreOptions.length);

        // A Visualizer if asked for; without a display it says why and the
        // simulation goes on without drawing.
        const Visualizer* viz =
            visualize ? flexbeam::openVisualizer(system, 1.0 / 30, &std::cerr) : nullptr;

        State state = system.realizeTopology();
        shoulder.setAngle(state, 0.6);
        elbow.setAngle(state, 0.8);
        beams.assembleCarriedBodies(
            state); // place elbow motor and payload on their sections
        RungeKuttaMersonIntegrator integ(system);
        integ.setAccuracy(1e-6);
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
        Real maxDrift = 0, maxAttach = 0;
        std::printf(
            "   t [s]  shoulder [rad]  elbow [rad]  upper tip [mm]  fore tip [mm]\n");
        for (int k = 1; k <= 60; ++k) {
            ts.stepTo(0.05 * k);
            const State& s = ts.getState();
            maxDrift = std::max(maxDrift, std::abs(energy(s) - E0));
            for (const flexbeam::Beam* b : {&upper, &forearm})
                maxAttach =
                    std::max(maxAttach, b->calcAttachmentError(s, 0).position.norm());
            if (k % 5 == 0)
                std::printf("%8.2f %15.4f %12.4f %15.3f %14.3f\n", s.getTime(),
                            shoulder.getAngle(s), elbow.getAngle(s),
                            1000 * upper.getTipDeflection(s),
                            1000 * forearm.getTipDeflection(s));
        }
        std::printf("max attachment error of the carried bodies: %.1e m\n", maxAttach);
        std::printf("energy budget (no damping): max |E - E0| = %.2e J of %.3f J\n",
                    maxDrift, std::abs(E0));
        return maxDrift < 1e-4 * std::max(1.0, std::abs(E0)) ? 0 : 1;
    } catch (const std::exception& e) {
        std::cerr << "flexible_manipulator: " << e.what() << "\n";
        return 1;
    }
}
