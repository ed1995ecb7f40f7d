// Cost of one right-hand side (issue 5, part 1), with Google Benchmark.
//
//   RealizeAcceleration/n   one beam (CCM, Example 4.2 section) on a pinned hub,
//                           full realize to Stage::Acceleration
//   BeamEvaluate/n          the physics core alone (BeamModel::evaluate)
//   CalcAcceleration        one SimbodyMatterSubsystem::calcAcceleration call
//                           (the coupling makes 1 + 6k of them for k hubs)
//   RigidOnly               the same hub without beams
//   Standalone/n            physics core + the hub's own equation, no Simbody
//   Feature/<name>          n = 16 with one feature changed (out_of_plane,
//                           torsion, full_3d, ...: the 3-D DOF families)
//   Chain/k                 k beams on the k bodies of a pinned chain
//   Carried/c/k             n = 16 beam whose tip is the tip mass (c = 0) or a
//                           carried body on a Planar (1) / Free (2) mobilizer;
//                           k = 3: the beam reduced to 3 modes
//   ThreeLinkChain          three flexible links joined by carried elbows
//   NonUniform/v            n = 16 beam, v = 0 the uniform section, v = 1 a
//                           tapered table with a step (5 stations, all inside
//                           elements): realize to Acceleration, side by side
//   NonUniformEvaluate/v    the same two beams, BeamModel::evaluate alone
//   StateCopy/b             copy of a State realized through Stage::Acceleration:
//                           b = 0 a bare pinned hub (no flexbeam), b = 1 the same
//                           hub with one n = 16 beam (flexbeam's share of what
//                           Simbody's interpolated reports and State snapshots cost);
//                           b = 2 the bare hub with an empty BeamSubsystem
//   Paired/tip_and_distributed_loads_over_none_n16, load_*: the
//                           right-hand side with BeamLoads (a tip force and a
//                           uniform dead load) over the one without; flexbeam's
//                           cost per station of a load evaluated at stations
//                           (ns), a trivial LoadFunction's overhead per station
//                           (ns) and a callback station's cost over a constant
//                           one's (each beyond the unloaded right-hand side)
//   Paired/<figure>         a ratio the README checks (nonuniform_over_uniform_n16,
//                           t512_over_t16, state_copy_ratio, ...), measured so
//                           that a load on the machine cannot move it: the
//                           models' right-hand sides in alternating blocks of
//                           ~0.3 ms each (the order reversed every round), each
//                           block timed in this thread's CPU time, the figure
//                           computed per round and its median over the rounds
//                           reported (counter "figure"; "t<i>_ns" the medians
//                           of each model's time per call). A load that comes
//                           and goes (another user's build) meets both sides of
//                           a round alike; a round it does disturb is an
//                           outlier the median drops. The benchmarks above,
//                           one model at a time, are the absolute costs: this
//                           machine's, as loaded as it was.
//
// Run: bench_rhs --benchmark_out=rhs.json --benchmark_out_format=json
#include "flexbeam/flexbeam.h"

#include <Simbody.h>
#include <benchmark/benchmark.h>
#include <algorithm>
#include <ctime>
#include <functional>
#include <memory>
#include <string>
#include <vector>

using flexbeam::BeamOptions;
using flexbeam::BeamSection;

namespace {

BeamSection section() {
    BeamSection s;
    s.massPerLength = 0.69167;
    s.axialStiffness = 6.8952e10 * 0.00025;
    s.bendingStiffness = 6.8952e10 * 1.3021e-10;
    // The strip 100 mm x 2.5 mm of Example 4.2, for the 3-D features: torsion
    // G J = G b h^3 / 3, rho I_p = rho_v (I_y + I_z); out-of-plane EI_y = EI_z
    // (the bench measures cost, not stiffness).
    s.torsionalStiffness = 2.6e10 * 0.1 * 2.5e-3 * 2.5e-3 * 2.5e-3 / 3;
    s.polarInertiaPerLength = 2767 * (2.0833e-7 + 1.3021e-10);
    s.rotaryInertiaY = 2767 * 1.3021e-10;
    s.rotaryInertiaZ = 2767 * 2.0833e-7;
    return s;
}

BeamOptions baseOptions(int n) {
    BeamOptions o;
    o.length = 1.8;
    o.numElements = n;
    return o;
}

// A chain of k pinned bodies, each carrying one beam (k = 0: no beam).
struct Model {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter{system};
    SimTK::GeneralForceSubsystem forces{system};
    flexbeam::BeamSubsystem beams{system};
    std::vector<SimTK::MobilizedBody::Pin> hubs;
    std::vector<std::unique_ptr<flexbeam::Beam>> beamList;
    SimTK::State state;

