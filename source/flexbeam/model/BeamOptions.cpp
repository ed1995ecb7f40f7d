#include "flexbeam/model/BeamOptions.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <sstream>
#include <stdexcept>
#include <string>

namespace flexbeam {

namespace detail {
void rejectInput(const std::string& parameter, double value, const std::string& unit,
                 const std::string& rule) {
    std::ostringstream os;
    os.precision(10);
    os << "flexbeam: " << parameter << " must " << rule << ", got " << value;
    if (!unit.empty())
        os << " " << unit;
    throw std::invalid_argument(os.str());
}
} // namespace detail

namespace {

void requirePositive(const std::string& name, double v, const std::string& unit) {
    if (!std::isfinite(v) || !(v > 0))
        detail::rejectInput(name, v, unit, "be positive and finite");
}

void requireNonNegative(const std::string& name, double v, const std::string& unit) {
    if (!std::isfinite(v) || v < 0)
        detail::rejectInput(name, v, unit, "be non-negative and finite");
}

// Symmetric positive semi-definite (Sylvester's criterion on all principal
// minors, with a relative tolerance).
void validateTipInertia(const TipInertia& J) {
    const double e[6] = {J.xx, J.yy, J.zz, J.xy, J.xz, J.yz};
    const char* names[6] = {"xx", "yy", "zz", "xy", "xz", "yz"};
    double scale = 0;
    for (int i = 0; i < 6; ++i) {
        if (!std::isfinite(e[i]))
            detail::rejectInput(std::string("BeamOptions.tipInertia.") + names[i], e[i],
                                "kg m^2", "be finite");
        scale = std::max(scale, std::abs(e[i]));
    }
    const double tol = 1e-12 * scale;
    for (int i = 0; i < 3; ++i)
        if (e[i] < -tol)
            detail::rejectInput(std::string("BeamOptions.tipInertia.") + names[i], e[i],
                                "kg m^2", "be non-negative (a principal minor)");
    const double mxy = J.xx * J.yy - J.xy * J.xy, mxz = J.xx * J.zz - J.xz * J.xz,
                 myz = J.yy * J.zz - J.yz * J.yz;
    const double det = J.xx * myz - J.xy * (J.xy * J.zz - J.yz * J.xz) +
                       J.xz * (J.xy * J.yz - J.yy * J.xz);
    for (double minor : {mxy, mxz, myz})
        if (minor < -tol * scale)
            detail::rejectInput("BeamOptions.tipInertia (a 2 x 2 principal minor)", minor,
                                "kg^2 m^4", "be non-negative: positive semi-definite");
    if (det < -tol * scale * scale)
        detail::rejectInput("BeamOptions.tipInertia (determinant)", det, "kg^3 m^6",
                            "be non-negative: positive semi-definite");
}

} // namespace

int dofsPerNodeOf(const BeamOptions& o) {
    return 2 + (o.axialDofs ? 1 : 0) + (o.outOfPlaneBending ? 2 : 0) + (o.torsion ? 1 : 0);
}

ModalOptions ModalOptions::resolvedBy(double dt) {
    if (!std::isfinite(dt) || !(dt > 0))
        detail::rejectInput("ModalOptions::resolvedBy: the report interval dt", dt, "s",
                            "be positive and finite");
    ModalOptions m;
    m.enabled = true;
    m.cutoffFrequency = M_PI / dt;
    return m;
}

void validateBeamSection(const BeamSection& s, const BeamOptions& o) {
    requirePositive("BeamSection.massPerLength (rho)", s.massPerLength, "kg/m");
    requirePositive("BeamSection.bendingStiffness (EI)", s.bendingStiffness, "N m^2");
    if (o.axialDofs)
        requirePositive("BeamSection.axialStiffness (EA, axial DOFs on)",
                        s.axialStiffness, "N");
    else
        requireNonNegative("BeamSection.axialStiffness (EA)", s.axialStiffness, "N");
    if (!std::isnan(s.outOfPlaneBendingStiffness)) {
        if (o.outOfPlaneBending)
            requirePositive("BeamSection.outOfPlaneBendingStiffness (EI_y, out-of-plane "
                            "bending on)",
                            s.outOfPlaneBendingStiffness, "N m^2");
        else
            requireNonNegative("BeamSection.outOfPlaneBendingStiffness (EI_y)",
                               s.outOfPlaneBendingStiffness, "N m^2");
    }
    if (o.torsion) {
        requirePositive("BeamSection.torsionalStiffness (GJ, torsion on)",
                        s.torsionalStiffness, "N m^2");
        requirePositive("BeamSection.polarInertiaPerLength (rho I_p, torsion on)",
                        s.polarInertiaPerLength, "kg m");
    } else {
        requireNonNegative("BeamSection.torsionalStiffness (GJ)", s.torsionalStiffness,
                           "N m^2");
        requireNonNegative("BeamSection.polarInertiaPerLength (rho I_p)",
                           s.polarInertiaPerLength, "kg m");
    }
    // Stress data are optional (NaN: not given) but, when given, physical.
    if (!std::isnan(s.stress.area))
        requirePositive("BeamSection.stress.area", s.stress.area, "m^2");
    if (!std::isnan(s.stress.sectionModulusZ))
        requirePositive("BeamSection.stress.sectionModulusZ", s.stress.sectionModulusZ,
                        "m^3");
    if (!std::isnan(s.stress.sectionModulusY))
        requirePositive("BeamSection.stress.sectionModulusY", s.stress.sectionModulusY,
                        "m^3");
    requireNonNegative("BeamSection.rotaryInertiaY (rho I_y)", s.rotaryInertiaY, "kg m");
    requireNonNegative("BeamSection.rotaryInertiaZ (rho I_z)", s.rotaryInertiaZ, "kg m");
    if (o.bendingRotaryInertia) {
        // A rigid section turning with the slopes must have a physical
        // inertia: each principal moment at most the sum of the other two.
        const double jx = s.polarInertiaPerLength, jy = s.rotaryInertiaY,
                     jz = s.rotaryInertiaZ, tol = 1e-12 * (jx + jy + jz);
        const double excess =
            std::max({jx - jy - jz, jy - jx - jz, jz - jx - jy});
        if (excess > tol)
            detail::rejectInput(
                "the section inertia (rho I_p, rho I_y, rho I_z) with "
                "BeamOptions.bendingRotaryInertia: the largest principal moment minus the "
                "sum of the other two",
                excess, "kg m", "be <= 0 (triangle inequality of a rigid body's inertia)");
    }
}

void validateBeamOptions(const BeamOptions& o) {
    using detail::rejectInput;
    requirePositive("BeamOptions.length (L)", o.length, "m");
    if (o.elementLengths.empty()) {
        if (o.numElements < 1 || o.numElements > 100000)
            rejectInput("BeamOptions.numElements", o.numElements, "",
                        "be in [1, 100000]");
    } else {
        double sum = 0;
        for (std::size_t i = 0; i < o.elementLengths.size(); ++i) {
            requirePositive("BeamOptions.elementLengths[" + std::to_string(i) + "]",
                            o.elementLengths[i], "m");
            sum += o.elementLengths[i];
        }
        if (std::abs(sum - o.length) > 1e-9 * o.length)
            rejectInput("sum of BeamOptions.elementLengths", sum, "m",
                        "equal BeamOptions.length = " + std::to_string(o.length) + " m");
    }
    const int numElementsInUse =
        o.elementLengths.empty() ? o.numElements : int(o.elementLengths.size());
    if (o.floatingFrames < 1 || o.floatingFrames > numElementsInUse)
        rejectInput("BeamOptions.floatingFrames (k)", o.floatingFrames, "",
                    "lie in [1, " + std::to_string(numElementsInUse) +
                        "] (at least one frame, at most one per element)");
    if (o.inertia != InertiaModel::Automatic && o.inertia != InertiaModel::SecondOrder &&
        o.inertia != InertiaModel::ExactField)
        rejectInput("BeamOptions.inertia", double(static_cast<int>(o.inertia)), "",
                    "be InertiaModel::Automatic, SecondOrder or ExactField");
    requireNonNegative("BeamOptions.tipMass (m_t)", o.tipMass, "kg");
    if (!std::isnan(o.tipMassPosition) &&
        (!std::isfinite(o.tipMassPosition) || !(o.tipMassPosition > 0) ||
         o.tipMassPosition > o.length))
        rejectInput("BeamOptions.tipMassPosition (L_t)", o.tipMassPosition, "m",
                    "lie in (0, L] with L = " + std::to_string(o.length) + " m");
    requireNonNegative("BeamOptions.tipRotaryInertia", o.tipRotaryInertia, "kg m^2");
    validateTipInertia(o.tipInertia);
    requireNonNegative("BeamOptions.rayleighMass (b1)", o.rayleighMass, "1/s");
    requireNonNegative("BeamOptions.rayleighStiffness (b2)", o.rayleighStiffness, "s");
    for (const auto& [name, d] :
         {std::pair<const char*, const RayleighDamping*>{"axialDamping", &o.axialDamping},
          {"outOfPlaneDamping", &o.outOfPlaneDamping},
          {"torsionDamping", &o.torsionDamping}}) {
        if (!std::isnan(d->mass))
            requireNonNegative(std::string("BeamOptions.") + name + ".mass (b1)", d->mass,
                               "1/s");
        if (!std::isnan(d->stiffness))
            requireNonNegative(std::string("BeamOptions.") + name + ".stiffness (b2)",
                               d->stiffness, "s");
    }
    requireNonNegative("BeamOptions.linearDrag (beta1)", o.linearDrag, "N s/m^2");
    requireNonNegative("BeamOptions.quadraticDrag (beta2)", o.quadraticDrag, "N s^2/m^3");
    if (!std::isnan(o.deflectionScale))
        requirePositive("BeamOptions.deflectionScale", o.deflectionScale, "m");
    if (!std::isnan(o.divergenceLimit))
        requirePositive("BeamOptions.divergenceLimit", o.divergenceLimit, "m");
    if (!(o.rangeLimit > 0)) // NaN fails too; infinity switches the warning off
        detail::rejectInput("BeamOptions.rangeLimit", o.rangeLimit, "rad",
                            "be positive (infinity: no warning)");
    if (!(o.outOfPlaneLoadShare > 0)) // NaN fails too; infinity switches the warning off
        detail::rejectInput("BeamOptions.outOfPlaneLoadShare", o.outOfPlaneLoadShare, "",
                            "be positive (a share of the in-plane load; infinity: no warning)");
    const ModalOptions& m = o.modal;
    if (m.enabled) {
        const int ne =
            o.elementLengths.empty() ? o.numElements : int(o.elementLengths.size());
        const int ndof = ne * dofsPerNodeOf(o);
        if (std::isnan(m.cutoffFrequency)) {
            if (m.numModes == 0)
                rejectInput("BeamOptions.modal.numModes (k)", m.numModes, "",
                            "lie in [1, " + std::to_string(ndof) +
                                "] when modal.enabled: set modal.numModes = k (the k lowest "
                                "modes) or modal.cutoffFrequency (every mode below it, rad/s)");
            if (m.numModes < 1 || m.numModes > ndof)
                rejectInput("BeamOptions.modal.numModes (k)", m.numModes, "",
                            "lie in [1, " + std::to_string(ndof) +
                                "] (1 <= k <= number of FE coordinates)");
        } else {
            requirePositive("BeamOptions.modal.cutoffFrequency", m.cutoffFrequency,
                            "rad/s");
            if (m.numModes != 0)
                rejectInput("BeamOptions.modal.numModes", m.numModes, "",
                            "be 0 when cutoffFrequency selects the modes");
        }
        if (!std::isfinite(m.spinRate))
            rejectInput("BeamOptions.modal.spinRate", m.spinRate, "rad/s", "be finite");
        requireNonNegative("BeamOptions.modal.spinRadius", m.spinRadius, "m");
    }
}

void validateBeamInput(const BeamSection& section, const BeamOptions& options) {
    validateBeamSection(section, options);
    validateBeamOptions(options);
}

} // namespace flexbeam
