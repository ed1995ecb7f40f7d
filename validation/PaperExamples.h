#ifndef FLEXBEAM_VALIDATION_PAPER_EXAMPLES_H
#define FLEXBEAM_VALIDATION_PAPER_EXAMPLES_H
// The paper's two examples as Simbody models, the simulation driver and the
// signal analysis shared by paper_validation and performance. Public API only.

#include "RigidFiniteElements.h"
#include "flexbeam/flexbeam.h"

#include <Simbody.h>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <complex>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace flexbeam::validation {

//------------------------------------------------------------------------------
// Time series and their analysis
//------------------------------------------------------------------------------
struct Series {
    std::vector<double> t, tip, rate, energy;
};

struct RunResult {
    std::string key;
    Series series;
    bool diverged = false; // stopped by the divergence event
    bool failed = false;   // the integrator failed
    std::string message;
    double wallSeconds = 0;
    long steps = 0;
};

// Amplitude spectrum |X(f)| of x (mean removed, Hann window, amplitude
// normalized so that a sinusoid of amplitude a reads a) on a uniform grid.
inline std::vector<std::pair<double, double>> amplitudeSpectrum(const std::vector<double>& t,
                                                         const std::vector<double>& x,
                                                         double t0, double fMax, double df) {
    std::vector<double> tt, xx;
    for (std::size_t k = 0; k < t.size(); ++k)
        if (t[k] >= t0) {
            tt.push_back(t[k]);
            xx.push_back(x[k]);
        }
    const std::size_t n = xx.size();
    double mean = 0;
    for (double v : xx) mean += v;
    mean /= double(n);
    double wsum = 0;
    std::vector<double> w(n);
    for (std::size_t k = 0; k < n; ++k) {
        w[k] = 0.5 - 0.5 * std::cos(2 * M_PI * double(k) / double(n - 1));
        wsum += w[k];
    }
    std::vector<std::pair<double, double>> spec;
    for (double f = df; f <= fMax + 1e-12; f += df) {
        std::complex<double> s = 0;
        for (std::size_t k = 0; k < n; ++k)
            s += w[k] * (xx[k] - mean) * std::polar(1.0, -2 * M_PI * f * (tt[k] - tt[0]));
        spec.emplace_back(f, 2 * std::abs(s) / wsum);
    }
    return spec;
}

// Peak of a spectrum within [f0, f1], refined by a parabola through the
// three grid points around the maximum. Returns (frequency, amplitude).
inline std::pair<double, double> spectralPeak(const std::vector<std::pair<double, double>>& spec,
                                       double f0, double f1) {
    std::size_t best = 0;
    double a = -1;
    for (std::size_t k = 0; k < spec.size(); ++k)
        if (spec[k].first >= f0 && spec[k].first <= f1 && spec[k].second > a) {
            a = spec[k].second;
            best = k;
        }
    if (best == 0 || best + 1 >= spec.size()) return spec[best];
    const double ym = spec[best - 1].second, y0 = spec[best].second, yp = spec[best + 1].second;
    const double denom = ym - 2 * y0 + yp;
    const double shift = denom != 0 ? 0.5 * (ym - yp) / denom : 0;
    const double df = spec[best + 1].first - spec[best].first;
    return {spec[best].first + shift * df, y0 - 0.25 * (ym - yp) * shift};
}

// Mean frequency from the zero crossings of (x - mean) after t0, Hz.
inline double zeroCrossingFrequency(const Series& s, double t0) {
    std::vector<double> crossings;
    double mean = 0;
    int count = 0;
    for (std::size_t k = 0; k < s.t.size(); ++k)
        if (s.t[k] >= t0) {
            mean += s.tip[k];
            ++count;
        }
    mean /= std::max(count, 1);
    for (std::size_t k = 1; k < s.t.size(); ++k) {
        if (s.t[k - 1] < t0) continue;
        const double a = s.tip[k - 1] - mean, b = s.tip[k] - mean;
        if ((a < 0) != (b < 0))
            crossings.push_back(s.t[k - 1] + (s.t[k] - s.t[k - 1]) * a / (a - b));
    }
    if (crossings.size() < 3) return std::nan("");
    return 0.5 * double(crossings.size() - 1) / (crossings.back() - crossings.front());
}

