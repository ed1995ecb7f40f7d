// tapered_blade: a non-uniform rotor blade read from a section table, spun
// up under gravity.
//
// The blade (examples/data/blade.csv: a heavy root fitting to 0.4 m, a step
// to the aerofoil, then a linear taper in chord and thickness to the 5 m
// tip) is clamped at 0.3 m on a hub that turns about the vertical. A speed
// controller spins the hub up to 25 rad/s in 4 s and holds it. Gravity bends
// the blade down out of its plane of rotation (flap); the centrifugal
// tension of its varying mass lifts it again, and the spin-up bends it back
// in its plane (lag). The blade bends in both planes and twists (its table
// gives EI_y, EI_z, GJ and the section inertias), with the modes of the
// spinning blade below 400 rad/s (modal reduction: what the scene needs).
//
// The program prints the tip flap and lag, the root flap moment and the
// largest fibre stress (the table's section moduli W(x)), and checks that
//  - the motor's work equals the energy gained plus the energy dissipated,
//  - the droop at the end equals the static droop of the blade spinning at
//    25 rad/s (the linearized equations at the held rate, solved directly).
//
// Usage: tapered_blade [--visualize] [--table FILE] [--csv FILE]
#include "flexbeam/simbody/SimbodyEigen.h"
#include "flexbeam/flexbeam.h"

#include <Eigen/Dense>
#include <Simbody.h>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>

// SimTK's operator templates would capture Eigen's expressions if SimTK were
// a using-directive at file scope: it is one inside main() only.
using SimTK::Force;
using SimTK::MobilizedBody;
using SimTK::Real;
using SimTK::SpatialVec;
using SimTK::State;
using SimTK::Vec3;
using SimTK::Vector;
using SimTK::Vector_;

namespace {

const Real kRate = 25.0, kSpinUp = 4.0, kDuration = 10.0; // rad/s, s, s

// The commanded rate: a smooth ramp (3 s^2 - 2 s^3) to kRate, then held.
Real commandedRate(Real t) {
    const Real s = std::min(1.0, t / kSpinUp);
    return kRate * s * s * (3 - 2 * s);
}

// A speed controller on the hub's pin: tau = c (Omega_ref(t) - omega).
class SpeedController : public Force::Custom::Implementation {
public:
    SpeedController(const MobilizedBody::Pin& hub, Real gain) : hub_(hub), gain_(gain) {}
    Real torque(const State& s) const {
        return gain_ * (commandedRate(s.getTime()) - hub_.getRate(s));
    }
    void calcForce(const State& s, Vector_<SpatialVec>&, Vector_<Vec3>&,
                   Vector& mobilityForces) const override {
        hub_.applyOneMobilityForce(s, 0, torque(s), mobilityForces);
    }
    Real calcPotentialEnergy(const State&) const override { return 0; }

private:
    MobilizedBody::Pin hub_;
    Real gain_;
};

// The static deflection of a beam whose root frame spins at Omega about z_F
// at radius r, under gravity g along -z_F: the coordinates x at which the
// beam's accelerations vanish (its equations are linear in x at a given
// frame motion, so two Newton steps with a difference Jacobian suffice).
Eigen::VectorXd spinningStaticDeflection(const flexbeam::BeamModel& m, Real Omega, Real r,
                                         Real g) {
    flexbeam::FrameMotion V;
    V.omega = Eigen::Vector3d(0, 0, Omega);
    V.velocity = Eigen::Vector3d(0, Omega * r, 0);
    flexbeam::Vector6d A = flexbeam::Vector6d::Zero();
    A[3] = -Omega * Omega * r; // centripetal acceleration of F's origin
    A[5] = g;                  // a - gravity, gravity along -z
    const int n = m.numCoordinates();
    Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
    const Eigen::VectorXd z = Eigen::VectorXd::Zero(n);
    for (int it = 0; it < 2; ++it) {
        const Eigen::VectorXd a0 = m.evaluate(x, z, V).accelerations(A);
        Eigen::MatrixXd J(n, n);
        for (int j = 0; j < n; ++j) {
            Eigen::VectorXd xj = x;
            const Real h = 1e-6 * (1 + std::abs(x[j]));
            xj[j] += h;
            J.col(j) = (m.evaluate(xj, z, V).accelerations(A) - a0) / h;
        }
        x -= J.partialPivLu().solve(a0);
    }
    return x;
}

} // namespace

