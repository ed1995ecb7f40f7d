// The README's code, compiled and run: every ```cpp block of README.md is a
// region of this file (between "// [readme NAME]" and "// [/readme]") or of
// tests/snippets/, and tests/docs/check_snippets.py fails when a block and
// its region differ. Each test builds what its snippet assumes (the lines
// before the region), runs the snippet as the README prints it, and checks
// what it computed, so no snippet can rot.
#include <flexbeam/flexbeam.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>

using namespace SimTK;

namespace {

// A pinned hub with the README's Example 4.2 beam section.
struct Scene {
    MultibodySystem system;
    SimbodyMatterSubsystem matter{system};
    GeneralForceSubsystem forces{system};
    MobilizedBody::Pin hub{matter.Ground(), Transform(),
                           Body::Rigid(MassProperties(5, Vec3(0), Inertia(0.6, 0.6, 1.16))),
                           Transform()};
};

// The files the snippets write go to a folder of their own.
void inScratchFolder() {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "flexbeam_snippets";
    std::filesystem::create_directories(dir / "examples" / "data");
    std::filesystem::copy_file(FLEXBEAM_SOURCE_DIR "/examples/data/blade.csv",
                               dir / "examples" / "data" / "blade.csv",
                               std::filesystem::copy_options::overwrite_existing);
    std::filesystem::current_path(dir);
}

} // namespace

TEST(ReadmeSnippets, NonUniformSections) {
    inScratchFolder();
    Scene sc;
    MobilizedBody& hub = sc.hub;
    flexbeam::BeamSubsystem beams(sc.system);
    const Transform X_BF;
    // [readme nonuniform]
    const flexbeam::SectionProfile blade =
        flexbeam::SectionProfile::fromCsv("examples/data/blade.csv");
    flexbeam::BeamOptions o;
    o.length = blade.span();                               // 5 m: the table must span the beam
    o.elementLengths = blade.meshFollowingBreaks(o.length, 12); // a node at every station
    o.outOfPlaneBending = o.torsion = true;
    flexbeam::Beam b(beams, hub, X_BF, blade, o);           // properties interpolated along x
    // [/readme]
    EXPECT_DOUBLE_EQ(b.getLength(), 5.0);
    EXPECT_GE(b.getModel().numElements(), 12);
    sc.system.realizeTopology();
}

TEST(ReadmeSnippets, ThreeDimensionalBeam) {
    Scene sc;
    MobilizedBody& hub = sc.hub;
    flexbeam::BeamSubsystem beams(sc.system);
    const Transform X_BF;
    // [readme beam3d]
    flexbeam::BeamSection s;
    s.massPerLength = 1.0;                 // kg/m
    s.bendingStiffness = 2000;             // EI_z, in the x-y plane of F (lead-lag), N m^2
    s.outOfPlaneBendingStiffness = 500;    // EI_y, in the x-z plane (flap), N m^2
    s.torsionalStiffness = 200;            // GJ, N m^2
    s.polarInertiaPerLength = 1e-3;        // rho I_p, kg m
    s.rotaryInertiaY = 1e-4;               // rho I_y, kg m (propeller moment: rho I_z - rho I_y)
    s.rotaryInertiaZ = 9e-4;               // rho I_z, kg m
    flexbeam::BeamOptions o;
    o.length = 2.0;
    o.outOfPlaneBending = true;            // w3, chi per node
    o.torsion = true;                      // phi per node
    o.tipInertia = {2e-3, 1e-3, 1e-3, 0, 0, 0};   // tip body, about the tip, section axes
    flexbeam::Beam blade(beams, hub, X_BF, s, o);
    // [/readme]
    EXPECT_EQ(blade.getNumCoordinates(), 8 * 5); // w2 psi w3 chi phi on 8 nodes
    sc.system.realizeTopology();
}

