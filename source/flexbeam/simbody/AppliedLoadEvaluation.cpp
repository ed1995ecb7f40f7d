// The loads along the beams (BeamLoad.h) at Stage::Dynamics: where each is
// evaluated (its stations on each piece, with their quadrature weights), the
// sections' motion there in Ground, the loads' values in the root frame F,
// their power and resultant, and the applied share of the section loads.

#include "flexbeam/simbody/BeamLoad.h"

#include "flexbeam/simbody/SimbodyEigen.h"
#include "flexbeam/simbody/detail/BeamSubsystemGuts.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <sstream>
#include <stdexcept>

namespace flexbeam {

using SimTK::Rotation;
using SimTK::SpatialVec;
using SimTK::State;
using SimTK::Vec3;

namespace {

// Gauss-Legendre rules on [-1, 1] with 1 ... 5 points (exact for degree 2N - 1).
constexpr double kX[5][5] = {
    {0.0, 0, 0, 0, 0},
    {-0.5773502691896258, 0.5773502691896258, 0, 0, 0},
    {-0.7745966692414834, 0.0, 0.7745966692414834, 0, 0},
    {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563, 0.8611363115940526, 0},
    {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831, 0.9061798459386640}};
constexpr double kW[5][5] = {
    {2.0, 0, 0, 0, 0},
    {1.0, 1.0, 0, 0, 0},
    {0.5555555555555556, 0.8888888888888888, 0.5555555555555556, 0, 0},
    {0.3478548451374538, 0.6521451548625461, 0.6521451548625461, 0.3478548451374538, 0},
    {0.2369268850561891, 0.4786286704993665, 0.5688888888888889, 0.4786286704993665,
     0.2369268850561891}};

// The axes of a constant load (Ground or the load Beam's root frame) in
// piece b's F, given R_GF and a function giving a piece's frame in Ground.
template <class RootRotation>
Eigen::Matrix3d loadAxesInF(LoadFrame frame, int root, int b, const Eigen::Matrix3d& R_GF,
                            RootRotation rootInGround) {
    if (frame == LoadFrame::Ground)
        return R_GF.transpose();
    if (root != b)
        return R_GF.transpose() * rootInGround(root);
    return Eigen::Matrix3d::Identity();
}

bool finite(const Vec3& v) {
    return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

} // namespace

int BeamSubsystem::Guts::addLoad(LoadRecord record) {
    loads_.push_back(std::move(record));
    invalidateSubsystemTopologyCache();
    return int(loads_.size()) - 1;
}

const SimTK::Vector& BeamSubsystem::Guts::loadAmplitudes(const State& s) const {
    return SimTK::Value<SimTK::Vector>::downcast(getDiscreteVariable(s, loadAmplitudes_)).get();
}

SimTK::Vector& BeamSubsystem::Guts::updLoadAmplitudes(State& s) const {
    return SimTK::Value<SimTK::Vector>::updDowncast(updDiscreteVariable(s, loadAmplitudes_))
        .upd();
}

void BeamSubsystem::Guts::appendLoadSamples(int i, int b, double from,
                                            std::vector<LoadSample>& out) const {
    const LoadRecord& r = loads_[i];
    const auto it = std::find(r.pieces.begin(), r.pieces.end(), b);
    if (it == r.pieces.end())
        return;
    const std::size_t k = std::size_t(it - r.pieces.begin());
    const double start = r.pieceStart[k];
    const double Lp = beams_[b].options.length;
    if (r.point) {
        // The piece holding the station: the earlier one at a junction
        // (Beam::locate()).
        std::size_t holder = r.pieces.size() - 1;
        for (std::size_t j = 0; j < r.pieces.size(); ++j)
            if (r.station <= r.pieceStart[j] + beams_[r.pieces[j]].options.length) {
                holder = j;
                break;
            }
        if (holder != k)
            return;
        const double local = std::clamp(r.station - start, 0.0, Lp);
        if (local >= from)
            out.push_back({i, local, 1.0, r.station});
        return;
    }
    const double lo = std::max({r.from - start, 0.0, from});
    const double hi = std::min(r.to - start, Lp);
    if (!(hi > lo))
        return;
    // Intervals: the piece's nodes and the load's breaks inside (lo, hi).
    std::vector<double> cuts{lo, hi};
    for (double x : beams_[b].model->nodes())
        if (x > lo && x < hi)
            cuts.push_back(x);
    for (double x : r.breaks)
        if (x - start > lo && x - start < hi)
            cuts.push_back(x - start);
    std::sort(cuts.begin(), cuts.end());
    const double merge = 1e-12 * Lp;
    const int n = r.points;
    for (std::size_t c = 0; c + 1 < cuts.size(); ++c) {
        const double a = cuts[c], e = cuts[c + 1];
        if (e - a <= merge)
            continue;
        const double h = 0.5 * (e - a);
        for (int g = 0; g < n; ++g) {
            const double x = a + h * (1 + kX[n - 1][g]);
            out.push_back({i, x, h * kW[n - 1][g], start + x});
        }
    }
}

void BeamSubsystem::Guts::evaluateLoads(const State& s, int b,
                                        const std::vector<LoadSample>& samples,
                                        const RootKinematics& k, const Eigen::VectorXd& x,
                                        const Eigen::VectorXd& xd, LoadEvaluation& e,
                                        std::vector<double>* power,
                                        std::vector<SpatialVec>* resultant,
                                        const LoadStations* prepared) const {
    const BeamModel& model = *beams_[b].model;
    const std::size_t n = samples.size();
    e.stations.resize(n);
    for (std::size_t j = 0; j < n; ++j)
        e.stations[j] = samples[j].station;
    if (prepared)
        model.sectionMotions(x, xd, *prepared, e.motions);
    else
        model.sectionMotions(x, xd, e.stations, e.motions);
    e.loads.resize(n);
    const Rotation& R_GF = k.R_GF;
    const Vec3 p_GF = matter().getMobilizedBody(beams_[b].hub).getBodyOriginLocation(s) +
                      k.p_BF_G;
    const Vec3 v_GF = R_GF * toSimTK(k.V.velocity);
    const Vec3& w_G = k.w_G;
    const SimTK::Vector& amplitude = loadAmplitudes(s);
    // The load Beams' root frames (LoadFrame::Root): this piece's own or
    // its Beam's first piece's; found once per call.
    int rootSeen = -1;
    Eigen::Matrix3d R_GRoot = Eigen::Matrix3d::Identity();
    for (std::size_t j = 0; j < n; ++j) {
        const LoadSample& smp = samples[j];
        const LoadRecord& r = loads_[smp.load];
        const SectionMotion& m = e.motions[j];
        const Vec3 p_F = toSimTK(m.position);
        SectionKinematics kin;
        kin.station = smp.arc;
        const Rotation R_GS = R_GF * Rotation(toSimTKMat33(m.rotation));
        kin.X_GS = SimTK::Transform(R_GS, p_GF + R_GF * p_F);
        kin.velocity = v_GF + w_G % (R_GF * p_F) + R_GF * toSimTK(m.velocity);
        kin.angularVelocity = w_G + R_GF * toSimTK(m.angularVelocity);
        LoadValue value = r.constant;
        if (r.function) {
            auto fail = [&](const std::string& why) {
                std::ostringstream os;
                os << "flexbeam::BeamLoad " << smp.load << " (on beam " << r.pieces.front()
                   << ", at arc length x = " << smp.arc << " m, time t = " << s.getTime()
                   << " s): " << why;
                throw std::runtime_error(os.str());
            };
            try {
                value = r.function(s, kin);
            } catch (const std::exception& ex) {
                fail(std::string("the load function threw: ") + ex.what());
            } catch (...) {
                fail("the load function threw a non-standard exception");
            }
            if (!finite(value.force) || !finite(value.moment)) {
                std::ostringstream os;
                os << "the load function returned a non-finite value (force " << value.force
                   << ", moment " << value.moment << ")";
                fail(os.str());
            }
        }
        const double scale = amplitude[smp.load] * smp.weight;
        Vec3 f_G = scale * value.force, m_G = scale * value.moment;
        switch (r.frame) {
        case LoadFrame::Ground:
            break;
        case LoadFrame::Root: {
            const int root = r.pieces.front();
            if (root != rootSeen) {
                R_GRoot = toEigen(root == b ? R_GF : X_GF(s, root).R());
                rootSeen = root;
            }
            f_G = toSimTK(Eigen::Vector3d(R_GRoot * toEigen(f_G)));
            m_G = toSimTK(Eigen::Vector3d(R_GRoot * toEigen(m_G)));
            break;
        }
        case LoadFrame::Section:
            f_G = R_GS * f_G;
            m_G = R_GS * m_G;
            break;
        }
        StationLoad& l = e.loads[j];
        l.station = smp.station;
        l.force = toEigen(~R_GF * f_G);
        l.moment = toEigen(~R_GF * m_G);
        if (power) {
            (*power)[smp.load] += dot(f_G, kin.velocity) + dot(m_G, kin.angularVelocity);
            (*resultant)[smp.load] += SpatialVec(kin.X_GS.p() % f_G + m_G, f_G);
        }
    }
}

bool BeamSubsystem::Guts::isUniformOn(int i, int b) const {
    const LoadRecord& r = loads_[i];
    if (r.point || r.function || r.frame == LoadFrame::Section)
        return false;
    if (std::find(r.pieces.begin(), r.pieces.end(), b) == r.pieces.end())
        return false;
    // A moment works through the section's rotation, which is not linear
    // in q unless the beam is rigid out of its plane.
    return beams_[b].model->isPlanar() || r.constant.moment == Vec3(0);
}

void BeamSubsystem::Guts::applyLoads(const State& s, int b, const RootKinematics& k,
                                     const Eigen::VectorXd& x, const Eigen::VectorXd& xd,
                                     BeamCache& bc, DynamicsCache& cache) const {
    const BeamModel& model = *beams_[b].model;
    GeneralizedLoad& applied = bc.applied;
    if (!loadSamples_[b].empty()) {
        evaluateLoads(s, b, loadSamples_[b], k, x, xd, bc.loadEvaluation, &cache.loadPower,
                      &cache.loadResultant, &loadStations_[b]);
        model.generalizedLoad(x, loadStations_[b], bc.loadEvaluation.loads,
                              bc.loadEvaluation.motions, applied);
    } else {
        applied.onCoordinates.resize(0);
        applied.onRoot.setZero();
        bc.loadEvaluation.loads.clear();
        bc.loadEvaluation.motions.clear();
    }
    if (uniformLoads_[b].empty())
        return;
    const SimTK::Vector& amplitude = loadAmplitudes(s);
    const Rotation& R_GF = k.R_GF;
    const Vec3 p_GF = matter().getMobilizedBody(beams_[b].hub).getBodyOriginLocation(s) +
                      k.p_BF_G;
    const Vector6d V = k.V.spatial();
    for (const UniformLoad& u : uniformLoads_[b]) {
        const LoadRecord& r = loads_[u.load];
        const Eigen::Matrix3d R_FX = loadAxesInF(
            r.frame, r.pieces.front(), b, toEigen(R_GF),
            [&](int p) { return toEigen(X_GF(s, p).R()); }); // the load's axes in F
        const double a = amplitude[u.load];
        const Eigen::Vector3d f = R_FX * toEigen(a * r.constant.force);
        const Eigen::Vector3d m = R_FX * toEigen(a * r.constant.moment);
        if (!(f.allFinite() && m.allFinite()))
            throw std::runtime_error("flexbeam::BeamLoad " + std::to_string(u.load) +
                                     ": non-finite value in F (amplitude " +
                                     std::to_string(a) + ")");
        double coordinatePower = 0;
        const Vector6d W = model.addUniformLoad(u.ops, x, f, m, applied, &xd, &coordinatePower);
        // Its power is that of its generalized forces (AppliedLoads.h).
        cache.loadPower[u.load] += coordinatePower + W.dot(V);
        const Vec3 F_G = R_GF * toSimTK(Eigen::Vector3d(W.tail<3>()));
        cache.loadResultant[u.load] +=
            SpatialVec(p_GF % F_G + R_GF * toSimTK(Eigen::Vector3d(W.head<3>())), F_G);
    }
}

std::pair<Eigen::Vector3d, Eigen::Vector3d>
BeamSubsystem::Guts::uniformLoadInF(const State& s, int b, const UniformLoad& u) const {
    const LoadRecord& r = loads_[u.load];
    const Eigen::Matrix3d R_FX =
        loadAxesInF(r.frame, r.pieces.front(), b, toEigen(X_GF(s, b).R()),
                    [&](int p) { return toEigen(X_GF(s, p).R()); });
    const double a = loadAmplitudes(s)[u.load];
    return {R_FX * toEigen(a * r.constant.force), R_FX * toEigen(a * r.constant.moment)};
}

Vector6d BeamSubsystem::Guts::appliedLoadBeyond(const State& s, int b, double from) const {
    if (loadSamples_[b].empty() && uniformLoads_[b].empty())
        return Vector6d::Zero();
    std::vector<LoadSample> samples;
    for (int i = 0; i < numLoads(); ++i)
        appendLoadSamples(i, b, from, samples);
    std::stable_sort(samples.begin(), samples.end(),
                     [](const LoadSample& a, const LoadSample& c) { return a.station < c.station; });
    LoadEvaluation e;
    evaluateLoads(s, b, samples, rootKinematics(s, b), q(s, b), qd(s, b), e);
    return BeamModel::loadResultant(e.loads, e.motions);
}

} // namespace flexbeam
