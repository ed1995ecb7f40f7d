// manipulator_modes: the modes of a flexible robot arm, and one of them drawn.
//
// The two-link arm of examples/flexible_manipulator.cpp (flexible upper arm
// carrying the elbow motor, joint 2 on it, flexible forearm carrying the
// payload; servo springs on both joints; gravity), held at its set points.
// flexbeam::BeamSubsystem::solveStaticEquilibrium finds the beams' sag under
// gravity with the joints held; the joints' own equilibrium (the servo
// springs against gravity) follows from a few Newton steps on the joint
// angles here. flexbeam::analyzeModes then linearizes the whole model about
// that equilibrium -- both joints, both beams, the carried bodies following
// their sections -- and prints every mode below 200 Hz: frequency, damping,
// what moves most. With --visualize it draws the first bending mode.
//
// Checks (exit 1 if one fails): the equilibrium holds to the linearization's
// tolerance, the arm is stable, no mode appears twice, and the linear model
// has the joints' and the beams' coordinates only (the carried bodies' drift
// control is not a mode).
//
// Usage: manipulator_modes [--visualize] [--csv FILE]
#include "flexbeam/flexbeam.h"

#include <Simbody.h>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>

using namespace SimTK;

int main(int argc, char** argv) {
    try {
        bool visualize = false;
        std::string csv;
        for (int i = 1; i < argc; ++i) {
            if (std::strcmp(argv[i], "--visualize") == 0)
                visualize = true;
            else if (std::strcmp(argv[i], "--csv") == 0 && i + 1 < argc)
                csv = argv[++i];
            else {
                std::cerr << "usage: manipulator_modes [--visualize] [--csv FILE]\n";
                return 2;
            }
        }
        const Vec3 gravity(0, -9.81, 0);
        MultibodySystem system;
        SimbodyMatterSubsystem matter(system);
        GeneralForceSubsystem forces(system);
        Force::Gravity(forces, matter, gravity);
        flexbeam::BeamSubsystem beams(system);

        MobilizedBody::Pin shoulder(
            matter.Ground(), Transform(),
            Body::Rigid(MassProperties(2.0, Vec3(0), Inertia(0.1, 0.1, 0.2))), Transform());
        Force::MobilityLinearSpring(forces, shoulder, 0, 300.0, 0.6);
        flexbeam::BeamSection upperSection;
        upperSection.massPerLength = 1.5;
        upperSection.bendingStiffness = 400;
        flexbeam::BeamOptions upperOptions;
        upperOptions.length = 1.0;
        upperOptions.numElements = 6;
        upperOptions.rayleighStiffness = 2e-4; // a little structural damping
        flexbeam::Beam upper(beams, shoulder, Transform(Vec3(0.05, 0, 0)), upperSection,
                             upperOptions);
        MobilizedBody::Planar elbowMotor(
            shoulder, Transform(Vec3(0.05, 0, 0)),
            Body::Rigid(MassProperties(1.5, Vec3(0.02, 0, 0), Inertia(2e-3, 2e-3, 3e-3))),
            Transform());
        upper.carry(elbowMotor, upperOptions.length);
        MobilizedBody::Pin elbow(elbowMotor, Transform(Vec3(0.04, 0, 0)),
                                 Body::Rigid(MassProperties(0.3, Vec3(0), Inertia(0.02))),
                                 Transform());
        Force::MobilityLinearSpring(forces, elbow, 0, 80.0, 0.8);
        Force::MobilityLinearDamper(forces, elbow, 0, 0.5);
        flexbeam::BeamSection foreSection;
        foreSection.massPerLength = 1.0;
        foreSection.bendingStiffness = 150;
        flexbeam::BeamOptions foreOptions;
        foreOptions.length = 0.8;
        foreOptions.numElements = 6;
        foreOptions.rayleighStiffness = 2e-4;
        flexbeam::Beam forearm(beams, elbow, Transform(Vec3(0.03, 0, 0)), foreSection,
                               foreOptions);
        MobilizedBody::Planar payload(
            elbow, Transform(Vec3(0.03, 0, 0)),
            Body::Rigid(MassProperties(0.5, Vec3(0), Inertia(5e-4, 5e-4, 5e-4))), Transform());
        forearm.carry(payload, foreOptions.length);

        // The static equilibrium: the beams' sag with the joints held, then
        // Newton on the two joint angles (their accelerations at rest), the
        // beams re-solved at each step.
        State state = system.realizeTopology();
        shoulder.setAngle(state, 0.6);
        elbow.setAngle(state, 0.8);
        auto jointAccelerations = [&](State& s) {
            beams.solveStaticEquilibrium(s);
            system.realize(s, Stage::Acceleration);
            return Vec2(shoulder.getOneUDot(s, MobilizerUIndex(0)),
                        elbow.getOneUDot(s, MobilizerUIndex(0)));
        };
        for (int it = 0; it < 8; ++it) {
            const Vec2 r = jointAccelerations(state);
            if (r.norm() < 1e-10)
                break;
            Mat22 J;
            for (int j = 0; j < 2; ++j) {
                State p = state;
                const MobilizedBody& mb = j == 0 ? MobilizedBody(shoulder) : MobilizedBody(elbow);
                mb.setOneQ(p, MobilizerQIndex(0), mb.getOneQ(p, MobilizerQIndex(0)) + 1e-6);
                J(0, j) = (jointAccelerations(p)[0] - r[0]) / 1e-6;
                J(1, j) = (jointAccelerations(p)[1] - r[1]) / 1e-6;
            }
            const Vec2 dq = -(J.invert() * r);
            shoulder.setAngle(state, shoulder.getAngle(state) + dq[0]);
            elbow.setAngle(state, elbow.getAngle(state) + dq[1]);
        }
        jointAccelerations(state);
        std::printf("static equilibrium: shoulder %.4f rad, elbow %.4f rad (set points 0.6, 0.8), "
                    "tips sag %.2f mm and %.2f mm\n",
                    shoulder.getAngle(state), elbow.getAngle(state),
                    -1000 * upper.getTipDeflection(state), -1000 * forearm.getTipDeflection(state));

        // The modes about it.
        const flexbeam::ModalAnalysis modes = flexbeam::analyzeModes(system, state);
        const flexbeam::LinearModel& lm = modes.linearModel();
        std::printf("linearized: %d states (2 joints, %d + %d beam coordinates; the carried "
                    "bodies follow their sections), %d evaluations; %s\n",
                    lm.numStates(), upper.getNumCoordinates(), forearm.getNumCoordinates(),
                    lm.numEvaluations(), modes.stabilityReport().c_str());
        std::printf("  mode   frequency [Hz]   damping ratio   largest coordinate\n");
        int firstBending = -1;
        for (std::size_t k = 0; k < modes.modes().size(); ++k) {
            const flexbeam::Mode& m = modes.modes()[k];
            if (m.frequencyHz > 200)
                break;
            Eigen::Index imax = 0;
            m.coordinates.cwiseAbs().maxCoeff(&imax);
            const std::string what = lm.coordinates()[std::size_t(imax)].name;
            std::printf("  %4zu %14.4f %15.5f   %s\n", k, m.frequencyHz, m.dampingRatio,
                        what.c_str());
            if (firstBending < 0 && what.rfind("beam", 0) == 0)
                firstBending = int(k);
        }
        if (!csv.empty()) {
            modes.writeCsv(csv);
            std::printf("modes written to %s\n", csv.c_str());
        }
        bool ok = modes.isStable() && lm.operatingPoint().isOperatingPoint;
        for (std::size_t k = 1; k < modes.modes().size(); ++k)
            if (std::abs(modes.modes()[k].eigenvalue - modes.modes()[k - 1].eigenvalue) <
                1e-9 * std::abs(modes.modes()[k].eigenvalue))
                ok = false; // a duplicated mode
        // Two joints and the beams' coordinates, nothing else: the carried
        // bodies are no states, so their drift control cannot be a mode.
        if (lm.numStates() != 2 * (2 + upper.getNumCoordinates() + forearm.getNumCoordinates()))
            ok = false;

        if (visualize && firstBending >= 0) {
            const Visualizer* viz = flexbeam::openVisualizer(system, 1.0 / 30, &std::cerr);
            if (viz) {
                flexbeam::BeamDrawing drawing;
                drawing.colorByCurvature = true;
                beams.setDrawing(drawing);
                flexbeam::frameCamera(*viz, state);
                std::printf("drawing mode %d (%.3f Hz)\n", firstBending,
                            modes.modes()[std::size_t(firstBending)].frequencyHz);
                flexbeam::animateMode(*viz, system, state, modes, firstBending, 5.0, 20, 60);
            }
        }
        std::printf("%s\n", ok ? "checks passed" : "a check FAILED");
        return ok ? 0 : 1;
    } catch (const std::exception& e) {
        std::cerr << "manipulator_modes: " << e.what() << "\n";
        return 1;
    }
}
