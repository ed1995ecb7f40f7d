#include "flexbeam/model/BeamMesh.h"

#include <algorithm>
#include <utility>

namespace flexbeam {

BeamMesh::BeamMesh(std::vector<double> nodes, const DofFamilies& families)
    : nodes_(std::move(nodes)), families_(families) {
    int k = 0;
    local_[int(Dof::Axial)] = families.axial ? k++ : -1;
    local_[int(Dof::Transverse)] = k++;
    local_[int(Dof::Slope)] = k++;
    local_[int(Dof::OutOfPlane)] = families.outOfPlane ? k++ : -1;
    local_[int(Dof::OutOfPlaneSlope)] = families.outOfPlane ? k++ : -1;
    local_[int(Dof::Twist)] = families.torsion ? k++ : -1;
    dofsPerNode_ = k;
}

BeamMesh::BeamMesh(std::vector<double> nodes, bool axialDofs)
    : BeamMesh(std::move(nodes), DofFamilies{axialDofs, false, false}) {}

std::vector<double> BeamMesh::nodesOf(double length, int numElements,
                                      const std::vector<double>& elementLengths) {
    std::vector<double> nodes{0.0};
    if (elementLengths.empty()) {
        for (int e = 1; e <= numElements; ++e)
            nodes.push_back(length * double(e) / numElements);
    } else {
        double x = 0;
        for (double l : elementLengths)
            nodes.push_back(x += l);
    }
    nodes.back() = length;
    return nodes;
}

int BeamMesh::dofIndex(int node, Dof d) const {
    if (node <= 0 || node > numElements())
        return -1;
    const int local = local_[int(d)];
    return local < 0 ? -1 : (node - 1) * dofsPerNode_ + local;
}

int BeamMesh::familyOf(int dof) const {
    const int local = dof % dofsPerNode_;
    if (local == local_[int(Dof::Axial)])
        return 0;
    if (local == local_[int(Dof::Transverse)] || local == local_[int(Dof::Slope)])
        return 1;
    if (local == local_[int(Dof::Twist)])
        return 3;
    return 2;
}

int BeamMesh::elementOf(double x) const {
    const auto it = std::upper_bound(nodes_.begin(), nodes_.end(), x);
    const int e = int(it - nodes_.begin()) - 1;
    return std::clamp(e, 0, numElements() - 1);
}

ElementShape BeamMesh::shapeAt(double x) const {
    const int e = elementOf(x);
    const double l = nodes_[e + 1] - nodes_[e];
    const double t = (x - nodes_[e]) / l, t2 = t * t, t3 = t2 * t;
    ElementShape s;
    s.idx1[0] = dofIndex(e, Dof::Axial);
    s.idx1[1] = dofIndex(e + 1, Dof::Axial);
    s.n1[0] = 1 - t;
    s.n1[1] = t;
    s.dn1[0] = -1 / l;
    s.dn1[1] = 1 / l;
    s.idx2[0] = dofIndex(e, Dof::Transverse);
    s.idx2[1] = dofIndex(e, Dof::Slope);
    s.idx2[2] = dofIndex(e + 1, Dof::Transverse);
    s.idx2[3] = dofIndex(e + 1, Dof::Slope);
    s.n2[0] = 1 - 3 * t2 + 2 * t3;
    s.n2[1] = l * (t - 2 * t2 + t3);
    s.n2[2] = 3 * t2 - 2 * t3;
    s.n2[3] = l * (t3 - t2);
    s.dn2[0] = (-6 * t + 6 * t2) / l;
    s.dn2[1] = 1 - 4 * t + 3 * t2;
    s.dn2[2] = (6 * t - 6 * t2) / l;
    s.dn2[3] = 3 * t2 - 2 * t;
    s.ddn2[0] = (-6 + 12 * t) / (l * l);
    s.ddn2[1] = (-4 + 6 * t) / l;
    s.ddn2[2] = (6 - 12 * t) / (l * l);
    s.ddn2[3] = (6 * t - 2) / l;
    s.idx3[0] = dofIndex(e, Dof::OutOfPlane);
    s.idx3[1] = dofIndex(e, Dof::OutOfPlaneSlope);
    s.idx3[2] = dofIndex(e + 1, Dof::OutOfPlane);
    s.idx3[3] = dofIndex(e + 1, Dof::OutOfPlaneSlope);
    s.idx4[0] = dofIndex(e, Dof::Twist);
    s.idx4[1] = dofIndex(e + 1, Dof::Twist);
    return s;
}

} // namespace flexbeam
