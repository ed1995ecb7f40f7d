// Bad input: every parameter out of range throws, naming the parameter, the
// value and the rule; model-building mistakes are explained.
#include "TestSupport.h"

#include <gtest/gtest.h>
#include <limits>

using namespace flexbeam;

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

BeamOptions goodOptions() {
    BeamOptions o;
    o.length = 1.8;
    o.numElements = 4;
    return o;
}

// Expects construction to throw std::invalid_argument whose message contains
// every fragment.
void expectRejected(const BeamSection& s, const BeamOptions& o,
                    std::initializer_list<const char*> fragments) {
    try {
        BeamModel m(s, o);
        ADD_FAILURE() << "no exception; expected one mentioning " << *fragments.begin();
    } catch (const std::invalid_argument& e) {
        const std::string msg = e.what();
        for (const char* f : fragments)
            EXPECT_NE(msg.find(f), std::string::npos) << "message: " << msg << "\nmissing: " << f;
    }
}

} // namespace

TEST(BadInput, SectionPropertiesMustBePositiveAndFinite) {
    const BeamOptions o = goodOptions();
    for (double bad : {0.0, -1.0, kNaN, kInf}) {
        BeamSection s = test::example2Section();
        s.massPerLength = bad;
        expectRejected(s, o, {"massPerLength", "positive and finite", "kg/m"});
        s = test::example2Section();
        s.bendingStiffness = bad;
        expectRejected(s, o, {"bendingStiffness", "positive", "N m^2"});
    }
    BeamSection s = test::example2Section();
    s.axialStiffness = -5;
    expectRejected(s, o, {"axialStiffness", "-5", "non-negative"});
    BeamOptions axial = o;
    axial.axialDofs = true;
    s.axialStiffness = 0;
    expectRejected(s, axial, {"axialStiffness", "axial DOFs on", "positive"});
}

TEST(BadInput, GeometryAndMeshMustBeValid) {
    const BeamSection s = test::example2Section();
    for (double bad : {0.0, -1.8, kNaN}) {
        BeamOptions o = goodOptions();
        o.length = bad;
        expectRejected(s, o, {"length", "positive and finite", "m"});
    }
    BeamOptions o = goodOptions();
    o.numElements = 0;
    expectRejected(s, o, {"numElements", "got 0", "[1, 100000]"});
    o = goodOptions();
    o.elementLengths = {0.9, -0.1, 1.0};
    expectRejected(s, o, {"elementLengths[1]", "-0.1", "positive"});
    o.elementLengths = {0.9, 0.8};
    expectRejected(s, o, {"sum of BeamOptions.elementLengths", "1.7", "equal BeamOptions.length"});
}

TEST(BadInput, TipMassAndItsPositionMustBeValid) {
    const BeamSection s = test::example2Section();
    BeamOptions o = goodOptions();
    o.tipMass = -0.09;
    expectRejected(s, o, {"tipMass", "-0.09", "non-negative"});
    for (double bad : {0.0, -0.5, 1.9, kInf}) {
        o = goodOptions();
        o.tipMass = 0.09;
        o.tipMassPosition = bad;
        expectRejected(s, o, {"tipMassPosition", "(0, L]"});
    }
    o = goodOptions();
    o.tipRotaryInertia = kNaN;
    expectRejected(s, o, {"tipRotaryInertia", "nan", "non-negative and finite"});
}

TEST(BadInput, DampingAndDragMustBeNonNegative) {
    const BeamSection s = test::example2Section();
    struct Field {
        double BeamOptions::*member;
        const char* name;
    };
    for (const Field& f : {Field{&BeamOptions::rayleighMass, "rayleighMass"},
                           Field{&BeamOptions::rayleighStiffness, "rayleighStiffness"},
                           Field{&BeamOptions::linearDrag, "linearDrag"},
                           Field{&BeamOptions::quadraticDrag, "quadraticDrag"}}) {
        for (double bad : {-1e-3, kNaN}) {
            BeamOptions o = goodOptions();
            o.*(f.member) = bad;
            expectRejected(s, o, {f.name, "non-negative and finite"});
        }
    }
    BeamOptions o = goodOptions();
    o.deflectionScale = -1;
    expectRejected(s, o, {"deflectionScale", "positive"});
}

TEST(BadInput, BeamOnGroundIsRejected) {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter(system);
    BeamSubsystem beams(system);
    try {
        Beam b(beams, matter.Ground(), SimTK::Transform(), test::example2Section(), goodOptions());
        ADD_FAILURE() << "no exception";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("Ground"), std::string::npos) << e.what();
    }
}

TEST(BadInput, BeamSubsystemBeforeAnotherForceSubsystemIsExplained) {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter(system);
    BeamSubsystem beams(system);
    SimTK::GeneralForceSubsystem forces(system); // wrong: after the beams
    SimTK::MobilizedBody::Pin hub(matter.Ground(), SimTK::Transform(),
                                  SimTK::Body::Rigid(SimTK::MassProperties(1, SimTK::Vec3(0),
                                                                           SimTK::Inertia(1))),
                                  SimTK::Transform());
    Beam b(beams, hub, SimTK::Transform(), test::example2Section(), goodOptions());
    try {
        system.realizeTopology();
        ADD_FAILURE() << "no exception";
    } catch (const std::exception& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find("must be the last force subsystem"), std::string::npos) << msg;
        EXPECT_NE(msg.find("Construct the BeamSubsystem after"), std::string::npos) << msg;
    }
}

TEST(BadInput, MasslessHubIsExplained) {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter(system);
    SimTK::GeneralForceSubsystem forces(system);
    BeamSubsystem beams(system);
    SimTK::MobilizedBody::Pin hub(matter.Ground(), SimTK::Transform(), SimTK::Body::Massless(),
                                  SimTK::Transform());
    Beam b(beams, hub, SimTK::Transform(), test::example2Section(), goodOptions());
    try {
        SimTK::State s = system.realizeTopology();
        system.realize(s, SimTK::Stage::Instance);
        ADD_FAILURE() << "no exception";
    } catch (const std::exception& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find("hub body"), std::string::npos) << msg;
        EXPECT_NE(msg.find("positive mass"), std::string::npos) << msg;
    }
}

TEST(BadInput, StateSettersAndQueriesCheckTheirArguments) {
    test::PinnedHubModel m(1.16, 0.121, test::example2Section(), goodOptions());
    SimTK::State s = m.system.realizeTopology();
    EXPECT_THROW(m.beam->setQ(s, SimTK::Vector(3, 0.0)), std::invalid_argument);
    SimTK::Vector q(m.beam->getModel().numDofs(), 0.0);
    q[2] = kNaN;
    EXPECT_THROW(m.beam->setQDot(s, q), std::invalid_argument);
    EXPECT_THROW(m.beam->getDisplacement(s, 2.0), std::invalid_argument);
    EXPECT_THROW(m.beam->getDisplacement(s, -0.1), std::invalid_argument);
    EXPECT_THROW(m.beams.setGravity(SimTK::Vec3(0, kNaN, 0)), std::invalid_argument);
}
