#include "harness/HubBeamRun.h"

#include "RigidFiniteElements.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace flexbeam::validation {

namespace {

// Hub torque of a TorqueProfile on the hub's pin, from the piece in use.
class HubTorque : public SimTK::Force::Custom::Implementation {
public:
    HubTorque(const SimTK::MobilizedBody& hub, TorqueProfile profile,
              SimTK::Measure_<double>::Variable piece)
        : hub_(hub), profile_(std::move(profile)), piece_(piece) {}
    void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>&,
                   SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector& mobilityForces) const override {
        const TorquePiece& p = profile_[std::size_t(piece_.getValue(s))];
        const double tau =
            s.getTime() < p.start
                ? 0.0
                : p.constant + p.cosine * (1 - std::cos(2 * M_PI * (s.getTime() - p.start) / p.period));
        hub_.applyOneMobilityForce(s, 0, tau, mobilityForces);
    }
    SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }

private:
    SimTK::MobilizedBody hub_;
    TorqueProfile profile_;
    SimTK::Measure_<double>::Variable piece_;
};

// Switches the torque piece at each piece start (Simbody scheduled event).
class TorquePieceSwitch : public SimTK::ScheduledEventHandler {
public:
    TorquePieceSwitch(TorqueProfile profile, SimTK::Measure_<double>::Variable piece)
        : profile_(std::move(profile)), piece_(piece) {}
    SimTK::Real getNextEventTime(const SimTK::State& s, bool includeCurrentTime) const override {
        for (std::size_t i = 1; i < profile_.size(); ++i) {
            const double t = profile_[i].start;
            if (t > s.getTime() || (includeCurrentTime && t == s.getTime())) return t;
        }
        return SimTK::Infinity;
    }
    void handleEvent(SimTK::State& s, SimTK::Real, bool&) const override {
        std::size_t i = 0;
        while (i + 1 < profile_.size() && profile_[i + 1].start <= s.getTime()) ++i;
        piece_.setValue(s, double(i));
    }

private:
    TorqueProfile profile_;
    SimTK::Measure_<double>::Variable piece_;
};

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

} // namespace

RunResult simulate(const std::string& key, const HubBeamRun& r) {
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
    if (!r.torque.empty()) {
        // The piece in use is a discrete variable switched by a scheduled
        // event at each piece start: a step ends there, and each stage of a
        // step sees one piece.
        const SimTK::Measure_<double>::Variable piece(forces, SimTK::Stage::Dynamics, 0.0);
        SimTK::Force::Custom(forces, new HubTorque(hub, r.torque, piece));
        system.addEventHandler(new TorquePieceSwitch(r.torque, piece));
    }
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
    // The final time one output interval beyond the last output: CPodes
    // otherwise declares the end of the simulation one output early (it
    // returned EndOfSimulation at 2.99 s when asked for 3 s).
    integ->setFinalTime(r.duration + r.dtOut);
    RunResult out;
    out.key = key;
    const int nOut = int(std::lround(r.duration / r.dtOut));
    const double tEnd = nOut * r.dtOut;

    // The channels: tip deflection in F (the hub frame shifted by r_A), hub
    // rate, energy when asked, and the run's own.
    HistoryRecorder rec(system);
    rec.setUniformSampleTimes(0, r.dtOut, tEnd);
    if (beam)
        rec.addTipDeflection(*beam, "tip");
    else
        rec.addChannel(
            "tip", "m", tipDeflection, [&](const SimTK::State& st) {
                return lateralRateInFrame(st, hub, SimTK::Rotation(), chain.back(),
                                          SimTK::Vec3(tipOffset, 0, 0));
            });
    rec.addMobilizerU(hub, 0, "rate", "rad/s");
    if (r.recordEnergy) rec.addTotalEnergy(system, beams, "energy");
    const int firstExtra = rec.getNumChannels();
    if (r.channels && beam) r.channels(rec, *beam, hub);
    rec.setStopCondition([&](const SimTK::State&) {
        return (r.maxSteps > 0 && integ->getNumStepsTaken() >= r.maxSteps) ||
               std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count() >
                   r.maxWallSeconds;
    });

    auto collect = [&]() {
        out.series.t = rec.getTimes();
        out.series.tip = rec.getValues(0);
        out.series.rate = rec.getValues(1);
        if (r.recordEnergy) out.series.energy = rec.getValues(2);
        for (int i = firstExtra; i < rec.getNumChannels(); ++i)
            out.series.extra.emplace_back(rec.getChannel(i).name, rec.getValues(i));
    };
    auto gaveUp = [&]() {
        out.failed = true;
        const double wall =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
        const bool budget = r.maxSteps > 0 && integ->getNumStepsTaken() >= r.maxSteps;
        out.message = (budget ? "gave up at its budget of " + std::to_string(r.maxSteps) +
                                    " steps"
                              : "gave up after " + std::to_string(int(wall)) + " s wall") +
                      " at t = " + std::to_string(integ->getTime()) + " s of " +
                      std::to_string(r.duration) + " s (" +
                      std::to_string(integ->getNumStepsTaken()) + " steps)";
    };
    try {
        integ->initialize(s);
        if (r.stepToEverySample) {
            // The route before the recorder: a step ends at every sample
            // (and at the torque breaks, which are scheduled events).
            SimTK::TimeStepper ts(system, *integ);
            ts.initialize(s);
            integ->setInternalStepLimit(2000);
            auto sample = [&](const SimTK::State& st) {
                system.realize(st, SimTK::Stage::Acceleration);
                out.series.t.push_back(st.getTime());
                out.series.tip.push_back(rec.getChannel(0).value(st));
                out.series.rate.push_back(rec.getChannel(1).value(st));
                if (r.recordEnergy) out.series.energy.push_back(rec.getChannel(2).value(st));
            };
            sample(ts.getState());
            for (int k = 1; k <= nOut; ++k) {
                SimTK::Integrator::SuccessfulStepStatus status;
                bool over = false;
                while ((status = ts.stepTo(k * r.dtOut)) == SimTK::Integrator::ReachedStepLimit)
                    if ((over = (r.maxSteps > 0 && integ->getNumStepsTaken() >= r.maxSteps) ||
                                std::chrono::duration<double>(std::chrono::steady_clock::now() -
                                                              wall0).count() > r.maxWallSeconds))
                        break;
                if (over) {
                    gaveUp();
                    break;
                }
                if (status == SimTK::Integrator::EndOfSimulation &&
                    ts.getTime() < k * r.dtOut - 1e-9) {
                    out.message = beams.getDivergenceMessage();
                    out.diverged = !out.message.empty();
                    sample(ts.getState());
                    break;
                }
                sample(ts.getState());
            }
        } else {
            const HistoryRunResult res = rec.run(*integ, tEnd);
            collect();
            if (res.end == HistoryRunResult::End::Stopped)
                gaveUp();
            else if (res.end == HistoryRunResult::End::Terminated) {
                out.message = beams.getDivergenceMessage();
                out.diverged = !out.message.empty();
            }
        }
    } catch (const std::exception& e) {
        // A failed integration is reported with its time and cause; the
        // series ends at the last good step.
        if (!r.stepToEverySample) collect();
        out.failed = true;
        out.message = "integration failed at t = " + std::to_string(integ->getTime()) + " s: " +
                      (beams.getDivergenceMessage().empty() ? std::string(e.what())
                                                            : beams.getDivergenceMessage());
    }
    out.steps = integ->getNumStepsTaken();
    out.wallSeconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    return out;
}

