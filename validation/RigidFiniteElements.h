#ifndef FLEXBEAM_VALIDATION_RIGID_FINITE_ELEMENTS_H
#define FLEXBEAM_VALIDATION_RIGID_FINITE_ELEMENTS_H
// The model a Simbody user builds without flexbeam: a cantilever as a chain of
// rigid finite elements (Wittbrodt, Adamiec-Wojcik & Wojciech, "Dynamics of
// Flexible Multibody Systems: Rigid Finite Element Method", Springer 2006).
// The link of length L is cut into m segments of length l = L/m; a pin with a
// rotational spring k = EI/l (the spring-damper element) sits at the centre of
// every segment, so the rigid pieces between them have length l, except the
// first one (rigid with the root, [0, l/2]) and the last one ([L - l/2, L]).
// Pure Simbody: no flexbeam code. The chain's kinematics are exact (finite
// rotations); it converges to the Euler-Bernoulli beam at second order in 1/m.
// The pieces move in the root frame's x-y plane (pins about z).

#include <Simbody.h>
#include <vector>

namespace flexbeam::validation {

struct RigidFiniteElementChain {
    /** The m moving pieces, root to tip; the first half piece is welded to
    the parent (pieces[0] is the one after the first spring). */
    std::vector<SimTK::MobilizedBody::Pin> pieces;
    SimTK::MobilizedBody root; ///< the welded first half piece
    double tipOffset = 0;      ///< the tip on the last piece, m along its x
    /** Tip location in Ground. */
    SimTK::Vec3 tipInGround(const SimTK::State& s) const {
        return pieces.back().findStationLocationInGround(s, SimTK::Vec3(tipOffset, 0, 0));
    }
    /** The last piece: where a body carried at the tip is welded. */
    SimTK::MobilizedBody& tipPiece() { return pieces.back(); }
};

// Mass properties of a uniform slender piece of length len and mass per length
// rho whose body frame sits at its start, x along the piece.
inline SimTK::MassProperties slenderPiece(double rho, double len) {
    const double m = rho * len;
    const double i = m * len * len / 12; // about the centre, bending axes
    const SimTK::Inertia central(1e-6 * i, i, i);
    return {m, SimTK::Vec3(len / 2, 0, 0),
            central.shiftFromMassCenter(SimTK::Vec3(-len / 2, 0, 0), m)};
}

/** Adds the chain of a link clamped to @p parent at @p X_PF (the link along
+x of that frame) with mass per length @p rho (kg/m), bending stiffness @p EI
(N m^2), length @p L (m) and @p m spring-damper elements; springs go into
@p forces. */
inline RigidFiniteElementChain
addRigidFiniteElementChain(SimTK::GeneralForceSubsystem& forces,
                           SimTK::MobilizedBody& parent, const SimTK::Transform& X_PF,
                           double rho, double EI, double L, int m) {
    RigidFiniteElementChain c;
    const double l = L / m;
    c.root = SimTK::MobilizedBody::Weld(
        parent, X_PF, SimTK::Body::Rigid(slenderPiece(rho, l / 2)), SimTK::Transform());
    SimTK::MobilizedBody previous = c.root;
    double previousLength = l / 2;
    for (int i = 1; i <= m; ++i) {
        const double len = i < m ? l : l / 2;
        SimTK::MobilizedBody::Pin piece(
            previous, SimTK::Transform(SimTK::Vec3(previousLength, 0, 0)),
            SimTK::Body::Rigid(slenderPiece(rho, len)), SimTK::Transform());
        SimTK::Force::MobilityLinearSpring(forces, piece, 0, EI / l, 0);
        c.pieces.push_back(piece);
        previous = piece;
        previousLength = len;
    }
    c.tipOffset = l / 2;
    return c;
}

// d/dt of the y coordinate, in a frame F fixed on `body` (R_BF: F's axes in
// the body), of station `station` of `pointBody`: its velocity relative to the
// body point it passes, in F's axes (the tip-deflection rate of a chain).
inline double lateralRateInFrame(const SimTK::State& s, const SimTK::MobilizedBody& body,
                                 const SimTK::Rotation& R_BF,
                                 const SimTK::MobilizedBody& pointBody,
                                 const SimTK::Vec3& station) {
    const SimTK::Vec3 p = pointBody.findStationLocationInGround(s, station);
    const SimTK::Vec3 v =
        pointBody.findStationVelocityInGround(s, station) -
        body.findStationVelocityInGround(s, body.findStationAtGroundPoint(s, p));
    return (~(body.getBodyRotation(s) * R_BF) * v)[1];
}

} // namespace flexbeam::validation
#endif
