// Beam's load outputs: section loads, root reaction and fibre stresses of a
// realized state (Beam.h, SectionLoads.h).

#include "flexbeam/simbody/Beam.h"

#include "flexbeam/simbody/SimbodyEigen.h"
#include "flexbeam/simbody/detail/BeamSubsystemGuts.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace flexbeam {


SectionLoads Beam::calcSectionLoads(const SimTK::State& s, double x,
                                    SectionLoadMethod method) const {
    checkArcLength("calcSectionLoads", x);
    const auto [p, xl] = locate(x);
    const BeamSubsystem::Guts::LoadState l = guts_->loadState(s, p, "calcSectionLoads");
    const BeamModel& m = *guts_->beam(p).model;
    // The loads beyond the cut enter the force summation only (and the
    // axial force of an inextensible beam): the Displacement method does
    // not evaluate them.
    const bool summed =
        method == SectionLoadMethod::ForceSummation || !m.mesh().hasAxialDofs();
    return m.sectionLoads(xl, l.x, l.xd, l.xdd, l.V, l.A, l.ports, method,
                          summed ? guts_->appliedLoadBeyond(s, p, xl) : Vector6d::Zero());
}

SimTK::SpatialVec Beam::calcRootReaction(const SimTK::State& s) const {
    const BeamSubsystem::Guts::LoadState l = guts_->loadState(s, index_, "calcRootReaction");
    const BeamDynamics& d = *l.dynamics;
    Vector6d W = d.W0 + d.Lambda * l.A;
    for (std::size_t j = 0; j < l.ports.size(); ++j)
        W += d.ports[j].R * l.ports[j];
    return toSpatialVec(Vector6d(l.Phi.transpose() * W));
}

double Beam::calcFibreStress(const SimTK::State& s, double x,
                             SectionLoadMethod method) const {
    const SectionLoads loads = calcSectionLoads(s, x, method);
    const auto [piece, local] = locate(x);
    return maxFibreStress(loads, guts_->beam(piece).section.at(local).stress,
                          !getModel().isPlanar());
}

Beam::StressPeak Beam::calcMaxFibreStress(const SimTK::State& s,
                                          SectionLoadMethod method) const {
    StressPeak peak;
    peak.stress = -1;
    const std::vector<int> all = pieces();
    for (std::size_t i = 0; i < all.size(); ++i) {
        const BeamSubsystem::Guts::LoadState l =
            guts_->loadState(s, all[i], "calcMaxFibreStress");
        const BeamModel& m = *guts_->beam(all[i]).model;
        const double start = getPieceStart(int(i));
        // The nodes and, for a varying section, its stations (both sides
        // of a step).
        std::vector<std::pair<double, double>> at; // (station, where W is taken)
        for (double x : m.nodes())
            at.push_back({x, x});
        for (double b : m.profile().breaks())
            at.insert(at.end(), {{b, b}, {b, std::max(0.0, b - 1e-9 * m.length())}});
        for (const auto& [x, xs] : at) {
            const bool summed =
                method == SectionLoadMethod::ForceSummation || !m.mesh().hasAxialDofs();
            const SectionLoads loads =
                m.sectionLoads(x, l.x, l.xd, l.xdd, l.V, l.A, l.ports, method,
                               summed ? guts_->appliedLoadBeyond(s, all[i], x)
                                      : Vector6d::Zero());
            const double sigma = maxFibreStress(loads, m.sectionAt(xs).stress, !m.isPlanar());
            if (sigma > peak.stress) {
                peak.stress = sigma;
                peak.station = start + x;
            }
        }
    }
    return peak;
}

} // namespace flexbeam