// Command line shared by the validation programs: [--out DIR] [--full] [--threads N].
struct CommandLine {
    std::string out = "build/validation";
    bool full = false;
    unsigned threads = 2;
    bool ok = true;
};
inline CommandLine parseCommandLine(int argc, char** argv) {
    CommandLine c;
    c.threads = std::max(1u, std::min(2u, std::thread::hardware_concurrency()));
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--out" && i + 1 < argc)
            c.out = argv[++i];
        else if (a == "--full")
            c.full = true;
        else if (a == "--threads" && i + 1 < argc)
            c.threads = unsigned(std::max(1, std::atoi(argv[++i])));
        else
            c.ok = false;
    }
    return c;
}

// RMS over time of the tip-deflection difference of two series, m.
// Only samples at the same time count (a series that ends early, or one
// with an extra sample, is not compared out of step).
inline double rmsTipError(const Series& a, const Series& ref) {
    const std::size_t n = std::min(a.tip.size(), ref.tip.size());
    double s2 = 0;
    std::size_t used = 0;
    for (std::size_t k = 0; k < n; ++k) {
        if (std::abs(a.t[k] - ref.t[k]) > 1e-9 * std::max(1.0, std::abs(ref.t[k]))) continue;
        s2 += std::pow(a.tip[k] - ref.tip[k], 2);
        ++used;
    }
    return used ? std::sqrt(s2 / double(used)) : NAN;
}

// A number for JSON: 6 significant digits, null if not finite.
inline std::string num(double v) {
    if (!std::isfinite(v)) return "null";
    std::ostringstream os;
    os.precision(6);
    os << v;
    return os.str();
}

inline double maxAbs(const std::vector<double>& v) {
    double m = 0;
    for (double x : v) m = std::max(m, std::abs(x));
    return m;
}

//------------------------------------------------------------------------------
// The two examples as Simbody models
//------------------------------------------------------------------------------

// Hub torque tau(t) on the hub's pin (rest-to-rest pulse of Example 4.1).
class HubTorque : public SimTK::Force::Custom::Implementation {
public:
    HubTorque(const SimTK::MobilizedBody& hub, std::function<double(double)> tau)
        : hub_(hub), tau_(std::move(tau)) {}
    void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>&,
                   SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector& mobilityForces) const override {
        hub_.applyOneMobilityForce(s, 0, tau_(s.getTime()), mobilityForces);
    }
    SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }

private:
    SimTK::MobilizedBody hub_;
    std::function<double(double)> tau_;
};

struct HubBeamRun {
    double hubInertia, rA, rate0, tip0;
    BeamSection section;
    BeamOptions options;
    std::function<double(double)> torque; // may be empty
    std::vector<double> breakTimes;       // torque discontinuities
    double duration, dtOut, accuracy;
    /** Simbody integrator: RungeKuttaMerson, RungeKutta3, RungeKuttaFeldberg,
    CPodes, SemiExplicitEuler2 or Verlet. */
    std::string integrator = "RungeKuttaMerson";
    /** > 0: instead of a flexbeam beam, the model a Simbody user would build
    without flexbeam: this many rigid segments joined by pins with rotational
    springs EI/l, lumped masses, tip mass on the last one. */
    int chainSegments = 0;
    /** With chainSegments: Wittbrodt's rigid-finite-element chain
    (RigidFiniteElements.h: springs EI/l at the segment centres, half pieces
    at both ends, second order in 1/m) instead of the first-order chain with
    a hinge at the start of every segment. */
    bool rfeChain = false;
    /** Finite: the hub is driven at this constant rate (Motion::Steady). */
    double prescribedRate = std::nan("");
    /** Record the total energy (rigid + beam kinetic, potential). */
    bool recordEnergy = false;
    /** Give up (reported as a failure) after this much wall time, s. */
    double maxWallSeconds = std::numeric_limits<double>::infinity();
    /** Called at every recorded output (flexbeam beam only) with the state
    realized to Stage::Acceleration, the beam and the hub. */
    std::function<void(const SimTK::State&, const Beam&, const SimTK::MobilizedBody&)> observe;
};

