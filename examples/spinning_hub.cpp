// spinning_hub: embed one flexible beam in an ordinary Simbody model.
//
// A motor spins a hub up to speed through a pin joint while a 1.8 m aluminium
// beam (Yang, Hong & Yu 2003, Table 1) clamped to the hub bends and then
// stiffens. The program prints the tip deflection, the hub rate and the
// energy budget, and checks at the end that the work done by the motor equals
// the energy gained plus the energy dissipated.
//
// Usage: spinning_hub [--visualize] [--csv FILE]   (the Visualizer needs a display;
// --csv writes the history: t, tip, hub rate, energy, powers, with units)
#include "flexbeam/flexbeam.h"

#include <Simbody.h>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iostream>

using namespace SimTK;

namespace {
// Motor torque: a smooth 1.5 N m pulse over the first 6 s, then off.
Real motorTorque(Real t) {
    return t < 6.0 ? 1.5 * std::sin(M_PI * t / 6) * std::sin(M_PI * t / 6) : 0.0;
}

class Motor : public Force::Custom::Implementation {
public:
    explicit Motor(const MobilizedBody::Pin& hub) : hub_(hub) {}
    void calcForce(const State& s, Vector_<SpatialVec>&, Vector_<Vec3>&,
                   Vector& mobilityForces) const override {
        hub_.applyOneMobilityForce(s, 0, motorTorque(s.getTime()), mobilityForces);
    }
    Real calcPotentialEnergy(const State&) const override { return 0; }

private:
    MobilizedBody::Pin hub_;
};
} // namespace

int main(int argc, char** argv) {
    try {
        bool visualize = false;
        for (int i = 1; i < argc; ++i) visualize = visualize || std::strcmp(argv[i], "--visualize") == 0;

        // 1. An ordinary Simbody model: matter, forces, a hub on a pin.
        MultibodySystem system;
        SimbodyMatterSubsystem matter(system);
        GeneralForceSubsystem forces(system);
        const Real hubInertia = 1.16; // kg m^2 about the pin axis
        Body::Rigid hubBody(MassProperties(5.0, Vec3(0), Inertia(0.6, 0.6, hubInertia)));
        MobilizedBody::Pin hub(matter.Ground(), Transform(), hubBody, Transform());
        Force::Custom(forces, new Motor(hub));

        // 2. The beam subsystem comes after every other force subsystem.
        flexbeam::BeamSubsystem beams(system);
        flexbeam::BeamSection section;
        section.massPerLength = 0.69167;                   // kg/m
        section.bendingStiffness = 6.8952e10 * 1.3021e-10; // N m^2
        flexbeam::BeamOptions options;
        options.length = 1.8; // m
        options.numElements = 6;
        options.model = flexbeam::DeformationModel::CCM;
        options.tipMass = 0.09;       // kg
        options.rayleighMass = 0.056; // 1/s
        options.linearDrag = 0.3;     // N s/m^2
        // Clamped at radius 0.121 m on the hub, along the hub's x axis.
        flexbeam::Beam beam(beams, hub, Transform(Vec3(0.121, 0, 0)), section, options);

        // A Visualizer if asked for; without a display it says why and the
        // simulation goes on without drawing.
        const Visualizer* viz =
            visualize ? flexbeam::openVisualizer(system, 1.0 / 30, &std::cerr) : nullptr;

        // 3. Any Simbody integrator integrates hub and beam together; the
        //    history is taken between its own steps (flexbeam::HistoryRecorder:
        //    no step ends at a sample, no State is copied).
        State state = system.realizeTopology();
        RungeKuttaMersonIntegrator integ(system);
        integ.setAccuracy(1e-6);
        if (viz)
            flexbeam::frameCamera(*viz, state);
        flexbeam::HistoryRecorder rec(system);
        const Real dt = 0.001, duration = 8.0;
        rec.setUniformSampleTimes(0, dt, duration);
        const int tip = rec.addTipDeflection(beam, "tip");
        const int rate = rec.addMobilizerU(hub, 0, "hub_rate", "rad/s");
        const int energy = rec.addTotalEnergy(system, beams, "energy");
        const int power = rec.addChannel("motor_power", "W", [&](const State& s) {
            return motorTorque(s.getTime()) * hub.getRate(s);
        });
        const int diss = rec.addChannel("dissipated_power", "W", [&](const State& s) {
            return beams.calcDissipatedPower(s);
        });
        integ.initialize(state);
        rec.run(integ, duration);
        if (argc > 2 && std::strcmp(argv[argc - 2], "--csv") == 0) rec.writeCsv(argv[argc - 1]);

        // Trapezoidal accumulation of the motor's work and the dissipation.
        const std::vector<double>& t = rec.getTimes();
        const Real E0 = rec.getValues(energy).front();
        Real work = 0, dissipated = 0;
        std::printf("   t [s]  tip [mm]  hub rate [rad/s]  energy [J]\n");
        for (std::size_t k = 1; k < t.size(); ++k) {
            work += 0.5 * dt * (rec.getValues(power)[k] + rec.getValues(power)[k - 1]);
            dissipated += 0.5 * dt * (rec.getValues(diss)[k] + rec.getValues(diss)[k - 1]);
            if (k % 500 == 0)
                std::printf("%8.3f %9.3f %17.4f %11.5f\n", t[k], 1000 * rec.getValues(tip)[k],
                            rec.getValues(rate)[k], rec.getValues(energy)[k]);
        }
        const Real gained = rec.getValues(energy).back() - E0;
        const Real imbalance = std::abs(work - gained - dissipated);
        std::printf("motor work %.6f J = energy gained %.6f J + dissipated %.6f J "
                    "(imbalance %.1e J)\n",
                    work, gained, dissipated, imbalance);
        // Trapezoid on 1 ms samples (powers interpolated linearly between the
        // integrator's steps): the imbalance is quadrature error, ~1e-6 of the work.
        return imbalance < 1e-4 * work ? 0 : 1;
    } catch (const std::exception& e) {
        std::cerr << "spinning_hub: " << e.what() << "\n";
        return 1;
    }
}
