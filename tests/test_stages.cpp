// Every public flexbeam function that reads a State says, in flexbeam's
// words, which stage it needs: called on a State realized to any stage
// below Acceleration it either answers or throws a std::logic_error that
// names the function and the stage to realize ("flexbeam::Beam::...: the
// state must be realized to Stage::Position ..."), never Simbody's raw
// "Expected stage to be at least ..."; at Stage::Acceleration every one
// answers.
#include <flexbeam/flexbeam.h>
#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <utility>
#include <vector>

using namespace SimTK;

namespace {

struct StagedModel {
    MultibodySystem system;
    SimbodyMatterSubsystem matter{system};
    GeneralForceSubsystem forces{system};
    MobilizedBody::Pin hub{matter.Ground(), Transform(),
                           Body::Rigid(MassProperties(2, Vec3(0), Inertia(0.5))), Transform()};
    flexbeam::BeamSubsystem beams{system};
    flexbeam::Beam beam;
    MobilizedBody::Planar payload;
    explicit StagedModel(int frames)
        : beam(beams, hub, Transform(), section(), options(frames)),
          payload(hub, Transform(), Body::Rigid(MassProperties(0.1, Vec3(0), Inertia(1e-4))),
                  Transform()) {
        beam.carry(payload, 1.0);
    }
    static flexbeam::BeamSection section() {
        flexbeam::BeamSection s{0.7, 0, 9.0};
        s.stress.area = 1e-4;
        s.stress.sectionModulusZ = 1e-7;
        return s;
    }
    static flexbeam::BeamOptions options(int frames) {
        flexbeam::BeamOptions o;
        o.length = 1.0;
        o.numElements = 4;
        o.floatingFrames = frames;
        return o;
    }
};

using Call = std::function<void(const State&)>;

std::vector<std::pair<std::string, Call>> calls(StagedModel& m) {
    const flexbeam::Beam& b = m.beam;
    const flexbeam::BeamSubsystem& beams = m.beams;
    return {
        {"getQ", [&](const State& s) { b.getQ(s); }},
        {"getQDot", [&](const State& s) { b.getQDot(s); }},
        {"getQDotDot", [&](const State& s) { b.getQDotDot(s); }},
        {"getFEDeformation", [&](const State& s) { b.getFEDeformation(s); }},
        {"getLocalRotation", [&](const State& s) { b.getLocalRotation(s); }},
        {"getSuggestedFloatingFrames", [&](const State& s) { b.getSuggestedFloatingFrames(s); }},
        {"findTipSectionInRootFrame", [&](const State& s) { b.findTipSectionInRootFrame(s); }},
        {"calcAttachmentError", [&](const State& s) { b.calcAttachmentError(s, 0); }},
        {"findSectionTransformInGround",
         [&](const State& s) { b.findSectionTransformInGround(s, 0.5); }},
        {"getTipDeflection", [&](const State& s) { b.getTipDeflection(s); }},
        {"getTipDeflectionRate", [&](const State& s) { b.getTipDeflectionRate(s); }},
        {"getTipAxialDisplacement", [&](const State& s) { b.getTipAxialDisplacement(s); }},
        {"getTipSlope", [&](const State& s) { b.getTipSlope(s); }},
        {"getDisplacement", [&](const State& s) { b.getDisplacement(s, 0.5); }},
        {"calcSectionMotion", [&](const State& s) { b.calcSectionMotion(s, 0.5); }},
        {"findPointLocationInGround", [&](const State& s) { b.findPointLocationInGround(s, 0.5); }},
        {"calcRootFrameMotion", [&](const State& s) { b.calcRootFrameMotion(s); }},
        {"Beam::calcKineticEnergy", [&](const State& s) { b.calcKineticEnergy(s); }},
        {"calcStrainEnergy", [&](const State& s) { b.calcStrainEnergy(s); }},
        {"calcGravityPotentialEnergy", [&](const State& s) { b.calcGravityPotentialEnergy(s); }},
        {"Beam::calcDissipatedPower", [&](const State& s) { b.calcDissipatedPower(s); }},
        {"Beam::calcMomentumAboutGroundOrigin",
         [&](const State& s) { b.calcMomentumAboutGroundOrigin(s); }},
        {"calcSectionLoads", [&](const State& s) { b.calcSectionLoads(s, 0.5); }},
        {"calcRootReaction", [&](const State& s) { b.calcRootReaction(s); }},
        {"calcFibreStress", [&](const State& s) { b.calcFibreStress(s, 0.0); }},
        {"calcMaxFibreStress", [&](const State& s) { b.calcMaxFibreStress(s); }},
        {"getGravity", [&](const State& s) { beams.getGravity(s); }},
        {"BeamSubsystem::calcKineticEnergy", [&](const State& s) { beams.calcKineticEnergy(s); }},
        {"BeamSubsystem::calcPotentialEnergy",
         [&](const State& s) { beams.calcPotentialEnergy(s); }},
        {"BeamSubsystem::calcDissipatedPower",
         [&](const State& s) { beams.calcDissipatedPower(s); }},
        {"BeamSubsystem::calcMomentumAboutGroundOrigin",
         [&](const State& s) { beams.calcMomentumAboutGroundOrigin(s); }},
        {"getNumForwardDynamicsCalls",
         [&](const State& s) { beams.getNumForwardDynamicsCalls(s); }},
    };
}

void expectFlexbeamWordsAtEveryStage(int frames) {
    StagedModel m(frames);
    State s0 = m.system.realizeTopology();
    m.system.realizeModel(s0);
    m.hub.setRate(s0, 1.0);
    m.beams.assembleCarriedBodies(s0);
    int refused = 0;
    for (const Stage stage : {Stage::Model, Stage::Instance, Stage::Time, Stage::Position,
                              Stage::Velocity, Stage::Dynamics, Stage::Acceleration}) {
        State s = s0;
        // A changed q invalidates everything above Model: realize afresh.
        s.invalidateAll(Stage::Instance);
        if (stage > Stage::Model)
            m.system.realize(s, stage);
        for (const auto& [name, call] : calls(m)) {
            try {
                call(s);
            } catch (const std::logic_error& e) {
                const std::string what = e.what();
                EXPECT_LT(stage, Stage::Acceleration) << name << " refused at Acceleration: " << what;
                EXPECT_EQ(what.rfind("flexbeam::", 0), 0u)
                    << name << " at Stage::" << stage.getName() << ": " << what;
                EXPECT_NE(what.find("Stage::"), std::string::npos) << name << ": " << what;
                EXPECT_EQ(what.find("Expected stage"), std::string::npos) << name << ": " << what;
                ++refused;
            } catch (const std::exception& e) {
                ADD_FAILURE() << name << " at Stage::" << stage.getName()
                              << " threw something other than flexbeam's stage error: "
                              << e.what();
            }
        }
    }
    // The test can fail: some calls do need a later stage than Model.
    EXPECT_GT(refused, 0);
}

} // namespace

TEST(Stages, EveryPublicReadSaysWhichStageItNeeds) { expectFlexbeamWordsAtEveryStage(1); }

TEST(Stages, EveryPublicReadOfASplitBeamSaysWhichStageItNeeds) {
    expectFlexbeamWordsAtEveryStage(2);
}

TEST(Stages, AnalysesAndSolvesRealizeWhatTheyNeed) {
    // The whole-model functions take a State at any stage from Model on and
    // realize it themselves.
    StagedModel m(1);
    State s = m.system.realizeTopology();
    m.system.realizeModel(s);
    EXPECT_NO_THROW(m.beams.solveStaticEquilibrium(s));
    State s2 = m.system.realizeTopology();
    m.system.realizeModel(s2);
    m.beams.assembleCarriedBodies(s2);
    EXPECT_NO_THROW(flexbeam::analyzeModes(m.system, s2));
}
