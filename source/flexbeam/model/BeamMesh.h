#ifndef FLEXBEAM_BEAM_MESH_H
#define FLEXBEAM_BEAM_MESH_H
/** @file
The finite-element mesh of a beam and its shape functions.

Nodes x_0 = 0 < x_1 < ... < x_n = L (m) along the undeformed beam; node 0 is
clamped. The deformation is described in the root frame F (x_F along the
undeformed beam) by up to four DOF families:
  - axial w1 (optional), linear;
  - in-plane bending w2 (always), displacement along y_F, Hermite cubic with
    the slope psi = dw2/dx (rotation about z_F);
  - out-of-plane bending w3 (optional), displacement along z_F, Hermite cubic
    with the slope chi = dw3/dx (the section turns by -chi about y_F);
  - torsion phi (optional), rotation of the section about its own axis, linear.
Each node 1..n carries, in this order, [w1] w2 psi [w3 chi] [phi] (brackets:
only when the family is on); global DOF index = (node - 1) * dofsPerNode() +
local index (see dofIndex()). Within element e = [x_e, x_e+1] of length l,
with t = (x - x_e) / l in [0, 1]: the linear functions are N1 = (1 - t, t)
and the Hermite cubics N2 = (1 - 3t^2 + 2t^3, l(t - 2t^2 + t^3), 3t^2 - 2t^3,
l(t^3 - t^2)), order w_e, slope_e, w_e+1, slope_e+1. A planar beam (no
out-of-plane bending, no torsion) has exactly the DOFs of the paper's beam. */

#include <vector>

namespace flexbeam {

/** Which DOF families a mesh carries besides in-plane bending. */
struct DofFamilies {
    bool axial = false;      ///< w1
    bool outOfPlane = false; ///< w3, chi
    bool torsion = false;    ///< phi
};

/** Shape functions of one element at one point: linear N1 (2 values, for w1
and phi) and Hermite cubics N2 (4 values, for w2 and w3), with their
x-derivatives, and the global indices of each family's DOFs in the element
(-1 for a clamped DOF or an absent family). */
struct ElementShape {
    int idx1[2];    ///< global indices of the two w1 DOFs
    double n1[2];   ///< N1
    double dn1[2];  ///< dN1/dx, 1/m
    int idx2[4];    ///< global indices of the four w2 DOFs (w2, psi at both nodes)
    double n2[4];   ///< N2
    double dn2[4];  ///< dN2/dx, 1/m
    double ddn2[4]; ///< d2N2/dx2, 1/m^2
    int idx3[4];    ///< global indices of the four w3 DOFs (w3, chi at both nodes; N2)
    int idx4[2];    ///< global indices of the two phi DOFs (N1)
};

/** Nodes, DOF numbering and shape functions of a clamped-free beam mesh. */
class BeamMesh {
public:
    /** The DOFs of a node: axial w1 (m), in-plane w2 (m) and its slope psi
    (rad), out-of-plane w3 (m) and its slope chi (rad), twist phi (rad). */
    enum class Dof {
        Axial = 0,
        Transverse = 1,
        Slope = 2,
        OutOfPlane = 3,
        OutOfPlaneSlope = 4,
        Twist = 5
    };

    BeamMesh() = default;
    /** Nodes at @p nodes (0 = x_0 < x_1 < ... < x_n = L, n >= 1) with the DOF
    families @p families. Input is assumed valid (validateBeamInput). */
    BeamMesh(std::vector<double> nodes, const DofFamilies& families);
    /** A planar mesh: in-plane bending, with axial DOFs if @p axialDofs. */
    BeamMesh(std::vector<double> nodes, bool axialDofs);

    /** The nodes of @p options: numElements equal elements or the given
    elementLengths, the last node exactly at the length. */
    static std::vector<double> nodesOf(double length, int numElements,
                                       const std::vector<double>& elementLengths);

    /** Undeformed node positions x_0 = 0 < ... < x_n = L, m. */
    const std::vector<double>& nodes() const { return nodes_; }
    double length() const { return nodes_.back(); }            ///< L, m
    int numElements() const { return int(nodes_.size()) - 1; } ///< n
    /** The DOF families besides in-plane bending. */
    const DofFamilies& families() const { return families_; }
    bool hasAxialDofs() const { return families_.axial; } ///< whether w1 has DOFs
    /** Whether the beam bends only in its x-y plane (no w3, no phi). */
    bool isPlanar() const { return !families_.outOfPlane && !families_.torsion; }
    /** Number of DOFs per node: 2 plus 1 (axial), 2 (out of plane), 1 (torsion). */
    int dofsPerNode() const { return dofsPerNode_; }
    /** numElements() * dofsPerNode(). */
    int numDofs() const { return numElements() * dofsPerNode(); }
    /** Half-bandwidth of every assembled operator: 2 * dofsPerNode() - 1. */
    int halfBandwidth() const { return 2 * dofsPerNode() - 1; }
    /** FE index of DOF @p d at @p node (1..n); -1 for node 0 (clamped) or a
    DOF of a family that is off. */
    int dofIndex(int node, Dof d) const;
    /** The family of FE DOF @p dof: 0 axial, 1 in-plane bending, 2
    out-of-plane bending, 3 torsion. */
    int familyOf(int dof) const;
    /** The element containing x (the left one at an interior node). */
    int elementOf(double x) const;
    /** Shape functions at undeformed position x in [0, L]. */
    ElementShape shapeAt(double x) const;

private:
    std::vector<double> nodes_{0.0};
    DofFamilies families_;
    int dofsPerNode_ = 2;
    int local_[6] = {-1, 0, 1, -1, -1, -1}; // local index of each Dof, -1: absent
};

} // namespace flexbeam
#endif
