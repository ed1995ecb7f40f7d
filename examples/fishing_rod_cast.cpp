// fishing_rod_cast: a long flexible rod swung through a large angle.
//
// A tapered 2.7 m carbon fishing rod with a 10 g lure at its tip, held at the
// handle. The caster's wrist is a pin about the horizontal z axis whose angle
// follows a prescribed cast (a Motion): the rod starts tilted back at 100
// degrees from the horizontal, drooping under its own weight and the lure's
// (its static shape found by BeamSubsystem::solveStaticEquilibrium), is swung
// forward to 40 degrees in 0.5 s and held there. The rod loads up against the
// swing, the tip whips through, and the rod rings down, damped by its
// stiffness-proportional damping and the air.
//
// The tip rotates by far more than the second-order beam's accurate range
// (up to about a radian relative to the handle), so the rod is split into
// floating frames (BeamOptions::floatingFrames): each piece's second-order
// field only carries its deflection relative to its own frame. The pieces
// are reduced to two modes each, so that an explicit integrator's steps are
// not bounded by the short pieces' high modes.
//
// The program checks the energy budget: the change of the total energy
// equals the work of the cast Motion minus the energy dissipated by the
// rod's damping and drag, both integrated with the state. Exits non-zero if
// it does not close.
//
// Usage: fishing_rod_cast [--visualize] [--csv FILE]
#include "flexbeam/flexbeam.h"

#include <Simbody.h>
#include <cmath>
#include <cstdio>
#include <algorithm>
#include <cstring>
#include <functional>
#include <fstream>
#include <iostream>
#include <string>

using namespace SimTK;

namespace {

// The cast: the wrist angle moves from theta0 to theta1 in T by a cycloidal
// rest-to-rest profile (zero rate and acceleration at both ends), then holds.
class Cast : public Motion::Custom::Implementation {
public:
    Cast(double theta0, double theta1, double T) : theta0_(theta0), theta1_(theta1), T_(T) {}
    Motion::Level getLevel(const State&) const override { return Motion::Position; }
    void calcPrescribedPosition(const State& s, int, Real* q) const override {
        q[0] = value(s.getTime(), 0);
    }
    void calcPrescribedPositionDot(const State& s, int, Real* qd) const override {
        qd[0] = value(s.getTime(), 1);
    }
    void calcPrescribedPositionDotDot(const State& s, int, Real* qdd) const override {
        qdd[0] = value(s.getTime(), 2);
    }

private:
    double theta0_, theta1_, T_;
    double value(double t, int derivative) const {
        const double d = theta1_ - theta0_;
        if (t >= T_ || t <= 0)
            return derivative == 0 ? (t >= T_ ? theta1_ : theta0_) : 0.0;
        const double tau = t / T_, w = 2 * M_PI;
        switch (derivative) {
        case 0:
            return theta0_ + d * (tau - std::sin(w * tau) / w);
        case 1:
            return d / T_ * (1 - std::cos(w * tau));
        default:
            return d / (T_ * T_) * w * std::sin(w * tau);
        }
    }
};

// A scalar Measure of the state evaluated by a function at a given stage, so
// that Measure::Integrate can integrate powers with the state. (A template
// only because Simbody's measure-handle macros need one.)
template <class T> class PowerMeasure : public Measure_<T> {
public:
    SimTK_MEASURE_HANDLE_PREAMBLE(PowerMeasure, Measure_<T>);
    PowerMeasure(Subsystem& sub, Stage stage, std::function<T(const State&)> f)
        : Measure_<T>(sub, new Implementation(stage, std::move(f)),
                      AbstractMeasure::SetHandle()) {}
    SimTK_MEASURE_HANDLE_POSTSCRIPT(PowerMeasure, Measure_<T>);
};

template <class T> class PowerMeasure<T>::Implementation : public Measure_<T>::Implementation {
public:
    Implementation(Stage stage, std::function<T(const State&)> f)
        : Measure_<T>::Implementation(1), stage_(stage), f_(std::move(f)) {}
    Implementation* cloneVirtual() const override { return new Implementation(*this); }
    int getNumTimeDerivativesVirtual() const override { return 0; }
    Stage getDependsOnStageVirtual(int) const override { return stage_; }
    void calcCachedValueVirtual(const State& s, int, T& value) const override { value = f_(s); }

private:
    Stage stage_;
    std::function<T(const State&)> f_;
};

} // namespace