inline std::unique_ptr<SimTK::Integrator> makeIntegrator(const std::string& name,
                                                         SimTK::MultibodySystem& system) {
    if (name == "RungeKuttaMerson") return std::make_unique<SimTK::RungeKuttaMersonIntegrator>(system);
    if (name == "RungeKutta3") return std::make_unique<SimTK::RungeKutta3Integrator>(system);
    if (name == "RungeKuttaFeldberg")
        return std::make_unique<SimTK::RungeKuttaFeldbergIntegrator>(system);
    if (name == "CPodes") return std::make_unique<SimTK::CPodesIntegrator>(system);
    if (name == "SemiExplicitEuler2")
        return std::make_unique<SimTK::SemiExplicitEuler2Integrator>(system);
    if (name == "Verlet") return std::make_unique<SimTK::VerletIntegrator>(system);
    throw std::invalid_argument("unknown integrator '" + name + "'");
}

// The rigid-segment chain's damping: linear drag -beta1 l v on each segment's
// centre and mass-proportional damping -b1 m v_rel relative to the hub frame,
// the lumped counterparts of the beam's beta1 and b1 (segment i of length
// lengths[i] starts at its body origin and runs along its x).
class ChainDamping : public SimTK::Force::Custom::Implementation {
public:
    ChainDamping(const SimTK::MobilizedBody& hub, std::vector<SimTK::MobilizedBody> segments,
                 std::vector<double> lengths, double rho, double b1, double beta1)
        : hub_(hub), segments_(std::move(segments)), lengths_(std::move(lengths)), rho_(rho),
          b1_(b1), beta1_(beta1) {}
    void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                   SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const override {
        for (std::size_t i = 0; i < segments_.size(); ++i) {
            const SimTK::MobilizedBody& seg = segments_[i];
            const double l = lengths_[i];
            const SimTK::Vec3 c(l / 2, 0, 0);
            const SimTK::Vec3 p = seg.findStationLocationInGround(s, c);
            const SimTK::Vec3 v = seg.findStationVelocityInGround(s, c);
            const SimTK::Vec3 vHub =
                hub_.findStationVelocityInGround(s, hub_.findStationAtGroundPoint(s, p));
            seg.applyForceToBodyPoint(s, c, -beta1_ * l * v - b1_ * rho_ * l * (v - vHub),
                                      bodyForces);
        }
    }
    SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }

private:
    SimTK::MobilizedBody hub_;
    std::vector<SimTK::MobilizedBody> segments_;
    std::vector<double> lengths_;
    double rho_, b1_, beta1_;
};