    // @p loads adds BeamLoads to each beam (before the topology is realized).
    using AddLoads = std::function<void(flexbeam::BeamSubsystem&, const flexbeam::Beam&)>;
    Model(int bodies, bool withBeams, const BeamOptions& o,
          const flexbeam::SectionProfile& profile = section(), const AddLoads& loads = {}) {
        SimTK::MobilizedBody parent = matter.Ground();
        for (int i = 0; i < bodies; ++i) {
            SimTK::MobilizedBody::Pin hub(
                parent, SimTK::Transform(SimTK::Vec3(i == 0 ? 0 : 0.3, 0, 0)),
                SimTK::Body::Rigid(SimTK::MassProperties(1, SimTK::Vec3(0),
                                                         SimTK::Inertia(0.6, 0.6, 1.16))),
                SimTK::Transform());
            hubs.push_back(hub);
            if (withBeams)
                beamList.push_back(std::make_unique<flexbeam::Beam>(
                    beams, hub, SimTK::Transform(SimTK::Vec3(0.121, 0, 0)), profile, o));
            if (withBeams && loads)
                loads(beams, *beamList.back());
            parent = hub;
        }
        state = system.realizeTopology();
        for (auto& h : hubs) h.setRate(state, 3.473);
        for (auto& b : beamList)
            for (int p = 0; p < b->getNumPieces(); ++p) { // each piece deflected alike
                const flexbeam::Beam piece = b->getPiece(p);
                const Eigen::VectorXd x =
                    piece.getModel().staticTipLoadShape(-0.229 / b->getNumPieces());
                SimTK::Vector v(int(x.size()));
                for (int i = 0; i < v.size(); ++i) v[i] = x[i];
                piece.setQ(state, v);
            }
        system.realize(state, SimTK::Stage::Acceleration);
    }
    // Invalidate positions (as a new integrator stage would) and realize.
    void realize() {
        state.updQ()[0] += 1e-15;
        system.realize(state, SimTK::Stage::Acceleration);
    }
};

void RealizeAcceleration(benchmark::State& st) {
    Model m(1, true, baseOptions(int(st.range(0))));
    for (auto _ : st) {
        m.realize();
        benchmark::DoNotOptimize(m.state.getZDot());
    }
    st.counters["n"] = double(st.range(0));
}
BENCHMARK(RealizeAcceleration)->RangeMultiplier(2)->Range(4, 512);

// BeamModel::evaluate of @p model at Example 4.2's initial state.
void evaluateLoop(benchmark::State& st, const flexbeam::BeamModel& model) {
    const Eigen::VectorXd q = model.staticTipLoadShape(-0.229);
    const Eigen::VectorXd qd = 0.1 * q;
    flexbeam::FrameMotion V;
    V.omega = Eigen::Vector3d(0, 0, 3.473);
    V.velocity = Eigen::Vector3d(0, 3.473 * 0.121, 0);
    for (auto _ : st) benchmark::DoNotOptimize(model.evaluate(q, qd, V));
}

void BeamEvaluate(benchmark::State& st) {
    evaluateLoop(st, flexbeam::BeamModel(section(), baseOptions(int(st.range(0)))));
    st.counters["n"] = double(st.range(0));
}
BENCHMARK(BeamEvaluate)->RangeMultiplier(2)->Range(4, 512);

void Standalone(benchmark::State& st) {
    // The beam equations with the pinned hub's own equation, solved without
    // Simbody: J_H thdd = moment of the beam force about the axis, with the
    // frame acceleration A = (0, 0, thdd, -thd^2 rA, thdd rA, 0) affine in thdd.
    const flexbeam::BeamModel model(section(), baseOptions(int(st.range(0))));
    const Eigen::VectorXd q = model.staticTipLoadShape(-0.229);
    const Eigen::VectorXd qd = 0.1 * q;
    const double JH = 1.16, rA = 0.121, thd = 3.473;
    flexbeam::FrameMotion V;
    V.omega = Eigen::Vector3d(0, 0, thd);
    V.velocity = Eigen::Vector3d(0, thd * rA, 0);
    for (auto _ : st) {
        const flexbeam::BeamDynamics d = model.evaluate(q, qd, V);
        flexbeam::Vector6d a0 = flexbeam::Vector6d::Zero(), a1 = flexbeam::Vector6d::Zero();
        a0[3] = -thd * thd * rA;
        a1[2] = 1;
        a1[4] = rA;
        const flexbeam::Vector6d w0 = d.W0 + d.Lambda * a0, w1 = d.Lambda * a1;
        const double thdd = (w0[2] + rA * w0[4]) / (JH - (w1[2] + rA * w1[4]));
        benchmark::DoNotOptimize(d.accelerations(a0 + thdd * a1));
    }
    st.counters["n"] = double(st.range(0));
}
BENCHMARK(Standalone)->Arg(16)->Arg(64)->Arg(256);

void CalcAcceleration(benchmark::State& st) {
    Model m(1, true, baseOptions(16));
    SimTK::Vector udot;
    SimTK::Vector_<SimTK::SpatialVec> A;
    const SimTK::Vector mob(m.state.getNU(), 0.0);
    const SimTK::Vector_<SimTK::SpatialVec> forces(m.matter.getNumBodies(),
                                                   SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0)));
    for (auto _ : st) {
        m.matter.calcAcceleration(m.state, mob, forces, udot, A);
        benchmark::DoNotOptimize(A);
    }
}
BENCHMARK(CalcAcceleration);

