#ifndef FLEXBEAM_SIMBODY_EIGEN_H
#define FLEXBEAM_SIMBODY_EIGEN_H
/** @file
The one place where SimTK and Eigen types meet: copies between SimTK::Vec3,
Rotation, SpatialVec, Vector and their Eigen counterparts. SpatialVec maps to
a 6-vector ordered (angular; linear). */

#include "flexbeam/model/BeamModel.h"

#include <Eigen/Core>
#include <SimTKcommon.h>

namespace flexbeam {

/** Copies a SimTK::Vec3. */
inline Eigen::Vector3d toEigen(const SimTK::Vec3& v) { return {v[0], v[1], v[2]}; }

/** Copies an Eigen 3-vector. */
inline SimTK::Vec3 toSimTK(const Eigen::Vector3d& v) { return {v[0], v[1], v[2]}; }

/** The direction-cosine matrix of a SimTK::Rotation. */
inline Eigen::Matrix3d toEigen(const SimTK::Rotation& R) {
    const SimTK::Mat33& r = R.asMat33();
    Eigen::Matrix3d m;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) m(i, j) = r(i, j);
    return m;
}

/** A 3 x 3 Eigen matrix as a SimTK::Mat33 (e.g. for a SimTK::Rotation). */
inline SimTK::Mat33 toSimTKMat33(const Eigen::Matrix3d& m) {
    SimTK::Mat33 r;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) r(i, j) = m(i, j);
    return r;
}

/** A SpatialVec as a 6-vector (angular; linear). */
inline Vector6d toEigen(const SimTK::SpatialVec& s) {
    Vector6d v;
    v << s[0][0], s[0][1], s[0][2], s[1][0], s[1][1], s[1][2];
    return v;
}

/** A 6-vector (angular; linear) as a SpatialVec. */
inline SimTK::SpatialVec toSpatialVec(const Vector6d& v) {
    return {SimTK::Vec3(v[0], v[1], v[2]), SimTK::Vec3(v[3], v[4], v[5])};
}

/** Copies a SimTK::Vector (allocates). */
inline Eigen::VectorXd toEigen(const SimTK::Vector& v) {
    Eigen::VectorXd e(v.size());
    for (int i = 0; i < v.size(); ++i) e[i] = v[i];
    return e;
}

/** Copies an Eigen vector (allocates). */
inline SimTK::Vector toSimTK(const Eigen::VectorXd& e) {
    SimTK::Vector v(int(e.size()));
    for (int i = 0; i < int(e.size()); ++i) v[i] = e[i];
    return v;
}

} // namespace flexbeam
#endif