inline RunResult simulate(const std::string& key, const HubBeamRun& r) {
    const auto wall0 = std::chrono::steady_clock::now();
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter(system);
    SimTK::GeneralForceSubsystem forces(system);
    BeamSubsystem beams(system); // last force subsystem
    // The hub: a rigid body on a pin about Ground's z axis with inertia J_H
    // (its mass and in-plane inertias play no role for a fixed pin).
    const SimTK::Body::Rigid hubBody(SimTK::MassProperties(
        1.0, SimTK::Vec3(0), SimTK::Inertia(r.hubInertia, r.hubInertia, r.hubInertia)));
    SimTK::MobilizedBody::Pin hub(matter.Ground(), SimTK::Transform(), hubBody,
                                  SimTK::Transform());
    if (r.torque) SimTK::Force::Custom(forces, new HubTorque(hub, r.torque));
    if (std::isfinite(r.prescribedRate)) SimTK::Motion::Steady(hub, r.prescribedRate);

    std::unique_ptr<Beam> beam;
    std::vector<SimTK::MobilizedBody::Pin> chain;
    double tipOffset = 0;            // the tip on the last chain body, along its x
    std::vector<double> springAt;    // chain: station of each spring along the beam
    const double L = r.options.length, rho = r.section.massPerLength;
    if (r.chainSegments > 0 && r.rfeChain) {
        const int m = r.chainSegments;
        const double l = L / m;
        SimTK::MobilizedBody parent = hub;
        RigidFiniteElementChain c = addRigidFiniteElementChain(
            forces, parent, SimTK::Transform(SimTK::Vec3(r.rA, 0, 0)), rho,
            r.section.bendingStiffness, L, m);
        chain = c.pieces;
        tipOffset = c.tipOffset;
        for (int i = 0; i < m; ++i) springAt.push_back((i + 0.5) * l);
        if (r.options.tipMass > 0)
            SimTK::MobilizedBody::Weld(c.tipPiece(), SimTK::Transform(SimTK::Vec3(tipOffset, 0, 0)),
                                       SimTK::Body::Rigid(SimTK::MassProperties(
                                           r.options.tipMass, SimTK::Vec3(0), SimTK::Inertia(0))),
                                       SimTK::Transform());
        if (r.options.rayleighMass > 0 || r.options.linearDrag > 0) {
            std::vector<SimTK::MobilizedBody> segs{c.root};
            std::vector<double> lengths{l / 2};
            for (int i = 0; i < m; ++i) {
                segs.push_back(chain[i]);
                lengths.push_back(i < m - 1 ? l : l / 2);
            }
            SimTK::Force::Custom(forces, new ChainDamping(hub, segs, lengths, rho,
                                                          r.options.rayleighMass,
                                                          r.options.linearDrag));
        }
    } else if (r.chainSegments == 0) {
        // The beam is clamped at radius r_A: frame F = hub frame shifted by r_A.
        beam = std::make_unique<Beam>(beams, hub, SimTK::Transform(SimTK::Vec3(r.rA, 0, 0)),
                                      r.section, r.options);
    } else {
        const int N = r.chainSegments;
        const double l = L / N;
        SimTK::MobilizedBody parent = hub;
        std::vector<SimTK::MobilizedBody> segs;
        for (int i = 0; i < N; ++i) {
            double m = rho * l, mx = rho * l * l / 2, izz = rho * l * l * l / 3;
            if (i == N - 1) {
                m += r.options.tipMass;
                mx += r.options.tipMass * l;
                izz += r.options.tipMass * l * l;
            }
            const SimTK::MassProperties mp(m, SimTK::Vec3(mx / m, 0, 0),
                                           SimTK::Inertia(1e-3 * izz, izz, izz));
            SimTK::MobilizedBody::Pin seg(parent,
                                          SimTK::Transform(SimTK::Vec3(i == 0 ? r.rA : l, 0, 0)),
                                          SimTK::Body::Rigid(mp), SimTK::Transform());
            SimTK::Force::MobilityLinearSpring(forces, seg, 0, r.section.bendingStiffness / l, 0);
            chain.push_back(seg);
            segs.push_back(seg);
            springAt.push_back(i * l);
            parent = seg;
        }
        tipOffset = l;
        if (r.options.rayleighMass > 0 || r.options.linearDrag > 0)
            SimTK::Force::Custom(forces,
                                 new ChainDamping(hub, segs, std::vector<double>(segs.size(), l),
                                                  rho, r.options.rayleighMass,
                                                  r.options.linearDrag));
    }
    // Tip deflection in F (the hub frame shifted by r_A).
    auto tipDeflection = [&](const SimTK::State& st) {
        if (beam) return beam->getTipDeflection(st);
        const SimTK::Vec3 pG =
            chain.back().findStationLocationInGround(st, SimTK::Vec3(tipOffset, 0, 0));
        return hub.findStationAtGroundPoint(st, pG)[1];
    };

    SimTK::State s = system.realizeTopology();
    if (!std::isfinite(r.prescribedRate)) hub.setRate(s, r.rate0);
    if (r.tip0 != 0 && beam) {
        const Eigen::VectorXd q0 = beam->getModel().staticTipLoadShape(r.tip0);
        SimTK::Vector q(int(q0.size()));
        for (int i = 0; i < q.size(); ++i) q[i] = q0[i];
        beam->setQ(s, q);
    }
    if (r.tip0 != 0 && !beam) {
        // The chain's static tip-load shape: the spring at x_i bends by
        // P (L - x_i) / k; P found by secant iteration so that the tip
        // deflection is tip0.
        const int N = r.chainSegments;
        const double l = L / N, k = r.section.bendingStiffness / l;
        auto shape = [&](double P) {
            for (int i = 0; i < N; ++i) chain[i].setAngle(s, P * (L - springAt[i]) / k);
            system.realize(s, SimTK::Stage::Position);
            return tipDeflection(s);
        };
        double P0 = 0, P1 = r.tip0 * 3 * r.section.bendingStiffness / (L * L * L);
        double f0 = -r.tip0, f1 = shape(P1) - r.tip0;
        for (int it = 0; it < 50 && std::abs(f1) > 1e-13; ++it) {
            const double P2 = P1 - f1 * (P1 - P0) / (f1 - f0);
            P0 = P1;
            f0 = f1;
            P1 = P2;
            f1 = shape(P1) - r.tip0;
        }
    }
    std::unique_ptr<SimTK::Integrator> integ = makeIntegrator(r.integrator, system);
    integ->setAccuracy(r.accuracy);
    integ->setAllowInterpolation(false); // steps end on output times and torque breaks
    // The final time one output interval beyond the last output: CPodes
    // otherwise declares the end of the simulation one output early (it
    // returned EndOfSimulation at 2.99 s when asked for 3 s), which put a
    // duplicate of the previous sample at the end of its series.
    integ->setFinalTime(r.duration + r.dtOut);
    SimTK::TimeStepper ts(system, *integ);
    RunResult out;
    out.key = key;
    auto record = [&](const SimTK::State& st) {
        out.series.t.push_back(st.getTime());
        out.series.tip.push_back(tipDeflection(st));
        out.series.rate.push_back(hub.getRate(st));
        if (r.observe && beam) {
            system.realize(st, SimTK::Stage::Acceleration);
            r.observe(st, *beam, hub);
        }
        if (r.recordEnergy) {
            system.realize(st, SimTK::Stage::Dynamics);
            out.series.energy.push_back(system.calcKineticEnergy(st) +
                                        beams.calcKineticEnergy(st) +
                                        system.calcPotentialEnergy(st));
        }
    };
    try {
        ts.initialize(s);
        record(ts.getState());
        std::vector<double> times;
        const int nOut = int(std::lround(r.duration / r.dtOut));
        for (int k = 1; k <= nOut; ++k) times.push_back(k * r.dtOut);
        for (double b : r.breakTimes) times.push_back(b);
        std::sort(times.begin(), times.end());
        times.erase(std::unique(times.begin(), times.end(),
                                [](double a, double b) { return std::abs(a - b) < 1e-12; }),
                    times.end());
        // Return to us every 2000 internal steps, so that the wall budget is
        // checked even when one output interval takes millions of steps.
        integ->setInternalStepLimit(2000);
        for (double t : times) {
            SimTK::Integrator::SuccessfulStepStatus status;
            bool overBudget = false;
            while ((status = ts.stepTo(t)) == SimTK::Integrator::ReachedStepLimit) {
                const double wall =
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0)
                        .count();
                if (wall > r.maxWallSeconds) {
                    overBudget = true;
                    break;
                }
            }
            if (status == SimTK::Integrator::EndOfSimulation && ts.getTime() < t - 1e-9) {
                // Stopped early: by the beams' divergence event, or (CPodes
                // near the final time) by reaching the final time.
                out.message = beams.getDivergenceMessage();
                out.diverged = !out.message.empty();
                record(ts.getState());
                break;
            }
            // Only the regular output times go into the series.
            if (!overBudget && std::abs(std::remainder(t, r.dtOut)) < 1e-9) record(ts.getState());
            const double wall =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
            if (overBudget || wall > r.maxWallSeconds) {
                out.failed = true;
                out.message = "gave up after " + std::to_string(int(wall)) +
                              " s wall at t = " + std::to_string(ts.getTime()) + " s of " +
                              std::to_string(r.duration) + " s (" +
                              std::to_string(integ->getNumStepsTaken()) + " steps)";
                break;
            }
        }
    } catch (const std::exception& e) {
        // A failed integration is reported with its time and cause; the
        // series ends at the last good output.
        out.failed = true;
        out.message = "integration failed at t = " + std::to_string(ts.getTime()) + " s: " +
                      (beams.getDivergenceMessage().empty() ? std::string(e.what())
                                                            : beams.getDivergenceMessage());
    }
    out.steps = integ->getNumStepsTaken();
    out.wallSeconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    return out;
}