TEST(ReadmeSnippets, ModalReduction) {
    Scene sc;
    flexbeam::BeamSubsystem beams(sc.system);
    flexbeam::BeamSection section{0.69167, 0, 8.978};
    flexbeam::BeamOptions options;
    options.length = 1.8;
    // [readme modal_reduction]
    options.numElements = 16;          // the FE model stays the source of truth
    options.modal.enabled = true;
    options.modal.numModes = 3;        // or: options.modal.cutoffFrequency = 100 (rad/s)
    options.modal.spinRate = 3.473;    // optional: modes of the beam spinning at 3.473 rad/s
    options.modal.spinRadius = 0.121;  //   with F at 0.121 m from the spin axis
    // [/readme]
    flexbeam::Beam beam(beams, sc.hub, Transform(Vec3(0.121, 0, 0)), section, options);
    EXPECT_EQ(beam.getNumCoordinates(), 3);
}

TEST(ReadmeSnippets, Histories) {
    inScratchFolder();
    Scene sc;
    MultibodySystem& system = sc.system;
    MobilizedBody::Pin& hub = sc.hub;
    flexbeam::BeamSubsystem beams(system);
    flexbeam::BeamSection section{0.69167, 0, 8.978};
    flexbeam::BeamOptions options;
    options.length = 1.8;
    options.numElements = 4;
    flexbeam::Beam beam(beams, hub, Transform(), section, options);
    MobilizedBody::Planar payload(hub, Transform(),
                                  Body::Rigid(MassProperties(0.1, Vec3(0), Inertia(1e-5))),
                                  Transform());
    beam.carry(payload, 1.8);
    State state = system.realizeTopology();
    hub.setRate(state, 1.0);
    // [readme histories]
    flexbeam::HistoryRecorder rec(system);
    rec.setUniformSampleTimes(0, 0.01, 20);             // s: 2001 samples
    rec.addTipDeflection(beam);                          // "tip_deflection" [m], with its rate
    rec.addTipSlope(beam);                               // [rad], with its rate
    rec.addMobilizerU(hub, 0, "hub_rate", "rad/s");      // rate: udot
    rec.addStationLocation(payload, Vec3(0), 1, "payload_y");  // rate: its velocity
    rec.addTotalEnergy(system, beams);                   // no rate: linear between steps
    rec.addChannel("root_moment", "N m",                 // any function of the State (a HistoryChannel)
        [&](const State& s) { return beam.calcSectionLoads(s, 0).Mz; });
    RungeKuttaMersonIntegrator integ(system);            // any Simbody integrator
    integ.setAccuracy(1e-4);
    integ.initialize(state);
    flexbeam::HistoryRunResult r = rec.run(integ, 20);   // why it ended, steps taken
    rec.writeCsv("history.csv");                         // t [s],tip_deflection [m],...
    const std::vector<double>& w = rec.getValues(0);     // at rec.getTimes()
    // [/readme]
    EXPECT_EQ(r.end, flexbeam::HistoryRunResult::End::ReachedFinalTime);
    ASSERT_EQ(w.size(), 2001u);
    EXPECT_TRUE(std::filesystem::exists("history.csv"));
    // The energy channel is conserved (no damping): within the accuracy.
    const std::vector<double>& e = rec.getValues(4);
    EXPECT_NEAR(e.back(), e.front(), 1e-3 * std::abs(e.front()));
}

TEST(ReadmeSnippets, SectionLoads) {
    Scene sc;
    MultibodySystem& system = sc.system;
    flexbeam::BeamSubsystem beams(system);
    flexbeam::BeamSection section{0.69167, 0, 8.978};
    section.stress.area = 2.5e-4;
    section.stress.sectionModulusZ = 2.6e-7;
    flexbeam::BeamOptions options;
    options.length = 1.8;
    flexbeam::Beam beam(beams, sc.hub, Transform(), section, options);
    State state = system.realizeTopology();
    sc.hub.setRate(state, 3.0);
    // [readme section_loads]
    system.realize(state, SimTK::Stage::Acceleration);           // loads need accelerations
    flexbeam::SectionLoads l = beam.calcSectionLoads(state, 0.9); // N, Vy, Vz, T, My, Mz at x = 0.9 m
    SimTK::SpatialVec W = beam.calcRootReaction(state);           // beam -> hub, Ground, about the hub origin
    double sigma = beam.calcFibreStress(state, 0.0);              // Pa, needs section.stress
    flexbeam::Beam::StressPeak p = beam.calcMaxFibreStress(state); // max over the nodes, and where

    // As Measures, for reporting and events: stop when the stress reaches 200 MPa.
    flexbeam::BeamMeasure stress(beams, beam, flexbeam::BeamMeasure::Quantity::MaxFibreStress);
    system.addEventHandler(new flexbeam::StopAtLimit(stress, 200e6, "max fibre stress"));
    // [/readme]
    // Spinning at 3 rad/s: the centrifugal tension of the outer half.
    const double L = 1.8, x = 0.9, rho = 0.69167;
    EXPECT_NEAR(l.N, rho * 9.0 * (L * L - x * x) / 2, 1e-9);
    EXPECT_GT(W[1].norm(), 0);
    EXPECT_GT(sigma, 0);
    EXPECT_GE(p.stress, sigma * (1 - 1e-12));
}

