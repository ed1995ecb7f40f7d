// HistoryRecorder: samples between the integrator's own steps by cubic
// Hermite interpolation of each channel's value and rate.
//  - the rates the recorder uses are the time derivatives of the outputs
//    (unsplit and split 3-D beams, against a central difference in q);
//  - a recorded history equals the same run stepped to every sample time, to
//    the integrator's accuracy (FE and modal, CCM and TLM, a carried body),
//    for every Simbody integrator;
//  - against Simbody's own interpolated reports on the identical steps, the
//    interpolation error is a small part of the integration error;
//  - scheduled events (an impulse), the divergence stop and StopAtLimit end
//    steps and runs as under TimeStepper;
//  - a channel without a rate is interpolated linearly (tested);
//  - bad input is rejected with the parameter named.
#include "TestSupport.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

using namespace flexbeam;
using SimTK::State;
using SimTK::Vec3;

namespace {

enum class Kind { FeCcm, ModalCcm, FeTlm, Carried };

// Example 4.2's beam (n = 8) released from its static tip-load shape on a
// free pin hub; with Kind::Carried the tip is a Simbody body carried by the
// beam. Channels: tip deflection and slope, hub angle and rate, energy (no
// rate), and for the carried body its location in Ground.
struct Scene {
    std::unique_ptr<test::PinnedHubModel> m;
    SimTK::MobilizedBody tip;
    State s;

    explicit Scene(Kind kind) {
        BeamOptions o;
        o.length = 1.8;
        o.numElements = 8;
        o.model = kind == Kind::FeTlm ? DeformationModel::TLM : DeformationModel::CCM;
        if (kind != Kind::Carried) o.tipMass = 0.09;
        if (kind == Kind::ModalCcm) {
            o.modal.enabled = true;
            o.modal.numModes = 3;
        }
        m = std::make_unique<test::PinnedHubModel>(1.16, 0.121, test::example2Section(), o);
        if (kind == Kind::Carried) {
            tip = SimTK::MobilizedBody::Free(
                m->hub, SimTK::Transform(Vec3(0.121 + 1.8, 0, 0)),
                SimTK::Body::Rigid(SimTK::MassProperties(0.09, Vec3(0), SimTK::Inertia(1e-5))),
                SimTK::Transform());
            m->beam->carry(tip, 1.8);
        }
        s = m->system.realizeTopology();
        m->hub.setRate(s, 3.473);
        m->beam->setQ(s, toSimTK(m->beam->getModel().staticTipLoadShape(-0.229)));
        if (kind == Kind::Carried) m->beams.assembleCarriedBodies(s);
    }
    void addChannels(HistoryRecorder& r) const {
        r.addTipDeflection(*m->beam);
        r.addTipSlope(*m->beam);
        r.addMobilizerQ(m->hub, 0, "hub_angle", "rad");
        r.addMobilizerU(m->hub, 0, "hub_rate", "rad/s");
        r.addTotalEnergy(m->system, m->beams);
        if (tip.isInSubsystem()) {
            r.addStationLocation(tip, Vec3(0), 0, "tip_body_x");
            r.addStationLocation(tip, Vec3(0), 1, "tip_body_y");
        }
    }
};

using Histories = std::vector<std::vector<double>>; // [channel][sample]

// The run with the recorder.
Histories recorded(Scene& sc, const std::string& integrator, double accuracy, double dt,
                   double T, long* steps = nullptr) {
    HistoryRecorder r(sc.m->system);
    r.setUniformSampleTimes(0, dt, T);
    sc.addChannels(r);
    auto integ = makeIntegrator(integrator, sc.m->system);
    integ->setAccuracy(accuracy);
    integ->initialize(sc.s);
    const HistoryRunResult res = r.run(*integ, T);
    EXPECT_EQ(res.end, HistoryRunResult::End::ReachedFinalTime);
    EXPECT_NEAR(res.time, T, 1e-12);
    if (steps) *steps = res.steps;
    Histories h;
    for (int i = 0; i < r.getNumChannels(); ++i) h.push_back(r.getValues(i));
    EXPECT_EQ(r.getTimes().size(), std::size_t(std::lround(T / dt)) + 1);
    return h;
}

// The same channels, read at every sample after TimeStepper::stepTo(t).
Histories steppedTo(Scene& sc, const std::string& integrator, double accuracy, double dt,
                    double T, long* steps = nullptr) {
    HistoryRecorder channels(sc.m->system); // only for its channel functions
    sc.addChannels(channels);
    auto integ = makeIntegrator(integrator, sc.m->system);
    integ->setAccuracy(accuracy);
    SimTK::TimeStepper ts(sc.m->system, *integ);
    ts.initialize(sc.s);
    Histories h(std::size_t(channels.getNumChannels()));
    const long n = std::lround(T / dt);
    for (long k = 0; k <= n; ++k) {
        if (k > 0) ts.stepTo(double(k) * dt);
        const State& st = ts.getState();
        sc.m->system.realize(st, SimTK::Stage::Acceleration);
        for (int i = 0; i < channels.getNumChannels(); ++i)
            h[std::size_t(i)].push_back(channels.getChannel(i).value(st));
    }
    if (steps) *steps = integ->getNumStepsTaken();
    return h;
}

// Largest difference of channel i relative to the channel's scale: its range
// or its largest magnitude, whichever is larger (the energy of an undamped
// run hardly varies: its scale is its size).
double relDiff(const Histories& a, const Histories& b, std::size_t i) {
    double lo = 1e300, hi = -1e300;
    for (double v : b[i]) lo = std::min(lo, v), hi = std::max(hi, v);
    const double scale = std::max({hi - lo, std::abs(hi), std::abs(lo), 1e-300});
    return test::maxDifference(a[i], b[i]) / scale;
}

} // namespace

