#ifndef FLEXBEAM_DETAIL_BEAM_SUBSYSTEM_GUTS_H
#define FLEXBEAM_DETAIL_BEAM_SUBSYSTEM_GUTS_H
// Implementation of BeamSubsystem; not part of the public API.

#include "flexbeam/BeamModel.h"
#include "flexbeam/BeamSubsystem.h"

#include <Simbody.h>
#include <memory>
#include <vector>

namespace flexbeam {

class BeamSubsystem::Guts : public SimTK::ForceSubsystem::Guts {
public:
    struct BeamRecord {
        SimTK::MobilizedBodyIndex hub;
        SimTK::Transform X_BF;
        std::shared_ptr<const BeamModel> model;
    };
    /** Per-beam results of the Dynamics stage, reused at Acceleration. */
    struct BeamCache {
        BeamDynamics dynamics;
        Matrix6d Phi;   // A_F = Phi * A_B + kappa (F frame <- hub body, Ground)
        Vector6d kappa;
    };
    struct DynamicsCache {
        std::vector<BeamCache> beams;
    };

    Guts();
    Guts* cloneImpl() const override { return new Guts(*this); }

    int addBeam(BeamRecord record);
    const BeamRecord& beam(int i) const { return beams_.at(i); }
    int numBeams() const { return int(beams_.size()); }

    void setGravity(const SimTK::Vec3& g) {
        gravity_ = g;
        invalidateSubsystemTopologyCache();
    }
    const SimTK::Vec3& gravity() const { return gravity_; }
    void setShowDeformedShape(bool b) { show_ = b; }
    /** True if the matter subsystem has an enabled constraint in @p s. */
    bool hasEnabledConstraints(const SimTK::State& s) const;
    /** calcAcceleration() calls per Dynamics realization: 1, or 1 + 6 per
    hub body when constraints are enabled. */
    int forwardDynamicsCalls(const SimTK::State& s) const {
        return hasEnabledConstraints(s) ? 1 + 6 * int(hubs_.size()) : 1;
    }

    // Per-beam state views.
    Eigen::VectorXd q(const SimTK::State& s, int b) const;
    Eigen::VectorXd qd(const SimTK::State& s, int b) const;
    void setQ(SimTK::State& s, int b, const Eigen::VectorXd& q, bool rates) const;
    /** Kinematics of beam b's root frame F (Stage::Velocity). */
    struct RootKinematics {
        SimTK::Rotation R_GF;
        SimTK::Vec3 p_BF_G; ///< hub origin to F's origin, in Ground
        SimTK::Vec3 w_G;    ///< hub angular velocity, in Ground
        FrameMotion V;      ///< (omega, v) of F, in F
    };
    RootKinematics rootKinematics(const SimTK::State& s, int b) const;
    FrameMotion frameMotion(const SimTK::State& s, int b) const { return rootKinematics(s, b).V; }
    SimTK::Transform X_GF(const SimTK::State& s, int b) const;
    double gravityPotential(const SimTK::State& s, int b) const;
    SimTK::SpatialVec momentumInGround(const SimTK::State& s, int b) const;

    SimTK::Real calcPotentialEnergy(const SimTK::State& state) const override;

    /** Margin to divergence: min over beams of (limit - max nodal |w2|), m. */
    double divergenceMargin(const SimTK::State& s) const;
    /** Records why the simulation was stopped (see BeamSubsystem). */
    void recordDivergence(const std::string& why) const { divergence_ = why; }
    const std::string& divergence() const { return divergence_; }
    /** The first beam whose state diverged, with the reason ("" if none). */
    std::string describeDivergence(const SimTK::State& s) const;

protected:
    int realizeSubsystemTopologyImpl(SimTK::State& s) const override;
    int realizeSubsystemInstanceImpl(const SimTK::State& s) const override;
    int realizeSubsystemDynamicsImpl(const SimTK::State& s) const override;
    int realizeSubsystemAccelerationImpl(const SimTK::State& s) const override;
    int calcDecorativeGeometryAndAppendImpl(
        const SimTK::State& s, SimTK::Stage stage,
        SimTK::Array_<SimTK::DecorativeGeometry>& geometry) const override;

private:
    std::vector<BeamRecord> beams_;
    SimTK::Vec3 gravity_{0, 0, 0};
    bool show_ = true;
    // Topology cache.
    mutable std::vector<int> zOffset_; // start of each beam's z block in this subsystem
    mutable std::vector<SimTK::MobilizedBodyIndex> hubs_; // distinct hub bodies
    mutable std::vector<int> hubSlot_; // beam -> index into hubs_
    mutable SimTK::CacheEntryIndex dynamicsCache_;
    // Diagnostic, not state: why the last simulation was stopped.
    mutable std::string divergence_;

    const SimTK::SimbodyMatterSubsystem& matter() const {
        return getMultibodySystem().getMatterSubsystem();
    }
};

} // namespace flexbeam
#endif
