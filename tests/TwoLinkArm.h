#ifndef FLEXBEAM_TESTS_TWO_LINK_ARM_H
#define FLEXBEAM_TESTS_TWO_LINK_ARM_H
// The two-link flexible arm of the links validation (shoulder on a pin held
// still, an elbow housing carried at link 1's tip, a passive elbow pin on a
// torsion spring, a payload carried at link 2's tip) as a flexbeam model or
// as the pure-Simbody rigid-finite-element chain a user would build without
// flexbeam (validation/RigidFiniteElements.h). Shared by the modal-analysis
// test and validation: both models are analysed by the same code.

#include "RigidFiniteElements.h"

#include "flexbeam/flexbeam.h"

#include <memory>

namespace flexbeam::test {

struct TwoLinkArm {
    // Parameters (links_validation's Arm).
    double rho = 0.675, EI = 36.5, L1 = 0.6, L2 = 0.6, rHub = 0.05;
    double hubMass = 1.0, hubInertia = 0.01;
    double elbowMass = 0.5, elbowInertia = 5e-4;
    double forearmMass = 0.1, forearmInertia = 1e-4, forearmOffset = 0.03;
    double payloadMass = 0.1, payloadInertia = 5e-5;
    double elbowSpring = 2.0; // N m/rad

    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter{system};
    SimTK::GeneralForceSubsystem forces{system};
    BeamSubsystem beams{system};
    SimTK::MobilizedBody::Pin shoulder;
    SimTK::MobilizedBody::Pin elbow;
    std::unique_ptr<Beam> link1, link2;
    validation::RigidFiniteElementChain chain1, chain2;

    /** @p chainSegments > 0: the RFE chain with that many spring elements per
    link; 0: flexbeam beams of @p elements FE elements each, in
    @p floatingFrames pieces of @p modes modes each (0: FE pieces). The
    shoulder is held at @p shoulderAngle (a Motion::Steady at rate 0),
    gravity @p g. */
    TwoLinkArm(int chainSegments, int elements, double shoulderAngle, const SimTK::Vec3& g,
               int floatingFrames = 1, int modes = 0)
        : angle(shoulderAngle) {
        SimTK::Force::Gravity(forces, matter, g);
        auto rigid = [](double m, double i) {
            return SimTK::Body::Rigid(
                SimTK::MassProperties(m, SimTK::Vec3(0), SimTK::Inertia(i, i, i)));
        };
        shoulder = SimTK::MobilizedBody::Pin(matter.Ground(), SimTK::Transform(),
                                             rigid(hubMass, hubInertia), SimTK::Transform());
        SimTK::Motion::Steady(shoulder, 0.0);
        const SimTK::Transform X_HF1(SimTK::Vec3(rHub, 0, 0));
        BeamSection section;
        section.massPerLength = rho;
        section.bendingStiffness = EI;
        BeamOptions o;
        o.numElements = elements;
        o.floatingFrames = floatingFrames;
        if (modes > 0) {
            o.modal.enabled = true;
            o.modal.numModes = modes;
        }
        SimTK::MobilizedBody elbowBody, payload;
        if (chainSegments == 0) {
            o.length = L1;
            link1 = std::make_unique<Beam>(beams, shoulder, X_HF1, section, o);
            elbowBody = SimTK::MobilizedBody::Planar(shoulder, X_HF1,
                                                     rigid(elbowMass, elbowInertia),
                                                     SimTK::Transform());
            link1->carry(elbowBody, L1);
        } else {
            chain1 = validation::addRigidFiniteElementChain(forces, shoulder, X_HF1, rho, EI, L1,
                                                            chainSegments);
            elbowBody = SimTK::MobilizedBody::Weld(
                chain1.tipPiece(), SimTK::Transform(SimTK::Vec3(chain1.tipOffset, 0, 0)),
                rigid(elbowMass, elbowInertia), SimTK::Transform());
        }
        elbow = SimTK::MobilizedBody::Pin(elbowBody, SimTK::Transform(),
                                          rigid(forearmMass, forearmInertia), SimTK::Transform());
        SimTK::Force::MobilityLinearSpring(forces, elbow, 0, elbowSpring, 0);
        const SimTK::Transform X_JF2(SimTK::Vec3(forearmOffset, 0, 0));
        if (chainSegments == 0) {
            o.length = L2;
            link2 = std::make_unique<Beam>(beams, elbow, X_JF2, section, o);
            payload = SimTK::MobilizedBody::Planar(elbow, X_JF2,
                                                   rigid(payloadMass, payloadInertia),
                                                   SimTK::Transform());
            link2->carry(payload, L2);
        } else {
            chain2 = validation::addRigidFiniteElementChain(forces, elbow, X_JF2, rho, EI, L2,
                                                            chainSegments);
            payload = SimTK::MobilizedBody::Weld(
                chain2.tipPiece(), SimTK::Transform(SimTK::Vec3(chain2.tipOffset, 0, 0)),
                rigid(payloadMass, payloadInertia), SimTK::Transform());
        }
    }
    /** The arm at rest, straight, the shoulder at its angle, the carried
    bodies on their sections. */
    SimTK::State state() {
        SimTK::State s = system.realizeTopology();
        shoulder.setAngle(s, angle);
        beams.assembleCarriedBodies(s);
        return s;
    }

private:
    double angle;
};

} // namespace flexbeam::test
#endif