// The rate functions are the time derivatives of the outputs: for outputs in
// F, d/dt f(q) = (f(q + e qd) - f(q - e qd)) / 2e, here with a 3-D beam
// (both bendings, torsion, axial DOFs) unsplit and in 3 floating frames.
TEST(HistoryRecorder, RatesAreTheDerivativesOfTheBeamOutputs) {
    for (int frames : {1, 3}) {
        BeamOptions o;
        o.length = 1.0;
        o.numElements = 6;
        o.outOfPlaneBending = true;
        o.torsion = true;
        o.axialDofs = true;
        o.floatingFrames = frames;
        BeamSection sec = test::bladeSection();
        test::PinnedHubModel m(1.0, 0.1, sec, o);
        State s = m.system.realizeTopology();
        m.hub.setRate(s, 2.0);
        const int n = m.beam->getNumCoordinates();
        SimTK::Vector q(n), qd(n);
        for (int i = 0; i < n; ++i) {
            q[i] = 0.02 * std::sin(1.3 * i + 0.4);
            qd[i] = 0.5 * std::cos(0.7 * i + 0.1);
        }
        m.beam->setQ(s, q);
        m.beam->setQDot(s, qd);
        HistoryRecorder r(m.system);
        r.addTipDeflection(*m.beam);
        r.addTipOutOfPlaneDeflection(*m.beam);
        r.addTipAxialDisplacement(*m.beam);
        r.addTipSlope(*m.beam);
        r.addTipOutOfPlaneSlope(*m.beam);
        r.addTipTwist(*m.beam);
        for (int axis = 0; axis < 3; ++axis)
            r.addDisplacement(*m.beam, 0.55, axis, "u" + std::to_string(axis));
        m.system.realize(s, SimTK::Stage::Acceleration);
        const double e = 1e-5;
        State sp = s, sm = s;
        m.beam->setQ(sp, q + e * qd);
        m.beam->setQ(sm, q - e * qd);
        m.system.realize(sp, SimTK::Stage::Velocity);
        m.system.realize(sm, SimTK::Stage::Velocity);
        for (int i = 0; i < r.getNumChannels(); ++i) {
            const HistoryChannel& c = r.getChannel(i);
            const double fd = (c.value(sp) - c.value(sm)) / (2 * e);
            EXPECT_NEAR(c.rate(s), fd, 1e-8 * std::max(1.0, std::abs(fd)))
                << c.name << " with " << frames << " frame(s)";
            EXPECT_GT(std::abs(fd), 1e-4) << c.name << " (the test must see a rate)";
        }
    }
}