int main(int argc, char** argv) {
    using namespace SimTK;
    try {
        bool visualize = false;
        std::string table = FLEXBEAM_EXAMPLES_DIR "/data/blade.csv", csv;
        for (int i = 1; i < argc; ++i) {
            if (std::strcmp(argv[i], "--visualize") == 0)
                visualize = true;
            else if (std::strcmp(argv[i], "--table") == 0 && i + 1 < argc)
                table = argv[++i];
            else if (std::strcmp(argv[i], "--csv") == 0 && i + 1 < argc)
                csv = argv[++i];
            else {
                std::cerr
                    << "usage: tapered_blade [--visualize] [--table FILE] [--csv FILE]\n";
                return 2;
            }
        }

        // 1. A hub on a vertical pin, a speed controller, gravity.
        MultibodySystem system;
        SimbodyMatterSubsystem matter(system);
        GeneralForceSubsystem forces(system);
        const Real g = 9.81;
        Force::Gravity(forces, matter, Vec3(0, 0, -g));
        Body::Rigid hubBody(MassProperties(80.0, Vec3(0), Inertia(30, 30, 50)));
        hubBody.addDecoration(Transform(Rotation(M_PI / 2, XAxis), Vec3(0)),
                              DecorativeCylinder(0.3, 0.1).setColor(Vec3(0.6)));
        MobilizedBody::Pin hub(matter.Ground(), Transform(), hubBody, Transform());
        auto* controller = new SpeedController(hub, 4000.0);
        Force::Custom(forces, controller);

        // 2. The blade: its section table, a mesh with a node at every
        //    station of the table, bending in both planes and torsion, the
        //    modes of the blade spinning at the held rate below 400 rad/s.
        flexbeam::BeamSubsystem beams(system);
        const flexbeam::SectionProfile blade = flexbeam::SectionProfile::fromCsv(table);
        flexbeam::BeamOptions o;
        o.length = blade.span(); // 5 m
        o.elementLengths = blade.meshFollowingBreaks(o.length, 12);
        o.outOfPlaneBending = true;
        o.torsion = true;
        o.rayleighMass = 1.0; // 1/s: the beam's own mass matrix M(x)
        o.modal.enabled = true;
        o.modal.cutoffFrequency = 400;
        o.modal.spinRate = kRate;
        o.modal.spinRadius = 0.3;
        const Real r = 0.3;
        flexbeam::Beam beam(beams, hub, Transform(Vec3(r, 0, 0)), blade, o);
        std::printf(
            "blade from %s: %g m, %d elements (nodes at the table's stations), %d "
            "modes below %g rad/s\n",
            table.c_str(), o.length, beam.getModel().numElements(),
            beam.getModel().numCoordinates(), o.modal.cutoffFrequency);

        const Visualizer* viz =
            visualize ? flexbeam::openVisualizer(system, 1.0 / 30, &std::cerr) : nullptr;
        if (viz) {
            flexbeam::BeamDrawing d;
            d.radius =
                0.06; // m at the heaviest section; thinner where the table is lighter
            d.magnification = 5; // the droop and lag drawn 5 times larger
            d.colorByCurvature = true;
            beams.setDrawing(d);
        }

        // 3. Start at rest in the static droop, integrate, record.
        State state = system.realizeTopology();
        beams.solveStaticEquilibrium(state);
        RungeKuttaMersonIntegrator integ(system);
        integ.setAccuracy(1e-6);
        if (viz) { // from above and aside, to see the droop out of the plane of rotation
            viz->setCameraTransform(
                Transform(Rotation(UnitVec3(0.3, -7, 1.2), ZAxis, Vec3(0, 0, 1), YAxis),
                          Vec3(2.8, -7, 1.2)));
            viz->report(state);
            viz->zoomCameraToShowAllGeometry();
        }
        flexbeam::HistoryRecorder rec(system);
        const Real dt = 0.005;
        rec.setUniformSampleTimes(0, dt, kDuration);
        const int flap = rec.addTipOutOfPlaneDeflection(beam, "tip_flap");
        const int lag = rec.addTipDeflection(beam, "tip_lag");
        const int moment = rec.addSectionLoad(beam, 0.0, 4, "root_flap_moment");
        const int rate = rec.addMobilizerU(hub, 0, "hub_rate", "rad/s");
        const int energy = rec.addTotalEnergy(system, beams, "energy");
        const int power = rec.addChannel("motor_power", "W", [&](const State& s) {
            return controller->torque(s) * hub.getRate(s);
        });
        const int diss = rec.addChannel("dissipated_power", "W", [&](const State& s) {
            return beams.calcDissipatedPower(s);
        });
        integ.initialize(state);
        const flexbeam::HistoryRunResult run = rec.run(integ, kDuration);
        if (run.end != flexbeam::HistoryRunResult::End::ReachedFinalTime) {
            std::cerr << "tapered_blade: the run ended early at t = " << run.time
                      << " s\n";
            return 1;
        }
        if (!csv.empty())
            rec.writeCsv(csv);

        const std::vector<double>& t = rec.getTimes();
        std::printf(
            "   t [s]  hub rate [rad/s]  tip flap [mm]  tip lag [mm]  root M_y [N m]\n");
        Real work = 0, dissipated = 0;
        for (std::size_t k = 1; k < t.size(); ++k) {
            work += 0.5 * dt * (rec.getValues(power)[k] + rec.getValues(power)[k - 1]);
            dissipated +=
                0.5 * dt * (rec.getValues(diss)[k] + rec.getValues(diss)[k - 1]);
            if (k % 200 == 0)
                std::printf("%8.2f %17.4f %14.2f %13.2f %15.1f\n", t[k],
                            rec.getValues(rate)[k], 1000 * rec.getValues(flap)[k],
                            1000 * rec.getValues(lag)[k], rec.getValues(moment)[k]);
        }
        const flexbeam::Beam::StressPeak peak = beam.calcMaxFibreStress(integ.getState());
        std::printf("largest fibre stress at the end: %.1f MPa at x = %.2f m\n",
                    1e-6 * peak.stress, peak.station);

        // The droop at the end (mean of the last second) against the static
        // droop of the blade spinning at the held rate.
        Real droop = 0;
        int count = 0;
        for (std::size_t k = 0; k < t.size(); ++k)
            if (t[k] >= kDuration - 1.0) {
                droop += rec.getValues(flap)[k];
                ++count;
            }
        droop /= count;
        const flexbeam::BeamModel& m = beam.getModel();
        const Eigen::VectorXd xs = spinningStaticDeflection(m, kRate, r, g);
        const Real staticDroop = m.lateralDisplacement(m.toFE(xs), m.length())[1];
        const Real droopError = std::abs(droop / staticDroop - 1);
        const Real gained = rec.getValues(energy).back() - rec.getValues(energy).front();
        const Real imbalance = std::abs(work - gained - dissipated);
        std::printf(
            "tip droop at 25 rad/s: %.3f mm (static %.3f mm, difference %.1e); at rest "
            "%.1f mm\n",
            1000 * droop, 1000 * staticDroop, droopError,
            1000 * rec.getValues(flap).front());
        std::printf(
            "motor work %.1f J = energy gained %.1f J + dissipated %.1f J (imbalance "
            "%.1e of the work)\n",
            work, gained, dissipated, imbalance / work);
        // Trapezoid on 5 ms samples of powers interpolated between steps:
        // the budget closes to quadrature error. The droop settles with the
        // mass-proportional damping (1/s) over the 6 s at the held rate.
        return imbalance < 1e-4 * work && droopError < 2e-3 ? 0 : 1;
    } catch (const std::exception& e) {
        std::cerr << "tapered_blade: " << e.what() << "\n";
        return 1;
    }
}