void RigidOnly(benchmark::State& st) {
    Model m(1, false, baseOptions(16));
    for (auto _ : st) {
        m.realize();
        benchmark::DoNotOptimize(m.state.getUDot());
    }
}
BENCHMARK(RigidOnly);

void Feature(benchmark::State& st, BeamOptions o) {
    Model m(1, true, o);
    for (auto _ : st) {
        m.realize();
        benchmark::DoNotOptimize(m.state.getZDot());
    }
}
BeamOptions with(std::function<void(BeamOptions&)> f) {
    BeamOptions o = baseOptions(16);
    f(o);
    return o;
}
BENCHMARK_CAPTURE(Feature, ccm_base, baseOptions(16));
BENCHMARK_CAPTURE(Feature, tlm, with([](BeamOptions& o) { o.model = flexbeam::DeformationModel::TLM; }));
BENCHMARK_CAPTURE(Feature, axial_dofs, with([](BeamOptions& o) { o.axialDofs = true; }));
BENCHMARK_CAPTURE(Feature, tip_mass, with([](BeamOptions& o) { o.tipMass = 0.09; }));
BENCHMARK_CAPTURE(Feature, rayleigh, with([](BeamOptions& o) {
                      o.rayleighMass = 0.056;
                      o.rayleighStiffness = 1e-3;
                  }));
BENCHMARK_CAPTURE(Feature, linear_drag, with([](BeamOptions& o) { o.linearDrag = 0.3; }));
BENCHMARK_CAPTURE(Feature, quadratic_drag, with([](BeamOptions& o) { o.quadraticDrag = 0.3; }));
BENCHMARK_CAPTURE(Feature, modal_k3, with([](BeamOptions& o) {
                      o.modal.enabled = true;
                      o.modal.numModes = 3;
                  }));
// 3-D: each DOF family alone and together (planar beam = ccm_base).
BENCHMARK_CAPTURE(Feature, out_of_plane, with([](BeamOptions& o) { o.outOfPlaneBending = true; }));
BENCHMARK_CAPTURE(Feature, torsion, with([](BeamOptions& o) { o.torsion = true; }));
BENCHMARK_CAPTURE(Feature, full_3d, with([](BeamOptions& o) {
                      o.outOfPlaneBending = o.torsion = o.axialDofs = true;
                  }));
