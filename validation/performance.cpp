// Speed-accuracy frontier and stability at the extremes (issue 5, parts 2-3).
//
// Writes OUT/performance_runs.json (every run: what, how long, how accurate,
// how it ended) for make_performance.py, which merges it with bench_rhs's
// Google Benchmark output into OUT/performance.json and performance.md.
//
// Usage: performance [--out DIR] [--full] [--threads N] [--shard i/N | --merge SHARD.json...]
//   quick (default): reference FE n = 16 (its 16 lowest modes) at accuracy
//   1e-8, 100-period drift, step budgets;
//   --full: reference n = 64 at 1e-10, 1000 periods, more variants.
// Beyond one machine (README, "Beyond one machine"; validation/slurm/): the
// runs are a flexbeam::Sweep. --shard i/N (or a Slurm array task's
// environment) runs shard i of N and writes OUT/performance_shard-i-of-N.json
// (the runs' results and histories) and stops; --merge SHARD.json... puts
// the shards back together (refusing a missing shard, another study or
// another build) and goes on as if it had run them: the side-by-side
// history timings (on this machine) and performance_runs.json.
#include "PaperExamples.h"

#include <atomic>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>

using namespace flexbeam::validation;
using flexbeam::DeformationModel;

namespace {

struct Job {
    std::string group; // frontier_ex1, frontier_ex2, reference_*, spin, stiff, slender, drift
    std::string key;
    HubBeamRun run;
    std::map<std::string, std::string> tags; // reported with the result
};


// A text as performance_runs.json has always carried it: double quotes and
// backslashes as single quotes, control characters as spaces.
std::string plain(std::string s) {
    for (char& c : s) c = (c == '"' || c == '\\') ? '\'' : (c >= 0 && c < 0x20) ? ' ' : c;
    return s;
}


// A run's result as the numbers of a sweep record (a shard file) and back:
// wall time, steps, how it ended, and its histories sample by sample.
flexbeam::SweepOutput encodeRun(const RunResult& r) {
    flexbeam::SweepOutput o;
    o.values = {{"wall_s", r.wallSeconds}, {"steps", double(r.steps)},
                {"diverged", r.diverged ? 1.0 : 0.0}, {"failed", r.failed ? 1.0 : 0.0}};
    o.message = r.message;
    const Series& s = r.series;
    for (const auto& [name, v] : {std::pair<const char*, const std::vector<double>*>{"t", &s.t},
                                  {"tip", &s.tip}, {"rate", &s.rate}, {"energy", &s.energy}})
        for (std::size_t i = 0; i < v->size(); ++i)
            o.values.push_back({std::string(name) + "#" + std::to_string(i), (*v)[i]});
    return o;
}

RunResult decodeRun(const flexbeam::SweepRecord& rec, const std::string& key) {
    RunResult r;
    r.key = key;
    r.message = rec.message;
    if (rec.status == flexbeam::SweepRecord::Status::Failed) { // the case itself threw
        r.failed = true;
        return r;
    }
    for (const auto& [name, v] : rec.values) {
        if (name == "wall_s") r.wallSeconds = v;
        else if (name == "steps") r.steps = long(v);
        else if (name == "diverged") r.diverged = v != 0;
        else if (name == "failed") r.failed = v != 0;
        else {
            const std::string series = name.substr(0, name.find('#'));
            std::vector<double>& s = series == "t"     ? r.series.t
                                     : series == "tip" ? r.series.tip
                                     : series == "rate" ? r.series.rate
                                                        : r.series.energy;
            s.push_back(v); // in order: the record keeps the order written
        }
    }
    return r;
}

} // namespace

