// BeamModel's load outputs: the outboard part's load on the inboard part by
// force summation (momentum balance of the part beyond the cut) or from the
// deformation (SectionLoads.h, source/DESIGN.md §8). Part of BeamModel's
// implementation (BeamModel.cpp holds the rest).

#include "flexbeam/model/BeamModel.h"

#include "flexbeam/model/detail/Damping.h"
#include "flexbeam/model/detail/InertiaAssembly.h"
#include "flexbeam/model/detail/Quadrature.h"
#include "flexbeam/model/detail/RigidAttachment.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace flexbeam {

namespace {

void checkStation(const char* function, double station, double L) {
    if (!(station >= 0 && station <= L))
        throw std::invalid_argument(std::string("flexbeam::BeamModel::") + function +
                                    ": station must lie in [0, L] = [0, " +
                                    std::to_string(L) + "] m, got " +
                                    std::to_string(station) + " m");
}

void checkSize(const char* function, const char* what, long got, long want) {
    if (got != want)
        throw std::invalid_argument(std::string("flexbeam::BeamModel::") + function +
                                    ": " + what + " has " + std::to_string(got) +
                                    " entries, the model needs " + std::to_string(want));
}

} // namespace

detail::SecondOrderInertia<BandMatrix> BeamModel::inertiaBeyond(double from) const {
    // The same parts as the whole beam's T2 (constructor), restricted to
    // [from, L]: the line density, the tip mass, the sections' rotation, the
    // tip body and the attached bodies at stations >= from.
    const SectionProfile& profile = profile_;
    std::vector<PointMass> tip;
    if (options_.tipMass > 0 && tipX_ >= from)
        tip.push_back({options_.tipMass, tipX_});
    std::vector<double> breaks = profile.breaks();
    breaks.push_back(from);
    detail::SecondOrderInertia<BandMatrix> t = detail::translationalInertia(assembleMoments(
        mesh_, options_.model,
        [&profile, from](double s) { return s >= from ? profile.at(s).massPerLength : 0.0; },
        tip, breaks));
    detail::addSectionRotaryInertia(t, mesh_, profile, options_.bendingRotaryInertia, from);
    const int kd = mesh_.halfBandwidth();
    const AttachedBody tipJ = tipBody();
    if (tipX_ >= from && tipJ.inertia.cwiseAbs().maxCoeff() > 0)
        detail::foldAttachment(t, detail::attachmentCoefficients(tipJ),
                               detail::sectionRows(mesh_, tipX_), BandMatrix(), kd);
    for (const auto& a : fe_.bodies)
        if (a.k.station >= from)
            detail::foldAttachment(t, a.k, a.S, a.Ds, kd);
    return t;
}

Vector6d BeamModel::outboardLoad(double station, const Eigen::VectorXd& x,
                                 const Eigen::VectorXd& xd, const Eigen::VectorXd& xdd,
                                 const FrameMotion& V, const Vector6d& A,
                                 const std::vector<Vector6d>& portWrenches,
                                 const Vector6d& appliedBeyond) const {
    checkStation("outboardLoad", station, length());
    checkSize("outboardLoad", "x", x.size(), numCoordinates());
    checkSize("outboardLoad", "xd", xd.size(), numCoordinates());
    checkSize("outboardLoad", "xdd", xdd.size(), numCoordinates());
    if (!portWrenches.empty())
        checkSize("outboardLoad", "portWrenches", long(portWrenches.size()),
                  numAttachedBodies());
    if (exact_) {
        // The same balance with the exact field of the part beyond the cut.
        const detail::ExactField seg = detail::buildExactField(
            mesh_, profile_, options_, tipX_, tipBody(), bodies_, basis_, station);
        const detail::ExactInertia ex = detail::exactInertia(seg, options_, x, xd, V);
        Vector6d W = appliedBeyond + ex.dragOnHub - ex.hA - ex.A * A - ex.E.transpose() * xdd;
        for (int j = 0; j < numAttachedBodies() && !portWrenches.empty(); ++j)
            if (bodies_[j].station >= station)
                W += ex.ports[j].port.T.transpose() * portWrenches[j];
        return W;
    }
    const Eigen::VectorXd q = toFE(x), qd = toFE(xd), qdd = toFE(xdd);

    // Momentum balance of the part beyond the cut: the load it exerts on the
    // rest is what acts on it from outside minus the rate of its momentum,
    // dP/dt = b + A_seg A + E_seg^T qdd (gravity is in A = (alpha, a - g)).
    const detail::SecondOrderInertia<BandMatrix> seg = inertiaBeyond(station);
    const detail::InertiaAtState s = detail::inertiaAtState(seg, q, qd);
    Vector6d W = appliedBeyond - detail::momentumRateTerms(s, qd, V.omega) - s.A * A -
                 s.E.transpose() * qdd;
    if (options_.linearDrag > 0 || options_.quadraticDrag > 0) {
        detail::FeOperators drag;
        detail::assembleDragInertia(mesh_, options_, kDragStations, station, drag.unitLine,
                                    drag.dragStations);
        W += detail::dragForces(drag, options_, q, qd, V).onHub;
    }
    for (int j = 0; j < numAttachedBodies() && !portWrenches.empty(); ++j) {
        const auto& body = fe_.bodies[j];
        if (body.k.station < station)
            continue;
        const detail::SectionPort port =
            detail::sectionPort(body, detail::sectionState(body, q, qd), V);
        W += port.T.transpose() * portWrenches[j];
    }
    return W;
}