TEST(ReadmeSnippets, BeamLoads) {
    Scene sc;
    MultibodySystem& system = sc.system;
    flexbeam::BeamSubsystem beams(system);
    flexbeam::BeamSection section{0.69167, 0, 8.978};
    flexbeam::BeamOptions options;
    options.length = 1.8;
    flexbeam::Beam beam(beams, sc.hub, Transform(), section, options);
    // [readme beam_loads]
    using flexbeam::BeamLoad;
    using flexbeam::LoadFrame;
    // A dead tip force (Ground's axes, N) and a follower end moment (N m),
    // which turns with the tip section.
    BeamLoad tip = BeamLoad::point(beams, beam, 1.8, Vec3(0, -2.0, 0));
    BeamLoad::point(beams, beam, 1.8, Vec3(0), Vec3(0, 0, 0.5), LoadFrame::Section);
    // A uniform load along the beam's y_F on [0.6 m, L], N/m; a table, linear between stations.
    BeamLoad::distributed(beams, beam, Vec3(0, 0.5, 0), Vec3(0), LoadFrame::Root, 0.6);
    BeamLoad::table(beams, beam, {0.0, 0.9, 1.8}, {Vec3(0), Vec3(0, 0.3, 0), Vec3(0, 0.1, 0)});
    // Drag from the section's motion in a wind, per unit length, in Ground.
    const Vec3 wind(0, 5.0, 0);
    BeamLoad::distributed(beams, beam,
        [wind](const SimTK::State&, const flexbeam::SectionKinematics& k) {
            const Vec3 v = wind - k.velocity;             // air past the section, m/s
            const double rho = 1.225, chord = 0.05, cd = 1.2;
            return flexbeam::LoadValue{0.5 * rho * chord * cd * v.norm() * v, Vec3(0)};
        },
        LoadFrame::Ground);
    // The work of all loads, for an energy budget.
    flexbeam::BeamLoadPower power(beams);
    SimTK::Measure::Integrate work(beams, power, SimTK::Measure::Zero());

    State state = system.realizeTopology();
    tip.setAmplitude(state, 0.5);                         // half the tip force in this State
    // [/readme]
    system.realize(state, SimTK::Stage::Dynamics);
    EXPECT_LT((tip.calcResultantInGround(state)[1] - Vec3(0, -1.0, 0)).norm(), 1e-15);
    EXPECT_EQ(tip.getNumStations(), 1);
    // The hub at rest in a wind: the drag does no work yet, nor does any load.
    EXPECT_EQ(power.getValue(state), 0.0);
    sc.hub.setRate(state, 1.0);
    system.realize(state, SimTK::Stage::Dynamics);
    EXPECT_NE(power.getValue(state), 0.0);
    EXPECT_EQ(work.getValue(state), 0.0);
}

TEST(ReadmeSnippets, Visualizer) {
    unsetenv("DISPLAY"); // the snippet must also work where there is none
    Scene sc;
    MultibodySystem& system = sc.system;
    flexbeam::BeamSubsystem beams(system);
    flexbeam::BeamSection section{0.69167, 0, 8.978};
    flexbeam::BeamOptions options;
    options.length = 1.8;
    flexbeam::Beam beam(beams, sc.hub, Transform(), section, options);
    State state; // stands for "realizeTopology(), initial conditions" below
    // [readme visualizer]
    const SimTK::Visualizer* viz = flexbeam::openVisualizer(system, 1.0 / 30, &std::cerr);
    // ... realizeTopology(), initial conditions ...
    if (viz) flexbeam::frameCamera(*viz, state);   // point the camera at the model
    // [/readme]
    EXPECT_EQ(viz, nullptr); // no display: declined, with the reason on std::cerr
    state = system.realizeTopology();
    EXPECT_EQ(beam.getNumCoordinates(), 16);
}

