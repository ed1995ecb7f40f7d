#ifndef FLEXBEAM_DETAIL_BEAM_SUBSYSTEM_GUTS_H
#define FLEXBEAM_DETAIL_BEAM_SUBSYSTEM_GUTS_H
// Implementation of BeamSubsystem; not part of the public API.
//
// Files: BeamSubsystem.cpp (handle, state views, energies, topology),
// Coupling.cpp (the exact coupled solve at Dynamics and Acceleration stage),
// CarriedBodies.cpp (carry(), attachment kinematics and errors, assembly).

#include "flexbeam/model/BeamModel.h"
#include "flexbeam/simbody/BeamLoad.h"
#include "flexbeam/simbody/BeamSubsystem.h"
#include "flexbeam/simbody/detail/OnceWarning.h"

#include <Simbody.h>
#include <memory>
#include <string>
#include <utility>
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
        /** The Simbody body the beam (or, for a child beam, the root of its
        chain of beams) is clamped to. */
        SimTK::MobilizedBodyIndex hub;
        /** F in the hub frame; for a child beam, the chain root's. */
        SimTK::Transform X_BF;
        /** A beam clamped to another beam's section (Beam's child
        constructor): the parent beam's index (always lower than this
        one's, so beams form a forest), the station on the parent and the
        child's root frame F in the parent's section frame S (a rotation;
        F's origin is S's). -1: clamped to the hub body. */
        int parent = -1;
        int childIndex = -1; ///< position in the parent's children
        double parentStation = 0;
        SimTK::Rotation R_SF;
        /** Every frame from the hub down to this beam's F turns about the
        root's z_F only and every beam above it is planar: a Planar carried
        body may then ride on this beam. */
        bool planarChain = true;
        /** Beams clamped to this one, in the order of their ports, which
        follow the carried bodies' in the model's port order. */
        std::vector<int> children;
        /** A Beam split into floating frames (BeamOptions::floatingFrames):
        on its first piece, the beam indices of all pieces in order and the
        arc length where each starts; empty otherwise. */
        std::vector<int> pieces;
        std::vector<double> pieceStart;
        SectionProfile section; ///< this beam's (a piece's part, if split)
        BeamOptions options;
        std::shared_ptr<const BeamModel> model;
        std::vector<CarriedRecord> carried; ///< in the model's port order
        /** Models superseded by carry(), kept so that references handed out
        by Beam::getModel() stay valid. */
        std::vector<std::shared_ptr<const BeamModel>> superseded;
        /** The range warning (BeamOptions::rangeLimit) and the out-of-plane
        load warning (BeamOptions::outOfPlaneLoadShare) of this beam (for a
        split beam: on its first piece), each given once. */
        mutable detail::OnceWarning rangeWarning;
        mutable detail::OnceWarning planeWarning;
        bool laterPiece = false; ///< a piece of a split beam other than its first
    };
    /** A load applied along a Beam (BeamLoad.h), in the Beam's arc length. */
    struct LoadRecord {
        /** The subsystem's beams (pieces) the load's Beam is made of, in
        order, and the arc length where each starts. */
        std::vector<int> pieces;
        std::vector<double> pieceStart;
        bool point = true;
        double station = 0;       ///< a point load's arc length, m
        double from = 0, to = 0;  ///< a distributed load's span, m
        LoadFrame frame = LoadFrame::Ground;
        LoadValue constant;       ///< the value when there is no function
        LoadFunction function;    ///< empty: the constant
        int points = 3;           ///< Gauss points per interval
        std::vector<double> breaks;
    };
    /** One station where a load is evaluated: the load, the station on its
    piece (m), the quadrature weight (m; 1 for a point load) and the arc
    length along the load's Beam. */
    struct LoadSample {
        int load = 0;
        double station = 0;
        double weight = 1;
        double arc = 0;
    };
    /** BeamLoad's constructors: validates nothing (BeamLoad.cpp does), adds
    the record, returns its index; invalidates the topology. */
    int addLoad(LoadRecord record);
    const LoadRecord& load(int i) const { return loads_.at(i); }
    int numLoads() const { return int(loads_.size()); }
    /** The stations of load @p i on piece @p b at or beyond the local
    station @p from (m), ascending (AppliedLoadEvaluation.cpp). */
    void appendLoadSamples(int i, int b, double from, std::vector<LoadSample>& out) const;
    /** Every load's stations on piece @p b (found at realizeTopology()). */
    const std::vector<LoadSample>& loadSamples(int b) const { return loadSamples_[b]; }
    /** The amplitudes of the loads (a discrete variable, Stage::Dynamics). */
    const SimTK::Vector& loadAmplitudes(const SimTK::State& s) const;
    SimTK::Vector& updLoadAmplitudes(SimTK::State& s) const;
    /** The per-section view of beam b's load stations: what evaluating
    them needs and gives. */
    struct LoadEvaluation {
        std::vector<double> stations;
        std::vector<SectionMotion> motions;
        std::vector<StationLoad> loads;
    };

    /** Kinematics of beam b's root frame F (Stage::Velocity). */
    struct RootKinematics {
        SimTK::Rotation R_GF;
        SimTK::Vec3 p_BF_G; ///< hub origin to F's origin, in Ground (the chain root's hub)
        SimTK::Vec3 w_G;    ///< F's angular velocity (the hub's for a root beam), in Ground
        FrameMotion V;      ///< (omega, v) of F, in F
    };
    /** Evaluates the loads at @p samples of piece @p b (Stage::Velocity):
    the sections' motion, each load's value in F (amplitude and weight
    applied) into @p e, and, if @p power is given, each load's power and
    resultant in Ground added to @p power and @p resultant (indexed by
    load). @p k is b's root kinematics, @p R_GRoot the load Beam's root
    frame in Ground for LoadFrame::Root. Throws std::runtime_error for a
    load function that throws or returns a non-finite value. */
    void evaluateLoads(const SimTK::State& s, int b, const std::vector<LoadSample>& samples,
                       const RootKinematics& k, const Eigen::VectorXd& x,
                       const Eigen::VectorXd& xd, LoadEvaluation& e,
                       std::vector<double>* power = nullptr,
                       std::vector<SimTK::SpatialVec>* resultant = nullptr,
                       const LoadStations* prepared = nullptr) const;
    /** All loads on piece @p b at Stage::Dynamics: those at stations
    (evaluateLoads() at loadSamples()) and the constant distributed ones in
    Ground or Root axes by their exact operators (UniformLoadOperators),
    into @p bc.applied, with their power and resultant into @p cache. */
    struct BeamCache;
    struct DynamicsCache;
    void applyLoads(const SimTK::State& s, int b, const RootKinematics& k,
                    const Eigen::VectorXd& x, const Eigen::VectorXd& xd, BeamCache& bc,
                    DynamicsCache& cache) const;
    /** The resultant of the loads on piece @p b's part [@p from, L] about
    F's origin, in F (Stage::Velocity): the applied share of the section
    loads by force summation. */
    Vector6d appliedLoadBeyond(const SimTK::State& s, int b, double from) const;

    /** Per-beam results of the Dynamics stage, reused at Acceleration. */
    struct BeamCache {
        BeamDynamics dynamics;
        /** The loads along the beam (BeamLoad.h) as applied: their stations'
        motions and values in F, and their generalized forces. */
        LoadEvaluation loadEvaluation;
        GeneralizedLoad applied;
        Matrix6d Phi; // A_F = Phi * A_B + kappa (F frame <- hub body, Ground)
        Vector6d kappa;
        std::vector<Vector6d> portWrench; // W_j on the beam at its ports (F axes, at S_j)
        /** portWrench in the shares of BeamDynamics::Share: the response to
        the beams' damping forces alone (dampingWrench) and to all the rest
        (restWrench), solved apart; portWrench is their sum. */
        std::vector<Vector6d> restWrench, dampingWrench;
        /** A child beam: R_FP, its F's axes from its parent's F axes (the
        parent's section rotation at the station, then R_SF). */
        Eigen::Matrix3d R_FP = Eigen::Matrix3d::Identity();
        /** Row block of the coupled solve: A_F = G y + h (y the unknowns). */
        Eigen::MatrixXd G;
        Vector6d h;
        /** The damping share of h (BeamDynamics::Share): A_F = G y + h + hd,
        with the damping's unknowns solved apart. */
        Vector6d hd = Vector6d::Zero();
        /** A child beam: its root acceleration as the coupled solve found
        it (an unknown of its own, tied to the parent's section by one row
        block), in the two shares; Stage::Acceleration derives the
        child's own children's root accelerations from it. */
        Vector6d rootRest = Vector6d::Zero(), rootDamping = Vector6d::Zero();
        /** A child beam: the largest eigenvalue of the inertia its massless
        root frame was given to keep the junction solvable (0 when the
        child's second-order articulated inertia is positive
        semi-definite), kg or kg m^2. */
        double junctionInertia = 0;
    };
    /** Matrices of the coupled solve, kept between realizations so that a
    right-hand side does not allocate them again. Scratch of the Dynamics
    stage only (nothing in it is read at Acceleration or by an output): a
    copied State gets an empty one, so that copying a State (Simbody's
    interpolated reports, snapshots) does not copy it. */
    struct Workspace {
        Workspace() = default;
        Workspace(const Workspace&) {}
        Workspace& operator=(const Workspace&) { return *this; }
        std::vector<std::vector<int>> lambdaAt;
        std::vector<int> rootAt; // a child beam's root-acceleration unknowns, -1 for hub beams
        std::vector<RootKinematics> kinematics;
        Eigen::Matrix<double, 6, Eigen::Dynamic> Q, GS, T6;
        Eigen::VectorXd Fc, gatt, A0, rhs, y, F;
        /** The damping share of Fc, gatt, rhs and y (BeamDynamics::Share). */
        Eigen::VectorXd Fcd, gattd, rhsd, yd, Fd;
        Eigen::MatrixXd L, Gatt, PhiSys, Je, MinvJt, Me, S, work;
        /** The coupled solve's power-of-two row and column scales
        (equilibrate() in Coupling.cpp). */
        Eigen::VectorXd rowScale, colScale;
        SimTK::Vector udot;
        SimTK::Vector_<SimTK::SpatialVec> A_GB;
        SimTK::Matrix_<SimTK::SpatialVec> Jsys;
        SimTK::Matrix Minv;
    };
    struct DynamicsCache {
        std::vector<BeamCache> beams;
        /** Each load's power (W) and resultant in Ground (about its origin). */
        std::vector<double> loadPower;
        std::vector<SimTK::SpatialVec> loadResultant;
        Workspace work;
    };

    Guts();
    Guts* cloneImpl() const override {
        Guts* copy = new Guts(*this);
        copy->matter_ = nullptr; // belongs to the copy's system, found at its topology
        return copy;
    }

    int addBeam(BeamRecord record);
    /** Beam's child constructor: validates and adds beam @p record clamped
    to beam @p parent's section at @p station (its port is appended to the
    parent's model). Resolves InertiaModel::Automatic and builds the
    child's model if @p record has none. Returns the new beam's index. */
    int addChildBeam(int parent, double station, const SimTK::Rotation& R_SF,
                     BeamRecord record);
    /** Beam::Beam with BeamOptions::floatingFrames > 1: the pieces, each
    clamped to the previous one's tip. Returns the first piece's index. */
    int addSplitBeam(BeamRecord record);
    /** Model port index of child beam @p c of beam @p b. */
    int childPort(int b, int c) const {
        return int(beams_[b].carried.size()) + c;
    }
    /** The port of child beam @p b in its parent's model. */
    int portInParent(int b) const {
        return childPort(beams_[b].parent, beams_[b].childIndex);
    }
    /** The pieces of the Beam whose first piece is @p b ({b} if unsplit). */
    /** The range indicator (RangeIndicator.cpp): the largest local
    rotation over the pieces of beam @p b (rad), the number of floating
    frames that would keep it within BeamOptions::rangeLimit, and the
    once-per-beam warning, checked at Stage::Acceleration (@p accepted false:
    the state may be an integrator's trial, reported only once the
    integration has gone past its time) and Stage::Report and on the static
    solution (@p accepted true: reported at once). */
    double localRotation(const SimTK::State& s, int b) const;
    int suggestFloatingFrames(const SimTK::State& s, int b) const;
    /** The slopes (psi, chi) at every node of beam @p b (all its pieces)
    relative to its first piece's frame, node 0 first. */
    std::vector<Eigen::Vector2d> rotationsAlong(const SimTK::State& s, int b) const;
    /** Judges every beam's range (BeamOptions::rangeLimit) and warns once
    per beam. @p accepted: the state is one the integration has accepted, or
    a static solution, judged at once; otherwise a candidate (see
    RangeIndicator.cpp). @p statics: @p s is a static or steady solution
    (the warning's wording). */
    void checkRange(const SimTK::State& s, bool accepted, bool statics = false) const;
    /** The out-of-plane load indicator (LoadPlaneIndicator.cpp): for a
    planar beam (BeamOptions::outOfPlaneBending off), the largest specific
    force (gravity and the inertial load of F's rigid motion, m/s^2) normal
    to its x-y plane at its root or tip, @p normal, and the ratio of it to
    the largest in-plane one (0 for a beam that bends out of plane;
    infinity for a normal load without an in-plane one). Stage::Acceleration. */
    double outOfPlaneLoadShare(const SimTK::State& s, int b, double& normal) const;
    /** For a planar beam, the loads along it (BeamLoad) as applied in @p s
    (Stage::Dynamics): @p normal their force normal to the plane plus their
    moment about in-plane axes over the beam's length (N), and the ratio of
    it to the in-plane part (0 without loads or for a beam that bends out
    of plane; infinity for a normal load without an in-plane one). */
    double appliedOutOfPlaneShare(const SimTK::State& s, int b, double& normal) const;
    /** Warns once per planar beam whose outOfPlaneLoadShare() or
    appliedOutOfPlaneShare() exceeds
    BeamOptions::outOfPlaneLoadShare (called by checkRange()). */
    void checkLoadPlane(const SimTK::State& s, int b, bool accepted, bool statics) const;
    std::string rangeWarning(const SimTK::State& s, int b, double rotation,
                             bool statics = false) const;
    /** Whether beam @p b's current shape is so far outside the range that
    not even one piece per element brings it within (the suggestion of
    suggestFloatingFrames(), one piece per element, is then a first try). */
    bool farOutsideRange(const SimTK::State& s, int b) const;
    /** Off while the static solve evaluates trial states (Statics.cpp). */
    mutable bool rangeCheckOff = false;
    std::vector<int> piecesOf(int b) const {
        return beams_[b].pieces.empty() ? std::vector<int>{b} : beams_[b].pieces;
    }
    /** The piece of Beam @p b holding arc length @p x of the whole beam
    (the earlier piece at a boundary) and the local station. */
    std::pair<int, double> locate(int b, double x) const;
    const BeamRecord& beam(int i) const { return beams_.at(i); }
    int numBeams() const { return int(beams_.size()); }
    /** Beam::carry(): validates, rebuilds beam @p b's model with the body's
    inertia, returns the carried-body index within the beam. */
    int carry(int b, const SimTK::MobilizedBody& body, double station,
              const SimTK::Transform& X_SB, double stabilizationRate);

    void setGravity(const SimTK::Vec3& g) {
        gravity_ = g;
        gravityExplicit_ = true;
        invalidateSubsystemTopologyCache();
    }
    /** The gravity setGravity() gave (zero if it was never called). */
    const SimTK::Vec3& gravity() const { return gravity_; }
    /** The gravity the beams feel in @p s: the sum of the system's enabled
    Force::Gravity (and Force::UniformGravity) elements, from the State; the
    vector of setGravity() if the system has none. */
    SimTK::Vec3 gravityIn(const SimTK::State& s) const;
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

    /** Start of beam b's block (x, xd) in this subsystem's z. */
    int zOffset(int b) const { return zOffset_[b]; }
    // Per-beam state views.
    Eigen::VectorXd q(const SimTK::State& s, int b) const;
    Eigen::VectorXd qd(const SimTK::State& s, int b) const;
    void setQ(SimTK::State& s, int b, const Eigen::VectorXd& q, bool rates) const;
    RootKinematics rootKinematics(const SimTK::State& s, int b) const;
    /** A child beam's root kinematics from its parent's (@p parent) and the
    parent's coordinates. */
    RootKinematics childKinematics(int b, const RootKinematics& parent,
                                   const Eigen::VectorXd& qp, const Eigen::VectorXd& qdp) const;
    /** Beam b's effective root acceleration A_F = (alpha, a - g) in F
    (Stage::Acceleration), from the hub's Simbody acceleration, or for a
    child beam from its parent's and the solved port wrenches. */
    Vector6d rootAcceleration(const SimTK::State& s, int b) const;
    /** rootAcceleration() in the two shares of BeamDynamics::Share: @p rest
    from all but the beams' damping (a root beam's whole hub acceleration),
    @p damping from the damping forces alone. */
    void rootAccelerationShares(const SimTK::State& s, int b, Vector6d& rest,
                                Vector6d& damping) const;
    FrameMotion frameMotion(const SimTK::State& s, int b) const {
        return rootKinematics(s, b).V;
    }
    SimTK::Transform X_GF(const SimTK::State& s, int b) const;
    double gravityPotential(const SimTK::State& s, int b) const;
    SimTK::SpatialVec momentumInGround(const SimTK::State& s, int b) const;

    /** Throws std::logic_error "flexbeam::@p caller: the state must be
    realized to Stage::@p needed (it is at ...); call system.realize(...)"
    unless both the matter subsystem and this one are realized to @p needed
    (the subsystems' stages, not the system's: event triggers and measures
    are evaluated while the system is still completing the stage).
    @p caller names the class and function ("Beam::getTipDeflection"). */
    void requireStage(const SimTK::State& s, SimTK::Stage needed, const char* caller) const;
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
    int realizeSubsystemReportImpl(const SimTK::State& s) const override;
    int calcDecorativeGeometryAndAppendImpl(
        const SimTK::State& s, SimTK::Stage stage,
        SimTK::Array_<SimTK::DecorativeGeometry>& geometry) const override;

