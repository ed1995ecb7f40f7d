// rotor_in_wind: a small three-bladed wind-turbine rotor starting up in a
// steady wind, its blades loaded by quasi-steady strip-theory aerodynamics.
//
// The rotor. A hub on a pin about Ground's z axis (the rotor axis) carries
// three flexible blades, 2 m long, clamped at 0.25 m from the axis 120
// degrees apart (tip radius R = 2.25 m). Each blade is a flexbeam::Beam with
// bending in both planes (CCM): in-plane bending along y_F is lag (in the
// rotor plane), out-of-plane bending along z_F is flap (along the rotor axis,
// the wind's direction). The blade tapers linearly: chord 0.20 m at the root
// to 0.08 m at the tip; mass per length and stiffness scale like a shell of
// constant proportions, rho ~ c^2 (1.6 to 0.256 kg/m) and EI ~ c^4 (flap
// EI_y 6000 N m^2, lag EI_z 18000 N m^2 at the root), 8 elements. Each
// blade is reduced to the modes of the blade spinning at the design speed
// below 600 rad/s (4 modes: flap at 86 and 301 rad/s, lag at 135 and 510
// rad/s): with all 32 FE coordinates the explicit integrator's steps are
// bounded by the elements' highest modes (~1e5 rad/s; 20 us steps). The 7
// modes below 1500 rad/s move the steady tip flap by 0.2 mm (0.3 %) and the
// root flap moment by 0.1 N m.
// Mild mass-proportional Rayleigh damping (0.5 1/s). No torsion, no gravity
// (a horizontal-axis rotor feels gravity as a once-per-revolution lag load;
// leaving it out keeps the steady state steady).
//
// The wind. A steady wind U = 10 m/s along +z, taken to be the wind at the
// rotor plane: the induced velocity of momentum (BEM) theory is not
// modelled, so the blade elements see the full wind; this overestimates the
// loads of a real rotor at high tip-speed ratio.
//
// The aerodynamics (stripLoad below, a BeamLoad::distributed LoadFunction in
// LoadFrame::Section). At each quadrature point:
//  - the relative air velocity w = U - v (v: the section's centroid velocity
//    in Ground, SectionKinematics), resolved in the section frame S and
//    projected on its y-z plane, the plane normal to the deformed blade axis
//    (the spanwise component is dropped: the independence principle);
//  - the inflow angle phi = atan2(w_z, -w_y) from the section's y_S axis
//    (the rotor plane for an undeformed blade; the blade moves along +y_S
//    when the rotor turns positively about z);
//  - the section's chord is pitched by theta(x) = pitch + twist(x) from y_S
//    towards the wind, with a linear twist of 16 degrees at the root to 0 at
//    the tip and a pitch of 2 degrees: angle of attack alpha = phi - theta;
//  - thin-aerofoil lift c_l = 2 pi alpha, clipped at the stall angle
//    +-12 degrees (c_l held at +-2 pi * 12 deg = +-1.32 beyond it: a flat
//    post-stall plateau, a deliberate simplification: real aerofoils lose
//    lift and gain a lot of drag in deep stall), constant drag c_d = 0.02;
//  - force per unit length f = 1/2 rho c |w|^2 (c_l e_L + c_d e_D), e_D along
//    w, e_L = e_D x x_S (perpendicular to w in the section plane, towards
//    +y_S and +z for the undeformed blade: it drives the rotor and pushes
//    the blade downwind). The force acts at the centroid (the aerodynamic
//    centre is taken there: no pitching moment).
// At rest the blades see the wind head-on (phi = 90 degrees, deep stall):
// the clipped lift along +y_S starts the rotor turning positively.
//
// The generator. A quadratic torque tau = -k omega |omega| (the usual
// below-rated control law of variable-speed turbines), with
// k = 1/2 rho pi R^5 C_p / lambda^3 for C_p = 0.45 at the tip-speed ratio
// lambda = 7: k = 0.146 N m s^2. (The rotor settles at lambda = 6.78 with
// C_p = 0.41, below Betz's 0.59 although no induction is modelled.)
//
// The program prints the start-up (rotor speed, root flap moments, tip flap
// and lag, the energy budget), writes the history with --csv, and checks
// (exit code 1 if any fails):
//  - the rotor turns the way the lift at rest drives it: the air's moment
//    about the axis at rest is positive and omega > 0 at every sample after
//    the start; and it settles: its speed changes by less than 1 % over the
//    last second;
//  - every blade's tip is bent downwind (+z) and its root flap moment
//    (Beam::calcSectionLoads at x = 0) is downwind too, but smaller than the
//    moment of the air loads about the root (BeamLoad::
//    calcResultantInGround()): the centrifugal load of the deflected blade
//    relieves it. The relief, computed here from the deformed shape (the
//    moment of rho Omega^2 r_perp about the root), must account for the
//    difference to 1e-3 of the air's moment (the order of the second-order
//    field's inertia terms, (u_tip / L)^2 ~ 1e-3; measured: 4e-5);
//  - the energy budget closes: E - E0 = W_air + W_gen - D at every sample,
//    with the kinetic and strain energy E, the work W_air of the beam loads
//    (BeamLoadPower integrated with the state by Measure::Integrate), the
//    generator's work W_gen and the structural dissipation D integrated the
//    same way, to 1e-6 of the air's work (the integrator's accuracy);
//  - the angular momentum about the axis (hub and blades) changes by the
//    impulse of the air's moment about the axis (BeamLoad::
//    calcResultantInGround()) and of the generator's torque, to 1e-6 of the
//    air's impulse;
//  - the load function is called once per quadrature point per evaluation
//    of the right-hand side (Integrator::getNumRealizations()), plus once
//    per point of a blade for each root flap moment output
//    (Beam::calcSectionLoads evaluates the loads beyond the cut again).
//
// Usage: rotor_in_wind [--visualize] [--csv FILE] [--duration SECONDS]
#include "flexbeam/flexbeam.h"