BENCHMARK_CAPTURE(Feature, rayleigh_beam_3d, with([](BeamOptions& o) {
                      o.outOfPlaneBending = o.torsion = o.bendingRotaryInertia = true;
                  }));
// Large deflection: the n = 16 beam in 2, 4 floating frames (ccm_base unsplit).
BENCHMARK_CAPTURE(Feature, floating_frames_k2, with([](BeamOptions& o) { o.floatingFrames = 2; }));
BENCHMARK_CAPTURE(Feature, floating_frames_k4, with([](BeamOptions& o) { o.floatingFrames = 4; }));
BENCHMARK_CAPTURE(Feature, floating_frames_k4_modal2, with([](BeamOptions& o) {
                      o.floatingFrames = 4;
                      o.modal.enabled = true;
                      o.modal.numModes = 2;
                  }));
BENCHMARK_CAPTURE(Feature, full_3d_modal_k6, with([](BeamOptions& o) {
                      o.outOfPlaneBending = o.torsion = o.axialDofs = true;
                      o.modal.enabled = true;
                      o.modal.numModes = 6;
                  }));

void Chain(benchmark::State& st) {
    Model m(int(st.range(0)), true, baseOptions(16));
    for (auto _ : st) {
        m.realize();
        benchmark::DoNotOptimize(m.state.getZDot());
    }
    st.counters["beams"] = double(st.range(0));
}
BENCHMARK(Chain)->Arg(1)->Arg(2)->Arg(4)->Arg(8);

// One beam (n = 16) whose tip is the built-in tip mass (Carried/0) or a
// carried Simbody body of the same mass on a Planar (Carried/1) or Free
// (Carried/2) mobilizer: what carrying a body costs per right-hand side.
struct CarrierModel {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter{system};
    SimTK::GeneralForceSubsystem forces{system};
    flexbeam::BeamSubsystem beams{system};
    SimTK::State state;
    CarrierModel(int carrier, const BeamOptions& base) {
        SimTK::MobilizedBody::Pin hub(
            matter.Ground(), SimTK::Transform(),
            SimTK::Body::Rigid(SimTK::MassProperties(1, SimTK::Vec3(0), SimTK::Inertia(0.6, 0.6, 1.16))),
            SimTK::Transform());
        BeamOptions o = base;
        if (carrier == 0) o.tipMass = 0.09;
        flexbeam::Beam beam(beams, hub, SimTK::Transform(SimTK::Vec3(0.121, 0, 0)), section(), o);
        const SimTK::Body::Rigid tipBody(
            SimTK::MassProperties(0.09, SimTK::Vec3(0), SimTK::Inertia(1e-4, 1e-4, 1e-4)));
        if (carrier == 1)
            beam.carry(SimTK::MobilizedBody::Planar(hub, SimTK::Transform(SimTK::Vec3(0.121, 0, 0)),
                                                    tipBody, SimTK::Transform()),
                       o.length);
        if (carrier == 2)
            beam.carry(SimTK::MobilizedBody::Free(hub, SimTK::Transform(), tipBody,
                                                  SimTK::Transform()),
                       o.length);
        state = system.realizeTopology();
        hub.setRate(state, 3.473);
        const Eigen::VectorXd x = beam.getModel().staticTipLoadShape(-0.229);
        SimTK::Vector v(int(x.size()));
        for (int i = 0; i < v.size(); ++i) v[i] = x[i];
        beam.setQ(state, v);
        beams.assembleCarriedBodies(state);
        system.realize(state, SimTK::Stage::Acceleration);
    }
};

void Carried(benchmark::State& st) {
    BeamOptions o = baseOptions(16);
    if (st.range(1) > 0) {
        o.modal.enabled = true;
        o.modal.numModes = int(st.range(1));
    }
    CarrierModel m(int(st.range(0)), o);
    for (auto _ : st) {
        m.state.updQ()[0] += 1e-15;
        m.system.realize(m.state, SimTK::Stage::Acceleration);
        benchmark::DoNotOptimize(m.state.getZDot());
    }
    st.counters["carrier"] = double(st.range(0)); // 0 tip mass, 1 Planar, 2 Free
    st.counters["modes"] = double(st.range(1));
}
BENCHMARK(Carried)->ArgsProduct({{0, 1, 2}, {0, 3}});