int main(int argc, char** argv) {
    try {
        // --shard and --merge are this program's own; the rest is the
        // validation programs' shared command line.
        std::vector<std::string> mergeFiles;
        std::vector<char*> rest{argv[0]};
        std::string shardText;
        for (int i = 1; i < argc; ++i) {
            const std::string a = argv[i];
            if (a == "--shard" && i + 1 < argc)
                shardText = argv[++i];
            else if (a == "--merge") {
                while (i + 1 < argc && std::string(argv[i + 1]).rfind("--", 0) != 0)
                    mergeFiles.push_back(argv[++i]);
            } else
                rest.push_back(argv[i]);
        }
        const CommandLine cl = parseCommandLine(int(rest.size()), rest.data());
        if (!cl.ok || (!shardText.empty() && !mergeFiles.empty())) {
            std::cerr << "usage: performance [--out DIR] [--full] [--threads N] "
                         "[--shard i/N | --merge SHARD.json...]\n";
            return 2;
        }
        const flexbeam::SweepShard shard = shardText.empty()
                                               ? flexbeam::SweepShard::fromEnvironment()
                                               : flexbeam::SweepShard::parse(shardText);
        const std::filesystem::path out = cl.out;
        const bool full = cl.full;
        const unsigned threads = cl.threads;
        std::filesystem::create_directories(out);
        std::vector<Job> jobs;
        const int refN = full ? 64 : 16;
        // The quick reference: the n = 16 beam reduced to its 16 lowest clamped
        // modes (of 32) at RKM 1e-7. Against the FE n = 16 beam at 1e-7 (84 s
        // for Example 4.2, 31 s for 4.1: its steps are bounded by the mesh's
        // highest frequencies) it differs by 1.8e-8 m RMS in Example 4.2 and
        // 2.5e-9 m in 4.1 (measured once, 2026-12-18), 30x and 80x below the
        // smallest errors the quick frontier resolves (6e-7 m and 2e-7 m,
        // modal k = 8), in 11 s and 13 s. At 1e-7 the FE run itself differs
        // from 1e-8 by 1.7e-10 m. The full set's reference is FE n = 64 at
        // 1e-10.
        const double refAccuracy = full ? 1e-10 : 1e-7;
        const int refModes = full ? 0 : 16;
        // What a run may use (not the references): an integrator that crawls
        // is reported as such once it has used its budget. The quick set's
        // budget is a number of steps, so that which runs give up, where,
        // and after how many steps is the same on every machine; the wall
        // time is only a safety net there, wide enough that a busy machine
        // (a run several times slower than on an idle one) never reaches it:
        // a run stopped by it would change the figures the README checks.
        // (The full set keeps its 600 s.)
        const double budget = full ? 600 : 300;
        const long stepBudget = full ? 0 : 120000;

        // ---- 2. Speed-accuracy frontier -----------------------------------
        // Example 4.2 (CCM, damped, 20 s) and Example 4.1 (m_t = 0.015 kg, 1 s).
        for (int ex : {1, 2}) {
            auto base = [&](int n) {
                return ex == 1 ? example1(0.015, DeformationModel::CCM, n)
                               : example2(true, DeformationModel::CCM, n, 20.0);
            };
            const std::string g = "frontier_ex" + std::to_string(ex);
            HubBeamRun ref = base(refN);
            ref.accuracy = refAccuracy;
            if (refModes > 0) {
                ref.options.modal.enabled = true;
                ref.options.modal.numModes = refModes;
            }
            jobs.push_back({"reference_ex" + std::to_string(ex), "ref", ref,
                            {{"model", "flexbeam"}, {"n", std::to_string(refN)}}});
            auto add = [&](const std::string& key, HubBeamRun r,
                           std::map<std::string, std::string> tags) {
                r.maxWallSeconds = budget;
                tags["integrator"] = r.integrator;
                tags["accuracy"] = num(r.accuracy);
                jobs.push_back({g, key, r, tags});
            };
            // FE meshes: n = 8 (66 000 steps for Example 4.1, more for 4.2) in
            // the full set.
            for (int n : full ? std::vector<int>{2, 4, 8, 16, 32} : std::vector<int>{2, 4}) {
                HubBeamRun r = base(n);
                r.accuracy = 1e-6;
                add("n" + std::to_string(n), r, {{"model", "flexbeam"}, {"n", std::to_string(n)}});
            }
            for (double acc : full ? std::vector<double>{1e-3, 1e-5, 1e-7, 1e-9}
                                   : std::vector<double>{1e-3, 1e-5}) {
                HubBeamRun r = base(4);
                r.accuracy = acc;
                add("n4_acc" + num(acc), r, {{"model", "flexbeam"}, {"n", "4"}});
            }
            // Other integrators on the n = 4 beam (the quick set: Example 4.2 only).
            for (const char* integ :
                 full ? std::vector<const char*>{"RungeKutta3", "RungeKuttaFeldberg", "CPodes",
                                                 "SemiExplicitEuler2", "Verlet"}
                 : ex == 2 ? std::vector<const char*>{"RungeKutta3", "RungeKuttaFeldberg", "CPodes"}
                           : std::vector<const char*>{}) {
                HubBeamRun r = base(4);
                r.accuracy = 1e-5;
                r.integrator = integ;
                add(std::string("n4_") + integ, r, {{"model", "flexbeam"}, {"n", "4"}});
            }
            if (full) { // the stiff group measures the axial DOFs in the quick set
                HubBeamRun r = base(4);
                r.accuracy = 1e-6;
                r.options.axialDofs = true;
                r.section.axialStiffness = ex == 1 ? 1.0e5 : 6.8952e10 * 0.00025;
                add("n4_axial", r, {{"model", "flexbeam"}, {"n", "4"}, {"axial", "true"}});
            }
            {
                // The default ModalOptions::resolvedBy() picks from the
                // report interval: every mode below the reports' Nyquist
                // frequency.
                HubBeamRun r = base(16);
                r.accuracy = 1e-6;
                r.options.modal = flexbeam::ModalOptions::resolvedBy(r.dtOut);
                const int k = flexbeam::BeamModel(r.section, r.options).numCoordinates();
                add("modal_nyquist", r,
                    {{"model", "flexbeam"}, {"n", "16"}, {"k", std::to_string(k)}});
            }
            for (int k : {1, 2, 3, 5, 8}) {
                HubBeamRun r = base(16);
                r.accuracy = 1e-6;
                r.options.modal.enabled = true;
                r.options.modal.numModes = k;
                add("modal_k" + std::to_string(k), r,
                    {{"model", "flexbeam"}, {"n", "16"}, {"k", std::to_string(k)}});
            }
            // A modal beam's other knob: the integrator's accuracy (its steps
            // are no longer bounded by the samples).
            for (int k : {1, 2, 3})
                for (double acc : {1e-3, 1e-4, 1e-5}) {
                    HubBeamRun r = base(16);
                    r.accuracy = acc;
                    r.options.modal.enabled = true;
                    r.options.modal.numModes = k;
                    add("modal_k" + std::to_string(k) + "_acc" + num(acc), r,
                        {{"model", "flexbeam"}, {"n", "16"}, {"k", std::to_string(k)}});
                }
            for (int N : full ? std::vector<int>{2, 4, 8, 16, 32} : std::vector<int>{2, 4, 8}) {
                HubBeamRun r = base(4);
                r.accuracy = 1e-6;
                r.chainSegments = N;
                add("chain_N" + std::to_string(N), r,
                    {{"model", "rigid_chain"}, {"n", std::to_string(N)}});
            }
            // The chain an expert builds: Wittbrodt's rigid finite elements
            // (springs at the segment centres, half pieces at the ends).
            for (int m : full ? std::vector<int>{2, 4, 8, 16, 32} : std::vector<int>{2, 4, 8, 16}) {
                HubBeamRun r = base(4);
                r.accuracy = 1e-6;
                r.chainSegments = m;
                r.rfeChain = true;
                add("rfe_m" + std::to_string(m), r,
                    {{"model", "rfe_chain"}, {"n", std::to_string(m)}});
                // The peer's accurate runs are what the equal-accuracy claims
                // rest on: they get the time they need (m = 16 takes ~20 s on
                // an idle machine, several times that on a busy one).
                jobs.back().run.maxWallSeconds = full ? 600 : 300;
            }
        }

        // ---- 2b. Before the recorder: the flexbeam rows of the frontier
        // again, their histories taken by stepping to every sample (a step
        // ends at each one), for the before/after table. Same inputs
        // otherwise. The quick set repeats the modal rows with k <= 3, whose
        // own steps are longer than the samples (an FE beam's are shorter: its
        // cost hardly changes); the full set every flexbeam row.
        {
            std::vector<Job> before;
            for (const Job& j : jobs)
                if (j.group.rfind("frontier_ex", 0) == 0 && j.tags.at("model") == "flexbeam" &&
                    (full || (j.key.rfind("modal_k", 0) == 0 && j.key != "modal_k5" &&
                              j.key != "modal_k8"))) {
                    Job b = j;
                    b.group = "before_ex" + j.group.substr(11);
                    b.run.stepToEverySample = true;
                    before.push_back(b);
                }
            jobs.insert(jobs.end(), before.begin(), before.end());
        }

        // ---- 3a. Spin sweep: hub driven at Omega = r omega_1 --------------
        const double w1 = flexbeam::BeamModel(example2(false, DeformationModel::CCM, 4, 1).section,
                                              example2(false, DeformationModel::CCM, 4, 1).options)
                              .naturalFrequencies()[0];
        for (DeformationModel m : {DeformationModel::CCM, DeformationModel::TLM})
            for (double ratio : full ? std::vector<double>{0.5, 0.9, 0.98, 1.02, 1.1, 2, 5, 10, 20}
                                     : std::vector<double>{0.5, 0.98, 1.02, 5}) {
                HubBeamRun r = example2(false, m, 4, 10 * 2 * M_PI / w1);
                r.prescribedRate = ratio * w1;
                r.tip0 = 0.01;
                r.accuracy = 1e-6;
                jobs.push_back({"spin", std::string(m == DeformationModel::CCM ? "ccm" : "tlm") +
                                            "_r" + num(ratio),
                                r,
                                {{"model", m == DeformationModel::CCM ? "CCM" : "TLM"},
                                 {"rate_over_omega1", num(ratio)}}});
            }

        // ---- 3b. Stiff extreme: axial DOFs with EA/EI up to 1e8 m^-2 -----
        for (double ratio : full ? std::vector<double>{1e2, 1e4, 1e6, 1e8}
                                 : std::vector<double>{1e2, 1e8})
            for (const char* integ : {"RungeKuttaMerson", "CPodes"}) {
                HubBeamRun r = example2(false, DeformationModel::CCM, 4, 0.5);
                r.options.axialDofs = true;
                r.section.axialStiffness = ratio * r.section.bendingStiffness;
                r.integrator = integ;
                r.accuracy = 1e-6;
                // The quick set's budget: RKM needs 46 000 steps at 1e8.
                if (!full) r.maxSteps = 50000;
                jobs.push_back({"stiff", num(ratio) + "_" + integ, r,
                                {{"EA_over_EI", num(ratio)}, {"integrator", integ}}});
            }

        // ---- 3c. Slender/flexible extreme: tip-mass ratio and fine meshes --
        for (double mu : {1e-3, 1.0, 1e3}) {
            HubBeamRun r = example2(false, DeformationModel::CCM, 8, 2.0);
            r.options.tipMass = mu * r.section.massPerLength * r.options.length;
            r.recordEnergy = true;
            r.accuracy = 1e-7;
            jobs.push_back({"slender", "mu" + num(mu), r,
                            {{"tip_mass_ratio", num(mu)}, {"n", "8"}}});
        }
        for (int n : {64, 256}) {
            // Graded mesh: elements shrink geometrically by 1e3 towards the tip.
            // The smallest element sets omega_max, and an explicit integrator's
            // step is about 3 / omega_max: the full FE run is only attempted in
            // the full set; both sets run the same mesh reduced to 5 modes.
            HubBeamRun r = example2(false, DeformationModel::CCM, n, 2.0);
            std::vector<double> lengths;
            double sum = 0;
            for (int e = 0; e < n; ++e) {
                lengths.push_back(std::pow(1e-3, double(e) / (n - 1)));
                sum += lengths.back();
            }
            for (double& l : lengths) l *= r.options.length / sum;
            r.options.elementLengths = lengths;
            r.recordEnergy = true;
            r.accuracy = 1e-6;
            const double wmax =
                flexbeam::BeamModel(r.section, r.options).naturalFrequencies().maxCoeff();
            const std::map<std::string, std::string> tags = {
                {"n", std::to_string(n)}, {"grading", "1e-3"}, {"omega_max_rad_s", num(wmax)},
                {"explicit_step_estimate_s", num(3.0 / wmax)}};
            if (full) {
                HubBeamRun fe = r;
                fe.duration = 0.01;
                fe.dtOut = 0.001;
                jobs.push_back({"slender", "graded_n" + std::to_string(n), fe, tags});
            }
            r.options.modal.enabled = true;
            r.options.modal.numModes = 5;
            r.dtOut = 0.01;
            auto t = tags;
            t["k"] = "5";
            jobs.push_back({"slender", "graded_n" + std::to_string(n) + "_modal_k5", r, t});
        }

        // ---- 3e. Stiffness-proportional damping: stiff, real eigenvalues ----
        // The Example 4.2 beam with b2 = 1e-3 s on a free hub slewed by a smooth
        // torque pulse (0.5 N m peak, 1 s) and left to spin: the high FE modes
        // are overdamped (zeta_k = b2 omega_k / 2 > 1 above 2000 rad/s), with
        // eigenvalues near -1 / (b2) ... -b2 omega_max^2: stiff for explicit
        // integrators, not for an implicit one. Errors against the same model
        // (mesh or modes) at RKM 1e-10 (cached).
        {
            auto slew = [&](int n, int modes) {
                HubBeamRun r = example2(false, DeformationModel::CCM, n, 3.0);
                r.rate0 = 0;
                r.tip0 = 0;
                r.options.rayleighStiffness = 1e-3;
                r.options.modal.enabled = modes > 0;
                r.options.modal.numModes = modes;
                r.torque = {{0.0, 0.0, 0.25, 1.0}, {1.0, 0.0}};
                r.dtOut = 0.01;
                return r;
            };
            struct Model {
                int n, modes;
            };
            const std::vector<Model> models =
                full ? std::vector<Model>{{4, 0}, {8, 0}, {16, 0}, {32, 0}, {16, 3}, {16, 8}}
                     : std::vector<Model>{{4, 0}, {16, 0}, {16, 3}};
            const std::vector<double> accuracies =
                full ? std::vector<double>{1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8}
                     : std::vector<double>{1e-3, 1e-5, 1e-7};
            const std::vector<const char*> integrators =
                full ? std::vector<const char*>{"RungeKuttaMerson", "RungeKutta3",
                                                "RungeKuttaFeldberg", "CPodes",
                                                "SemiExplicitEuler2", "Verlet"}
                     : std::vector<const char*>{"RungeKuttaMerson", "CPodes"};
            for (const Model& m : models) {
                const std::string name =
                    m.modes ? "n" + std::to_string(m.n) + "_k" + std::to_string(m.modes)
                            : "n" + std::to_string(m.n);
                std::map<std::string, std::string> tags = {
                    {"n", std::to_string(m.n)}, {"k", std::to_string(m.modes)}, {"b2", "0.001"}};
                HubBeamRun ref = slew(m.n, m.modes);
                ref.accuracy = 1e-10;
                // The FE n = 16 beam at RKM 1e-10 takes 170 000 steps (18-24
                // s); CPodes at 1e-12 agrees with it to 1.2e-12 m RMS
                // (measured once, 2026-12-18) in 3 000 steps: the quick set's
                // reference for that model.
                if (!full && m.n == 16 && m.modes == 0) {
                    ref.integrator = "CPodes";
                    ref.accuracy = 1e-12;
                }
                jobs.push_back({"reference_stiffdamp_" + name, "ref", ref, tags});
                for (const char* integ : integrators)
                    for (double acc : accuracies) {
                        HubBeamRun r = slew(m.n, m.modes);
                        r.integrator = integ;
                        r.accuracy = acc;
                        auto t = tags;
                        t["integrator"] = integ;
                        t["accuracy"] = num(acc);
                        t["model_name"] = name;
                        // Quick: 20 000 steps (CPodes needs 400-1 200, RKM on
                        // the n = 16 FE beam over 100 000).
                        if (!full) r.maxSteps = 20000;
                        jobs.push_back({"stiffdamp", name + "_" + integ + "_" + num(acc), r, t});
                    }
            }
        }

        // ---- 3d. Long runs: energy drift, undamped free hub -----------------
        const int periods = full ? 1000 : 100;
        for (const char* integ : {"RungeKuttaMerson", "RungeKutta3", "RungeKuttaFeldberg", "CPodes",
                                  "SemiExplicitEuler2", "Verlet"})
            for (double acc : full ? std::vector<double>{1e-3, 1e-5, 1e-7, 1e-9}
                                   : std::vector<double>{1e-6}) {
                // CCM undamped Example 4.2 beam, reduced to 3 modes so that
                // long runs are affordable; ~1 Hz: 1 s per period.
                HubBeamRun r = example2(false, DeformationModel::CCM, 16, periods * 1.0);
                r.options.modal.enabled = true;
                r.options.modal.numModes = 3;
                r.recordEnergy = true;
                r.integrator = integ;
                r.accuracy = acc;
                r.dtOut = 1.0;
                // Quick: 80 000 steps (RKM takes about 15 000 for 100
                // periods, Verlet 68 000).
                if (!full) r.maxSteps = 80000;
                jobs.push_back({"drift", std::string(integ) + "_" + num(acc), r,
                                {{"integrator", integ}, {"accuracy", num(acc)},
                                 {"periods", std::to_string(periods)}}});
            }

        for (Job& j : jobs)
            if (j.group.rfind("reference_", 0) != 0 && j.key.rfind("rfe_", 0) != 0) {
                j.run.maxWallSeconds = std::min(j.run.maxWallSeconds, budget);
                if (j.run.maxSteps == 0) j.run.maxSteps = stepBudget;
            }
        // Longest first (the references), so that the workers finish together.
        std::stable_partition(jobs.begin(), jobs.end(), [](const Job& j) {
            return j.group.rfind("reference_", 0) == 0;
        });
        // Then the runs allowed the most time.
        std::stable_sort(jobs.begin(), jobs.end(), [](const Job& a, const Job& b) {
            return a.run.maxWallSeconds > b.run.maxWallSeconds;
        });

        // ---- run everything on the worker threads ----------------------------
        // The references are cached (keyed by their inputs and this build);
        // every measured run is run afresh.
        const flexbeam::validation::RunCache cache(out / "cache");
        std::vector<RunResult> results(jobs.size());
        std::vector<char> fromCache(jobs.size(), 0);
        auto runJob = [&](std::size_t j) {
            try {
                bool hit = false;
                results[j] = jobs[j].group.rfind("reference_", 0) == 0
                                 ? cache.simulate(jobs[j].key, jobs[j].run, &hit)
                                 : simulate(jobs[j].key, jobs[j].run);
                fromCache[j] = hit;
            } catch (const std::exception& e) { // a model that cannot be built
                results[j].key = jobs[j].key;
                results[j].failed = true;
                results[j].message = std::string("could not build the model: ") + e.what();
            }
        };
        // The same runs as a flexbeam::Sweep, for shards and their merge: one
        // case per job, its inputs every input of the run, so that the case
        // digest changes with anything that changes a result.
        std::vector<flexbeam::SweepCase> cases;
        for (const Job& j : jobs)
            cases.push_back({j.group + "/" + j.key,
                             {{"group", j.group}, {"key", j.key}, {"run", describe(j.run)}}});
        const flexbeam::Sweep sweep(std::string("performance_") + (full ? "full" : "quick"),
                                    std::move(cases));
        if (shard.count > 1) {
            flexbeam::SweepOptions so;
            so.threads = threads;
            so.shard = shard;
            const flexbeam::SweepResults r = sweep.run(
                [&](const flexbeam::SweepCase& c) {
                    std::size_t j = 0;
                    while (sweep.cases()[j].name != c.name) ++j;
                    runJob(j);
                    return encodeRun(results[j]);
                },
                so);
            const std::filesystem::path file =
                out / ("performance_shard-" + std::to_string(shard.index) + "-of-" +
                       std::to_string(shard.count) + ".json");
            r.writeJson(file.string());
            std::printf("performance: shard %s: %zu of %zu runs (%d failed) in %.1f s -> %s\n",
                        shard.text().c_str(), r.records.size(), jobs.size(), r.failed(),
                        r.wallSeconds, file.string().c_str());
            return 0;
        }
        if (!mergeFiles.empty()) {
            const flexbeam::SweepResults m = flexbeam::Sweep::merge(mergeFiles);
            if (m.caseDigest != sweep.caseDigest() || m.sweep != sweep.name())
                throw std::runtime_error(
                    "the shards are of another study ('" + m.sweep + "') than this program's " +
                    sweep.name() + " (its runs or their inputs differ): run the shards and the "
                    "merge with the same build and the same set (quick or --full)");
            if (m.programDigest != flexbeam::programDigest())
                std::printf("performance: note: the shards were computed by another build of "
                            "this program (same study, same inputs)\n");
            for (std::size_t j = 0; j < jobs.size(); ++j)
                results[j] = decodeRun(m.records[j], jobs[j].key);
            std::printf("performance: merged %d shards: %zu runs (%d failed)\n", m.mergedShards,
                        m.records.size(), m.failed());
        } else {
            std::printf("flexbeam performance study: %zu simulations on %u threads (%s set)\n",
                        jobs.size(), threads, full ? "full" : "quick");
            // Expected cost of a job, for the time-left estimate: its wall budget
            // (or the references' typical share).
            auto cost = [&](std::size_t j) {
                return jobs[j].group.rfind("reference_", 0) == 0
                           ? 60.0
                           : std::min(jobs[j].run.maxWallSeconds, 3.0);
            };
            double totalCost = 0, doneCost = 0;
            for (std::size_t j = 0; j < jobs.size(); ++j) totalCost += cost(j);
            int done = 0;
            const auto wall0 = std::chrono::steady_clock::now();
            flexbeam::parallelFor(jobs.size(), threads, runJob, [&](std::size_t j) {
                doneCost += fromCache[j] ? 0.0 : cost(j);
                if (fromCache[j]) totalCost -= cost(j);
                const double elapsed =
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0)
                        .count();
                std::printf("  [%3d/%zu] %-14s %-28s %7.2f s wall %9ld steps%s  (%s)\n", ++done,
                            jobs.size(), jobs[j].group.c_str(), jobs[j].key.c_str(),
                            results[j].wallSeconds, results[j].steps,
                            results[j].failed     ? "  FAILED"
                            : results[j].diverged ? "  diverged"
                            : fromCache[j]        ? "  cached"
                                                  : "",
                            flexbeam::validation::progressNote(doneCost, totalCost, elapsed)
                                .c_str());
                std::fflush(stdout);
            });
        }

        // ---- Histories: the recorder against stepTo per sample, side by side -
        // Example 4.2 modal k = 1 (20 s, 2000 samples) at the frontier row's
        // accuracy 1e-6 and at 1e-4, and the cheapest frontier row within 1 %
        // RMS of the amplitude, each alone on this thread after the pool,
        // alternating the two routes 7 times: the wall times are medians (this
        // machine's, as loaded as it was), the ratio is of the two routes'
        // smallest CPU times (this thread's own), which a load on the machine
        // hardly moves: the alternation puts both routes in the same stretch
        // of the run and the minimum keeps the least disturbed run of each.
        auto median = [](std::vector<double> v) {
            std::sort(v.begin(), v.end());
            return v[v.size() / 2];
        };
        auto threadCpuSeconds = [] {
            timespec ts{};
            clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
            return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
        };
        struct SideBySide {
            std::string what;
            double recorder = NAN, stepTo = NAN, recorderCpu = NAN, stepToCpu = NAN;
            long recorderSteps = 0, stepToSteps = 0;
        };
        auto sideBySide = [&](const std::string& what, const HubBeamRun& r) {
            std::vector<double> a, b, ca, cb;
            SideBySide out;
            out.what = what;
            for (int rep = 0; rep < 7; ++rep)
                for (bool stepTo : {false, true}) {
                    HubBeamRun x = r;
                    x.stepToEverySample = stepTo;
                    x.maxWallSeconds = std::numeric_limits<double>::infinity();
                    const double cpu0 = threadCpuSeconds();
                    const RunResult res = simulate("histories", x);
                    (stepTo ? cb : ca).push_back(threadCpuSeconds() - cpu0);
                    (stepTo ? b : a).push_back(res.wallSeconds);
                    (stepTo ? out.stepToSteps : out.recorderSteps) = res.steps;
                }
            out.recorder = median(a);
            out.stepTo = median(b);
            out.recorderCpu = *std::min_element(ca.begin(), ca.end());
            out.stepToCpu = *std::min_element(cb.begin(), cb.end());
            std::printf("histories: %s: recorder %.4f s (%ld steps), stepTo per sample %.4f s "
                        "(%ld steps), ratio of the smallest CPU times %.3f\n",
                        what.c_str(), out.recorder, out.recorderSteps, out.stepTo,
                        out.stepToSteps, out.recorderCpu / out.stepToCpu);
            std::fflush(stdout);
            return out;
        };
        std::vector<SideBySide> histories;
        for (double acc : {1e-6, 1e-4}) {
            HubBeamRun r = example2(true, DeformationModel::CCM, 16, 20.0);
            r.accuracy = acc;
            r.options.modal.enabled = true;
            r.options.modal.numModes = 1;
            histories.push_back(sideBySide("modal_k1_acc" + num(acc), r));
        }
        // The cheapest row of Example 4.2's frontier within 1 % RMS.
        std::string best1;
        {
            const RunResult* ref = nullptr;
            for (std::size_t j = 0; j < jobs.size(); ++j)
                if (jobs[j].group == "reference_ex2") ref = &results[j];
            const double amp = maxAbs(ref->series.tip);
            double bestWall = INFINITY;
            std::size_t bestJob = jobs.size();
            for (std::size_t j = 0; j < jobs.size(); ++j) {
                if (jobs[j].group != "frontier_ex2" || results[j].failed || results[j].diverged)
                    continue;
                const double e = rmsTipError(results[j].series, ref->series);
                if (e <= 1e-2 * amp && results[j].wallSeconds < bestWall) {
                    bestWall = results[j].wallSeconds;
                    bestJob = j;
                }
            }
            if (bestJob < jobs.size()) {
                best1 = jobs[bestJob].key;
                histories.push_back(sideBySide("best_1pct " + best1, jobs[bestJob].run));
            }
        }

        // ---- JSON -------------------------------------------------------------
        std::map<std::string, const RunResult*> refs;
        for (std::size_t j = 0; j < jobs.size(); ++j)
            if (jobs[j].group.rfind("reference_", 0) == 0) refs[jobs[j].group] = &results[j];
        using Json = nlohmann::ordered_json;
        Json js;
        js["reference"] = {{"n", refN}, {"accuracy", jsonNum(refAccuracy)}, {"modes", refModes},
                           {"integrator", "RungeKuttaMerson"}};
        js["omega1_rad_s"] = jsonNum(w1);
        Json& hist = js["histories"];
        hist["case"] = "example4.2, 20 s, 2000 samples, each alone after the pool, 7 "
                       "alternating runs: wall times their medians, CPU times their minima";
        hist["best_1pct_variant"] = plain(best1);
        Json& histRuns = hist["runs"] = Json::array();
        for (const SideBySide& h : histories)
            histRuns.push_back({{"what", plain(h.what)},
                                {"recorder_wall_s", jsonNum(h.recorder)},
                                {"recorder_steps", h.recorderSteps},
                                {"stepto_wall_s", jsonNum(h.stepTo)},
                                {"stepto_steps", h.stepToSteps},
                                {"recorder_cpu_s", jsonNum(h.recorderCpu)},
                                {"stepto_cpu_s", jsonNum(h.stepToCpu)}});
        Json& runs = js["runs"] = Json::array();
        for (std::size_t j = 0; j < jobs.size(); ++j) {
            const Job& job = jobs[j];
            const RunResult& r = results[j];
            Json run;
            run["group"] = plain(job.group);
            run["key"] = plain(job.key);
            run["wall_s"] = jsonNum(r.wallSeconds);
            run["steps"] = r.steps;
            run["end_time_s"] = jsonNum(r.series.t.empty() ? NAN : r.series.t.back());
            run["duration_s"] = jsonNum(job.run.duration);
            run["failed"] = r.failed;
            run["diverged"] = r.diverged;
            run["message"] = plain(r.message);
            run["max_abs_tip_m"] = jsonNum(maxAbs(r.series.tip));
            for (const auto& [k, v] : job.tags) run[plain(k)] = plain(v);
            if (job.group.rfind("frontier_ex", 0) == 0 || job.group.rfind("before_ex", 0) == 0) {
                const RunResult* ref = refs.at("reference_ex" + job.group.substr(job.group.size() - 1));
                run["rms_error_m"] =
                    jsonNum(r.failed || r.diverged ? NAN : rmsTipError(r.series, ref->series));
            }
            if (job.group == "stiffdamp") {
                const RunResult* ref = refs.at("reference_stiffdamp_" + job.tags.at("model_name"));
                run["rms_error_m"] =
                    jsonNum(r.failed || r.diverged || ref->failed ? NAN
                                                                  : rmsTipError(r.series, ref->series));
            }
            if (!r.series.energy.empty()) {
                const double E0 = r.series.energy.front();
                double maxDrift = 0;
                for (double e : r.series.energy) maxDrift = std::max(maxDrift, std::abs(e - E0));
                run["rel_drift"] = jsonNum(std::abs(r.series.energy.back() - E0) / E0);
                run["max_rel_drift"] = jsonNum(maxDrift / E0);
            }
            runs.push_back(std::move(run));
        }
        writeJson(out / "performance_runs.json", js);
        std::printf("wrote %s\n", (out / "performance_runs.json").string().c_str());
        return 0;
    } catch (const std::exception& e) {
        std::cerr << "performance: " << e.what() << "\n";
        return 2;
    }
}