// A recorded history equals the same run stepped to every sample time, to the
// integrator's accuracy: the difference is below 10 x the accuracy relative
// to each channel's scale.
TEST(HistoryRecorder, EqualsTheRunSteppedToEverySampleForEveryModel) {
    const double acc = 1e-6, dt = 0.01, T = 2.0;
    for (Kind kind : {Kind::FeCcm, Kind::ModalCcm, Kind::FeTlm, Kind::Carried}) {
        Scene sc(kind);
        long stepsRec = 0, stepsTo = 0;
        const Histories a = recorded(sc, "RungeKuttaMerson", acc, dt, T, &stepsRec);
        const Histories b = steppedTo(sc, "RungeKuttaMerson", acc, dt, T, &stepsTo);
        EXPECT_LE(stepsRec, stepsTo);
        ASSERT_EQ(a.size(), b.size());
        for (std::size_t i = 0; i < a.size(); ++i) {
            const double d = relDiff(a, b, i);
            std::printf("kind %d channel %zu: %.2e of the range (%ld steps against %ld)\n",
                        int(kind), i, d, stepsRec, stepsTo);
            EXPECT_LT(d, 10 * acc) << "kind " << int(kind) << " channel " << i;
        }
    }
}

TEST(HistoryRecorder, WorksWithEverySimbodyIntegrator) {
    const double dt = 0.01, T = 1.0;
    ASSERT_EQ(integratorNames().size(), 6u);
    for (const std::string& name : integratorNames()) {
        Scene sc(Kind::ModalCcm);
        const double acc = 1e-6;
        const Histories a = recorded(sc, name, acc, dt, T);
        const Histories b = steppedTo(sc, name, acc, dt, T);
        for (std::size_t i = 0; i < a.size(); ++i) {
            const double d = relDiff(a, b, i);
            std::printf("%s channel %zu: %.2e of the range\n", name.c_str(), i, d);
            EXPECT_LT(d, 10 * acc) << name << " channel " << i;
        }
    }
}

namespace {
// Simbody's idiom: a PeriodicEventReporter reads the channels on the
// integrator's interpolated State (a State copy per sample), one stepTo(T).
class ChannelReporter : public SimTK::PeriodicEventReporter {
public:
    ChannelReporter(const SimTK::MultibodySystem& system, const HistoryRecorder& channels,
                    double dt, Histories& out)
        : PeriodicEventReporter(dt), system_(system), channels_(channels), out_(out) {}
    void handleEvent(const State& s) const override {
        system_.realize(s, SimTK::Stage::Acceleration);
        for (int i = 0; i < channels_.getNumChannels(); ++i)
            out_[std::size_t(i)].push_back(channels_.getChannel(i).value(s));
    }

private:
    const SimTK::MultibodySystem& system_;
    const HistoryRecorder& channels_;
    Histories& out_;
};
} // namespace

