#ifndef FLEXBEAM_SPATIAL_H
#define FLEXBEAM_SPATIAL_H
/** @file
Spatial (6-D) vectors of flexbeam's physics core and the motion of a beam's
root frame. Spatial vectors are ordered (angular; linear), like Simbody's
SpatialVec: a velocity (omega, v), an acceleration (alpha, a), a force
(moment; force), a momentum (angular; linear). */

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace flexbeam {

using Vector6d = Eigen::Matrix<double, 6, 1>; ///< a spatial vector (angular; linear)
using Matrix6d = Eigen::Matrix<double, 6, 6>; ///< a spatial operator (6 x 6)

/** The cross-product matrix [c]x, with [c]x v = c x v. */
inline Eigen::Matrix3d crossMatrix(const Eigen::Vector3d& c) {
    Eigen::Matrix3d m;
    m << 0, -c.z(), c.y(), c.z(), 0, -c.x(), -c.y(), c.x(), 0;
    return m;
}

/** Kinematic state of the root frame F: spatial velocity V = (omega, v) of F
(v: velocity of F's origin), expressed in F. */
struct FrameMotion {
    Eigen::Vector3d omega = Eigen::Vector3d::Zero();    ///< angular velocity of F, in F (rad/s)
    Eigen::Vector3d velocity = Eigen::Vector3d::Zero(); ///< velocity of F's origin, in F (m/s)
    /** (omega; velocity) as one spatial vector. */
    Vector6d spatial() const {
        Vector6d s;
        s << omega, velocity;
        return s;
    }
};

} // namespace flexbeam
#endif