SectionLoads BeamModel::elasticSectionLoads(const Eigen::VectorXd& q,
                                            double station) const {
    checkStation("elasticSectionLoads", station, length());
    checkSize("elasticSectionLoads", "q", q.size(), numDofs());
    const ElementShape sh = mesh_.shapeAt(station);
    const int e = mesh_.elementOf(station);
    const double h = mesh_.nodes()[e + 1] - mesh_.nodes()[e];
    // Third derivatives of the Hermite cubics (w_a, psi_a, w_b, psi_b) of
    // the element: constant.
    const double d3[4] = {12 / (h * h * h), 6 / (h * h), -12 / (h * h * h), 6 / (h * h)};
    // The section at the station (the tip side at a step) and, for the
    // shear V = -(EI w'')' = -EI w''' - EI' w'', the slope of its stiffness.
    const BeamSection section = profile_.at(station);
    const BeamSection slope = profile_.slopeAt(station);
    const double EIz = section.bendingStiffness;
    const double EIy = detail::outOfPlaneStiffnessOf(section);
    const double dEIz = slope.bendingStiffness;
    const double dEIy = detail::outOfPlaneStiffnessOf(slope);
    const double kz = detail::dotRow(sh.idx2, sh.ddn2, q);
    const double ky = detail::dotRow(sh.idx3, sh.ddn2, q);
    SectionLoads l;
    l.N = section.axialStiffness * detail::dotRow(sh.idx1, sh.dn1, q);
    l.Mz = EIz * kz;
    l.My = -EIy * ky;
    l.Vy = -EIz * detail::dotRow(sh.idx2, d3, q);
    l.Vz = -EIy * detail::dotRow(sh.idx3, d3, q);
    if (dEIz != 0)
        l.Vy -= dEIz * kz;
    if (dEIy != 0)
        l.Vz -= dEIy * ky;
    l.T = section.torsionalStiffness * detail::dotRow(sh.idx4, sh.dn1, q);
    return l;
}

SectionLoads BeamModel::sectionLoads(double station, const Eigen::VectorXd& x,
                                     const Eigen::VectorXd& xd, const Eigen::VectorXd& xdd,
                                     const FrameMotion& V, const Vector6d& A,
                                     const std::vector<Vector6d>& portWrenches,
                                     SectionLoadMethod method,
                                     const Vector6d& appliedBeyond) const {
    checkStation("sectionLoads", station, length());
    checkSize("sectionLoads", "x", x.size(), numCoordinates());
    const Eigen::VectorXd q = toFE(x);
    const bool summation = method == SectionLoadMethod::ForceSummation;
    SectionLoads l;
    if (!summation)
        l = elasticSectionLoads(q, station);
    if (summation || !mesh_.hasAxialDofs()) {
        // The load about F's origin moved to the deformed centroid and
        // turned into the section frame.
        const Vector6d W =
            outboardLoad(station, x, xd, xdd, V, A, portWrenches, appliedBeyond);
        const Eigen::Vector3d u = displacement(q, station);
        const Eigen::Vector3d p(station + u[0], u[1], u[2]);
        const Eigen::Matrix3d R = sectionRotation(q, station);
        const Eigen::Vector3d F = R.transpose() * W.tail<3>();
        const Eigen::Vector3d M =
            R.transpose() * (W.head<3>() - p.cross(Eigen::Vector3d(W.tail<3>())));
        l.N = F.x();
        if (summation) {
            l.Vy = F.y();
            l.Vz = F.z();
            l.T = M.x();
            l.My = M.y();
            l.Mz = M.z();
        }
    }
    return l;
}

} // namespace flexbeam
