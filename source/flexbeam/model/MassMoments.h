#ifndef FLEXBEAM_MASS_MOMENTS_H
#define FLEXBEAM_MASS_MOMENTS_H
/** @file
Element integrals of a mass distribution along the beam's centroid against
the shape functions, assembled into banded operators: the building blocks of
the paper's eqs (18)-(23) and (A.1)-(A.7), extended to the out-of-plane
displacement w3. With N_1, N_2, N_3 the rows of the shape matrix that give
w1, w2, w3 (u = (w1 + w_c, w2, w3), w_c the CCM's foreshortening), the
moments are int mu N_i, int mu x N_i and int mu N_i^T N_j; the geometric
matrices D0, D1 belong to S(x) = int_0^x (N_2'^T N_2' + N_3'^T N_3'). */

#include "flexbeam/model/BandMatrix.h"
#include "flexbeam/model/BeamMesh.h"
#include "flexbeam/model/BeamOptions.h"

#include <Eigen/Core>
#include <functional>
#include <vector>

namespace flexbeam {

/** Point mass on the beam (m kg at undeformed position x m). */
struct PointMass {
    double mass; ///< kg (> 0)
    double x;    ///< undeformed station, m, in [0, L]
};

/** Integrals of a mass-like distribution mu (line density plus point masses)
against the shape functions: the building blocks of eqs (18)-(23) and
(A.1)-(A.7). The geometric matrices D0, D1 (eq. 22) are assembled banded with
the swapped integration order int c(x) q^T S(x) q dx = int C(s) (w2'^2 +
w3'^2)(s) ds, C(s) = int_s^L c(x) dx (+ point masses beyond s). Mat is
BandMatrix for the FE model and a dense k x k matrix for a modally reduced
one. Matrices of an absent DOF family are empty (size 0). */
template <class Mat> struct MassMomentsT {
    double mass = 0;         ///< int mu dx, kg
    double firstMoment = 0;  ///< int mu x dx, kg m
    double secondMoment = 0; ///< int mu x^2 dx, kg m^2 (J_i about F's origin)
    Eigen::VectorXd u01;     ///< eq. (21): int mu N1
    Eigen::VectorXd u02;     ///< eq. (21): int mu N2
    Eigen::VectorXd u03;     ///< int mu N3 (zero for a planar beam)
    Eigen::VectorXd u11;     ///< eq. (21): int mu x N1
    Eigen::VectorXd u12;     ///< eq. (21): int mu x N2
    Eigen::VectorXd u13;     ///< int mu x N3
    Mat m11;                 ///< int mu N1^T N1
    Mat m22;                 ///< int mu N2^T N2
    Mat m33;                 ///< int mu N3^T N3 (empty for a planar beam)
    Mat m12;                 ///< int mu N1^T N2 (= R)
    Mat m13;                 ///< int mu N1^T N3 (empty for a planar beam)
    Mat m23;                 ///< int mu N2^T N3 (empty for a planar beam)
    Mat d0;                  ///< eq. (22), int mu S (empty for the TLM)
    Mat d1;                  ///< eq. (22), int mu x S (empty for the TLM)
    Mat mass_qq;             ///< m11 + m22 + m33: the translational mass matrix (eq. 19)
};
using MassMoments = MassMomentsT<BandMatrix>; ///< the moments of an FE model

/** Assembles the FE moments on @p mesh of an arbitrary distribution: line
density @p lineDensity(x) (may be empty: none) plus @p points. D0 and D1 are
assembled for the CCM only. Exact for line densities that are polynomials of
degree <= 3 between consecutive @p densityBreaks (and element nodes): the
highest integrand, mu x S in D1, has degree deg(mu) + 6 and the 5-point rule
is exact to degree 9. */
MassMoments assembleMoments(const BeamMesh& mesh, DeformationModel model,
                            const std::function<double(double)>& lineDensity,
                            const std::vector<PointMass>& points,
                            const std::vector<double>& densityBreaks = {});

} // namespace flexbeam
#endif