private:
    std::vector<BeamRecord> beams_;
    SimTK::Vec3 gravity_{0, 0, 0};
    bool gravityExplicit_ = false;
    // The system's gravity elements, found at realizeTopology().
    mutable std::vector<SimTK::Force::Gravity> gravityForces_;
    mutable std::vector<SimTK::Force::UniformGravity> uniformGravityForces_;
    BeamDrawing drawing_;
    // Topology cache.
    mutable std::vector<int> zOffset_; // start of each beam's z block in this subsystem
    /** Bodies the beams apply forces to: hubs and carried bodies, each once. */
    mutable std::vector<SimTK::MobilizedBodyIndex> touched_;
    mutable std::vector<int> hubSlot_;                  // beam -> index into touched_
    mutable std::vector<std::vector<int>> carriedSlot_; // beam, carried -> touched_
    mutable SimTK::CacheEntryIndex dynamicsCache_;
    std::vector<LoadRecord> loads_;
    /** Per beam, the stations of the loads evaluated at stations on it,
    ascending, and the same prepared (topology). */
    mutable std::vector<std::vector<LoadSample>> loadSamples_;
    mutable std::vector<LoadStations> loadStations_;
    /** Per beam, the constant distributed loads in Ground or Root axes
    (without a moment unless the beam is planar): exact operators, no
    stations (topology). */
    struct UniformLoad {
        int load = 0;
        UniformLoadOperators ops;
    };
    mutable std::vector<std::vector<UniformLoad>> uniformLoads_;
    /** Whether load @p i is applied by its UniformLoadOperators on piece @p b. */
    bool isUniformOn(int i, int b) const;