// A chain of three flexible links (n = 8 each): shoulder pin, link 1, elbow
// carried at its tip, pin, link 2, wrist carried, pin, link 3, payload
// carried; everything on Planar mobilizers.
struct ThreeLinks {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter{system};
    SimTK::GeneralForceSubsystem forces{system};
    flexbeam::BeamSubsystem beams{system};
    std::vector<std::unique_ptr<flexbeam::Beam>> links;
    SimTK::State state;
    ThreeLinks() {
        const SimTK::Body::Rigid housing(
            SimTK::MassProperties(0.2, SimTK::Vec3(0), SimTK::Inertia(1e-3, 1e-3, 1e-3)));
        BeamOptions o = baseOptions(8);
        o.length = 0.6;
        SimTK::MobilizedBody parent = matter.Ground();
        for (int i = 0; i < 3; ++i) {
            SimTK::MobilizedBody::Pin joint(parent, SimTK::Transform(), housing,
                                            SimTK::Transform());
            links.push_back(std::make_unique<flexbeam::Beam>(beams, joint, SimTK::Transform(),
                                                             section(), o));
            SimTK::MobilizedBody::Planar tip(joint, SimTK::Transform(SimTK::Vec3(o.length, 0, 0)),
                                             housing, SimTK::Transform());
            links.back()->carry(tip, o.length);
            parent = tip;
        }
        state = system.realizeTopology();
        beams.assembleCarriedBodies(state);
        system.realize(state, SimTK::Stage::Acceleration);
    }
};

void ThreeLinkChain(benchmark::State& st) {
    ThreeLinks m;
    for (auto _ : st) {
        m.state.updQ()[0] += 1e-15;
        m.system.realize(m.state, SimTK::Stage::Acceleration);
        benchmark::DoNotOptimize(m.state.getZDot());
    }
    st.counters["links"] = 3;
}
BENCHMARK(ThreeLinkChain);

} // namespace

// A pinned hub without flexbeam (emptySubsystem: with an empty
// BeamSubsystem), realized through Stage::Acceleration.
struct BareHub {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter{system};
    SimTK::GeneralForceSubsystem forces{system};
    std::unique_ptr<flexbeam::BeamSubsystem> empty;
    SimTK::State state;
    explicit BareHub(bool emptySubsystem) {
        if (emptySubsystem) empty = std::make_unique<flexbeam::BeamSubsystem>(system);
        SimTK::MobilizedBody::Pin hub(matter.Ground(), SimTK::Transform(),
                                      SimTK::Body::Rigid(SimTK::MassProperties(
                                          1, SimTK::Vec3(0), SimTK::Inertia(0.6, 0.6, 1.16))),
                                      SimTK::Transform());
        state = system.realizeTopology();
        hub.setRate(state, 3.473);
        system.realize(state, SimTK::Stage::Acceleration);
    }
};

void StateCopy(benchmark::State& st) {
    if (st.range(0) == 0 || st.range(0) == 2) {
        BareHub h(st.range(0) == 2);
        for (auto _ : st) {
            SimTK::State copy(h.state);
            benchmark::DoNotOptimize(copy.getY());
        }
        return;
    }
    Model m(1, true, baseOptions(16));
    for (auto _ : st) {
        SimTK::State copy(m.state);
        benchmark::DoNotOptimize(copy.getY());
    }
}
BENCHMARK(StateCopy)->Arg(0)->Arg(1)->Arg(2);

// The n = 16 beam with a tapered table: mass and stiffnesses falling linearly
// from the root to the tip, a step at 0.95 m; every station inside an
// element, so that the operators' assembly is cut at every one.
flexbeam::SectionProfile taperedTable() {
    const BeamSection root = section();
    auto part = [&root](double fm, double fk) {
        BeamSection r = root;
        for (double* v : {&r.massPerLength, &r.polarInertiaPerLength, &r.rotaryInertiaY,
                          &r.rotaryInertiaZ})
            *v *= fm;
        for (double* v : {&r.axialStiffness, &r.bendingStiffness, &r.torsionalStiffness})
            *v *= fk;
        return r;
    };
    return flexbeam::SectionProfile::table(
        {0.0, 0.41, 0.95, 0.95, 1.8},
        {part(1.3, 1.8), part(1.15, 1.4), part(1.0, 1.0), part(0.8, 0.7), part(0.5, 0.3)});
}

