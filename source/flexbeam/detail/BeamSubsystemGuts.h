#ifndef FLEXBEAM_DETAIL_BEAM_SUBSYSTEM_GUTS_H
#define FLEXBEAM_DETAIL_BEAM_SUBSYSTEM_GUTS_H
// Implementation of BeamSubsystem; not part of the public API.
//
// Files: BeamSubsystem.cpp (handle, state views, energies, topology),
// Coupling.cpp (the exact coupled solve at Dynamics and Acceleration stage),
// CarriedBodies.cpp (carry(), attachment kinematics and errors, assembly).

#include "flexbeam/BeamModel.h"
#include "flexbeam/BeamSubsystem.h"

#include <Simbody.h>
#include <memory>
#include <vector>

namespace flexbeam {

class BeamSubsystem::Guts : public SimTK::ForceSubsystem::Guts {
public:
    /** A Simbody body riding on a beam's section frame (Beam::carry()). */
    struct CarriedRecord {
        SimTK::MobilizedBodyIndex body;
        double station = 0;    ///< s, m
        SimTK::Transform X_SB; ///< the body frame B in the section frame S
        double stabilizationRate =
            0; ///< omega_c of the attachment's drift control, rad/s
        SimTK::MassProperties massProperties; ///< B's, as given to the beam model
        /** Planar mobilizer on the hub: the attachment acts in the beam's
        plane only (omega_z, v_x, v_y); otherwise in all six directions. */
        bool planar = false;
    };
    struct BeamRecord {
        SimTK::MobilizedBodyIndex hub;
        SimTK::Transform X_BF;
        BeamSection section;
        BeamOptions options;
        std::shared_ptr<const BeamModel> model;
        std::vector<CarriedRecord> carried; ///< in the model's port order
        /** Models superseded by carry(), kept so that references handed out
        by Beam::getModel() stay valid. */
        std::vector<std::shared_ptr<const BeamModel>> superseded;
    };
    /** Per-beam results of the Dynamics stage, reused at Acceleration. */
    struct BeamCache {
        BeamDynamics dynamics;
        Matrix6d Phi; // A_F = Phi * A_B + kappa (F frame <- hub body, Ground)
        Vector6d kappa;
        std::vector<Vector6d> portWrench; // W_j on the beam at its ports (F axes, at S_j)
    };
    /** Matrices of the coupled solve, kept between realizations so that a
    right-hand side does not allocate them again. */
    struct Workspace {
        Eigen::VectorXd Fc, gatt, A0, rhs, y, F;
        Eigen::MatrixXd L, Gatt, PhiSys, Je, MinvJt, Me, S, work;
        SimTK::Vector udot;
        SimTK::Vector_<SimTK::SpatialVec> A_GB;
        SimTK::Matrix_<SimTK::SpatialVec> Jsys;
        SimTK::Matrix Minv;
    };
    struct DynamicsCache {
        std::vector<BeamCache> beams;
        Workspace work;
    };

    Guts();
    Guts* cloneImpl() const override {
        Guts* copy = new Guts(*this);
        copy->matter_ = nullptr; // belongs to the copy's system, found at its topology
        return copy;
    }

    int addBeam(BeamRecord record);
    const BeamRecord& beam(int i) const { return beams_.at(i); }
    int numBeams() const { return int(beams_.size()); }
    /** Beam::carry(): validates, rebuilds beam @p b's model with the body's
    inertia, returns the carried-body index within the beam. */
    int carry(int b, const SimTK::MobilizedBody& body, double station,
              const SimTK::Transform& X_SB, double stabilizationRate);

