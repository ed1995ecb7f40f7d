// Reproduces section 4 of Yang, Hong & Yu, J. Sound Vib. 266 (2003) 759-774
// with flexbeam: Example 4.1 (hub maneuver, Yigit et al. parameters) and
// Example 4.2 (free vibration, Table 1). Uses the public API only: this is
// also a model of how to embed beams in a Simbody model.
//
// Writes CSV time series and spectra, summary.json and runinfo.json into the
// output folder; make_figures.py turns them into figures and report.md.
// Exit status: 0 if every CCM number is within the tolerance stated in
// checks() below, 1 if one is not, 2 on error.
//
// Usage: paper_validation [--out DIR] [--full] [--threads N]
#include "flexbeam/flexbeam.h"

#include <Simbody.h>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

using flexbeam::Beam;
using flexbeam::BeamOptions;
using flexbeam::BeamSection;
using flexbeam::BeamSubsystem;
using flexbeam::DeformationModel;

#include "PaperExamples.h"

using namespace flexbeam::validation;

namespace {

//------------------------------------------------------------------------------
// Output helpers
//------------------------------------------------------------------------------
void writeSeries(const std::filesystem::path& file, const Series& s) {
    std::ofstream f(file);
    f << "t_s,tip_deflection_m,hub_rate_rad_s\n";
    f.precision(10);
    for (std::size_t k = 0; k < s.t.size(); ++k)
        f << s.t[k] << "," << s.tip[k] << "," << s.rate[k] << "\n";
}

void writeSpectrum(const std::filesystem::path& file,
                   const std::vector<std::pair<double, double>>& spec) {
    std::ofstream f(file);
    f << "f_hz,amplitude_m\n";
    f.precision(10);
    for (const auto& [fr, a] : spec) f << fr << "," << a << "\n";
}


const char* modelName(DeformationModel m) { return m == DeformationModel::CCM ? "ccm" : "tlm"; }

} // namespace