namespace {
// The "Embedding a beam" model, with the hub's spin held by a Motion, so
// that the modal snippet analyzes the model the README builds.
struct EmbeddingModel {
    MultibodySystem system;
    SimbodyMatterSubsystem matter{system};
    GeneralForceSubsystem forces{system};
    MobilizedBody::Pin hub{matter.Ground(), Transform(),
                           Body::Rigid(MassProperties(5, Vec3(0), Inertia(0.6, 0.6, 1.16))),
                           Transform()};
    flexbeam::BeamSubsystem beams{system};
    flexbeam::Beam beam;
    EmbeddingModel()
        : beam(beams, hub, Transform(Vec3(0.121, 0, 0)), section(), options()) {}
    static flexbeam::BeamSection section() {
        flexbeam::BeamSection s;
        s.massPerLength = 0.69167;
        s.bendingStiffness = 8.978;
        return s;
    }
    static flexbeam::BeamOptions options() {
        flexbeam::BeamOptions o;
        o.length = 1.8;
        o.numElements = 8;
        o.tipMass = 0.09;
        o.rayleighMass = 0.056;
        o.linearDrag = 0.3;
        return o;
    }
};
} // namespace

TEST(ReadmeSnippets, ModalAnalysis) {
    inScratchFolder();
    unsetenv("DISPLAY");
    EmbeddingModel em;
    MultibodySystem& system = em.system;
    MobilizedBody::Pin& hub = em.hub;
    flexbeam::BeamSubsystem& beams = em.beams;
    // [readme modal_analysis]
    #include <flexbeam/flexbeam.h>
    // ... any MultibodySystem (here the one of "Embedding a beam"); before
    // realizeTopology(), a Motion that holds the spin (the drag would slow a
    // free hub: not an operating point) and, to draw a mode, a Visualizer:
    Motion::Steady spin(hub, 3.473);                    // rad/s
    const SimTK::Visualizer* viz = flexbeam::openVisualizer(system);   // nullptr: no display
    SimTK::State state = system.realizeTopology();
    beams.solveSteadyState(state);                      // the beams' steady shape at that spin
    // (at rest: beams.solveStaticEquilibrium(state), a static equilibrium)
    const flexbeam::ModalAnalysis modes = flexbeam::analyzeModes(system, state);
    for (const flexbeam::Mode& m : modes.modes())       // sorted; rigid-body modes first
        std::printf("%9.4f Hz  zeta %.5f%s\n", m.frequencyHz, m.dampingRatio,
                    m.isRigidBody ? "  (rigid body)" : "");
    std::puts(modes.stabilityReport().c_str());         // "stable: ..." or which mode grows
    modes.writeCsv("modes.csv");                        // frequencies, damping, kind, stability
    modes.writeShapesCsv("shapes.csv");                 // shapes: coordinates and beams at stations
    if (viz) flexbeam::animateMode(*viz, system, state, modes, 2, 1.0);  // draw mode 2
    // or a State in mode 2 (phase 0, amplitude 1), to draw or to start a run from:
    SimTK::State inMode = modes.modeState(system, state, 2, 0.0, 1.0);
    // the linear model itself: A, B, C, D with named states, inputs, outputs
    const flexbeam::LinearModel lin = flexbeam::linearize(system, state);
    // [/readme]
    EXPECT_TRUE(modes.isStable());
    // The hub is prescribed: the beam's 16 coordinates, 16 modes (a complex
    // pair reported once), none rigid.
    ASSERT_EQ(modes.modes().size(), 16u);
    EXPECT_FALSE(modes.modes()[0].isRigidBody);
    // b1 = 0.056 1/s and the drag damp the first mode lightly.
    EXPECT_GT(modes.modes()[0].dampingRatio, 0);
    EXPECT_LT(modes.modes()[0].dampingRatio, 0.05);
    EXPECT_EQ(lin.A().rows(), 32);
    EXPECT_EQ(inMode.getNY(), state.getNY());
    EXPECT_EQ(viz, nullptr);
}