    void setGravity(const SimTK::Vec3& g) {
        gravity_ = g;
        invalidateSubsystemTopologyCache();
    }
    const SimTK::Vec3& gravity() const { return gravity_; }
    void setShowDeformedShape(bool b) { drawing_.showDeformedShape = b; }
    void setDrawing(const BeamDrawing& d) { drawing_ = d; }
    const BeamDrawing& drawing() const { return drawing_; }
    /** True if the matter subsystem has an enabled constraint in @p s. */
    bool hasEnabledConstraints(const SimTK::State& s) const;
    /** calcAcceleration() calls per Dynamics realization: 1, or 1 + 6 per
    touched body (hubs and carried bodies) when constraints are enabled. */
    int forwardDynamicsCalls(const SimTK::State& s) const {
        return hasEnabledConstraints(s) ? 1 + 6 * int(touched_.size()) : 1;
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
    FrameMotion frameMotion(const SimTK::State& s, int b) const {
        return rootKinematics(s, b).V;
    }
    SimTK::Transform X_GF(const SimTK::State& s, int b) const;
    double gravityPotential(const SimTK::State& s, int b) const;
    SimTK::SpatialVec momentumInGround(const SimTK::State& s, int b) const;

    /** What beam b's load outputs need (Stage::Acceleration, else throws
    std::logic_error naming @p caller): its generalized coordinates, rates and
    accelerations, the root motion V and effective acceleration A (in F), the
    port wrenches, Phi (A_F = Phi A_B + kappa: F's wrenches map to the hub's
    origin in Ground by Phi^T) and the beam's dynamics of this state. */
    struct LoadState {
        Eigen::VectorXd x, xd, xdd;
        FrameMotion V;
        Vector6d A;
        std::vector<Vector6d> ports;
        Matrix6d Phi;
        const BeamDynamics* dynamics = nullptr;
    };
    LoadState loadState(const SimTK::State& s, int b, const char* caller) const;

    /** How carried body j of beam b sits on its section (Stage::Velocity):
    the map from the body's Simbody acceleration to the acceleration of its
    S point in F's axes, A_S = Psi A_GB + kappa, and the attachment's pose
    and velocity errors (F's axes, at S). */
    struct Attachment {
        Matrix6d Psi;
        Vector6d kappa;
        Vector6d poseError;            ///< (rotation vector, rad; position, m)
        Vector6d velocityError;        ///< (angular, rad/s; linear, m/s)
        SimTK::Transform X_GB_target;  ///< where the body should be
        SimTK::SpatialVec V_GB_target; ///< and how it should move (at its origin)
    };
    Attachment attachment(const SimTK::State& s, int b, int j) const;
    /** The same with beam b's root kinematics and coordinates at hand. */
    Attachment attachment(const SimTK::State& s, int b, int j, const RootKinematics& k,
                          const Eigen::VectorXd& q, const Eigen::VectorXd& qd) const;
    /** The carried bodies' kinetic energy and momentum as Simbody's matter
    subsystem counts them (exact rigid-body values), which the beams replace
    by their second-order ones. */
    double carriedKineticEnergy(const SimTK::State& s) const;
    SimTK::SpatialVec carriedMomentum(const SimTK::State& s) const;
    /** Potential energy of the gravity the beams cancel on carried bodies
    (the beam model applies it to them instead), J. */
    double carriedGravityPotential(const SimTK::State& s) const;
    /** BeamSubsystem::assembleCarriedBodies(). */
    void assembleCarriedBodies(SimTK::State& s) const;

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
    BeamDrawing drawing_;
    // Topology cache.
    mutable std::vector<int> zOffset_; // start of each beam's z block in this subsystem
    /** Bodies the beams apply forces to: hubs and carried bodies, each once. */
    mutable std::vector<SimTK::MobilizedBodyIndex> touched_;
    mutable std::vector<int> hubSlot_;                  // beam -> index into touched_
    mutable std::vector<std::vector<int>> carriedSlot_; // beam, carried -> touched_
    mutable SimTK::CacheEntryIndex dynamicsCache_;
    // Diagnostic, not state: why the last simulation was stopped.
    mutable std::string divergence_;

    // The matter subsystem, found once per topology (the lookup downcasts).
    mutable const SimTK::SimbodyMatterSubsystem* matter_ = nullptr;
    const SimTK::SimbodyMatterSubsystem& matter() const {
        return matter_ ? *matter_ : getMultibodySystem().getMatterSubsystem();
    }
    int touchedSlot(SimTK::MobilizedBodyIndex body) const;
};

} // namespace flexbeam
#endif