int main(int argc, char** argv) {
    try {
        bool visualize = false;
        std::string csv;
        for (int i = 1; i < argc; ++i) {
            if (std::strcmp(argv[i], "--visualize") == 0)
                visualize = true;
            else if (std::strcmp(argv[i], "--csv") == 0 && i + 1 < argc)
                csv = argv[++i];
            else {
                std::cerr << "usage: fishing_rod_cast [--visualize] [--csv FILE]\n";
                return 2;
            }
        }
        const double L = 2.7;                   // rod length, m
        const double theta0 = 100 * Pi / 180;   // back cast: tilted back past vertical
        const double theta1 = 40 * Pi / 180;    // forward stop
        const double castTime = 0.5;            // s
        const double duration = 3.0;            // s
        const Vec3 gravity(0, -9.81, 0);

        MultibodySystem system;
        SimbodyMatterSubsystem matter(system);
        GeneralForceSubsystem forces(system);
        Force::Gravity(forces, matter, gravity);
        flexbeam::BeamSubsystem beams(system); // the rod feels the Force::Gravity

        // The wrist and the handle: a pin about z at the origin; the rod
        // leaves the handle along the handle's x axis, 0.2 m from the pin.
        Body::Rigid handleBody(MassProperties(0.15, Vec3(0.1, 0, 0), Inertia(2e-4, 2e-3, 2e-3)));
        handleBody.addDecoration(Transform(Rotation(-Pi / 2, ZAxis), Vec3(0.1, 0, 0)),
                                 DecorativeCylinder(0.015, 0.1).setColor(Vec3(0.4, 0.25, 0.1)));
        MobilizedBody::Pin wrist(matter.Ground(), Transform(), handleBody, Transform());
        Motion::Custom(wrist, new Cast(theta0, theta1, castTime));

        // The rod: a hollow carbon tube whose diameter falls linearly from
        // butt to tip (u = 1 - 0.8 x/L), wall thickness in proportion, so
        // that the mass per length goes like u^2 and the bending stiffness
        // like u^4: 60 g/m and 20 N m^2 at the butt, 2.4 g/m and 0.032 N m^2
        // at the tip.
        const flexbeam::SectionProfile rod = flexbeam::SectionProfile::function(
            L,
            [L](double x) {
                const double u = 1 - 0.8 * x / L;
                flexbeam::BeamSection s;
                s.massPerLength = 0.060 * u * u;
                s.bendingStiffness = 20.0 * u * u * u * u;
                return s;
            },
            {});
        flexbeam::BeamOptions options;
        options.length = L;
        options.numElements = 18;
        options.floatingFrames = 6;          // 6 pieces of 3 elements
        options.modal.enabled = true;        // 2 modes per piece
        options.modal.numModes = 2;
        options.tipMass = 0.010;             // the lure, kg
        options.rayleighStiffness = 0.002;   // b2, s
        options.linearDrag = 0.05;           // N s/m^2
        flexbeam::Beam beam(beams, wrist, Transform(Vec3(0.2, 0, 0)), rod, options);

        // The cast's work and the rod's dissipation, integrated with the state.
        Measure::Integrate work(
            matter,
            PowerMeasure<Real>(matter, Stage::Acceleration,
                               [&](const State& s) { return matter.calcMotionPower(s); }),
            Measure::Zero(matter));
        Measure::Integrate dissipated(
            matter,
            PowerMeasure<Real>(matter, Stage::Velocity,
                               [&](const State& s) { return beams.calcDissipatedPower(s); }),
            Measure::Zero(matter));

        const Visualizer* viz =
            visualize ? flexbeam::openVisualizer(system, 1.0 / 30, &std::cerr) : nullptr;
        if (viz) {
            flexbeam::BeamDrawing drawing;
            drawing.radius = 0.012;
            drawing.colorByCurvature = true;
            drawing.curvatureScale = 1.0; // 1/m
            beams.setDrawing(drawing);
            std::cout << beams.describeDrawing();
        }

        // 1. The back cast pose, at rest: the rod droops under its weight and
        // the lure's. The wrist is prescribed, so only the rod is solved for.
        State state = system.realizeTopology();
        system.realize(state, Stage::Position);
        const flexbeam::BeamSubsystem::StaticSolution droop =
            beams.solveStaticEquilibrium(state);
        system.realize(state, Stage::Position);
        std::printf("static droop at the back cast pose (%d Newton iterations, residual %.1e): "
                    "tip %.3f m below the rod's axis, turned %.1f degrees\n",
                    droop.iterations, droop.residual, -beam.getTipDeflection(state),
                    -beam.getTipSlope(state) * 180 / Pi);

        // 2. The forward cast and the ring-down.
        RungeKuttaMersonIntegrator integ(system);
        integ.setAccuracy(1e-5);
        flexbeam::HistoryRecorder rec(system);
        rec.setUniformSampleTimes(0, 0.005, duration);
        rec.addMobilizerQ(wrist, 0, "wrist_angle", "rad");
        rec.addTipDeflection(beam, "tip_deflection");
        rec.addTipSlope(beam, "tip_slope");
        rec.addChannel("tip_x", "m",
                       [&](const State& s) { return beam.findPointLocationInGround(s, L)[0]; });
        rec.addChannel("tip_y", "m",
                       [&](const State& s) { return beam.findPointLocationInGround(s, L)[1]; });
        rec.addTotalEnergy(system, beams, "energy");
        rec.addChannel("motion_work", "J", [&](const State& s) { return work.getValue(s); });
        rec.addChannel("dissipated", "J", [&](const State& s) { return dissipated.getValue(s); });
        if (viz) { // the whole sweep of the rod: a view of the x-y plane from +z
            viz->report(state);
            viz->setCameraTransform(Transform(Vec3(1.0, 0.9, 5.0)));
            viz->setCameraFieldOfView(0.8);
        }
        integ.initialize(state);
        const flexbeam::HistoryRunResult result = rec.run(integ, duration);
        if (result.end != flexbeam::HistoryRunResult::End::ReachedFinalTime)
            throw std::runtime_error("the simulation stopped at t = " +
                                     std::to_string(result.time) + " s: " +
                                     beams.getDivergenceMessage());
        if (!csv.empty())
            rec.writeCsv(csv);

        // 3. What happened, and the energy budget.
        const std::vector<double>& t = rec.getTimes();
        const std::vector<double>& v = rec.getValues(1);
        const std::vector<double>& psi = rec.getValues(2);
        const std::vector<double>& E = rec.getValues(5);
        const std::vector<double>& W = rec.getValues(6);
        const std::vector<double>& D = rec.getValues(7);
        double maxV = 0, maxPsi = 0, maxBudget = 0, tMax = 0;
        for (std::size_t k = 0; k < t.size(); ++k) {
            if (std::abs(v[k]) > maxV) {
                maxV = std::abs(v[k]);
                tMax = t[k];
            }
            maxPsi = std::max(maxPsi, std::abs(psi[k]));
            maxBudget = std::max(maxBudget, std::abs(E[k] - E[0] - W[k] + D[k]));
        }
        std::printf("   t [s]  wrist [deg]  tip deflection [m]  tip angle [deg]\n");
        for (std::size_t k = 0; k < t.size(); k += 40)
            std::printf("%8.3f %12.1f %19.3f %16.1f\n", t[k], rec.getValues(0)[k] * 180 / Pi,
                        v[k], psi[k] * 180 / Pi);
        std::printf("largest tip deflection %.3f m (%.0f %% of the rod) at t = %.3f s, tip turned "
                    "up to %.0f degrees relative to the handle; %ld steps\n",
                    maxV, 100 * maxV / L, tMax, maxPsi * 180 / Pi, result.steps);
        std::printf("energy budget: E - E0 - (work of the cast) + (dissipated) within %.2e J "
                    "(the cast did up to %.3f J, the rod dissipated %.3f J)\n",
                    maxBudget, *std::max_element(W.begin(), W.end()), D.back());
        return maxBudget < 1e-4 * std::max(1.0, *std::max_element(W.begin(), W.end())) ? 0 : 1;
    } catch (const std::exception& e) {
        std::cerr << "fishing_rod_cast: " << e.what() << "\n";
        return 1;
    }
}