#include <Simbody.h>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

using namespace SimTK;

namespace {

// The rotor's data (SI units).
const Real kRho = 1.225;       // air density, kg/m^3
const Real kWind = 10.0;       // wind speed along +z at the rotor, m/s
const Real kHubRadius = 0.25;  // blade root radius, m
const Real kBladeLength = 2.0; // m
const Real kTipRadius = kHubRadius + kBladeLength;
const Real kChordRoot = 0.20, kChordTip = 0.08;       // m
const Real kTwistRoot = 16 * Pi / 180, kTwistTip = 0; // rad
const Real kPitch = 2 * Pi / 180;                     // rad
const Real kStall = 12 * Pi / 180;                    // rad
const Real kDrag = 0.02;                              // c_d
const Real kCp = 0.45, kLambda = 7.0;                 // the generator law's design point
const Real kGenerator = 0.5 * kRho * Pi * std::pow(kTipRadius, 5) * kCp /
                        (kLambda * kLambda * kLambda); // N m s^2

Real chord(Real x) {
    return kChordRoot + (kChordTip - kChordRoot) * x / kBladeLength;
}
Real pitchAndTwist(Real x) {
    return kPitch + kTwistRoot + (kTwistTip - kTwistRoot) * x / kBladeLength;
}
// Mass per length, kg/m: ~ chord^2, 1.6 kg/m at the root.
Real massPerLength(Real x) {
    const Real u = chord(x) / kChordRoot;
    return 1.6 * u * u;
}
Real liftCoefficient(Real alpha) {
    return 2 * Pi * std::clamp(alpha, -kStall, kStall);
}

// The strip-theory load per unit length at one section, in the section
// frame S (file comment).
// [readme strip_load]
flexbeam::LoadValue stripLoad(const State&, const flexbeam::SectionKinematics& k) {
    // The air's velocity relative to the section's centroid, in S (x_S along
    // the deformed blade axis); its y-z part is what the aerofoil sees.
    const Vec3 w = ~k.X_GS.R() * (Vec3(0, 0, kWind) - k.velocity);
    const Real wy = w[1], wz = w[2];
    const Real w2 = wy * wy + wz * wz;
    flexbeam::LoadValue load; // zero force and moment
    if (w2 == 0)
        return load;
    const Real speed = std::sqrt(w2);
    // Inflow angle from y_S minus the chord's pitch and twist at this station.
    Real alpha = std::atan2(wz, -wy) - pitchAndTwist(k.station);
    if (alpha > Pi)
        alpha -= 2 * Pi;
    if (alpha <= -Pi)
        alpha += 2 * Pi;
    const Vec3 eD(0, wy / speed, wz / speed);  // drag: along w
    const Vec3 eL(0, wz / speed, -wy / speed); // lift: eD x x_S, normal to w
    const Real q = 0.5 * kRho * w2 * chord(k.station); // N/m per unit coefficient
    load.force = q * (liftCoefficient(alpha) * eL + kDrag * eD); // N/m, in S
    return load; // acts at the centroid; no moment (aerodynamic centre there)
}
// [/readme]

// Calls of the load function (all blades), for the cost figures.
long gCalls = 0;

// The generator on the hub's pin: tau = -k omega |omega|.
class Generator : public Force::Custom::Implementation {
public:
    explicit Generator(const MobilizedBody::Pin& hub) : hub_(hub) {}
    Real torque(const State& s) const {
        const Real w = hub_.getRate(s);
        return -kGenerator * w * std::abs(w);
    }
    void calcForce(const State& s, Vector_<SpatialVec>&, Vector_<Vec3>&,
                   Vector& mobilityForces) const override {
        hub_.applyOneMobilityForce(s, 0, torque(s), mobilityForces);
    }
    Real calcPotentialEnergy(const State&) const override { return 0; }

private:
    MobilizedBody::Pin hub_;
};

// A scalar Measure of the state evaluated by a function at a given stage, so
// that Measure::Integrate can integrate powers with the state.
template <class T> class PowerMeasure : public Measure_<T> {
public:
    SimTK_MEASURE_HANDLE_PREAMBLE(PowerMeasure, Measure_<T>);
    PowerMeasure(Subsystem& sub, Stage stage, std::function<T(const State&)> f)
        : Measure_<T>(sub, new Implementation(stage, std::move(f)),
                      AbstractMeasure::SetHandle()) {}
    SimTK_MEASURE_HANDLE_POSTSCRIPT(PowerMeasure, Measure_<T>);
};

template <class T>
class PowerMeasure<T>::Implementation : public Measure_<T>::Implementation {
public:
    Implementation(Stage stage, std::function<T(const State&)> f)
        : Measure_<T>::Implementation(1), stage_(stage), f_(std::move(f)) {}
    Implementation* cloneVirtual() const override { return new Implementation(*this); }
    int getNumTimeDerivativesVirtual() const override { return 0; }
    Stage getDependsOnStageVirtual(int) const override { return stage_; }
    void calcCachedValueVirtual(const State& s, int, T& value) const override {
        value = f_(s);
    }

private:
    Stage stage_;
    std::function<T(const State&)> f_;
};

} // namespace

