#ifndef FLEXBEAM_BEAM_MEASURE_H
#define FLEXBEAM_BEAM_MEASURE_H
/** @file
A beam's outputs as SimTK Measures, so that they plug into Simbody's
reporting and event handling (Measure::Integrate, Measure::Extreme,
Measure::Delay, TriggeredEventHandler), and an event handler that stops a
simulation when a Measure crosses a limit (for example a stress limit). */

#include "flexbeam/simbody/Beam.h"
#include "flexbeam/model/SectionLoads.h"

#include <Simbody.h>
#include <string>

namespace flexbeam {

/** One scalar output of a Beam as a Measure_<Real>. Its value is computed
when first asked for at a state (and cached there), so a measure that
nobody reads costs nothing. Tip quantities depend on Stage::Position, loads
and stresses on Stage::Acceleration. The Beam's system must outlive it. */
class BeamMeasure : public SimTK::Measure_<SimTK::Real> {
public:
    /** What the measure reports (SI units; loads by the method given to the
    constructor, in the sign convention of SectionLoads.h). */
    enum class Quantity {
        TipDeflection,           ///< u2(L) along y_F, m
        TipOutOfPlaneDeflection, ///< u3(L) along z_F, m
        TipTwist,                ///< phi(L), rad
        RootAxialForce,          ///< N(0), N
        RootShearForce,          ///< V_y(0), N
        RootBendingMoment,       ///< M_z(0), N m
        RootOutOfPlaneMoment,    ///< M_y(0), N m
        RootTorque,              ///< T(0), N m
        MaxFibreStress,          ///< max over the nodes of the fibre stress, Pa
        LocalRotation            ///< Beam::getLocalRotation(), the range indicator, rad
    };
    /** A measure of @p quantity of @p beam, owned by @p beams. */
    BeamMeasure(BeamSubsystem& beams, const Beam& beam, Quantity quantity,
                SectionLoadMethod method = SectionLoadMethod::ForceSummation);
    /** Name of a quantity, with its unit (for reports). */
    static std::string nameOf(Quantity quantity);
    class Implementation;
};

/** Stops the simulation (TimeStepper/Integrator termination) when
@p measure rises through @p limit: the event is located to the
integrator's accuracy, the reason is printed on std::cout when @p verbose,
and hasFired() tells afterwards. Add it with
MultibodySystem::addEventHandler() (the system takes ownership). */
class StopAtLimit : public SimTK::TriggeredEventHandler {
public:
    /** @p measure is read at Stage::Acceleration; @p what names it in the
    message. */
    StopAtLimit(const SimTK::Measure_<SimTK::Real>& measure, double limit, std::string what,
                bool verbose = true);
    /** limit - measure: a trigger function that crosses zero downwards. */
    SimTK::Real getValue(const SimTK::State& state) const override;
    /** Requests termination. */
    void handleEvent(SimTK::State& state, SimTK::Real accuracy,
                     bool& shouldTerminate) const override;
    /** Whether the limit was reached. */
    bool hasFired() const { return fired_; }
    /** Time at which it was reached, s (NaN before). */
    double firedAt() const { return firedAt_; }

private:
    SimTK::Measure_<SimTK::Real> measure_;
    double limit_;
    std::string what_;
    bool verbose_;
    mutable bool fired_ = false;
    mutable double firedAt_;
};

} // namespace flexbeam
#endif
