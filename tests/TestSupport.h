#ifndef FLEXBEAM_TESTS_TEST_SUPPORT_H
#define FLEXBEAM_TESTS_TEST_SUPPORT_H
// Shared helpers for the flexbeam tests of the Simbody layer and above: small
// Simbody hub-beam models, energies and momenta (and, from ModelSupport.h,
// the paper's parameter sets and the dense helpers of the model tests).

#include "ModelSupport.h"

#include "flexbeam/flexbeam.h"
#include "flexbeam/simbody/SimbodyEigen.h"

#include <memory>

namespace flexbeam::test {

// Total energy of a model with beams: rigid kinetic + beam kinetic +
// potential (the beams' strain and gravity energy is in the system's).
inline double totalEnergy(const SimTK::MultibodySystem& system, const BeamSubsystem& beams,
                          const SimTK::State& s) {
    system.realize(s, SimTK::Stage::Dynamics);
    return system.calcKineticEnergy(s) + beams.calcKineticEnergy(s) +
           system.calcPotentialEnergy(s);
}

// Total spatial momentum about Ground's origin: rigid bodies + beams.
inline SimTK::SpatialVec totalMomentum(const SimTK::SimbodyMatterSubsystem& matter,
                                       const BeamSubsystem& beams, const SimTK::State& s) {
    matter.getSystem().realize(s, SimTK::Stage::Velocity);
    return matter.calcSystemMomentumAboutGroundOrigin(s) + beams.calcMomentumAboutGroundOrigin(s);
}

// Torque tau(t) about the hub's z axis. On a one-mobility hub (Pin) it is a
// mobility force; otherwise a body torque about Ground's z axis.
class HubTorque : public SimTK::Force::Custom::Implementation {
public:
    HubTorque(const SimTK::MobilizedBody& hub, std::function<double(double)> tau)
        : hub_(hub), tau_(std::move(tau)) {}
    void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                   SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector& mobilityForces) const override {
        if (hub_.getNumU(s) == 1)
            hub_.applyOneMobilityForce(s, 0, tau_(s.getTime()), mobilityForces);
        else
            hub_.applyBodyTorque(s, SimTK::Vec3(0, 0, tau_(s.getTime())), bodyForces);
    }
    SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }

private:
    SimTK::MobilizedBody hub_;
    std::function<double(double)> tau_;
};

// A hub on a Pin about Ground's z axis carrying one beam at radius rA.
struct PinnedHubModel {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter{system};
    SimTK::GeneralForceSubsystem forces{system};
    BeamSubsystem beams{system};
    SimTK::MobilizedBody::Pin hub;
    std::unique_ptr<Beam> beam;

    PinnedHubModel(double hubInertia, double rA, const SectionProfile& section,
                   const BeamOptions& options) {
        // Hub inertia about z = hubInertia; x, y chosen to satisfy the
        // triangle inequality (they play no role for a pin about z).
        SimTK::Body::Rigid body(SimTK::MassProperties(
            1.0, SimTK::Vec3(0),
            SimTK::Inertia(hubInertia / 2 + 1e-3, hubInertia / 2 + 1e-3, hubInertia)));
        hub = SimTK::MobilizedBody::Pin(matter.Ground(), SimTK::Transform(), body,
                                        SimTK::Transform());
        beam = std::make_unique<Beam>(beams, hub, SimTK::Transform(SimTK::Vec3(rA, 0, 0)),
                                      section, options);
    }
    double totalEnergy(const SimTK::State& s) const { return test::totalEnergy(system, beams, s); }
    SimTK::SpatialVec totalMomentum(const SimTK::State& s) const {
        return test::totalMomentum(matter, beams, s);
    }
};

// Tip deflection and hub rate of a PinnedHubModel released at hub rate
// @p rate0 from the static tip-load shape with tip deflection @p tip0,
// sampled every @p dt for @p samples samples (RKM at @p accuracy).
struct Trajectory {
    std::vector<double> tip, rate;
};
inline Trajectory runPinnedHub(PinnedHubModel& m, double rate0, double tip0, double accuracy,
                               double dt, int samples) {
    SimTK::State s = m.system.realizeTopology();
    m.hub.setRate(s, rate0);
    m.beam->setQ(s, toSimTK(m.beam->getModel().staticTipLoadShape(tip0)));
    SimTK::RungeKuttaMersonIntegrator integ(m.system);
    integ.setAccuracy(accuracy);
    SimTK::TimeStepper ts(m.system, integ);
    ts.initialize(s);
    Trajectory r;
    for (int k = 1; k <= samples; ++k) {
        ts.stepTo(dt * k);
        r.tip.push_back(m.beam->getTipDeflection(ts.getState()));
        r.rate.push_back(m.hub.getRate(ts.getState()));
    }
    return r;
}

} // namespace flexbeam::test
#endif