int main(int argc, char** argv) {
    try {
        bool visualize = false;
        std::string csv;
        Real duration = 8.0; // s
        for (int i = 1; i < argc; ++i) {
            if (std::strcmp(argv[i], "--visualize") == 0)
                visualize = true;
            else if (std::strcmp(argv[i], "--csv") == 0 && i + 1 < argc)
                csv = argv[++i];
            else if (std::strcmp(argv[i], "--duration") == 0 && i + 1 < argc)
                duration = std::atof(argv[++i]);
            else {
                std::cerr << "usage: rotor_in_wind [--visualize] [--csv FILE] "
                             "[--duration SECONDS]\n";
                return 2;
            }
        }
        if (!(duration >= 2)) {
            std::cerr << "rotor_in_wind: --duration must be at least 2 s (the checks "
                         "compare the last second with the one before)\n";
            return 2;
        }

        // 1. The hub on a pin about z, the generator.
        MultibodySystem system;
        SimbodyMatterSubsystem matter(system);
        GeneralForceSubsystem forces(system);
        Body::Rigid hubBody(MassProperties(8.0, Vec3(0), Inertia(0.15, 0.15, 0.25)));
        hubBody.addDecoration(Transform(Rotation(Pi / 2, XAxis), Vec3(0, 0, 0.05)),
                              DecorativeCylinder(0.22, 0.1).setColor(Vec3(0.6)));
        MobilizedBody::Pin hub(matter.Ground(), Transform(), hubBody, Transform());
        auto* generator = new Generator(hub);
        Force::Custom(forces, generator);
        // The nacelle and the tower, downwind of the rotor (drawn only).
        matter.Ground().addBodyDecoration(
            Transform(Rotation(Pi / 2, XAxis), Vec3(0, 0, 0.55)),
            DecorativeCylinder(0.18, 0.4).setColor(Vec3(0.8)));
        matter.Ground().addBodyDecoration(
            Transform(Vec3(0, -3.0, 0.6)),
            DecorativeCylinder(0.12, 2.9).setColor(Vec3(0.8)));

        // 2. The blades: a linear taper, both bending planes, CCM.
        flexbeam::BeamSubsystem beams(system);
        const flexbeam::SectionProfile blade = flexbeam::SectionProfile::function(
            kBladeLength,
            [](Real x) {
                const Real u = chord(x) / kChordRoot; // 1 at the root, 0.4 at the tip
                flexbeam::BeamSection s;
                s.massPerLength = massPerLength(x);                  // kg/m
                s.bendingStiffness = 18000 * u * u * u * u;          // lag EI_z, N m^2
                s.outOfPlaneBendingStiffness = 6000 * u * u * u * u; // flap EI_y, N m^2
                return s;
            },
            {});
        flexbeam::BeamOptions o;
        o.length = kBladeLength;
        o.numElements = 8;
        o.model = flexbeam::DeformationModel::CCM;
        o.outOfPlaneBending = true;
        o.rayleighMass = 0.5; // 1/s
        // Modal reduction: the modes of the blade spinning at the design
        // speed below 600 rad/s (explicit steps are then not bounded by the
        // 8 elements' highest modes, ~1e5 rad/s).
        o.modal.enabled = true;
        o.modal.cutoffFrequency = 600;
        o.modal.spinRate = kLambda * kWind / kTipRadius;
        o.modal.spinRadius = kHubRadius;
        std::vector<flexbeam::Beam> blades;
        for (int b = 0; b < 3; ++b) { // clamped at r = 0.25 m, 120 degrees apart
            const Rotation R(2 * Pi * b / 3, ZAxis);
            blades.emplace_back(beams, hub, Transform(R, R * Vec3(kHubRadius, 0, 0)),
                                blade, o);
        }

        // 3. The air loads: one strip-theory load per blade, 3 Gauss points
        //    in each of the 8 elements.
        // [readme strip_load_use]
        auto countedStripLoad = [](const State& s, const flexbeam::SectionKinematics& k) {
            ++gCalls; // how many times the subsystem calls it
            return stripLoad(s, k);
        };
        std::vector<flexbeam::BeamLoad> air;
        for (const flexbeam::Beam& b : blades) // 8 elements x 3 Gauss points each
            air.push_back(flexbeam::BeamLoad::distributed(beams, b, countedStripLoad,
                                                          flexbeam::LoadFrame::Section));
        // [/readme]
        int stations = 0;
        for (const flexbeam::BeamLoad& l : air)
            stations += l.getNumStations();

        // 4. The energy budget's works, integrated with the state.
        Measure::Integrate airWork(matter, flexbeam::BeamLoadPower(beams),
                                   Measure::Zero(matter));
        Measure::Integrate generatorWork(
            matter,
            PowerMeasure<Real>(
                matter, Stage::Velocity,
                [&](const State& s) { return generator->torque(s) * hub.getRate(s); }),
            Measure::Zero(matter));
        Measure::Integrate dissipated(
            matter,
            PowerMeasure<Real>(
                matter, Stage::Velocity,
                [&](const State& s) { return beams.calcDissipatedPower(s); }),
            Measure::Zero(matter));

        // The angular momentum budget about the rotor axis: H_z - H_z0 equals
        // the impulse of the air's moment about the axis plus the
        // generator's (the pin's reaction has none about its axis).
        Measure::Integrate airImpulse(
            matter,
            PowerMeasure<Real>(beams, Stage::Dynamics,
                               [&](const State& s) {
                                   Real mz = 0;
                                   for (const flexbeam::BeamLoad& l : air)
                                       mz += l.calcResultantInGround(s)[0][2];
                                   return mz;
                               }),
            Measure::Zero(matter));
        Measure::Integrate generatorImpulse(
            matter,
            PowerMeasure<Real>(matter, Stage::Velocity,
                               [&](const State& s) { return generator->torque(s); }),
            Measure::Zero(matter));
        auto axialMomentum = [&](const State& s) {
            return matter.calcSystemMomentumAboutGroundOrigin(s)[0][2] +
                   beams.calcMomentumAboutGroundOrigin(s)[0][2];
        };

        const Visualizer* viz =
            visualize ? flexbeam::openVisualizer(system, 1.0 / 30, &std::cerr) : nullptr;
        if (viz) {
            flexbeam::BeamDrawing d;
            d.radius = 0.05;     // m at the root, thinner towards the tip
            d.magnification = 5; // the flap (3 % of the blade) drawn 5 times larger
            d.colorByCurvature = true;
            beams.setDrawing(d);
            std::cout << beams.describeDrawing();
        }

        // 5. From rest, undeformed.
        State state = system.realizeTopology();
        system.realize(state, Stage::Acceleration);
        Real startTorque = 0; // the air's moment about the rotor axis at rest
        for (const flexbeam::BeamLoad& l : air)
            startTorque += l.calcResultantInGround(state)[0][2];
        std::string modes;
        for (int i = 0; i < blades[0].getModel().modalFrequencies().size(); ++i)
            modes += (i ? ", " : "") + std::to_string(int(std::lround(
                                           blades[0].getModel().modalFrequencies()[i])));
        std::printf(
            "rotor: 3 blades of %g m at r = %g m (R = %g m), %d modes each (%s rad/s "
            "at %.1f rad/s); wind %g m/s along +z; generator k = %.4f N m s^2\n",
            kBladeLength, kHubRadius, kTipRadius, blades[0].getNumCoordinates(),
            modes.c_str(), o.modal.spinRate, kWind, kGenerator);
        std::printf("at rest: the air's torque about the axis %.2f N m; the air load is "
                    "evaluated at %d stations\n",
                    startTorque, stations);

        RungeKuttaMersonIntegrator integ(system);
        integ.setAccuracy(1e-6);
        if (viz) { // from upwind and to one side: the blades bend away, downwind
            const Vec3 eye(6, 1.2, -3), target(0, 0, 0.3);
            viz->setCameraTransform(Transform(
                Rotation(UnitVec3(eye - target), ZAxis, Vec3(0, 1, 0), YAxis), eye));
            viz->setCameraFieldOfView(0.75);
            viz->report(state);
        }

        flexbeam::HistoryRecorder rec(system);
        const Real dt = 0.01;
        rec.setUniformSampleTimes(0, dt, duration);
        const int rate = rec.addMobilizerU(hub, 0, "rotor_speed", "rad/s");
        std::array<int, 3> flap{}, lag{}, moment{};
        long sectionLoadCalls = 0;
        for (int b = 0; b < 3; ++b) {
            const std::string n = "blade" + std::to_string(b + 1);
            flap[b] = rec.addTipOutOfPlaneDeflection(blades[b], n + "_tip_flap");
            lag[b] = rec.addTipDeflection(blades[b], n + "_tip_lag");
            // The flap moment at the root, positive when the blade is bent
            // downwind: -M_y of the outboard part on the root.
            // (calcSectionLoads sums the loads beyond the cut: it calls the
            // load function at the blade's 24 stations again.)
            moment[b] =
                rec.addChannel(n + "_root_flap_moment", "N m", [&, b](const State& s) {
                    ++sectionLoadCalls;
                    return -blades[b].calcSectionLoads(s, 0.0).My;
                });
        }
        const int energy = rec.addTotalEnergy(system, beams, "energy");
        const int wAir = rec.addChannel(
            "air_work", "J", [&](const State& s) { return airWork.getValue(s); });
        const int wGen = rec.addChannel("generator_work", "J", [&](const State& s) {
            return generatorWork.getValue(s);
        });
        const int wDiss = rec.addChannel(
            "dissipated", "J", [&](const State& s) { return dissipated.getValue(s); });
        const int torque = rec.addChannel("generator_torque", "N m", [&](const State& s) {
            return generator->torque(s);
        });
        const int momentum =
            rec.addChannel("axial_angular_momentum", "N m s", axialMomentum);
        const int impulse = rec.addChannel("axial_impulse", "N m s", [&](const State& s) {
            return airImpulse.getValue(s) + generatorImpulse.getValue(s);
        });
        const int airImpulseChannel =
            rec.addChannel("air_axial_impulse", "N m s",
                           [&](const State& s) { return airImpulse.getValue(s); });

        // 6. Integrate in half-second pieces, printing as it goes.
        std::printf(
            "   t [s]  speed [rad/s]  root flap moments [N m]     tip flap [mm]  "
            "tip lag [mm]   E-E0 [J]  W_air [J]  W_gen [J]    D [J]  residual [J]\n");
        const long callsBefore = gCalls, sectionLoadCallsBefore = sectionLoadCalls;
        const auto wall0 = std::chrono::steady_clock::now();
        const std::clock_t cpu0 = std::clock();
        integ.initialize(state);
        flexbeam::HistoryRunResult run;
        Real maxResidual = 0, maxMomentumResidual = 0;
        std::size_t printed = 0;
        for (Real t = 0; t < duration;) {
            t = std::min(t + 0.5, duration);
            run = rec.run(integ, t);
            if (run.end != flexbeam::HistoryRunResult::End::ReachedFinalTime)
                throw std::runtime_error(
                    "the simulation stopped at t = " + std::to_string(run.time) +
                    " s: " + beams.getDivergenceMessage());
            const std::vector<double>& T = rec.getTimes();
            for (; printed < T.size(); ++printed) {
                const std::size_t k = printed;
                const Real E = rec.getValues(energy)[k] - rec.getValues(energy)[0];
                const Real Wa = rec.getValues(wAir)[k], Wg = rec.getValues(wGen)[k],
                           D = rec.getValues(wDiss)[k];
                maxResidual = std::max(maxResidual, std::abs(E - Wa - Wg + D));
                maxMomentumResidual =
                    std::max(maxMomentumResidual, std::abs(rec.getValues(momentum)[k] -
                                                           rec.getValues(momentum)[0] -
                                                           rec.getValues(impulse)[k]));
                if (k % 50 == 0)
                    std::printf(
                        "%8.2f %14.3f %8.1f %8.1f %8.1f %15.1f %13.2f %10.2f %10.1f "
                        "%10.1f %8.3f %13.1e\n",
                        T[k], rec.getValues(rate)[k], rec.getValues(moment[0])[k],
                        rec.getValues(moment[1])[k], rec.getValues(moment[2])[k],
                        1000 * rec.getValues(flap[0])[k], 1000 * rec.getValues(lag[0])[k],
                        E, Wa, Wg, D, E - Wa - Wg + D);
            }
        }
        const Real wall =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0)
                .count();
        const Real cpu = Real(std::clock() - cpu0) / CLOCKS_PER_SEC;
        const long calls = gCalls - callsBefore;
        if (!csv.empty())
            rec.writeCsv(csv);

        // 7. What happened.
        const std::vector<double>& T = rec.getTimes();
        const std::vector<double>& w = rec.getValues(rate);
        const std::size_t last = T.size() - 1;
        const std::size_t oneBefore = std::size_t(std::lround((T[last] - 1.0) / dt));
        const Real wEnd = w[last];
        std::size_t k90 = 0;
        while (k90 < last && std::abs(w[k90]) < 0.9 * std::abs(wEnd))
            ++k90;
        Real wMin = w[1];
        for (std::size_t k = 1; k < T.size(); ++k)
            wMin = std::min(wMin, w[k]);
        const Real settle = std::abs(wEnd - w[oneBefore]) / std::abs(wEnd);
        std::printf(
            "rotor speed %.3f rad/s (%.0f rpm, tip-speed ratio %.2f) at t = %g s, "
            "90 %% of it at t = %.2f s; it changed by %.2f %% over the last second; "
            "generator %.0f W (C_p %.2f)\n",
            wEnd, wEnd * 30 / Pi, wEnd * kTipRadius / kWind, T[last], T[k90],
            100 * settle, -rec.getValues(torque)[last] * wEnd,
            -rec.getValues(torque)[last] * wEnd /
                (0.5 * kRho * Pi * kTipRadius * kTipRadius * kWind * kWind * kWind));

        // The air's moment about each blade's root, from the loads as applied.
        const State& end = integ.getState();
        system.realize(end, Stage::Acceleration);
        bool bladesOk = true;
        for (int b = 0; b < 3; ++b) {
            const SpatialVec F =
                air[b].calcResultantInGround(end); // about Ground's origin
            const Transform X_GF = blades[b].findSectionTransformInGround(end, 0.0);
            const Vec3 aboutRoot = F[0] - X_GF.p() % F[1];
            const Real airFlap = -dot(aboutRoot, X_GF.R().y()); // positive: downwind
            // The centrifugal relief, from the deformed shape: the moment about
            // the root of the centrifugal force rho Omega^2 r_perp of the
            // blade's mass (steady rotation: the only inertial load), by
            // 5-point Gauss-Legendre quadrature on each element.
            const Real Omega = hub.getRate(end);
            const std::vector<double>& nodes = blades[b].getModel().nodes();
            static const Real gx[5] = {-0.9061798459386640, -0.5384693101056831, 0.0,
                                       0.5384693101056831, 0.9061798459386640};
            static const Real gw[5] = {0.2369268850561891, 0.4786286704993665,
                                       0.5688888888888889, 0.4786286704993665,
                                       0.2369268850561891};
            Vec3 centrifugal(0);
            for (std::size_t e = 0; e + 1 < nodes.size(); ++e)
                for (int g = 0; g < 5; ++g) {
                    const Real h = 0.5 * (nodes[e + 1] - nodes[e]);
                    const Real x = nodes[e] + h * (1 + gx[g]);
                    const Vec3 p = blades[b].findPointLocationInGround(end, x);
                    const Vec3 f = massPerLength(x) * Omega * Omega * Vec3(p[0], p[1], 0);
                    centrifugal += h * gw[g] * ((p - X_GF.p()) % f);
                }
            const Real relief = dot(centrifugal, X_GF.R().y()); // flap moment taken off
            const Real rootFlap = -blades[b].calcSectionLoads(end, 0.0).My;
            const Real tipFlap = blades[b].getTipOutOfPlaneDeflection(end);
            const Real tipLag = blades[b].getTipDeflection(end);
            const Real reliefError = std::abs(rootFlap - (airFlap - relief)) / std::abs(airFlap);
            std::printf(
                "blade %d: tip flap %+.1f mm (+: downwind), lag %+.1f mm; thrust %.1f N; "
                "root flap moment %.2f N m = the air's %.2f N m - the centrifugal "
                "relief %.2f N m (%.1f %%) within %.1e of the air's\n",
                b + 1, 1000 * tipFlap, 1000 * tipLag, F[1][2], rootFlap, airFlap, relief,
                100 * relief / airFlap, reliefError);
            bladesOk = bladesOk && tipFlap > 0 && rootFlap > 0 && relief > 0 &&
                       rootFlap < airFlap && reliefError < 1e-3;
        }
        const Real airWorkEnd = rec.getValues(wAir)[last];
        const Real budgetTolerance = 1e-6 * std::abs(airWorkEnd);
        std::printf(
            "energy budget over %g s: air work %.1f J, generator %.1f J, dissipated "
            "%.3f J, E - E0 = %.1f J; largest residual %.2e J (%.1e of the air's "
            "work)\n",
            T[last], airWorkEnd, rec.getValues(wGen)[last], rec.getValues(wDiss)[last],
            rec.getValues(energy)[last] - rec.getValues(energy)[0], maxResidual,
            maxResidual / airWorkEnd);
        const Real airImpulseEnd = rec.getValues(airImpulseChannel)[last];
        const Real momentumTolerance = 1e-6 * std::abs(airImpulseEnd);
        std::printf(
            "angular momentum about the axis: %.2f N m s = the air's impulse %.2f N m "
            "s + the generator's %.2f N m s within %.2e N m s (%.1e of the air's)\n",
            rec.getValues(momentum)[last] - rec.getValues(momentum)[0], airImpulseEnd,
            rec.getValues(impulse)[last] - airImpulseEnd, maxMomentumResidual,
            maxMomentumResidual / airImpulseEnd);
        const long realizations = integ.getNumRealizations();
        const long outputs = sectionLoadCalls - sectionLoadCallsBefore;
        std::printf(
            "cost: %d steps, %ld right-hand sides; %ld calls of the load function (%.0f "
            "per simulated second) = %d stations x %ld right-hand sides + %ld (%ld "
            "root-moment outputs x %d stations of a blade); %.1f s wall, %.1f s CPU\n",
            integ.getNumStepsTaken(), realizations, calls, calls / T[last], stations,
            realizations, calls - realizations * stations, outputs,
            air[0].getNumStations(), wall, cpu);

        // 8. The checks.
        bool ok = true;
        if (!(startTorque > 0 && wMin > 0)) {
            std::printf(
                "FAILED: the rotor does not start the way the lift at rest drives it "
                "(the air's torque %.3g N m, lowest speed %.3g rad/s)\n",
                startTorque, wMin);
            ok = false;
        }
        if (!(settle < 0.01)) {
            std::printf("FAILED: the rotor has not settled (%.2f %% change over the last "
                        "second)\n",
                        100 * settle);
            ok = false;
        }
        if (!bladesOk) {
            std::printf("FAILED: a blade is not bent downwind with a root flap moment "
                        "below the air's by the centrifugal relief\n");
            ok = false;
        }
        if (!(maxResidual < budgetTolerance)) {
            std::printf("FAILED: the energy budget does not close (residual %.2e J, "
                        "tolerance %.2e J)\n",
                        maxResidual, budgetTolerance);
            ok = false;
        }
        if (calls != stations * realizations + air[0].getNumStations() * outputs) {
            std::printf("FAILED: the load function was called %ld times, not once per "
                        "station per right-hand side and output (%ld)\n",
                        calls, stations * realizations + air[0].getNumStations() * outputs);
            ok = false;
        }
        if (!(maxMomentumResidual < momentumTolerance)) {
            std::printf(
                "FAILED: the angular momentum budget does not close (residual %.2e N "
                "m s, tolerance %.2e N m s)\n",
                maxMomentumResidual, momentumTolerance);
            ok = false;
        }
        return ok ? 0 : 1;
    } catch (const std::exception& e) {
        std::cerr << "rotor_in_wind: " << e.what() << "\n";
        return 1;
    }
}
