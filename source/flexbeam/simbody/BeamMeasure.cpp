// Beam outputs as Simbody Measures, and a limit-stop event handler.

#include "flexbeam/simbody/BeamMeasure.h"

#include <iostream>
#include <limits>

namespace flexbeam {

class BeamMeasure::Implementation : public SimTK::Measure_<SimTK::Real>::Implementation {
public:
    Implementation(const Beam& beam, Quantity quantity, SectionLoadMethod method)
        : SimTK::Measure_<SimTK::Real>::Implementation(1), beam_(beam), quantity_(quantity),
          method_(method) {}
    Implementation* cloneVirtual() const override { return new Implementation(*this); }
    int getNumTimeDerivativesVirtual() const override { return 0; }
    SimTK::Stage getDependsOnStageVirtual(int) const override {
        return isTip() ? SimTK::Stage::Position : SimTK::Stage::Acceleration;
    }
    void calcCachedValueVirtual(const SimTK::State& s, int,
                                SimTK::Real& value) const override {
        switch (quantity_) {
        case Quantity::TipDeflection:
            value = beam_.getTipDeflection(s);
            return;
        case Quantity::TipOutOfPlaneDeflection:
            value = beam_.getTipOutOfPlaneDeflection(s);
            return;
        case Quantity::TipTwist:
            value = beam_.getTipTwist(s);
            return;
        case Quantity::MaxFibreStress:
            value = beam_.calcMaxFibreStress(s, method_).stress;
            return;
        case Quantity::LocalRotation:
            value = beam_.getLocalRotation(s);
            return;
        default:
            break;
        }
        const SectionLoads l = beam_.calcSectionLoads(s, 0.0, method_);
        switch (quantity_) {
        case Quantity::RootAxialForce:
            value = l.N;
            break;
        case Quantity::RootShearForce:
            value = l.Vy;
            break;
        case Quantity::RootBendingMoment:
            value = l.Mz;
            break;
        case Quantity::RootOutOfPlaneMoment:
            value = l.My;
            break;
        default:
            value = l.T;
            break;
        }
    }

private:
    bool isTip() const {
        return quantity_ == Quantity::TipDeflection || quantity_ == Quantity::LocalRotation ||
               quantity_ == Quantity::TipOutOfPlaneDeflection ||
               quantity_ == Quantity::TipTwist;
    }
    Beam beam_;
    Quantity quantity_;
    SectionLoadMethod method_;
};

BeamMeasure::BeamMeasure(BeamSubsystem& beams, const Beam& beam, Quantity quantity,
                         SectionLoadMethod method)
    : SimTK::Measure_<SimTK::Real>(beams, new Implementation(beam, quantity, method),
                                   SimTK::AbstractMeasure::SetHandle()) {}

std::string BeamMeasure::nameOf(Quantity q) {
    switch (q) {
    case Quantity::TipDeflection:
        return "tip deflection (m)";
    case Quantity::TipOutOfPlaneDeflection:
        return "tip out-of-plane deflection (m)";
    case Quantity::TipTwist:
        return "tip twist (rad)";
    case Quantity::RootAxialForce:
        return "root axial force (N)";
    case Quantity::RootShearForce:
        return "root shear force (N)";
    case Quantity::RootBendingMoment:
        return "root bending moment (N m)";
    case Quantity::RootOutOfPlaneMoment:
        return "root out-of-plane bending moment (N m)";
    case Quantity::RootTorque:
        return "root torque (N m)";
    case Quantity::MaxFibreStress:
        return "maximum fibre stress (Pa)";
    case Quantity::LocalRotation:
        return "largest local rotation of a section (rad)";
    }
    return "?";
}

StopAtLimit::StopAtLimit(const SimTK::Measure_<SimTK::Real>& measure, double limit,
                         std::string what, bool verbose)
    : SimTK::TriggeredEventHandler(SimTK::Stage::Acceleration), measure_(measure),
      limit_(limit), what_(std::move(what)), verbose_(verbose),
      firedAt_(std::numeric_limits<double>::quiet_NaN()) {
    getTriggerInfo().setTriggerOnRisingSignTransition(false);
}

SimTK::Real StopAtLimit::getValue(const SimTK::State& s) const {
    return limit_ - measure_.getValue(s);
}

void StopAtLimit::handleEvent(SimTK::State& s, SimTK::Real, bool& shouldTerminate) const {
    fired_ = true;
    firedAt_ = s.getTime();
    shouldTerminate = true;
    if (verbose_)
        std::cout << "flexbeam::StopAtLimit: " << what_ << " reached its limit " << limit_
                  << " at t = " << s.getTime() << " s; stopping the simulation\n";
}

} // namespace flexbeam