namespace {
// A beam on a hub held at a spin rate by a Motion: one point of a Campbell
// diagram.
struct Model {
    EmbeddingModel m;
    Motion::Steady spin;
    State s;
    explicit Model(double rate) : spin(m.hub, rate) {
        s = m.system.realizeTopology();
        m.beams.solveSteadyState(s); // the beam's steady shape at that spin
    }
    MultibodySystem& system = m.system;
    const State& state() { return s; }
};
} // namespace

TEST(ReadmeSnippets, CampbellDiagram) {
    inScratchFolder();
    const std::vector<double> spins{0, 1, 2, 3};
    // [readme campbell]
    const flexbeam::CampbellDiagram d = flexbeam::campbellDiagram(
        [&](double spin) { Model m(spin); return flexbeam::analyzeModes(m.system, m.state()); },
        spins);                                        // each point a fresh model
    d.writeCsv("campbell.csv", "spin [rad/s]");
    double critical = d.branches()[0].instabilityOnset();   // NaN if never unstable
    // [/readme]
    EXPECT_TRUE(std::isnan(critical)); // the CCM stiffens: never unstable
    ASSERT_FALSE(d.branches().empty());
    // Dynamic stiffening: the first branch rises with the spin.
    const auto& pts = d.branches()[0].points;
    ASSERT_EQ(pts.size(), spins.size());
    EXPECT_GT(pts.back().naturalFrequencyHz, pts.front().naturalFrequencyHz);
}

TEST(ReadmeSnippets, PhysicsCoreWithoutSimbody) {
    const flexbeam::BeamSection section = EmbeddingModel::section();
    flexbeam::BeamOptions options = EmbeddingModel::options();
    // [readme model_core]
    #include <flexbeam/flexbeam.h>
    flexbeam::BeamModel model(section, options);       // a BeamSection or a SectionProfile
    flexbeam::FrameMotion V;                            // F's motion, in F
    V.omega = Eigen::Vector3d(0, 0, 3.473);             // rad/s
    Eigen::VectorXd q = model.staticTipLoadShape(-0.229), qd = Eigen::VectorXd::Zero(q.size());
    flexbeam::BeamDynamics d = model.evaluate(q, qd, V);  // qdd = d.qdd0 - d.Y A, W = d.W0 + d.Lambda A
    flexbeam::Vector6d A;                                // effective acceleration (alpha; a - g) of F, in F
    A << 0, 0, 0, -0.121 * 3.473 * 3.473, 0, 0;
    Eigen::VectorXd qdd = d.accelerations(A);
    // [/readme]
    ASSERT_EQ(qdd.size(), q.size());
    EXPECT_TRUE(qdd.allFinite());
    // Released against the spin, the tip springs forward: its acceleration
    // is positive (the last node's w2).
    EXPECT_GT(qdd[qdd.size() - 2], 0);
}

TEST(ReadmeSnippets, Sweep) {
    inScratchFolder();
    int argc = 1;
    const char* argvStorage[] = {"sweep"};
    const char* const* argv = argvStorage;
    // [readme sweep]
    std::vector<flexbeam::SweepCase> cases;
    for (double EI : {4.0, 5.5, 7.0})
        for (int n : {4, 8, 16})
            cases.push_back({"EI" + std::to_string(EI) + "_n" + std::to_string(n),
                             {{"EI", std::to_string(EI)}, {"n", std::to_string(n)}}});
    const flexbeam::Sweep sweep("my_study", cases);
    flexbeam::SweepOptions o;
    o.shard = flexbeam::SweepShard::fromCommandLine(argc, argv); // --shard i/N or Slurm's array
    const flexbeam::SweepResults r = sweep.run([](const flexbeam::SweepCase& c) {
        const double EI = c.number("EI");    // the case's inputs
        const int n = int(c.number("n"));
        // this case's own model (a BeamModel here; a Simbody System works alike)
        flexbeam::BeamSection section{0.0858, 0, EI};
        flexbeam::BeamOptions options;
        options.length = 0.5;
        options.numElements = n;
        const flexbeam::BeamModel model(section, options);
        flexbeam::SweepOutput out;
        out.values = {{"omega1_rad_s", model.naturalFrequencies()[0]}};
        return out;                          // or throw: the case is recorded as failed
    }, o);
    r.writeJson("shard.json");               // one SweepRecord per case with its inputs; writeCsv too
    // [/readme]
    ASSERT_EQ(r.records.size(), 9u);
    // omega_1 = 1.8751^2 sqrt(EI / (rho L^4)) at every mesh, to the mesh's error.
    for (const flexbeam::SweepRecord& rec : r.records) {
        ASSERT_EQ(rec.status, flexbeam::SweepRecord::Status::Completed) << rec.message;
        const double EI = rec.input.number("EI");
        const double exact = 1.8751040687 * 1.8751040687 * std::sqrt(EI / (0.0858 * 0.0625));
        ASSERT_EQ(rec.values.size(), 1u);
        EXPECT_NEAR(rec.values[0].second / exact, 1, 1e-4) << rec.input.name;
    }
}

