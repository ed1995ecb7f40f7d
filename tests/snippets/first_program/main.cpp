// A motor spins up a hub carrying a 1.8 m aluminium beam; the beam bends
// back as the hub accelerates and swings about that lag.
#include <flexbeam/flexbeam.h>
#include <cstdio>
using namespace SimTK;

int main() {
    MultibodySystem system;
    SimbodyMatterSubsystem matter(system);
    GeneralForceSubsystem forces(system);
    MobilizedBody::Pin hub(matter.Ground(), Transform(),            // turns about z
                           Body::Rigid(MassProperties(5, Vec3(0), Inertia(1))), Transform());
    Force::MobilityConstantForce motor(forces, hub, 0, 1.0);         // 1 N m
    flexbeam::BeamSubsystem beams(system);                           // after the other forces
    flexbeam::BeamSection section;
    section.massPerLength = 0.69167;                                 // rho, kg/m
    section.bendingStiffness = 8.978;                                // EI, N m^2
    flexbeam::BeamOptions options;                                   // the CCM, 8 elements
    options.length = 1.8;                                            // m, along x of the hub
    flexbeam::Beam beam(beams, hub, Transform(), section, options);  // clamped to the hub

    State state = system.realizeTopology();
    RungeKuttaMersonIntegrator integrator(system);
    TimeStepper stepper(system, integrator);
    stepper.initialize(state);
    for (int i = 1; i <= 4; ++i) {
        stepper.stepTo(0.5 * i);
        const State& s = stepper.getState();
        std::printf("t = %.1f s   hub rate %.3f rad/s   tip deflection %+.4f m\n",
                    s.getTime(), hub.getRate(s), beam.getTipDeflection(s));
    }
}