// Where the integrator's steps are longer than the sample interval (a 1-mode
// beam, RKM at 1e-4, 20 s sampled every 10 ms), the recorder takes the
// integrator's own steps while stepTo per sample takes one step per sample at
// least. On those free steps, the recorder's interpolation and Simbody's own
// (interpolated States, same steps) differ by a small part of what both
// differ from a tight reference (here by round-off: for channels linear in
// the state both are the same cubic Hermite): the interpolation adds nothing
// to the integrator's error. (Free steps at 1e-4 are less accurate than 2000
// forced ones: 4e-3 against 9e-7 of the tip's range; the accuracy setting,
// not the sampling, is the knob.)
TEST(HistoryRecorder, DoesNotShortenStepsAndInterpolatesAsWellAsSimbody) {
    BeamOptions o;
    o.length = 1.8;
    o.numElements = 8;
    o.tipMass = 0.09;
    o.modal.enabled = true;
    o.modal.numModes = 1;
    const double acc = 1e-4, dt = 0.01, T = 20;
    auto scene = [&] {
        Scene sc(Kind::FeCcm);
        sc.m = std::make_unique<test::PinnedHubModel>(1.16, 0.121, test::example2Section(), o);
        return sc;
    };
    auto start = [](Scene& sc) {
        sc.s = sc.m->system.realizeTopology();
        sc.m->hub.setRate(sc.s, 3.473);
        sc.m->beam->setQ(sc.s, toSimTK(sc.m->beam->getModel().staticTipLoadShape(-0.229)));
    };
    Scene a = scene(), b = scene(), c = scene(), d = scene();
    for (Scene* sc : {&a, &b, &d}) start(*sc);
    // c: Simbody's interpolated reports (the reporter joins before the topology).
    HistoryRecorder cChannels(c.m->system);
    c.addChannels(cChannels);
    Histories hc(std::size_t(cChannels.getNumChannels()));
    c.m->system.addEventReporter(new ChannelReporter(c.m->system, cChannels, dt, hc));
    start(c);
    long stepsRec = 0, stepsTo = 0;
    const Histories ha = recorded(a, "RungeKuttaMerson", acc, dt, T, &stepsRec);
    const Histories hb = steppedTo(b, "RungeKuttaMerson", acc, dt, T, &stepsTo);
    const Histories hd = steppedTo(d, "RungeKuttaMerson", 1e-9, dt, T); // reference
    {
        SimTK::RungeKuttaMersonIntegrator integ(c.m->system);
        integ.setAccuracy(acc);
        SimTK::TimeStepper ts(c.m->system, integ);
        ts.initialize(c.s);
        ts.stepTo(T);
        ASSERT_EQ(integ.getNumStepsTaken(), stepsRec) << "the same free steps";
    }
    std::printf("1-mode beam, 20 s, 2000 samples: %ld steps with the recorder, %ld with "
                "stepTo per sample\n", stepsRec, stepsTo);
    EXPECT_GE(stepsTo, 2000);
    EXPECT_LT(stepsRec * 5, stepsTo);
    for (std::size_t i = 0; i < 4; ++i) {
        ASSERT_EQ(hc[i].size(), ha[i].size());
        const double interp = relDiff(ha, hc, i), err = relDiff(hc, hd, i),
                     errRec = relDiff(ha, hd, i), stepped = relDiff(hb, hd, i);
        std::printf("channel %zu: recorder - Simbody interpolation %.2e, Simbody - reference "
                    "%.2e, recorder - reference %.2e, stepTo - reference %.2e\n",
                    i, interp, err, errRec, stepped);
        EXPECT_LT(interp, 0.1 * err) << "channel " << i;
    }
}

// A channel with a rate is interpolated by cubic Hermite (exact for a cubic
// in t); one without a rate linearly between the step ends (the chord).
TEST(HistoryRecorder, ChannelsWithoutRateAreInterpolatedLinearly) {
    Scene sc(Kind::ModalCcm);
    HistoryRecorder r(sc.m->system);
    r.setUniformSampleTimes(0, 0.0037, 1.0);
    const int cubic = r.addChannel(
        "cubic", "s^3", [](const State& s) { return std::pow(s.getTime(), 3); },
        [](const State& s) { return 3 * std::pow(s.getTime(), 2); });
    const int square = r.addChannel("square", "s^2",
                                    [](const State& s) { return std::pow(s.getTime(), 2); });
    std::vector<double> ends{0};
    r.setStopCondition([&](const State& s) {
        ends.push_back(s.getTime());
        return false;
    });
    SimTK::RungeKuttaMersonIntegrator integ(sc.m->system);
    integ.setAccuracy(1e-3);
    integ.initialize(sc.s);
    r.run(integ, 1.0);
    ASSERT_GT(ends.size(), 3u);
    int inside = 0;
    for (std::size_t k = 0; k < r.getTimes().size(); ++k) {
        const double t = r.getTimes()[k];
        EXPECT_NEAR(r.getValues(cubic)[k], t * t * t, 1e-14);
        const auto it = std::upper_bound(ends.begin(), ends.end(), t);
        if (it == ends.end() || it == ends.begin()) continue;
        const double a = *(it - 1), b = *it;
        // The chord of t^2 on [a, b] lies (t - a)(b - t) above it.
        EXPECT_NEAR(r.getValues(square)[k], t * t + (t - a) * (b - t), 1e-14) << t;
        if ((t - a) * (b - t) > 1e-9) ++inside;
    }
    EXPECT_GT(inside, 10);
}

namespace {
// Adds a hub-rate impulse at the given times (a state change at an event).
class HubKick : public SimTK::ScheduledEventHandler {
public:
    HubKick(const SimTK::MobilizedBody& hub, std::vector<double> times)
        : hub_(hub), times_(std::move(times)) {}
    SimTK::Real getNextEventTime(const State& s, bool includeCurrentTime) const override {
        for (double t : times_)
            if (t > s.getTime() || (includeCurrentTime && t == s.getTime())) return t;
        return SimTK::Infinity;
    }
    void handleEvent(State& s, SimTK::Real, bool&) const override {
        hub_.setOneU(s, 0, hub_.getOneU(s, 0) + 0.5);
    }

private:
    SimTK::MobilizedBody hub_;
    std::vector<double> times_;
};
} // namespace