//------------------------------------------------------------------------------
// Running many simulations: threads and a result cache
//------------------------------------------------------------------------------

// Runs work(i) for every i in [0, count) on `threads` worker threads, in
// index order of start (put the longest first so that the workers finish
// together), and calls done(i) under a lock as each finishes. Each
// simulation builds its own Simbody System: independent systems in parallel
// threads give the same results as one after the other, bit for bit
// (tests/test_threads.cpp).
inline void runParallel(std::size_t count, unsigned threads,
                        const std::function<void(std::size_t)>& work,
                        const std::function<void(std::size_t)>& done) {
    std::mutex mutex;
    std::atomic<std::size_t> next{0};
    auto worker = [&]() {
        for (std::size_t i; (i = next++) < count;) {
            work(i);
            std::lock_guard<std::mutex> lock(mutex);
            done(i);
        }
    };
    std::vector<std::thread> pool;
    for (unsigned t = 0; t < std::max(1u, threads); ++t) pool.emplace_back(worker);
    for (auto& t : pool) t.join();
}

// "k/N done, elapsed, about X s left" for progress lines: the time left is
// extrapolated from the estimated cost of what is done and what remains.
inline std::string progressNote(double doneCost, double totalCost, double elapsed) {
    std::ostringstream os;
    os.setf(std::ios::fixed);
    os.precision(0);
    os << elapsed << " s elapsed";
    if (doneCost > 0 && totalCost > doneCost)
        os << ", about " << elapsed * (totalCost - doneCost) / doneCost << " s left";
    return os.str();
}