TEST(ReadmeSnippets, EmbeddingABeam) {
    // [readme embedding]
    #include <flexbeam/flexbeam.h>
    using namespace SimTK;

    MultibodySystem system;
    SimbodyMatterSubsystem matter(system);
    GeneralForceSubsystem forces(system);             // your other forces
    MobilizedBody::Pin hub(matter.Ground(), Transform(),
        Body::Rigid(MassProperties(5, Vec3(0), Inertia(0.6, 0.6, 1.16))), Transform());

    flexbeam::BeamSubsystem beams(system);            // after ALL other force subsystems
    flexbeam::BeamSection section;                    // SI units
    section.massPerLength = 0.69167;                  // rho, kg/m
    section.bendingStiffness = 8.978;                 // EI, N m^2
    section.axialStiffness = 1.72e7;                  // EA, N (used with axialDofs)
    flexbeam::BeamOptions options;
    options.length = 1.8;                             // m
    options.numElements = 8;
    options.model = flexbeam::DeformationModel::CCM;  // or TLM
    options.tipMass = 0.09;                           // kg, at L unless tipMassPosition
    options.rayleighMass = 0.056;                     // b1, 1/s
    options.linearDrag = 0.3;                         // beta1, N s/m^2
    flexbeam::Beam beam(beams, hub, Transform(Vec3(0.121, 0, 0)), section, options);

    State state = system.realizeTopology();
    hub.setRate(state, 3.473);
    // initial deformation: getNumCoordinates() values (FE DOFs, or modal
    // coordinates); here the static shape of a 0.229 m tip deflection, back
    beam.setQ(state, flexbeam::toSimTK(beam.getModel().staticTipLoadShape(-0.229)));
    RungeKuttaMersonIntegrator integ(system);          // or any Simbody integrator
    TimeStepper ts(system, integ);
    ts.initialize(state);
    ts.stepTo(10.0);
    double tip = beam.getTipDeflection(ts.getState()); // u2(L) in F, m
    // [/readme]
    // Released from 0.229 m back, damped by drag and b1: smaller, still spinning.
    EXPECT_TRUE(std::isfinite(tip));
    EXPECT_LT(std::abs(tip), 0.229);
    EXPECT_GT(hub.getRate(ts.getState()), 0);
}

