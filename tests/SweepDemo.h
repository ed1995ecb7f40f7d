#ifndef FLEXBEAM_TESTS_SWEEP_DEMO_H
#define FLEXBEAM_TESTS_SWEEP_DEMO_H
// The demonstration sweep of the sweep tests, the shard tests in separate
// processes and on a local Slurm cluster, and the sweep measurement: Example
// 4.1's beam on a pinned hub released spinning with its tip bent, over a
// grid of bending stiffness scales, spin rates and two models; one case of
// the grid (named "bad_section") has a negative stiffness and throws.

#include "TestSupport.h"

#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace flexbeam::test {

/// @p count cases (the grid repeated with growing durations); with
/// @p withBadCase, case 3 is one whose section is refused.
inline std::vector<SweepCase> demoCases(int count, bool withBadCase = false,
                                        double duration = 0.05) {
    std::vector<SweepCase> cases;
    for (int i = 0; i < count; ++i) {
        const double ei = 0.7 + 0.1 * (i % 7), rate = 2.0 + 3.0 * ((i / 7) % 3);
        const char* model = i % 2 ? "TLM" : "CCM";
        SweepCase c;
        char name[64];
        std::snprintf(name, sizeof name, "case%02d_%s", i, model);
        c.name = name;
        c.inputs = {{"EI_scale", std::to_string(ei)},
                    {"hub_rate_rad_s", std::to_string(rate)},
                    {"model", model},
                    {"duration_s", std::to_string(duration)}};
        if (withBadCase && i == 3) {
            c.name = "bad_section";
            c.inputs[0].second = "-1";
        }
        cases.push_back(c);
    }
    return cases;
}

/// Builds and runs one demo case in its own Simbody System.
inline SweepOutput runDemoCase(const SweepCase& c) {
    BeamSection s = example1Section();
    s.bendingStiffness *= c.number("EI_scale");
    BeamOptions o;
    o.length = 0.5;
    o.numElements = 3;
    o.model = c.input("model") == "TLM" ? DeformationModel::TLM : DeformationModel::CCM;
    o.tipMass = 0.01;
    PinnedHubModel m(7.845e-4, 0.05, s, o);
    SimTK::State st = m.system.realizeTopology();
    m.hub.setRate(st, c.number("hub_rate_rad_s"));
    m.beam->setQ(st, toSimTK(m.beam->getModel().staticTipLoadShape(0.004)));
    SimTK::RungeKuttaMersonIntegrator integ(m.system);
    integ.setAccuracy(1e-7);
    SimTK::TimeStepper ts(m.system, integ);
    ts.initialize(st);
    ts.stepTo(c.number("duration_s"));
    SweepOutput out;
    out.values = {{"tip_m", m.beam->getTipDeflection(ts.getState())},
                  {"hub_rate_rad_s", m.hub.getRate(ts.getState())},
                  {"steps", double(integ.getNumStepsTaken())}};
    return out;
}

/// Whether @p a and @p b hold the same records: index, name, inputs,
/// status, message and values bit for bit (wall times aside); @p why names
/// the first difference.
inline bool sameRecords(const SweepResults& a, const SweepResults& b,
                        std::string* why = nullptr) {
    if (a.records.size() != b.records.size()) {
        if (why)
            *why = std::to_string(a.records.size()) + " against " +
                   std::to_string(b.records.size()) + " records";
        return false;
    }
    for (std::size_t i = 0; i < a.records.size(); ++i) {
        const SweepRecord &x = a.records[i], &y = b.records[i];
        bool same = x.index == y.index && x.input.name == y.input.name &&
                    x.input.inputs == y.input.inputs && x.status == y.status &&
                    x.message == y.message && x.values.size() == y.values.size();
        for (std::size_t k = 0; same && k < x.values.size(); ++k)
            same = x.values[k].first == y.values[k].first &&
                   std::memcmp(&x.values[k].second, &y.values[k].second, sizeof(double)) == 0;
        if (!same) {
            if (why)
                *why = "record " + std::to_string(i) + " ('" + x.input.name + "')";
            return false;
        }
    }
    return true;
}

} // namespace flexbeam::test
#endif