void NonUniform(benchmark::State& st) {
    const flexbeam::SectionProfile profile =
        st.range(0) == 0 ? flexbeam::SectionProfile(section()) : taperedTable();
    Model m(1, true, baseOptions(16), profile);
    for (auto _ : st) {
        m.realize();
        benchmark::DoNotOptimize(m.state.getZDot());
    }
}
BENCHMARK(NonUniform)->Arg(0)->Arg(1);

void NonUniformEvaluate(benchmark::State& st) {
    const flexbeam::SectionProfile profile =
        st.range(0) == 0 ? flexbeam::SectionProfile(section()) : taperedTable();
    evaluateLoop(st, flexbeam::BeamModel(profile, baseOptions(16)));
}
BENCHMARK(NonUniformEvaluate)->Arg(0)->Arg(1);

// ---- Paired: the checked ratios, load-proof --------------------------------
using Unit = std::function<void()>;
using Units = std::vector<Unit>;

double threadCpuNs() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return 1e9 * double(ts.tv_sec) + double(ts.tv_nsec);
}

double median(std::vector<double> v) {
    if (v.empty()) return NAN;
    std::sort(v.begin(), v.end());
    const std::size_t h = v.size() / 2;
    return v.size() % 2 ? v[h] : 0.5 * (v[h - 1] + v[h]);
}

// One right-hand side of a model: positions invalidated, realized through
// Stage::Acceleration (as RealizeAcceleration, Feature, Carried above).
template <class M>
Unit realizeUnit(std::shared_ptr<M> m) {
    return [m] {
        m->state.updQ()[0] += 1e-15;
        m->system.realize(m->state, SimTK::Stage::Acceleration);
        benchmark::DoNotOptimize(m->state.getZDot());
    };
}
Unit beamUnit(int n, const BeamOptions& o = BeamOptions(),
              const flexbeam::SectionProfile& profile = section(), bool withBeam = true) {
    BeamOptions opt = o;
    opt.length = 1.8;
    opt.numElements = n;
    return realizeUnit(std::make_shared<Model>(1, withBeam, opt, profile));
}
Unit evaluateUnit(const flexbeam::SectionProfile& profile) {
    auto model = std::make_shared<flexbeam::BeamModel>(profile, baseOptions(16));
    const Eigen::VectorXd q = model->staticTipLoadShape(-0.229);
    const Eigen::VectorXd qd = 0.1 * q;
    flexbeam::FrameMotion V;
    V.omega = Eigen::Vector3d(0, 0, 3.473);
    V.velocity = Eigen::Vector3d(0, 3.473 * 0.121, 0);
    return [model, q, qd, V] { benchmark::DoNotOptimize(model->evaluate(q, qd, V)); };
}
template <class M>
Unit copyUnit(std::shared_ptr<M> m) {
    return [m] {
        SimTK::State copy(m->state);
        benchmark::DoNotOptimize(copy.getY());
    };
}
BeamOptions modal(int k) {
    BeamOptions o = baseOptions(16);
    if (k > 0) {
        o.modal.enabled = true;
        o.modal.numModes = k;
    }
    return o;
}