// A scheduled event that changes the state ends a step; a sample at the event
// time takes the value before the event, as TimeStepper::stepTo() reports it.
TEST(HistoryRecorder, ScheduledEventsEndStepsAndSamplesAtThemFollowTheEvent) {
    const double acc = 1e-6, dt = 0.01, T = 1.0;
    // The handler joins the system before its topology is realized again.
    auto build = [&] {
        auto sc = std::make_unique<Scene>(Kind::ModalCcm);
        sc->m->system.addEventHandler(new HubKick(sc->m->hub, {0.5053, 0.6}));
        sc->s = sc->m->system.realizeTopology();
        sc->m->hub.setRate(sc->s, 3.473);
        sc->m->beam->setQ(sc->s, toSimTK(sc->m->beam->getModel().staticTipLoadShape(-0.229)));
        return sc;
    };
    auto a = build(), b = build();
    const Histories ha = recorded(*a, "RungeKuttaMerson", acc, dt, T);
    const Histories hb = steppedTo(*b, "RungeKuttaMerson", acc, dt, T);
    for (std::size_t i = 0; i < 4; ++i) EXPECT_LT(relDiff(ha, hb, i), 10 * acc) << i;
    const std::vector<double>& rate = ha[3];
    EXPECT_NEAR(rate[61] - rate[60], 0.5, 0.05); // the kick at 0.6 s is in the next sample
    EXPECT_LT(std::abs(rate[60] - rate[59]), 0.05);
    EXPECT_NEAR(rate[51] - rate[50], 0.5, 0.05); // the kick at 0.5053 s
}

// The beams' divergence stop ends the run (Terminated) at the time it fires;
// the samples end there.
TEST(HistoryRecorder, DivergenceStopEndsTheRun) {
    BeamOptions o;
    o.length = 1.8;
    o.numElements = 4;
    o.tipMass = 0.09;
    o.model = DeformationModel::TLM;
    test::PinnedHubModel m(1.16, 0.121, test::example2Section(), o);
    SimTK::Motion::Steady(m.hub, 3.0 * m.beam->getModel().naturalFrequencies()[0]);
    State s = m.system.realizeTopology();
    m.beam->setQ(s, toSimTK(m.beam->getModel().staticTipLoadShape(0.01)));
    HistoryRecorder r(m.system);
    r.setUniformSampleTimes(0, 0.01, 10);
    const int tip = r.addTipDeflection(*m.beam);
    SimTK::RungeKuttaMersonIntegrator integ(m.system);
    integ.setAccuracy(1e-6);
    integ.initialize(s);
    const HistoryRunResult res = r.run(integ, 10);
    EXPECT_EQ(res.end, HistoryRunResult::End::Terminated);
    EXPECT_LT(res.time, 10);
    EXPECT_NE(m.beams.getDivergenceMessage().find("diverged at t = "), std::string::npos);
    ASSERT_FALSE(r.getTimes().empty());
    EXPECT_LE(r.getTimes().back(), res.time);
    EXPECT_GT(r.getTimes().back(), res.time - 0.0100001);
    EXPECT_LE(test::maxAbs(r.getValues(tip)), 1.8 + 1e-3);
}

// flexbeam::StopAtLimit (a triggered event) stops the run where the tip
// deflection rises through 0.
TEST(HistoryRecorder, StopAtLimitEndsTheRun) {
    auto sc = std::make_unique<Scene>(Kind::FeCcm);
    auto* stop = new StopAtLimit(
        BeamMeasure(sc->m->beams, *sc->m->beam, BeamMeasure::Quantity::TipDeflection), 0.0,
        "tip deflection", false);
    sc->m->system.addEventHandler(stop);
    sc->s = sc->m->system.realizeTopology();
    sc->m->hub.setRate(sc->s, 3.473);
    sc->m->beam->setQ(sc->s, toSimTK(sc->m->beam->getModel().staticTipLoadShape(-0.229)));
    HistoryRecorder r(sc->m->system);
    r.setUniformSampleTimes(0, 0.001, 2);
    const int tip = r.addTipDeflection(*sc->m->beam);
    SimTK::RungeKuttaMersonIntegrator integ(sc->m->system);
    integ.setAccuracy(1e-6);
    integ.initialize(sc->s);
    const HistoryRunResult res = r.run(integ, 2);
    EXPECT_EQ(res.end, HistoryRunResult::End::Terminated);
    EXPECT_TRUE(stop->hasFired());
    EXPECT_NEAR(res.time, stop->firedAt(), 1e-12);
    const std::vector<double>& w = r.getValues(tip);
    ASSERT_GT(w.size(), 10u);
    EXPECT_LT(w.front(), -0.2);
    EXPECT_LE(w[w.size() - 2], 0.0);
    EXPECT_NEAR(w.back(), 0.0, 2e-3); // the last sample lies within 1 ms of the crossing
}