public:
    /** The force and moment per unit length (in piece @p b's F) of uniform
    load @p u on it in @p s (Stage::Position), amplitude applied. */
    std::pair<Eigen::Vector3d, Eigen::Vector3d> uniformLoadInF(const SimTK::State& s, int b,
                                                               const UniformLoad& u) const;
    const std::vector<UniformLoad>& uniformLoads(int b) const { return uniformLoads_[b]; }
private:
    mutable SimTK::DiscreteVariableIndex loadAmplitudes_;
public:
    /** The cache of the Dynamics stage (realized). */
    const DynamicsCache& dynamicsCache(const SimTK::State& s) const {
        return SimTK::Value<DynamicsCache>::downcast(getCacheEntry(s, dynamicsCache_)).get();
    }
private:
    // Diagnostic, not state: why the last simulation was stopped.
    mutable std::string divergence_;

    // The matter subsystem, found once per topology (the lookup downcasts).
    mutable const SimTK::SimbodyMatterSubsystem* matter_ = nullptr;
    const SimTK::SimbodyMatterSubsystem& matter() const {
        return matter_ ? *matter_ : getMultibodySystem().getMatterSubsystem();
    }
    int touchedSlot(SimTK::MobilizedBodyIndex body) const;
    /** Rebuilds beam @p b's model with its carried bodies' inertia and its
    children's massless ports. */
    void rebuildModel(int b);
};

} // namespace flexbeam
#endif