int main(int argc, char** argv) {
    try {
        const CommandLine cl = parseCommandLine(argc, argv);
        if (!cl.ok) {
            std::cerr << "usage: paper_validation [--out DIR] [--full] [--threads N]\n";
            return 2;
        }
        const std::filesystem::path out = cl.out;
        const bool full = cl.full;
        const unsigned threads = cl.threads;
        std::filesystem::create_directories(out / "data");
        // The quick set keeps the headline mesh and a coarse one; --full adds
        // n = 8 and 32 for the convergence table.
        const std::vector<int> meshes = full ? std::vector<int>{4, 8, 16, 32}
                                             : std::vector<int>{4, 16};
        const int headline = 16; // mesh of the numbers set beside the paper's
        const double duration2 = 20.0;

        // The job list.
        struct Job {
            std::string key;
            HubBeamRun run;
        };
        std::vector<Job> jobs;
        // The quick set runs the headline mesh reduced to its lowest
        // kQuickModes clamped modes: an n = 16 FE run's explicit steps are
        // bounded by the mesh's highest frequencies (15-30 s each). The
        // reduced run reproduces the FE tip history to 6e-7 of its amplitude
        // (RMS; the full set runs both and reports the difference as
        // "quick_substitution_max_rel_rms"). The modal-reduction rows are
        // measured against the FE runs in the full set and against these
        // substitutes in the quick set (the report says what that changes).
        const int kQuickModes = 12;
        std::vector<std::pair<std::string, std::string>> substitutions; // FE key, reduced key
        auto addMeshRun = [&](const std::string& key, HubBeamRun r, int n) {
            if (n != headline) {
                jobs.push_back({key, r});
                return;
            }
            HubBeamRun reduced = r;
            reduced.options.modal.enabled = true;
            reduced.options.modal.numModes = kQuickModes;
            if (full) { // both: the FE run and the quick set's substitute
                jobs.push_back({key, r});
                jobs.push_back({key + "_modal" + std::to_string(kQuickModes), reduced});
                substitutions.emplace_back(key, jobs.back().key);
            } else
                jobs.push_back({key, reduced});
        };
        for (int n : meshes) {
            for (double mt : {0.0, 0.015})
                for (DeformationModel m : {DeformationModel::CCM, DeformationModel::TLM}) {
                    std::ostringstream k;
                    k << "ex1_mt" << (mt > 0 ? "0.015" : "0") << "_" << modelName(m) << "_n" << n;
                    addMeshRun(k.str(), example1(mt, m, n), n);
                }
            for (bool damped : {true, false})
                for (DeformationModel m : {DeformationModel::CCM, DeformationModel::TLM}) {
                    std::ostringstream k;
                    k << "ex2_" << modelName(m) << "_" << (damped ? "damped" : "undamped") << "_n"
                      << n;
                    addMeshRun(k.str(), example2(damped, m, n, duration2), n);
                }
        }
        // Modal reduction (issue 4): Example 4.1 with the tip mass as the
        // paper's Fig. 5 (non-rotating clamped-mass modes), and Example 4.2
        // (CCM, damped) with non-rotating and spinning (3.473 rad/s) bases,
        // all from the n = 16 FE beam.
        for (int k : {1, 2, 3, 5}) {
            HubBeamRun r = example1(0.015, DeformationModel::CCM, headline);
            r.options.modal.enabled = true;
            r.options.modal.numModes = k;
            jobs.push_back({"ex1_modal_k" + std::to_string(k), r});
        }
        for (int k : {1, 2, 3, 5, 8}) {
            HubBeamRun r = example2(true, DeformationModel::CCM, headline, duration2);
            r.options.modal.enabled = true;
            r.options.modal.numModes = k;
            jobs.push_back({"ex2_modal_k" + std::to_string(k), r});
            r.options.modal.spinRate = 3.473;
            r.options.modal.spinRadius = 0.121;
            jobs.push_back({"ex2_modalspin_k" + std::to_string(k), r});
        }
        // Diagnostic: does modelling the axial DOFs (EA of Table 1) change the
        // damped TLM? (n = 4: the axial modes make this run expensive, 30 s:
        // full set only.)
        if (full) {
            HubBeamRun r = example2(true, DeformationModel::TLM, 4, duration2);
            r.options.axialDofs = true;
            jobs.push_back({"ex2_tlm_damped_axial_n4", r});
        }
        // Longest first, so that the two workers finish together.
        auto cost = [](const Job& j) {
            const double n = j.run.options.modal.enabled ? 1 : j.run.options.numElements;
            const double axial = j.run.options.axialDofs ? 16 : 1; // measured, roughly
            return axial * n * n * j.run.duration / (j.run.options.length * j.run.options.length);
        };
        std::stable_sort(jobs.begin(), jobs.end(),
                         [&](const Job& a, const Job& b) { return cost(a) > cost(b); });
        double totalCost = 0, doneCost = 0;
        for (const Job& job : jobs) totalCost += cost(job);

        std::printf("flexbeam paper validation: %zu simulations on %u threads (%s set; results "
                    "cached in %s)\n",
                    jobs.size(), threads, full ? "full" : "quick", (out / "cache").c_str());
        const flexbeam::validation::RunCache cache(out / "cache");
        std::map<std::string, RunResult> results;
        std::vector<RunResult> done(jobs.size());
        std::vector<char> fromCache(jobs.size(), 0);
        int finished = 0;
        const auto wall0 = std::chrono::steady_clock::now();
        flexbeam::parallelFor(
            jobs.size(), threads,
            [&](std::size_t j) {
                bool hit = false;
                try {
                    done[j] = cache.simulate(jobs[j].key, jobs[j].run, &hit);
                } catch (const std::exception& e) {
                    done[j].key = jobs[j].key;
                    done[j].failed = true;
                    done[j].message = e.what();
                }
                fromCache[j] = hit;
            },
            [&](std::size_t j) {
                const RunResult& r = done[j];
                if (fromCache[j])
                    totalCost -= cost(jobs[j]); // took no time
                else
                    doneCost += cost(jobs[j]);
                const double elapsed =
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0)
                        .count();
                std::printf("  [%2d/%zu] %-26s %7.1f s wall, %8ld steps%s%s  (%s)\n",
                            ++finished, jobs.size(), r.key.c_str(), r.wallSeconds, r.steps,
                            r.diverged ? "  (diverged)" : "", fromCache[j] ? "  (cached)" : "",
                            flexbeam::validation::progressNote(doneCost, totalCost, elapsed).c_str());
                std::fflush(stdout);
            });
        for (RunResult& r : done) results[r.key] = std::move(r);
        const double wallTotal =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();

        for (const auto& [key, r] : results)
            if (r.failed)
                throw std::runtime_error("simulation " + key + " failed: " + r.message);
        for (const auto& [key, r] : results) writeSeries(out / "data" / (key + ".csv"), r.series);

        // Clamped-free natural frequencies with the tip mass (Example 4.2's
        // beam), Hz. The third-mode band lies between the geometric means of
        // modes 2/3 and 3/4.
        std::map<int, double> clamped;
        std::map<int, std::pair<double, double>> band3;
        for (int n : meshes) {
            const HubBeamRun r = example2(false, DeformationModel::CCM, n, 1.0);
            const Eigen::VectorXd w =
                flexbeam::BeamModel(r.section, r.options).naturalFrequencies() / (2 * M_PI);
            clamped[n] = w[0];
            band3[n] = {std::sqrt(w[1] * w[2]), w.size() > 3 ? std::sqrt(w[2] * w[3]) : 2 * w[2]};
        }

        // Example 4.2 metrics per run and mesh. Spectra over the whole 20 s
        // record (resolution 1/20 s = 0.05 Hz; the grid is 0.002 Hz and the
        // peak is refined by a parabola).
        struct Ex2 {
            double f1 = NAN, f1zc = NAN, maxTip = NAN, f3 = NAN, a3 = NAN, a1 = NAN;
            double minRate = NAN, maxRate = NAN, divergedAt = NAN;
            bool bounded = true;
        };
        std::map<std::string, std::map<int, Ex2>> ex2;
        for (int n : meshes)
            for (const char* c : {"ccm_damped", "ccm_undamped", "tlm_damped", "tlm_undamped"}) {
                const RunResult& r = results.at(std::string("ex2_") + c + "_n" + std::to_string(n));
                Ex2 e;
                e.maxTip = maxAbs(r.series.tip);
                e.bounded = !r.diverged;
                e.minRate = *std::min_element(r.series.rate.begin(), r.series.rate.end());
                e.maxRate = *std::max_element(r.series.rate.begin(), r.series.rate.end());
                if (r.diverged) e.divergedAt = r.series.t.back();
                if (!r.diverged) {
                    const auto spec = amplitudeSpectrum(r.series.t, r.series.tip, 0, 20, 0.002);
                    const auto p1 = spectralPeak(spec, 0.2, 3.0);
                    const auto p3 = spectralPeak(spec, band3[n].first, band3[n].second);
                    e.f1 = p1.first;
                    e.a1 = p1.second;
                    e.f3 = p3.first;
                    e.a3 = p3.second;
                    e.f1zc = zeroCrossingFrequency(r.series, 0);
                    if (n == headline) writeSpectrum(out / "data" / (std::string("ex2_") + c +
                                                                      "_spectrum.csv"),
                                                     spec);
                }
                ex2[c][n] = e;
            }

        // Example 4.1 metrics: extreme tip deflections, peak hub rate, and the
        // residual vibration frequency after the maneuver (t > t3 = 0.15 s).
        struct Ex1 {
            double tipMin, tipMax, peakRate, fResidual, tipMaxFirstPulse;
        };
        std::map<std::string, std::map<int, Ex1>> ex1;
        for (int n : meshes)
            for (const char* mt : {"mt0", "mt0.015"})
                for (const char* m : {"ccm", "tlm"}) {
                    const RunResult& r =
                        results.at(std::string("ex1_") + mt + "_" + m + "_n" + std::to_string(n));
                    Ex1 e;
                    e.tipMin = *std::min_element(r.series.tip.begin(), r.series.tip.end());
                    e.tipMax = *std::max_element(r.series.tip.begin(), r.series.tip.end());
                    e.peakRate = maxAbs(r.series.rate);
                    const auto spec = amplitudeSpectrum(r.series.t, r.series.tip, 0.15, 100, 0.05);
                    e.fResidual = spectralPeak(spec, 2, 100).first;
                    e.tipMaxFirstPulse = 0;
                    for (std::size_t k = 0; k < r.series.t.size(); ++k)
                        if (r.series.t[k] <= 0.5)
                            e.tipMaxFirstPulse =
                                std::max(e.tipMaxFirstPulse, std::abs(r.series.tip[k]));
                    ex1[std::string(mt) + "/" + m][n] = e;
                }
        // CCM - TLM difference of the Example 4.1 tip histories (headline mesh).
        std::map<std::string, double> ex1Diff;
        for (const char* mt : {"mt0", "mt0.015"}) {
            const auto& a = results.at(std::string("ex1_") + mt + "_ccm_n" + std::to_string(headline));
            const auto& b = results.at(std::string("ex1_") + mt + "_tlm_n" + std::to_string(headline));
            double d = 0;
            for (std::size_t k = 0; k < a.series.tip.size() && k < b.series.tip.size(); ++k)
                d = std::max(d, std::abs(a.series.tip[k] - b.series.tip[k]));
            ex1Diff[mt] = d / maxAbs(a.series.tip);
        }

        // Modal reduction metrics against the FE beam (n = headline).
        const std::string feKey1 = "ex1_mt0.015_ccm_n" + std::to_string(headline);
        const std::string feKey2 = "ex2_ccm_damped_n" + std::to_string(headline);
        auto residualFrequency = [&](const Series& s) {
            return spectralPeak(amplitudeSpectrum(s.t, s.tip, 0.15, 100, 0.05), 2, 100).first;
        };
        using Json = nlohmann::ordered_json;
        Json modal, modal2;
        for (int k : {1, 2, 3, 5}) {
            const RunResult& r = results.at("ex1_modal_k" + std::to_string(k));
            Json& m = modal["k" + std::to_string(k)];
            m["f_hz"] = jsonNum(residualFrequency(r.series));
            m["tip_rms_error_m"] = jsonNum(rmsTipError(r.series, results.at(feKey1).series));
            m["wall_s"] = jsonNum(r.wallSeconds);
            m["steps"] = r.steps;
        }
        const HubBeamRun ex1Beam = example1(0.015, DeformationModel::CCM, headline);
        const double clamped1 =
            flexbeam::BeamModel(ex1Beam.section, ex1Beam.options).naturalFrequencies()[0] /
            (2 * M_PI);
        // What the rows are measured against: the FE run (full set) or the
        // quick set's substitute for it.
        const std::string reference =
            full ? "FE" : "FE reduced to " + std::to_string(kQuickModes) + " modes";
        {
            Json& m = modal["fem"];
            m["reference"] = reference;
            m["f_hz"] = jsonNum(residualFrequency(results.at(feKey1).series));
            m["clamped_f1_hz"] = jsonNum(clamped1);
            m["n"] = headline;
            m["wall_s"] = jsonNum(results.at(feKey1).wallSeconds);
            m["steps"] = results.at(feKey1).steps;
        }
        for (const char* basis : {"modal", "modalspin"}) {
            Json& b = modal2[std::string(basis) == "modal" ? "nonrotating" : "spinning"];
            for (int k : {1, 2, 3, 5, 8}) {
                const RunResult& r = results.at(std::string("ex2_") + basis + "_k" + std::to_string(k));
                Json& m = b["k" + std::to_string(k)];
                m["tip_rms_error_m"] = jsonNum(rmsTipError(r.series, results.at(feKey2).series));
                m["wall_s"] = jsonNum(r.wallSeconds);
                m["steps"] = r.steps;
            }
        }
        {
            Json& m = modal2["fem"];
            m["reference"] = reference;
            m["n"] = headline;
            m["wall_s"] = jsonNum(results.at(feKey2).wallSeconds);
            m["steps"] = results.at(feKey2).steps;
        }

        // summary.json
        {
            const Ex2 &cd = ex2["ccm_damped"][headline], &cu = ex2["ccm_undamped"][headline],
                      &td = ex2["tlm_damped"][headline], &tu = ex2["tlm_undamped"][headline];
            Json j;
            j["mesh_elements"] = headline;
            Json& e2 = j["example2"];
            e2["clamped_f1_hz"] = jsonNum(clamped[headline]);
            e2["ccm_damped"] = {{"f1_hz", jsonNum(cd.f1)}, {"max_abs_tip_m", jsonNum(cd.maxTip)},
                                {"f3_hz", jsonNum(cd.f3)}, {"a3_over_a1", jsonNum(cd.a3 / cd.a1)}};
            e2["ccm_undamped"] = {{"f1_hz", jsonNum(cu.f1)}, {"max_abs_tip_m", jsonNum(cu.maxTip)}};
            e2["tlm_damped"] = {{"f1_hz", jsonNum(td.f1)}, {"max_abs_tip_m", jsonNum(td.maxTip)}};
            if (results.count("ex2_tlm_damped_axial_n4"))
                e2["tlm_damped_axial_dofs_n4"]["max_abs_tip_m"] =
                    jsonNum(maxAbs(results.at("ex2_tlm_damped_axial_n4").series.tip));
            e2["tlm_undamped"] = {{"bounded", tu.bounded}, {"max_abs_tip_m", jsonNum(tu.maxTip)},
                                  {"diverged_at_s", jsonNum(tu.divergedAt)}};
            Json& conv = e2["convergence"];
            for (const auto& [c, byN] : ex2) {
                Json& byMesh = conv[c] = Json::object();
                for (const auto& [n, e] : byN)
                    byMesh["n" + std::to_string(n)] = {
                        {"f1_hz", jsonNum(e.f1)},
                        {"f1_zero_crossing_hz", jsonNum(e.f1zc)},
                        {"max_abs_tip_m", jsonNum(e.maxTip)},
                        {"f3_hz", jsonNum(e.f3)},
                        {"bounded", e.bounded},
                        {"diverged_at_s", jsonNum(e.divergedAt)},
                        {"min_hub_rate_rad_s", jsonNum(e.minRate)},
                        {"max_hub_rate_rad_s", jsonNum(e.maxRate)}};
            }
            Json& cl = conv["clamped_f1_hz"] = Json::object();
            for (const auto& [n, f] : clamped) cl["n" + std::to_string(n)] = jsonNum(f);
            Json& e1 = j["example1"];
            for (const char* mt : {"mt0", "mt0.015"}) {
                Json& byMass = e1[mt];
                for (const char* m : {"ccm", "tlm"}) {
                    const Ex1& e = ex1[std::string(mt) + "/" + m][headline];
                    Json& me = byMass[m];
                    me["tip_min_m"] = jsonNum(e.tipMin);
                    me["tip_max_m"] = jsonNum(e.tipMax);
                    me["peak_hub_rate_rad_s"] = jsonNum(e.peakRate);
                    me["residual_f_hz"] = jsonNum(e.fResidual);
                    me["max_abs_tip_first_0.5s_m"] = jsonNum(e.tipMaxFirstPulse);
                    Json& mc = me["convergence"] = Json::object();
                    for (const auto& [n, en] : ex1[std::string(mt) + "/" + m])
                        mc["n" + std::to_string(n)] = {
                            {"tip_min_m", jsonNum(en.tipMin)},
                            {"tip_max_m", jsonNum(en.tipMax)},
                            {"peak_hub_rate_rad_s", jsonNum(en.peakRate)},
                            {"residual_f_hz", jsonNum(en.fResidual)}};
                }
                byMass["ccm_tlm_max_tip_difference_relative"] = jsonNum(ex1Diff[mt]);
            }
            j["modal"] = std::move(modal);
            j["modal_example2"] = std::move(modal2);
            writeJson(out / "summary.json", j);
        }
        // runinfo.json: how the numbers were obtained.
        {
            Json j;
            j["integrator"] = "RungeKuttaMerson";
            j["accuracy_example1"] = 1e-6;
            j["accuracy_example2"] = 1e-5;
            j["interpolation"] = false;
            j["example1_duration_s"] = 1.0;
            j["example1_dt_out_s"] = 0.001;
            j["example2_duration_s"] = jsonNum(duration2);
            j["example2_dt_out_s"] = 0.01;
            j["spectrum"] = "Hann window, mean removed, direct DFT on a 0.002 Hz grid, parabolic "
                            "peak refinement";
            j["headline_mesh"] = headline;
            j["meshes"] = meshes;
            j["quick_substitute_modes"] = kQuickModes;
            j["quick_reduced_modes"] = full ? 0 : kQuickModes;
            Json& reducedRuns = j["quick_reduced_runs"] = Json::array();
            for (const Job& job : jobs)
                if (!full && job.run.options.modal.enabled &&
                    job.run.options.numElements == headline &&
                    job.key.find("modal") == std::string::npos)
                    reducedRuns.push_back(job.key);
            // The full set measures what the quick set's substitution changes:
            // RMS of the tip-history difference over the FE run's amplitude.
            if (!substitutions.empty()) {
                double worst = 0;
                for (const auto& [feKey, redKey] : substitutions) {
                    const auto& a = results.at(feKey).series.tip;
                    const auto& b = results.at(redKey).series.tip;
                    double s = 0;
                    const std::size_t m = std::min(a.size(), b.size());
                    for (std::size_t i = 0; i < m; ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
                    worst = std::max(worst, std::sqrt(s / double(m)) / maxAbs(a));
                }
                j["quick_substitution_max_rel_rms"] = jsonNum(worst);
                std::printf("quick set substitution (n = %d reduced to %d modes): tip history "
                            "differs from the FE run by at most %.2e of its amplitude (RMS)\n",
                            headline, kQuickModes, worst);
            }
            j["wall_seconds"] = jsonNum(wallTotal);
            j["threads"] = threads;
            std::string msg = results.at("ex2_tlm_undamped_n" + std::to_string(headline)).message;
            std::replace(msg.begin(), msg.end(), '"', '\''); // ' for ", as the file always had it
            j["tlm_undamped_message"] = msg;
            writeJson(out / "runinfo.json", j);
        }

        // Checks against the paper, tolerances fixed before looking at results:
        //  - clamped fundamental 0.548 Hz: +-0.001 Hz (the paper's rounding,
        //    0.0005 Hz, doubled);
        //  - CCM fundamentals 0.879 / 0.988 Hz: +-0.05 Hz, the resolution
        //    1/T of a 20 s record (the paper states neither record length nor
        //    FFT resolution);
        //  - CCM damped maximum tip deflection = initial 0.229 m: +-1 %.
        struct Check {
            std::string what;
            double ours, paper, tol;
        };
        const std::vector<Check> checks = {
            {"clamped-free f1 with tip mass [Hz]", clamped[headline], 0.548, 0.001},
            {"CCM damped f1 [Hz]", ex2["ccm_damped"][headline].f1, 0.879, 0.05},
            {"CCM undamped f1 [Hz]", ex2["ccm_undamped"][headline].f1, 0.988, 0.05},
            {"CCM damped max |tip| [m]", ex2["ccm_damped"][headline].maxTip, 0.229, 0.00229},
        };
        bool ok = true;
        std::printf("\nExample 4.2 (n = %d, 20 s, RKM accuracy 1e-5):\n", headline);
        std::printf("  %-36s %10s %10s %10s  %s\n", "quantity", "flexbeam", "paper", "tol", "");
        for (const Check& c : checks) {
            const bool pass = std::isfinite(c.ours) && std::abs(c.ours - c.paper) <= c.tol;
            ok = ok && pass;
            std::printf("  %-36s %10.4f %10.4f %10.4f  %s\n", c.what.c_str(), c.ours, c.paper,
                        c.tol, pass ? "ok" : "OUTSIDE");
        }
        const Ex2 &td = ex2["tlm_damped"][headline], &tu = ex2["tlm_undamped"][headline];
        std::printf("  %-36s %10.4f %10.4f %10s  (not checked: TLM)\n", "TLM damped f1 [Hz]",
                    td.f1, 0.730, "-");
        std::printf("  %-36s %10.4f %10.4f %10s  (not checked: TLM)\n",
                    "TLM damped max |tip| [m]", td.maxTip, 1.26, "-");
        std::printf("  %-36s %10s %10s %10s  %s\n", "TLM undamped", tu.bounded ? "bounded" : "diverges",
                    "unstable", "-", tu.bounded ? "" : ("at t = " + num(tu.divergedAt) + " s").c_str());
        std::printf("  %-36s %10.4f %10.2f %10s  (a3/a1 = %.3g)\n", "CCM damped 3rd-mode f [Hz]",
                    ex2["ccm_damped"][headline].f3, 10.16, "-",
                    ex2["ccm_damped"][headline].a3 / ex2["ccm_damped"][headline].a1);
        std::printf("\nExample 4.1 (n = %d, 1 s): CCM-TLM max tip difference %.2f%% (m_t = 0), "
                    "%.2f%% (m_t = 0.015 kg)\n",
                    headline, 100 * ex1Diff["mt0"], 100 * ex1Diff["mt0.015"]);
        std::printf("  residual frequency after the maneuver: %.2f Hz (m_t = 0), %.2f Hz "
                    "(m_t = 0.015 kg)\n",
                    ex1["mt0/ccm"][headline].fResidual, ex1["mt0.015/ccm"][headline].fResidual);
        std::printf("  max |tip| in 0-0.5 s: %.4f m (m_t = 0), %.4f m (m_t = 0.015 kg)\n",
                    ex1["mt0/ccm"][headline].tipMaxFirstPulse,
                    ex1["mt0.015/ccm"][headline].tipMaxFirstPulse);
        std::printf("\nModal reduction, Example 4.1 (m_t = 0.015 kg), residual frequency: FE n = %d "
                    "%.2f Hz;",
                    headline, residualFrequency(results.at(feKey1).series));
        for (int k : {1, 2, 3, 5})
            std::printf(" k=%d %.2f Hz", k,
                        residualFrequency(results.at("ex1_modal_k" + std::to_string(k)).series));
        std::printf("\nModal reduction, Example 4.2 (CCM damped), tip RMS error / wall: %s %.1f s;",
                    reference.c_str(), results.at(feKey2).wallSeconds);
        for (int k : {1, 2, 3, 5, 8}) {
            const RunResult& r = results.at("ex2_modal_k" + std::to_string(k));
            std::printf(" k=%d %.1e m / %.2f s", k, rmsTipError(r.series, results.at(feKey2).series),
                        r.wallSeconds);
        }
        std::printf("\n\n%zu simulations in %.1f s wall. Results in %s\n", jobs.size(), wallTotal,
                    out.string().c_str());
        return ok ? 0 : 1;
    } catch (const std::exception& e) {
        std::cerr << "paper_validation: " << e.what() << "\n";
        return 2;
    }
}