namespace {
// Sizes of the described structs when describe() was last completed: a new
// field changes the size and stops the build here until describe() writes it.
// (Sizes on Debian amd64, the platform the validation runs on.)
static_assert(sizeof(BeamSection) == 88, "describe(): BeamSection changed");
static_assert(sizeof(BeamOptions) == 272, "describe(): BeamOptions changed");
static_assert(sizeof(TorquePiece) == 32, "describe(): TorquePiece changed");
static_assert(sizeof(HubBeamRun) == 544, "describe(): HubBeamRun changed");

void put(std::ostream& os, const BeamSection& c) {
    os << "section " << c.massPerLength << " " << c.axialStiffness << " " << c.bendingStiffness
       << " " << c.outOfPlaneBendingStiffness << " " << c.torsionalStiffness << " "
       << c.polarInertiaPerLength << " " << c.rotaryInertiaY << " " << c.rotaryInertiaZ << " "
       << c.stress.area << " " << c.stress.sectionModulusZ << " " << c.stress.sectionModulusY;
}
void put(std::ostream& os, const RayleighDamping& d) { os << " " << d.mass << " " << d.stiffness; }
void put(std::ostream& os, const BeamOptions& o) {
    os << " options " << o.length << " " << o.numElements << " [";
    for (double l : o.elementLengths) os << " " << l;
    os << " ] " << int(o.model) << " " << o.axialDofs << " " << o.outOfPlaneBending << " "
       << o.torsion << " " << o.bendingRotaryInertia << " " << o.tipMass << " "
       << o.tipMassPosition << " " << o.tipRotaryInertia << " " << o.tipInertia.xx << " "
       << o.tipInertia.yy << " " << o.tipInertia.zz << " " << o.tipInertia.xy << " "
       << o.tipInertia.xz << " " << o.tipInertia.yz << " " << o.rayleighMass << " "
       << o.rayleighStiffness;
    put(os, o.axialDamping);
    put(os, o.outOfPlaneDamping);
    put(os, o.torsionDamping);
    os << " " << o.linearDrag << " " << o.quadraticDrag << " " << o.deflectionScale << " "
       << o.divergenceLimit << " modal " << o.modal.enabled << " " << o.modal.numModes << " "
       << o.modal.cutoffFrequency << " " << o.modal.spinRate << " " << o.modal.spinRadius
       << " frames " << o.floatingFrames << " inertia " << int(o.inertia) << " range "
       << o.rangeLimit << " plane " << o.outOfPlaneLoadShare;
}
} // namespace

std::string describe(const HubBeamRun& r) {
    std::ostringstream os;
    os.precision(17);
    os << "run " << r.hubInertia << " " << r.rA << " " << r.rate0 << " " << r.tip0 << " ";
    put(os, r.section);
    put(os, r.options);
    os << " torque [";
    for (const TorquePiece& p : r.torque)
        os << " " << p.start << " " << p.constant << " " << p.cosine << " " << p.period;
    os << " ] " << r.duration << " " << r.dtOut << " " << r.accuracy << " " << r.integrator << " "
       << r.chainSegments << " " << r.rfeChain << " " << r.prescribedRate << " "
       << r.recordEnergy << " " << r.stepToEverySample << " " << r.maxWallSeconds << " "
       << r.maxSteps << " " << bool(r.channels);
    return os.str();
}

} // namespace flexbeam::validation