void Paired(benchmark::State& st, std::function<Units()> make,
            std::function<double(const std::vector<double>&)> figure) {
    const Units units = make();
    const std::size_t n = units.size();
    // Calls per block: about 0.3 ms of CPU time each.
    std::vector<int> calls(n, 1);
    for (std::size_t i = 0; i < n; ++i) {
        for (int k = 0; k < 3; ++k) units[i]();
        const double c0 = threadCpuNs();
        for (int k = 0; k < 10; ++k) units[i]();
        const double per = std::max((threadCpuNs() - c0) / 10, 1.0);
        calls[i] = std::max(1, int(3e5 / per));
    }
    std::vector<double> t(n), values;
    std::vector<std::vector<double>> each(n);
    long round = 0;
    for (auto _ : st) {
        for (std::size_t j = 0; j < n; ++j) {
            const std::size_t i = round % 2 == 0 ? j : n - 1 - j;
            const double c0 = threadCpuNs();
            for (int k = 0; k < calls[i]; ++k) units[i]();
            t[i] = (threadCpuNs() - c0) / calls[i];
            each[i].push_back(t[i]);
        }
        values.push_back(figure(t));
        ++round;
    }
    st.counters["figure"] = median(values);
    for (std::size_t i = 0; i < n; ++i)
        st.counters["t" + std::to_string(i) + "_ns"] = median(each[i]);
    st.counters["rounds"] = double(round);
}
double ratio10(const std::vector<double>& t) { return t[1] / t[0]; }

// PAIRED(name, make, figure): make and figure may hold commas (a macro's
// variadic arguments are passed on whole).
#define PAIRED(name, ...)                                                            \
    BENCHMARK_CAPTURE(Paired, name, __VA_ARGS__)->Repetitions(1)->MinTime(0.3)      \
        ->Unit(benchmark::kMicrosecond)
PAIRED(nonuniform_over_uniform_n16,
       [] { return Units{beamUnit(16), beamUnit(16, BeamOptions(), taperedTable())}; },
       ratio10);
PAIRED(evaluate_nonuniform_over_uniform_n16,
       [] { return Units{evaluateUnit(section()), evaluateUnit(taperedTable())}; }, ratio10);
PAIRED(t512_over_t16, [] { return Units{beamUnit(16), beamUnit(512)}; }, ratio10);
// (embedded n = 16 minus the bare hub's realization) over BeamModel::evaluate.
PAIRED(added_over_beam_n16,
       [] { return Units{beamUnit(16), beamUnit(16, BeamOptions(), section(), false),
                         evaluateUnit(section())}; },
       [](const std::vector<double>& t) { return (t[0] - t[1]) / t[2]; });
PAIRED(modal_k3_over_bare_hub,
       [] { return Units{beamUnit(16, BeamOptions(), section(), false),
                         realizeUnit(std::make_shared<Model>(1, true, modal(3)))}; },
       ratio10);
PAIRED(carried_over_tip_mass_planar_fe_n16,
       [] { return Units{realizeUnit(std::make_shared<CarrierModel>(0, modal(0))),
                         realizeUnit(std::make_shared<CarrierModel>(1, modal(0)))}; },
       ratio10);
PAIRED(carried_over_tip_mass_planar_modal_k3,
       [] { return Units{realizeUnit(std::make_shared<CarrierModel>(0, modal(3))),
                         realizeUnit(std::make_shared<CarrierModel>(1, modal(3)))}; },
       ratio10);
PAIRED(carried_over_tip_mass_free_fe_n16,
       [] { return Units{realizeUnit(std::make_shared<CarrierModel>(0, modal(0))),
                         realizeUnit(std::make_shared<CarrierModel>(2, modal(0)))}; },
       ratio10);
PAIRED(carried_over_tip_mass_free_modal_k3,
       [] { return Units{realizeUnit(std::make_shared<CarrierModel>(0, modal(3))),
                         realizeUnit(std::make_shared<CarrierModel>(2, modal(3)))}; },
       ratio10);
PAIRED(three_flexible_links_over_one_beam_n16,
       [] { return Units{beamUnit(16), realizeUnit(std::make_shared<ThreeLinks>())}; },
       ratio10);
