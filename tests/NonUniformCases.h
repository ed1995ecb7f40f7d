#ifndef FLEXBEAM_TESTS_NON_UNIFORM_CASES_H
#define FLEXBEAM_TESTS_NON_UNIFORM_CASES_H
// The non-uniform beams of the tests and of the non-uniform validation: a
// stepped beam, a depth-tapered one, their references (NonUniformCantilever.h)
// and the yardstick of the discretization error, the uniform beam on the
// same mesh.

#include "ModelSupport.h"
#include "reference/NonUniformCantilever.h"
#include "reference/RotatingCantilever.h"

#include <array>
#include <cmath>
#include <vector>

namespace flexbeam::test {

/// Mass-like properties times @p fm, stiffnesses times @p fk.
inline BeamSection scaledSection(BeamSection s, double fm, double fk) {
    s.massPerLength *= fm;
    s.polarInertiaPerLength *= fm;
    s.rotaryInertiaY *= fm;
    s.rotaryInertiaZ *= fm;
    s.axialStiffness *= fk;
    s.bendingStiffness *= fk;
    s.outOfPlaneBendingStiffness *= fk;
    s.torsionalStiffness *= fk;
    return s;
}

/// A 3-D section (Example 4.2's strip with out-of-plane bending, torsion and
/// section inertias).
inline BeamSection nonUniformRootSection() {
    BeamSection s = example2Section();
    s.outOfPlaneBendingStiffness = 2.0 * s.bendingStiffness;
    s.torsionalStiffness = 2.0;
    s.polarInertiaPerLength = 1e-4;
    s.rotaryInertiaY = 4e-5;
    s.rotaryInertiaZ = 6e-5;
    return s;
}

/// The depth taper u = 1 - c x / L: rho A and EA ~ u, the bending and
/// torsional stiffnesses and the section inertias ~ u^3 (polynomials the
/// quadrature integrates exactly).
inline SectionProfile depthTaper(const BeamSection& root, double L, double c) {
    return SectionProfile::function(L, [root, L, c](double x) {
        const double u = 1 - c * x / L, u3 = u * u * u;
        BeamSection s = root;
        s.massPerLength *= u;
        s.axialStiffness *= u;
        s.bendingStiffness *= u3;
        s.outOfPlaneBendingStiffness *= u3;
        s.torsionalStiffness *= u3;
        s.polarInertiaPerLength *= u3;
        s.rotaryInertiaY *= u3;
        s.rotaryInertiaZ *= u3;
        return s;
    });
}

inline BeamOptions beamOptions(double L, int n) {
    BeamOptions o;
    o.length = L;
    o.numElements = n;
    return o;
}

/// Two uniform parts: the root part on [0, a L], the tip part 5 times softer
/// and 2.5 times lighter.
struct SteppedCase {
    double L = 1.0, a = 0.5;
    BeamSection root = example2Section();
    BeamSection tip() const { return scaledSection(root, 1 / 2.5, 1 / 5.0); }
    SectionProfile profile() const {
        return SectionProfile::steps({a * L, L}, {root, tip()});
    }
    /// The first three frequencies, rad/s, from the closed-form frequency
    /// equation.
    std::vector<double> reference() const {
        return reference::steppedFrequencies(
            {{a * L, root.bendingStiffness, root.massPerLength},
             {(1 - a) * L, tip().bendingStiffness, tip().massPerLength}},
            3);
    }
    /// The same beam spinning at lambda (the root's nondimensional rate,
    /// hub radius 0.1 L), by shooting; flap or lead-lag.
    reference::NonUniformCantilever shooting(bool flap, double lambda) const {
        reference::NonUniformCantilever r;
        r.length = L;
        const BeamSection R = root, T = tip();
        const double b = a * L;
        r.EI = [R, T, b](double x) {
            return x < b ? R.bendingStiffness : T.bendingStiffness;
        };
        r.rho = [R, T, b](double x) { return x < b ? R.massPerLength : T.massPerLength; };
        r.breaks = {b};
        r.spin =
            lambda * std::sqrt(R.bendingStiffness / (R.massPerLength * L * L * L * L));
        r.hubRadius = 0.1 * L;
        r.leadLag = !flap;
        return r;
    }
};

/// The depth-tapered cantilever (c = 0.5: the tip half as deep as the root).
struct TaperCase {
    double L = 1.8, c = 0.5;
    BeamSection root = nonUniformRootSection();
    SectionProfile profile() const { return depthTaper(root, L, c); }
    /// Spinning at lambda = Omega L^2 sqrt(rho0 / EI0) (root values, hub
    /// radius 0.1 L), by shooting; flap (EI_y) or lead-lag (EI_z).
    reference::NonUniformCantilever shooting(bool flap, double lambda) const {
        reference::NonUniformCantilever r;
        r.length = L;
        const double EI0 = flap ? root.outOfPlaneBendingStiffness : root.bendingStiffness,
                     rho0 = root.massPerLength, Lc = L, cc = c;
        r.EI = [EI0, Lc, cc](double x) { return EI0 * std::pow(1 - cc * x / Lc, 3); };
        r.rho = [rho0, Lc, cc](double x) { return rho0 * (1 - cc * x / Lc); };
        r.spin = lambda * std::sqrt(EI0 / (rho0 * L * L * L * L));
        r.hubRadius = 0.1 * L;
        r.leadLag = !flap;
        r.steps = 3000;
        return r;
    }
    /// The static tip deflection under a tip force P in closed form:
    /// P int_0^L (L - x)^2 / EI(x) dx with EI = EI0 u^3, u = 1 - c x/L,
    /// = P L^3 / (c^3 EI0) [-a^2 / (2 u^2) - 2 a / u + ln u] from 1 - c to 1,
    /// a = c - 1.
    double tipDeflection(double P) const {
        const double a = c - 1, EI0 = root.bendingStiffness;
        auto F = [a](double u) { return -a * a / (2 * u * u) - 2 * a / u + std::log(u); };
        return P * L * L * L / (c * c * c * EI0) * (F(1.0) - F(1 - c));
    }
};

/// The first three frequencies (rad/s) of @p m spinning at @p Omega about
/// z_F with F at @p r from the axis, of the flap (w3) or lag (w2) family.
inline Eigen::VectorXd spinningFrequencies(const BeamModel& m, double Omega, double r,
                                           bool flap) {
    using Dof = BeamMesh::Dof;
    return familyFrequencies(spinStiffness(m, Omega, r), m.mass().toDense(),
                             flap ? familyDofs(m, {Dof::OutOfPlane, Dof::OutOfPlaneSlope})
                                  : familyDofs(m, {Dof::Transverse, Dof::Slope}))
        .head(3);
}

/// Relative errors of the first three FE frequencies of the uniform
/// clamped-free beam on n equal elements (exact: beta_k^2 sqrt(EI / rho
/// L^4)): the yardstick of the discretization error on the same mesh.
inline std::array<double, 3> uniformBeamErrors(int n) {
    const BeamSection s = example2Section();
    const Eigen::VectorXd w = BeamModel(s, beamOptions(1.0, n)).naturalFrequencies();
    const double beta[3] = {1.875104068711961, 4.694091132974175, 7.854757438237613};
    std::array<double, 3> e{};
    for (int k = 0; k < 3; ++k) {
        const double exact =
            beta[k] * beta[k] * std::sqrt(s.bendingStiffness / s.massPerLength);
        e[k] = std::abs(w[k] - exact) / exact;
    }
    return e;
}

/// The same yardstick spinning at lambda (hub radius 0.1 L), against the
/// shooting solution of RotatingCantilever.h (flap; lead-lag omega^2 = flap
/// omega^2 - Omega^2).
inline std::array<double, 3> uniformSpinningBeamErrors(int n, double lambda, bool flap) {
    if (lambda == 0)
        return uniformBeamErrors(n);
    BeamSection s = example2Section();
    s.outOfPlaneBendingStiffness = s.bendingStiffness;
    const double L = 1.0,
                 t = std::sqrt(s.massPerLength * L * L * L * L / s.bendingStiffness);
    BeamOptions o = beamOptions(L, n);
    o.outOfPlaneBending = true;
    const Eigen::VectorXd w =
        spinningFrequencies(BeamModel(s, o), lambda / t, 0.1 * L, flap);
    reference::RotatingCantilever rc;
    rc.speed = lambda;
    rc.hubRadius = 0.1;
    const std::vector<double> ref = flap ? rc.flapwise(3) : rc.leadLag(3);
    std::array<double, 3> e{};
    for (int k = 0; k < 3; ++k)
        e[k] = std::abs(w[k] * t - ref[k]) / ref[k];
    return e;
}

inline double observedOrder(double coarse, double fine, double ratio) {
    return std::log(coarse / fine) / std::log(ratio);
}

} // namespace flexbeam::test
#endif