TEST(HistoryRecorder, WritesCsvWithUnits) {
    Scene sc(Kind::ModalCcm);
    HistoryRecorder r(sc.m->system);
    r.setUniformSampleTimes(0, 0.1, 0.5);
    sc.addChannels(r);
    SimTK::RungeKuttaMersonIntegrator integ(sc.m->system);
    integ.initialize(sc.s);
    r.run(integ, 0.5);
    const std::string path = ::testing::TempDir() + "history.csv";
    r.writeCsv(path);
    std::ifstream f(path);
    std::string header, line;
    std::getline(f, header);
    EXPECT_EQ(header, "t [s],tip_deflection [m],tip_slope [rad],hub_angle [rad],"
                      "hub_rate [rad/s],energy [J]");
    int rows = 0;
    while (std::getline(f, line)) ++rows;
    EXPECT_EQ(rows, 6);
    EXPECT_THROW(r.writeCsv("/nonexistent-dir/x.csv"), std::runtime_error);
}

TEST(HistoryRecorder, RejectsBadInput) {
    Scene sc(Kind::ModalCcm);
    HistoryRecorder r(sc.m->system);
    auto msg = [](auto f) {
        try {
            f();
        } catch (const std::exception& e) {
            return std::string(e.what());
        }
        return std::string("no exception");
    };
    EXPECT_NE(msg([&] { r.setSampleTimes({0, 0.1, 0.1}); }).find("times[2] = 0.1"),
              std::string::npos);
    EXPECT_NE(msg([&] { r.setSampleTimes({0, NAN}); }).find("must be finite"),
              std::string::npos);
    EXPECT_NE(msg([&] { r.setUniformSampleTimes(0, 0, 1); }).find("interval = 0"),
              std::string::npos);
    EXPECT_NE(msg([&] { r.setUniformSampleTimes(1, 0.1, 0); }).find("end = 0"),
              std::string::npos);
    EXPECT_NE(msg([&] { r.addChannel("a,b", "m", [](const State&) { return 0.0; }); })
                  .find("'a,b'"),
              std::string::npos);
    EXPECT_NE(msg([&] { r.addChannel("", "m", [](const State&) { return 0.0; }); })
                  .find("non-empty"),
              std::string::npos);
    EXPECT_NE(msg([&] { r.addChannel("x", "m", {}); }).find("no value function"),
              std::string::npos);
    EXPECT_NE(msg([&] { r.addDisplacement(*sc.m->beam, 2.0, 1, "u"); }).find("x = 2"),
              std::string::npos);
    EXPECT_NE(msg([&] { r.addDisplacement(*sc.m->beam, 1.0, 3, "u"); }).find("axis = 3"),
              std::string::npos);
    EXPECT_NE(msg([&] { r.addSectionLoad(*sc.m->beam, 1.0, 6, "m"); }).find("component = 6"),
              std::string::npos);
    EXPECT_NE(msg([&] { r.findChannel("nothing"); }).find("'nothing'"), std::string::npos);
    EXPECT_NE(msg([&] { makeIntegrator("Euler", sc.m->system); }).find("name = 'Euler'"),
              std::string::npos);
    SimTK::RungeKuttaMersonIntegrator integ(sc.m->system);
    sc.s.setTime(1.0);
    integ.initialize(sc.s);
    EXPECT_NE(msg([&] { r.run(integ, 0.5); }).find("finalTime = 0.5"), std::string::npos);
    r.setUniformSampleTimes(0, 0.1, 2);
    EXPECT_NE(msg([&] { r.run(integ, 2); }).find("sample time 0 s lies before"),
              std::string::npos);
}
