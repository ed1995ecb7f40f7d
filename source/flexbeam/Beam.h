#ifndef FLEXBEAM_BEAM_H
#define FLEXBEAM_BEAM_H
/** @file
Beam: a handle to one flexible beam of a BeamSubsystem. */

#include "flexbeam/BeamModel.h"
#include "flexbeam/BeamSubsystem.h"

#include <Simbody.h>

namespace flexbeam {

/** One flexible beam clamped to a Simbody body (the hub).

The beam's root frame F is fixed on the hub body B at @p X_BF: the beam is
clamped at F's origin, lies along +x_F and deforms in F's x-y plane (see
BeamModel.h for the DOF order and the equations). For the paper's hub of
radius r_A, use X_BF = Transform(Vec3(r_A, 0, 0)).

The handle is cheap to copy; it stays valid as long as its system lives.
State accessors need the state realized to the stage noted (Model for the
deformation itself, Position for positions, Velocity for energies and
momenta). */
class Beam {
public:
    /** Adds a beam to @p beams, clamped to @p hub at frame X_BF.
    Throws std::invalid_argument on bad section/options (see
    validateBeamInput) or if @p hub is Ground. */
    Beam(BeamSubsystem& beams, const SimTK::MobilizedBody& hub, const SimTK::Transform& X_BF,
         const BeamSection& section, const BeamOptions& options);

    /** Index of this beam in its subsystem. */
    int getIndex() const { return index_; }
    /** The physics model (mesh, operators). */
    const BeamModel& getModel() const;
    SimTK::MobilizedBodyIndex getHubBodyIndex() const;
    /** X_BF: the root frame F in the hub body frame. */
    const SimTK::Transform& getRootFrameInHub() const;

    /** Generalized deformation coordinates (size getModel().numCoordinates()):
    the FE DOFs q (m and rad, order in BeamModel.h) or, with modal
    reduction, the modal coordinates eta (q = Phi eta). */
    SimTK::Vector getQ(const SimTK::State& state) const;
    /** Their rates. */
    SimTK::Vector getQDot(const SimTK::State& state) const;
    /** The FE DOFs q = Phi eta (= getQ() without modal reduction). */
    SimTK::Vector getFEDeformation(const SimTK::State& state) const;
    void setQ(SimTK::State& state, const SimTK::Vector& q) const;
    void setQDot(SimTK::State& state, const SimTK::Vector& qd) const;

    /** Transverse tip deflection u2(L) in F, m. */
    double getTipDeflection(const SimTK::State& state) const;
    /** Axial tip displacement u1(L) in F (includes the foreshortening in the
    CCM), m. */
    double getTipAxialDisplacement(const SimTK::State& state) const;
    /** Tip slope psi(L), rad. */
    double getTipSlope(const SimTK::State& state) const;
    /** Deformation (u1, u2) at undeformed position x in [0, L], in F, m. */
    SimTK::Vec2 getDisplacement(const SimTK::State& state, double x) const;
    /** Location of material point x in Ground, m (Stage::Position). */
    SimTK::Vec3 findPointLocationInGround(const SimTK::State& state, double x) const;

    /** Spatial velocity (omega, v) of F, in F (Stage::Velocity). */
    FrameMotion calcRootFrameMotion(const SimTK::State& state) const;
    /** Kinetic energy of beam and tip mass, second order (eq. 16), J. */
    double calcKineticEnergy(const SimTK::State& state) const;
    /** Strain energy (eq. 17), J. */
    double calcStrainEnergy(const SimTK::State& state) const;
    /** Gravitational potential energy of beam and tip, zero at Ground's
    origin, J (Stage::Position). */
    double calcGravityPotentialEnergy(const SimTK::State& state) const;
    /** Power dissipated by Rayleigh damping and drag, W (>= 0). */
    double calcDissipatedPower(const SimTK::State& state) const;
    /** Spatial momentum of beam and tip about Ground's origin, in Ground
    (angular kg m^2/s; linear kg m/s). */
    SimTK::SpatialVec calcMomentumAboutGroundOrigin(const SimTK::State& state) const;

private:
    BeamSubsystem::Guts* guts_;
    int index_;
};

} // namespace flexbeam
#endif