// A digest of this program's own executable: results cached by one build are
// never reused by another (a changed library or driver is a new key).
inline std::uint64_t executableDigest() {
    static const std::uint64_t digest = [] {
        std::ifstream f("/proc/self/exe", std::ios::binary);
        std::uint64_t h = 1469598103934665603ull;
        char buf[1 << 16];
        while (f) {
            f.read(buf, sizeof buf);
            for (std::streamsize i = 0; i < f.gcount(); ++i) {
                h ^= static_cast<unsigned char>(buf[i]);
                h *= 1099511628211ull;
            }
        }
        return h;
    }();
    return digest;
}

// Results of simulate() cached in a directory (in the build folder), keyed by
// the run's key, its inputs and the executable's digest. Wall times in a
// cached result are those of the run that computed it.
class RunCache {
public:
    explicit RunCache(std::filesystem::path dir) : dir_(std::move(dir)) {
        std::filesystem::create_directories(dir_);
    }
    // The simulation, from the cache if it holds it; `cached` tells which.
    RunResult simulate(const std::string& key, const HubBeamRun& r, bool* cached = nullptr) const {
        const std::string id = identity(key, r);
        const std::filesystem::path file = dir_ / (hex(fnv(id)) + ".run");
        RunResult out;
        if (load(file, id, out)) {
            if (cached) *cached = true;
            return out;
        }
        out = validation::simulate(key, r);
        if (cached) *cached = false;
        if (!out.failed) store(file, id, out);
        return out;
    }

private:
    std::filesystem::path dir_;
    static std::uint64_t fnv(const std::string& s) {
        std::uint64_t h = 1469598103934665603ull;
        for (unsigned char c : s) {
            h ^= c;
            h *= 1099511628211ull;
        }
        return h;
    }
    static std::string hex(std::uint64_t v) {
        std::ostringstream os;
        os << std::hex << v;
        return os.str();
    }
    static std::string identity(const std::string& key, const HubBeamRun& r) {
        const BeamOptions& o = r.options;
        std::ostringstream os;
        os.precision(17);
        os << "exe " << executableDigest() << " key " << key << " run " << r.hubInertia << " "
           << r.rA << " " << r.rate0 << " " << r.tip0 << " " << r.duration << " " << r.dtOut
           << " " << r.accuracy << " " << r.integrator << " " << r.chainSegments << " " << r.rfeChain << " "
           << r.prescribedRate << " " << r.recordEnergy << " beam " << o.length << " "
           << o.numElements << " " << int(o.model) << " " << o.tipMass << " " << o.axialDofs
           << " " << o.rayleighMass << " " << o.rayleighStiffness << " " << o.linearDrag << " "
           << o.quadraticDrag << " " << o.modal.enabled << " " << o.modal.numModes << " "
           << o.modal.spinRate << " section " << r.section.massPerLength << " "
           << r.section.bendingStiffness << " " << r.section.axialStiffness;
        return os.str();
    }
    static bool load(const std::filesystem::path& file, const std::string& id, RunResult& out) {
        std::ifstream f(file);
        std::string line;
        if (!f || !std::getline(f, line) || line != id) return false;
        std::size_t n = 0;
        if (!(f >> out.key >> out.diverged >> out.failed >> out.wallSeconds >> out.steps >> n))
            return false;
        std::getline(f, line);
        std::getline(f, out.message);
        Series& s = out.series;
        for (std::vector<double>* v : {&s.t, &s.tip, &s.rate, &s.energy}) {
            std::size_t m = 0;
            if (!(f >> m)) return false;
            v->resize(m);
            for (double& x : *v)
                if (!(f >> x)) return false;
        }
        return true;
    }
    static void store(const std::filesystem::path& file, const std::string& id,
                      const RunResult& r) {
        const std::filesystem::path tmp = file.string() + ".tmp" +
            std::to_string(std::hash<std::thread::id>()(std::this_thread::get_id()));
        {
            std::ofstream f(tmp);
            f.precision(17);
            f << id << "\n" << r.key << " " << r.diverged << " " << r.failed << " "
              << r.wallSeconds << " " << r.steps << " " << r.series.t.size() << "\n"
              << r.message << "\n";
            for (const std::vector<double>* v :
                 {&r.series.t, &r.series.tip, &r.series.rate, &r.series.energy}) {
                f << v->size();
                for (double x : *v) f << " " << x;
                f << "\n";
            }
        }
        std::filesystem::rename(tmp, file);
    }
};