TEST(ReadmeSnippets, FlexibleLinks) {
    MultibodySystem system;
    SimbodyMatterSubsystem matter(system);
    GeneralForceSubsystem forces(system);
    MobilizedBody::Pin shoulder(matter.Ground(), Transform(),
                                Body::Rigid(MassProperties(1, Vec3(0), Inertia(0.05))),
                                Transform());
    flexbeam::BeamSubsystem beams(system);
    const Transform X_HF(Vec3(0.05, 0, 0)), X_SE, X_EJ(Vec3(0.04, 0, 0)), X_JF(Vec3(0.03, 0, 0));
    flexbeam::BeamSection section1{1.2, 0, 400}, section2{1.0, 0, 150}; // rho, EA, EI
    flexbeam::BeamOptions options1, options2;
    options1.length = 1.0;
    options2.length = 0.8;
    options1.numElements = options2.numElements = 4;
    const Body::Rigid elbowBody(MassProperties(0.4, Vec3(0), Inertia(0.002)));
    const Body::Rigid forearmBody(MassProperties(0.3, Vec3(0), Inertia(0.02)));
    const Body::Rigid payloadBody(MassProperties(0.5, Vec3(0), Inertia(5e-4)));
    const double k = 80, theta0 = 0.8; // joint 2's spring, N m/rad and rad
    // [readme links]
    flexbeam::Beam link1(beams, shoulder, X_HF, section1, options1);
    // The elbow: an ordinary MobilizedBody that rides on link 1's tip section.
    MobilizedBody::Planar elbow(shoulder, X_HF, elbowBody, Transform());   // or ::Free
    link1.carry(elbow, options1.length /* station, m */, X_SE /* elbow frame in S */);
    MobilizedBody::Pin forearm(elbow, X_EJ, forearmBody, Transform());      // joint 2
    Force::MobilityLinearSpring(forces, forearm, 0, k, theta0);             // or a Motion
    flexbeam::Beam link2(beams, forearm, X_JF, section2, options2);         // a second flexible link
    MobilizedBody::Planar payload(forearm, X_JF, payloadBody, Transform());
    link2.carry(payload, options2.length);

    State state = system.realizeTopology();
    // ... set joint angles, rates, beam deformations ...
    beams.assembleCarriedBodies(state);   // put every carried body on its section
    // [/readme]
    // The arm swings from a shoulder rate of 1 rad/s; nothing dissipates.
    shoulder.setRate(state, 1.0);
    beams.assembleCarriedBodies(state);
    auto energy = [&](const State& s) {
        system.realize(s, Stage::Dynamics);
        return system.calcKineticEnergy(s) + beams.calcKineticEnergy(s) +
               system.calcPotentialEnergy(s);
    };
    const double E0 = energy(state);
    RungeKuttaMersonIntegrator integ(system);
    integ.setAccuracy(1e-7);
    TimeStepper ts(system, integ);
    ts.initialize(state);
    ts.stepTo(0.2);
    EXPECT_GT(E0, 0);
    EXPECT_NEAR(energy(ts.getState()), E0, 1e-5 * E0);
    EXPECT_NE(link2.getTipDeflection(ts.getState()), 0); // the forearm bends
    EXPECT_LT(link1.calcAttachmentError(ts.getState(), 0).position.norm(), 1e-6);
}

TEST(ReadmeSnippets, LargeDeflectionStatics) {
    MultibodySystem system;
    SimbodyMatterSubsystem matter(system);
    GeneralForceSubsystem forces(system);
    Force::Gravity(forces, matter, Vec3(0, -9.81, 0));
    MobilizedBody::Weld hub(matter.Ground(), Transform(),
                            Body::Rigid(MassProperties(1, Vec3(0), Inertia(1))), Transform());
    flexbeam::BeamSubsystem beams(system);
    const Transform X_BF;
    flexbeam::BeamSection section{1.0, 0, 20.0}; // rho, EA, EI
    MobilizedBody::Planar payload(hub, X_BF,
                                  Body::Rigid(MassProperties(0.2, Vec3(0), Inertia(1e-4))),
                                  Transform());
    // [readme statics]
    flexbeam::BeamOptions o;
    o.length = 1.0;
    o.numElements = 16;
    o.floatingFrames = 4;            // 4 pieces of 4 elements
    flexbeam::Beam arm(beams, hub, X_BF, section, o);
    arm.carry(payload, o.length);    // carried bodies, loads, drawing by arc length
    State state = system.realizeTopology();
    const auto eq = beams.solveStaticEquilibrium(state);  // equilibria without settling
    double v = arm.getTipDeflection(state);                // whole beam, in F of piece 0
    if (!eq.inRange)                 // a section turns beyond BeamOptions::rangeLimit
        std::printf("not accurate: use floatingFrames = %d\n",
                    eq.ranges[0].suggestedFloatingFrames);
    // [/readme]
    EXPECT_TRUE(eq.converged);
    EXPECT_TRUE(eq.stable);
    EXPECT_TRUE(eq.inRange);
    ASSERT_EQ(eq.ranges.size(), 1u);
    EXPECT_LT(v, 0);
    EXPECT_LE(eq.ranges[0].localRotation, o.rangeLimit);
}