// Loads on the beam (BeamLoad) on the n = 16 beam: none; a dead tip force;
// the tip force plus a uniform dead load (a constant in Ground axes: its
// exact operators, no station); the uniform load as a constant follower
// load (LoadFrame::Section: 3 Gauss points per element, 48 stations) and
// as a trivial LoadFunction returning the same constant in the same axes
// (48 stations each: flexbeam's cost per station, and the callback's
// overhead per station beyond it).
using flexbeam::BeamLoad;
using flexbeam::LoadFrame;
using flexbeam::LoadValue;
using flexbeam::SectionKinematics;
constexpr int kLoadStations = 16 * 3;
enum class Loads { None, Tip, TipAndUniform, Uniform, UniformSection, UniformCallback };
Unit loadedUnit(Loads which, flexbeam::DeformationModel model = flexbeam::DeformationModel::CCM) {
    const Model::AddLoads add = [which](flexbeam::BeamSubsystem& b, const flexbeam::Beam& beam) {
        const SimTK::Vec3 tip(0, -2.0, 0), perLength(0, -1.0, 0);
        if (which == Loads::Tip || which == Loads::TipAndUniform)
            BeamLoad::point(b, beam, 1.8, tip);
        if (which == Loads::TipAndUniform || which == Loads::Uniform)
            BeamLoad::distributed(b, beam, perLength);
        if (which == Loads::UniformSection)
            BeamLoad::distributed(b, beam, perLength, SimTK::Vec3(0), LoadFrame::Section);
        if (which == Loads::UniformCallback)
            BeamLoad::distributed(
                b, beam,
                [perLength](const SimTK::State&, const SectionKinematics&) {
                    return LoadValue{perLength, SimTK::Vec3(0)};
                },
                LoadFrame::Section);
    };
    BeamOptions o = baseOptions(16);
    o.model = model;
    return realizeUnit(std::make_shared<Model>(1, true, o, section(), add));
}
// A right-hand side with a tip load and a distributed load over one without.
PAIRED(tip_and_distributed_loads_over_none_n16,
       [] { return Units{loadedUnit(Loads::None), loadedUnit(Loads::TipAndUniform)}; }, ratio10);
// The same for the TLM (no foreshortening to integrate up to each station),
// and the tip force alone (one station).
PAIRED(tip_and_distributed_loads_over_none_tlm_n16,
       [] {
           return Units{loadedUnit(Loads::None, flexbeam::DeformationModel::TLM),
                        loadedUnit(Loads::TipAndUniform, flexbeam::DeformationModel::TLM)};
       },
       ratio10);
PAIRED(tip_load_over_none_n16,
       [] { return Units{loadedUnit(Loads::None), loadedUnit(Loads::Tip)}; }, ratio10);
// flexbeam's cost per station: (t1 - t0) / 48 for the constant follower
// load's 48 stations, ns; a trivial LoadFunction's overhead per station
// beyond it, (t2 - t1) / 48, ns; and the callback's stations over the
// constant's, each beyond the unloaded right-hand side, (t2 - t0) /
// (t1 - t0). On the TLM beam (no foreshortening integral up to each
// station), where the callback's share is the larger.
Units callbackUnits() {
    const auto tlm = flexbeam::DeformationModel::TLM;
    return Units{loadedUnit(Loads::None, tlm), loadedUnit(Loads::UniformSection, tlm),
                 loadedUnit(Loads::UniformCallback, tlm)};
}
// Differences of right-hand sides over 48 points: 1 s of rounds (0.3 s
// left them at +-10 ns per point on a loaded machine).
PAIRED(load_station_ns_tlm_n16, callbackUnits,
       [](const std::vector<double>& t) { return (t[1] - t[0]) / kLoadStations; })
    ->MinTime(1.0);
PAIRED(load_callback_overhead_ns_per_point_tlm_n16, callbackUnits,
       [](const std::vector<double>& t) { return (t[2] - t[1]) / kLoadStations; })
    ->MinTime(1.0);
PAIRED(load_callback_over_constant_per_point_tlm_n16, callbackUnits,
       [](const std::vector<double>& t) { return (t[2] - t[0]) / (t[1] - t[0]); })
    ->MinTime(1.0);
// The constant follower load's 48 stations on the CCM beam, over none.
PAIRED(follower_distributed_load_over_none_n16,
       [] { return Units{loadedUnit(Loads::None), loadedUnit(Loads::UniformSection)}; },
       ratio10);
PAIRED(state_copy_ratio,
       [] { return Units{copyUnit(std::make_shared<BareHub>(false)),
                         copyUnit(std::make_shared<Model>(1, true, baseOptions(16)))}; },
       ratio10);

BENCHMARK_MAIN();