// Example 4.1: L = 0.5 m, rho = 0.0858 kg/m, EI = 5.50 N m^2,
// J_H = 7.845e-4 kg m^2, r_A = 0.05 m; torque pulse tau_P = 1 N m on
// [0, 0.05], 0 on (0.05, 0.1), -tau_P on [0.1, 0.15], 0 after (source/DESIGN.md §1: the
// printed eq. 47 is garbled). No damping.
inline HubBeamRun example1(double mt, DeformationModel model, int n) {
    HubBeamRun r;
    r.hubInertia = 7.845e-4;
    r.rA = 0.05;
    r.rate0 = 0;
    r.tip0 = 0;
    r.section.massPerLength = 0.0858;
    r.section.bendingStiffness = 5.50;
    r.options.length = 0.5;
    r.options.numElements = n;
    r.options.model = model;
    r.options.tipMass = mt;
    r.torque = [](double t) {
        if (t <= 0.05) return 1.0;
        if (t < 0.1) return 0.0;
        if (t <= 0.15) return -1.0;
        return 0.0;
    };
    r.breakTimes = {0.05, 0.1, 0.15};
    r.duration = 1.0;
    r.dtOut = 1e-3;
    r.accuracy = 1e-6;
    return r;
}

// Example 4.2 (Table 1): L = 1.8 m, rho = 0.69167 kg/m, E = 6.8952e10 Pa,
// A_r = 2.5e-4 m^2, I = 1.3021e-10 m^4, J_H = 1.16 kg m^2, m_t = 0.09 kg,
// r_A = 0.121 m, b1 = 0.056, b2 = 0, beta1 = 0.3, beta2 = 0, C_H = 0.
// Initial: static tip-load shape with w(L) = -0.229 m (against the spin),
// zero deformation rate, hub rate 3.473 rad/s (source/DESIGN.md §1).
inline HubBeamRun example2(bool damped, DeformationModel model, int n, double duration) {
    HubBeamRun r;
    r.hubInertia = 1.16;
    r.rA = 0.121;
    r.rate0 = 3.473;
    r.tip0 = -0.229;
    r.section.massPerLength = 0.69167;
    r.section.axialStiffness = 6.8952e10 * 0.00025;
    r.section.bendingStiffness = 6.8952e10 * 1.3021e-10;
    r.options.length = 1.8;
    r.options.numElements = n;
    r.options.model = model;
    r.options.tipMass = 0.09;
    if (damped) {
        r.options.rayleighMass = 0.056;
        r.options.linearDrag = 0.3;
    }
    r.duration = duration;
    r.dtOut = 0.01;
    r.accuracy = 1e-5;
    return r;
}

} // namespace flexbeam::validation
#endif
