// The exact coupling of the beams to the rigid system (BeamSubsystem.h): at
// Stage::Dynamics one linear solve for the spatial accelerations of every
// body the beams touch (hubs and carried bodies) and the attachment wrenches
// of the carried bodies; at Stage::Acceleration the beams' accelerations from
// the hub accelerations Simbody computed.
#include "flexbeam/simbody/SimbodyEigen.h"
#include "flexbeam/simbody/detail/BeamSubsystemGuts.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace flexbeam {

using SimTK::MobilizedBody;
using SimTK::MobilizedBodyIndex;
using SimTK::Real;
using SimTK::SimbodyMatterSubsystem;
using SimTK::SpatialVec;
using SimTK::Stage;
using SimTK::State;
using SimTK::Value;
using SimTK::Vec3;
using SimTK::Vector;
using SimTK::Vector_;

namespace {

// Attachment directions of a carried body, in F's axes at S: all six, or the
// beam's plane (omega_z, v_x, v_y) when a Planar mobilizer carries the rest.
Eigen::Matrix<double, 6, Eigen::Dynamic> attachmentDirections(bool planar) {
    if (!planar)
        return Matrix6d::Identity();
    Eigen::Matrix<double, 6, Eigen::Dynamic> D = Eigen::Matrix<double, 6, 3>::Zero();
    D(2, 0) = D(3, 1) = D(4, 2) = 1;
    return D;
}

// Spatial inertia about the body origin, in Ground, and the velocity-dependent
// Newton-Euler terms b, so that the body's inertial force is M A + b.
void rigidInertia(const MobilizedBody& mb, const State& s, Matrix6d& M, Vector6d& b) {
    const SimTK::SpatialInertia& I = mb.getBodySpatialInertiaInGround(s);
    const double m = I.getMass();
    const Eigen::Vector3d c = toEigen(I.getMassCenter());
    const SimTK::Mat33 Io = (m * I.getUnitInertia()).toMat33();
    Eigen::Matrix3d J;
    for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 3; ++k)
            J(i, k) = Io(i, k);
    M.setZero();
    M.block<3, 3>(0, 0) = J;
    M.block<3, 3>(0, 3) = m * crossMatrix(c);
    M.block<3, 3>(3, 0) = -m * crossMatrix(c);
    M.block<3, 3>(3, 3) = m * Eigen::Matrix3d::Identity();
    const Eigen::Vector3d w = toEigen(mb.getBodyAngularVelocity(s));
    b.head<3>() = w.cross(J * w);
    b.tail<3>() = m * w.cross(w.cross(c));
}

// Y = A X for a 6 x 6 A and a 6 x N X, column by column, skipping X's zero
// columns (Y's are then zero): a row block of the coupled solve (G, Q) has
// nonzero columns only for its hub and its ancestors' ports. Y is resized,
// allocating only when N grows; Y must not alias X.
template <class XType>
void blockRowProduct(const Matrix6d& A, const XType& X,
                     Eigen::Matrix<double, 6, Eigen::Dynamic>& Y) {
    const int n = int(X.cols());
    Y.resize(6, n);
    for (int j = 0; j < n; ++j) {
        const auto x = X.col(j);
        if ((x.array() == 0).all())
            Y.col(j).setZero();
        else
            Y.col(j).noalias() = A.lazyProduct(x);
    }
}

// Solves A x = b and A z = c in place (x overwrites b, z c; A is destroyed;
// c, if not null, is the damping share's right-hand side,
// BeamDynamics::Share) by Gaussian
// elimination with partial pivoting: the coupled system is small (6 per
// touched body plus the attachment rows) and Eigen's blocked LU costs more in
// overhead than in arithmetic at that size. The update runs down A's columns
// (Eigen stores them contiguously) and skips the zero entries of the pivot
// row, many for beams in floating frames (a piece's
// junction row couples only its hub and its ancestors' ports): the same
// products and differences as the textbook row-by-row loop, so the same
// rounding. Returns false, with A, b and c unusable, if a pivot is negligible
// against the matrix: the system is then rank deficient (a user constraint
// duplicating an attachment direction).
bool solveInPlace(Eigen::MatrixXd& A, Eigen::VectorXd& b, Eigen::VectorXd* c) {
    const int n = int(A.rows());
    const double tiny = 1e-12 * A.cwiseAbs().maxCoeff();
    for (int k = 0; k < n; ++k) {
        int p = k;
        for (int i = k + 1; i < n; ++i)
            if (std::abs(A(i, k)) > std::abs(A(p, k)))
                p = i;
        if (!(std::abs(A(p, k)) > tiny))
            return false;
        if (p != k) { // columns left of k are no longer read
            for (int j = k; j < n; ++j)
                std::swap(A(k, j), A(p, j));
            std::swap(b[k], b[p]);
            if (c)
                std::swap((*c)[k], (*c)[p]);
        }
        const double pivot = A(k, k);
        const int m = n - k - 1; // rows below the pivot
        if (m == 0)
            continue;
        double* f = &A(k + 1, k); // the multipliers, in place of column k
        for (int i = 0; i < m; ++i)
            f[i] /= pivot;
        for (int j = k + 1; j < n; ++j) {
            const double akj = A(k, j);
            if (akj == 0)
                continue;
            double* a = &A(k + 1, j);
            for (int i = 0; i < m; ++i)
                a[i] -= f[i] * akj;
        }
        for (Eigen::VectorXd* r : {&b, c}) {
            if (!r)
                continue;
            const double rk = (*r)[k];
            if (rk != 0)
                for (int i = 0; i < m; ++i)
                    (*r)[k + 1 + i] -= f[i] * rk;
        }
    }
    for (Eigen::VectorXd* r : {&b, c})
        for (int k = n - 1; r && k >= 0; --k) {
            double v = (*r)[k];
            for (int j = k + 1; j < n; ++j)
                v -= A(k, j) * (*r)[j];
            (*r)[k] = v / A(k, k);
        }
    return true;
}

// Solves A X = B in place (X overwrites B; A is destroyed) for a small
// symmetric positive-definite A by Cholesky factorization.
void solveSpdInPlace(Eigen::MatrixXd& A, Eigen::MatrixXd& B) {
    const int n = int(A.rows());
    for (int j = 0; j < n; ++j) {
        double d = A(j, j);
        for (int k = 0; k < j; ++k)
            d -= A(j, k) * A(j, k);
        if (!(d > 0))
            throw std::runtime_error(
                "flexbeam::BeamSubsystem: the free-mobility mass matrix "
                "is not positive definite (a massless body?)");
        A(j, j) = std::sqrt(d);
        for (int i = j + 1; i < n; ++i) {
            double v = A(i, j);
            for (int k = 0; k < j; ++k)
                v -= A(i, k) * A(j, k);
            A(i, j) = v / A(j, j);
        }
    }
    for (int c = 0; c < B.cols(); ++c) {
        for (int i = 0; i < n; ++i) { // L y = b
            double v = B(i, c);
            for (int k = 0; k < i; ++k)
                v -= A(i, k) * B(k, c);
            B(i, c) = v / A(i, i);
        }
        for (int i = n - 1; i >= 0; --i) { // L^T x = y
            double v = B(i, c);
            for (int k = i + 1; k < n; ++k)
                v -= A(k, i) * B(k, c);
            B(i, c) = v / A(i, i);
        }
    }
}

// Power-of-two row scales r and column scales c that equilibrate A (as
// LAPACK's dgeequb): every row of diag(r) A, then every column of
// diag(r) A diag(c), has its largest magnitude in [1, 2); zero rows and
// columns keep the scale 1. The coupled system mixes units (the
// accelerations of bodies and of sections, attachment and junction
// wrenches, rows of compliances and of inverse inertias): for a beam in
// one-element floating frames carrying a light body its entries span 1e-6
// to 1e10 and its 2-norm condition number is 5.6e15, while the equilibrated
// matrix's is 2.5e2 (DESIGN.md, "The coupled solve's scaling"). Powers of two
// scale exactly: no rounding is added.
void equilibrate(const Eigen::MatrixXd& A, Eigen::VectorXd& r, Eigen::VectorXd& c) {
    const int n = int(A.rows());
    r.setOnes(n);
    c.setOnes(n);
    auto scaleOf = [](double m) { // 2^(1 - e) for m = f 2^e, f in [0.5, 1): m 2^(1 - e) in [1, 2)
        int e = 0;
        std::frexp(m, &e);
        return std::ldexp(1.0, 1 - e);
    };
    for (int i = 0; i < n; ++i) {
        const double m = A.row(i).cwiseAbs().maxCoeff();
        if (m > 0 && std::isfinite(m))
            r[i] = scaleOf(m);
    }
    for (int j = 0; j < n; ++j) {
        double m = 0;
        for (int i = 0; i < n; ++i)
            m = std::max(m, std::abs(A(i, j)) * r[i]);
        if (m > 0 && std::isfinite(m))
            c[j] = scaleOf(m);
    }
}

// W = diag(r) A diag(c), W resized (allocating only when A grows).
void scaledCopy(const Eigen::MatrixXd& A, const Eigen::VectorXd& r, const Eigen::VectorXd& c,
                Eigen::MatrixXd& W) {
    const int n = int(A.rows());
    W.resize(n, n);
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
            W(i, j) = r[i] * A(i, j) * c[j];
}

// The minimum-norm solution of a rank-deficient (consistent) system: a force
// that both a user constraint and an attachment could carry is not split
// arbitrarily, as Simbody's own constraint solve does not either.
Eigen::VectorXd solveRankDeficient(const Eigen::MatrixXd& A, const Eigen::VectorXd& b) {
    Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod;
    cod.setThreshold(1e-10);
    cod.compute(A);
    return cod.solve(b);
}

// The inertia J (symmetric positive semi-definite) given to a child beam's
// massless root frame so that its junction with the parent stays solvable.
// The junction's matrix is 1 + A C, with A = -Lambda the child's
// articulated inertia and C the parent's port compliance (both in the
// child's axes): its eigenvalues are at least 1 + lambda_min(A) |C|. The
// second-order energy keeps A positive semi-definite only to O(q^2), and
// a short FE piece has an articulated rotational inertia close to zero, so
// the truncation can make A indefinite; once lambda_min(A) |C| nears -1 the
// accelerations blow up. J lifts every eigenvalue of A below
// -delta = -1 / (4 |C|_F) to -delta, so the junction's eigenvalues stay
// >= 3/4; J = 0 (one 6 x 6 Cholesky) in every other case, where the
// model's equations are used exactly. Records the largest eigenvalue of J.
Matrix6d junctionInertia(const Matrix6d& Lambda, const Matrix6d& C,
                         BeamSubsystem::Guts::BeamCache& bc) {
    const Matrix6d A = -0.5 * (Lambda + Lambda.transpose());
    const double delta = 0.25 / std::max(C.norm(), 1e-300);
    bc.junctionInertia = 0;
    if (Eigen::LLT<Matrix6d>(A + delta * Matrix6d::Identity()).info() == Eigen::Success)
        return Matrix6d::Zero();
    const Eigen::SelfAdjointEigenSolver<Matrix6d> es(A);
    const Eigen::Matrix<double, 6, 1> lift = (-es.eigenvalues().array() - delta).cwiseMax(0.0);
    bc.junctionInertia = lift.maxCoeff();
    return es.eigenvectors() * lift.asDiagonal() * es.eigenvectors().transpose();
}

} // namespace

int BeamSubsystem::Guts::realizeSubsystemDynamicsImpl(const State& s) const {
    if (beams_.empty())
        return 0;
    const SimTK::MultibodySystem& mbs = getMultibodySystem();
    const SimbodyMatterSubsystem& mat = matter();
    DynamicsCache& cache =
        Value<DynamicsCache>::updDowncast(updCacheEntry(s, dynamicsCache_)).upd();
    cache.beams.resize(beams_.size());
    const int T = int(touched_.size());
    Workspace& ws = cache.work;
    const Eigen::Vector3d g_G = toEigen(gravityIn(s));
    Vector6d G_G = Vector6d::Zero(); // gravity as a spatial acceleration
    G_G.tail<3>() = g_G;

    // Unknowns y = (A_T, lambda): the spatial accelerations of the touched
    // bodies (Ground, at body origins) and the wrenches on the beams at their
    // ports in the port's directions D (W = D lambda, F's axes, at S): for a
    // carried body the attachment wrench the body applies to the beam; for a
    // child beam (all six directions) the load of the child on its parent.
    // Rows below the touched bodies' own: a carried body's attachment
    // condition, or a child beam's balance (its massless root frame passes
    // its load on to the parent's section).
    const int nb = numBeams();
    std::vector<std::vector<int>>& lambdaAt = ws.lambdaAt;
    lambdaAt.resize(nb);
    int nLambda = 0;
    for (int b = 0; b < nb; ++b) {
        lambdaAt[b].clear();
        for (const CarriedRecord& c : beams_[b].carried) {
            lambdaAt[b].push_back(6 * T + nLambda);
            nLambda += c.planar ? 3 : 6;
        }
        for (std::size_t c = 0; c < beams_[b].children.size(); ++c) {
            lambdaAt[b].push_back(6 * T + nLambda);
            nLambda += 6;
        }
    }
    // A child beam's root acceleration is an unknown of its own (six more,
    // below the wrenches), tied to its parent's section by six rows: every
    // row block of the system then holds one beam's local operators. Written
    // as the parents' affine functions instead (A_F = P A_Fp + C W, nested),
    // a chain of k pieces multiplies k transmissions P, and a one-element
    // piece's |P| is about 2: entries of 2^k and as large an amplification
    // of the solve's round-off (DESIGN.md, "The coupled solve's scaling").
    std::vector<int>& rootAt = ws.rootAt;
    rootAt.assign(std::size_t(nb), -1);
    int nRoot = 0;
    for (int b = 0; b < nb; ++b)
        if (beams_[b].parent >= 0) {
            rootAt[b] = 6 * T + nLambda + nRoot;
            nRoot += 6;
        }
    const int nRows = nLambda + nRoot; // rows below the touched bodies'
    const int N = 6 * T + nRows;
    // Port directions of beam b's port m.
    auto directions = [&](int b, int m) {
        const std::vector<CarriedRecord>& carried = beams_[b].carried;
        return attachmentDirections(m < int(carried.size()) && carried[m].planar);
    };
    // Forces on the touched bodies, F_T = Fc + L y; the other rows G y = g.
    Eigen::VectorXd& Fc = ws.Fc;
    Eigen::MatrixXd& L = ws.L;
    Eigen::MatrixXd& Gatt = ws.Gatt;
    Eigen::VectorXd& gatt = ws.gatt;
    Fc.setZero(6 * T);
    L.setZero(6 * T, N);
    Gatt.setZero(nRows, N);
    gatt.setZero(nRows);
    // The damping shares (BeamDynamics::Share): the beams' damping forces
    // alone, solved apart from the rest so that their small, linear effect is
    // not rounded with the large static loads (an implicit integrator's
    // difference quotients at rest).
    Eigen::VectorXd& Fcd = ws.Fcd;
    Eigen::VectorXd& gattd = ws.gattd;
    Fcd.setZero(6 * T);
    gattd.setZero(nRows);
    bool damped = false; // any beam with a damping share
    std::vector<RootKinematics>& kin = ws.kinematics;
    kin.resize(nb);
    cache.loadPower.assign(loads_.size(), 0.0);
    cache.loadResultant.assign(loads_.size(), SimTK::SpatialVec(Vec3(0), Vec3(0)));

    for (int b = 0; b < nb; ++b) {
        const BeamRecord& r = beams_[b];
        BeamCache& bc = cache.beams[b];
        const Eigen::VectorXd qb = q(s, b), qdb = qd(s, b);
        if (!qb.allFinite() || !qdb.allFinite()) {
            recordDivergence(describeDivergence(s));
            throw std::runtime_error(divergence_);
        }
        const int p = r.parent;
        kin[b] = p < 0 ? rootKinematics(s, b) : childKinematics(b, kin[p], q(s, p), qd(s, p));
        const RootKinematics& k = kin[b];
        if (!loadSamples_[b].empty() || !uniformLoads_[b].empty()) {
            // The loads along the beam, applied through its field.
            applyLoads(s, b, k, qb, qdb, bc, cache);
            bc.dynamics = r.model->evaluate(qb, qdb, k.V, bc.applied);
        } else {
            bc.applied.onCoordinates.resize(0);
            bc.applied.onRoot.setZero();
            bc.dynamics = r.model->evaluate(qb, qdb, k.V);
        }
        const BeamDynamics& d = bc.dynamics;
        const Eigen::Matrix3d R_FG = toEigen(k.R_GF).transpose();
        // The effective acceleration of F (in F) as a function of the
        // unknowns, A_F = G y + h.
        bc.G.setZero(6, N);
        Matrix6d Cport = Matrix6d::Zero(); // a child's parent port compliance, in F's axes
        if (p < 0) {
            // The hub body's acceleration moved to F's origin, in F, minus
            // gravity: A_F = Phi A_B + kappa.
            const Vec3& w = k.w_G;
            const Vec3& p_G = k.p_BF_G;
            bc.Phi.setZero();
            bc.Phi.block<3, 3>(0, 0) = R_FG;
            bc.Phi.block<3, 3>(3, 0) = -R_FG * crossMatrix(toEigen(p_G));
            bc.Phi.block<3, 3>(3, 3) = R_FG;
            bc.kappa.head<3>().setZero();
            bc.kappa.tail<3>() = R_FG * (toEigen(w % (w % p_G)) - g_G);
            bc.G.middleCols<6>(6 * hubSlot_[b]) = bc.Phi;
            bc.h = bc.kappa;
            bc.hd.setZero();
        } else {
            // The parent's section acceleration, turned into F's axes (F's
            // origin is the section's, so no shift).
            const BeamCache& pc = cache.beams[p];
            const int j = portInParent(b);
            const PortDynamics& port = pc.dynamics.ports[j];
            bc.R_FP = R_FG * toEigen(kin[p].R_GF);
            Matrix6d R6 = Matrix6d::Zero();
            R6.block<3, 3>(0, 0) = R6.block<3, 3>(3, 3) = bc.R_FP;
            Eigen::Matrix<double, 6, Eigen::Dynamic>& GS = ws.GS;
            blockRowProduct(port.P, pc.G, GS);
            for (int m = 0; m < int(pc.dynamics.ports.size()); ++m) {
                const Eigen::Matrix<double, 6, Eigen::Dynamic> Dm = directions(p, m);
                GS.middleCols(lambdaAt[p][m], Dm.cols()) +=
                    pc.dynamics.C.block<6, 6>(6 * j, 6 * m) * Dm;
            }
            blockRowProduct(R6, GS, ws.T6);
            // The root acceleration's own unknowns a and their rows,
            // a - R6 (P A_Fp + sum C D lambda) = R6 (a0 + P h_p).
            const int arow = rootAt[b] - 6 * T;
            Gatt.middleRows<6>(arow) -= ws.T6;
            Gatt.block<6, 6>(arow, rootAt[b]) += Matrix6d::Identity();
            gatt.segment<6>(arow) = R6 * (pc.dynamics.restA0(j) + port.P * pc.h);
            gattd.segment<6>(arow) = R6 * (pc.dynamics.dampingA0(j) + port.P * pc.hd);
            bc.G.middleCols<6>(rootAt[b]).setIdentity();
            Cport = R6 * pc.dynamics.C.block<6, 6>(6 * j, 6 * j) * R6.transpose();
            bc.h.setZero();
            bc.hd.setZero();
            bc.Phi.setZero();
            bc.Phi.block<3, 3>(0, 0) = bc.Phi.block<3, 3>(3, 3) = R_FG;
            bc.kappa.setZero();
        }
        // A child's root frame has no inertia of its own: the child's
        // articulated inertia -Lambda alone meets the parent's port
        // compliance (junctionInertia above says when that needs help).
        const Matrix6d Lambda =
            p < 0 ? d.Lambda : Matrix6d(d.Lambda - junctionInertia(d.Lambda, Cport, bc));
        // The beam's load on its root frame, W_F = (W0 + Lambda h) + Q y.
        Eigen::Matrix<double, 6, Eigen::Dynamic>& Q = ws.Q;
        blockRowProduct(Lambda, bc.G, Q);
        const int np = int(d.ports.size());
        for (int m = 0; m < np; ++m) {
            const Eigen::Matrix<double, 6, Eigen::Dynamic> Dm = directions(b, m);
            Q.middleCols(lambdaAt[b][m], Dm.cols()) += d.ports[m].R * Dm;
        }
        damped = damped || d.hasDampingShare();
        const Vector6d Wc = d.restW0() + Lambda * bc.h;
        const Vector6d Wcd = d.dampingW0() + Lambda * bc.hd;
        if (p < 0) {
            const int h = 6 * hubSlot_[b];
            Fc.segment<6>(h) += bc.Phi.transpose() * Wc;
            Fcd.segment<6>(h) += bc.Phi.transpose() * Wcd;
            blockRowProduct(bc.Phi.transpose(), Q, ws.T6);
            L.middleRows<6>(h) += ws.T6;
        } else {
            // Balance of the massless root frame: the wrench on the parent
            // at its port is the child's load on its root frame, in the
            // parent's axes: W_port - R6^T W_F = 0.
            const int col = lambdaAt[p][portInParent(b)], row = col - 6 * T;
            Matrix6d R6t = Matrix6d::Zero();
            R6t.block<3, 3>(0, 0) = R6t.block<3, 3>(3, 3) = bc.R_FP.transpose();
            blockRowProduct(R6t, Q, ws.T6);
            Gatt.middleRows<6>(row) -= ws.T6;
            Gatt.block<6, 6>(row, col) += Matrix6d::Identity();
            gatt.segment<6>(row) = R6t * Wc;
            gattd.segment<6>(row) = R6t * Wcd;
        }

        const int nc = int(r.carried.size());
        for (int j = 0; j < nc; ++j) {
            const CarriedRecord& c = r.carried[j];
            const PortDynamics& port = d.ports[j];
            const Eigen::Matrix<double, 6, Eigen::Dynamic> D = directions(b, j);
            const int dj = int(D.cols()), lj = lambdaAt[b][j];
            const int t = 6 * carriedSlot_[b][j];
            const Attachment att = attachment(s, b, j, k, qb, qdb);
            // The port wrench reaches the hub through the beam (Q above);
            // its reaction acts on the carried body, whose own inertia (and
            // the beams' gravity on it) is replaced by the beam model's
            // second-order one: the body gets M (A - g) + b back.
            Matrix6d MB;
            Vector6d bB;
            rigidInertia(mat.getMobilizedBody(c.body), s, MB, bB);
            L.block(t, lj, 6, dj) -= att.Psi.transpose() * D;
            L.block<6, 6>(t, t) += MB;
            Fc.segment<6>(t) += bB - MB * G_G;
            // Attachment: the body's S point accelerates with the section
            // (true accelerations: the beam's are effective, a - g), plus the
            // drift control -2 w_c de - w_c^2 e.
            const int row = lj - 6 * T;
            Gatt.block(row, t, dj, 6) += D.transpose() * att.Psi;
            Gatt.middleRows(row, dj) -= D.transpose() * port.P * bc.G;
            for (int m = 0; m < np; ++m) {
                const Eigen::Matrix<double, 6, Eigen::Dynamic> Dm = directions(b, m);
                Gatt.block(row, lambdaAt[b][m], dj, Dm.cols()) -=
                    D.transpose() * d.C.block<6, 6>(6 * j, 6 * m) * Dm;
            }
            Vector6d gF = Vector6d::Zero();
            gF.tail<3>() = R_FG * g_G;
            const double wc = c.stabilizationRate;
            const Vector6d stab = 2 * wc * att.velocityError + wc * wc * att.poseError;
            gatt.segment(row, dj) =
                D.transpose() * (d.restA0(j) + port.P * bc.h + gF - att.kappa - stab);
            gattd.segment(row, dj) = D.transpose() * (d.dampingA0(j) + port.P * bc.hd);
        }
    }

    // The rigid system's affine answer A = A0 + PhiSys F, constraints and
    // prescribed motion included. A0: one forward-dynamics call with all
    // the other forces.
    const Vector& mobilityForces = mbs.getMobilityForces(s, Stage::Dynamics);
    const Vector_<SpatialVec>& bodyForces = mbs.getRigidBodyForces(s, Stage::Dynamics);
    Vector& udot = ws.udot;
    Vector_<SpatialVec>& A_GB = ws.A_GB;
    mat.calcAcceleration(s, mobilityForces, bodyForces, udot, A_GB);
    Eigen::VectorXd& A0 = ws.A0;
    A0.resize(6 * T);
    for (int t = 0; t < T; ++t)
        A0.segment<6>(6 * t) = toEigen(A_GB[touched_[t]]);
    Eigen::MatrixXd& PhiSys = ws.PhiSys;
    PhiSys.resize(6 * T, 6 * T);
    if (!hasEnabledConstraints(s)) {
        // No constraints: the response to forces on the touched bodies is
        // Phi = J M^-1 J^T with J their frame Jacobian; Simbody's M^-1 is
        // restricted to the free mobilities, so prescribed motion and locks
        // are honoured. With few mobilities (nu <= 6T) J comes column by
        // column (J e_k) and M^-1 explicitly, 2 nu O(n) passes; otherwise J
        // row by row and M^-1 J^T column by column, 12 T passes.
        const int nu = s.getNU();
        Eigen::MatrixXd& Je = ws.Je;
        Eigen::MatrixXd& MinvJt = ws.MinvJt;
        Je.resize(6 * T, nu);
        MinvJt.resize(nu, 6 * T);
        if (nu <= 6 * T) {
            SimTK::Matrix_<SpatialVec>& Jsys = ws.Jsys;
            mat.calcSystemJacobian(s, Jsys); // nb x nu, all bodies
            for (int t = 0; t < T; ++t)
                for (int j = 0; j < nu; ++j)
                    Je.block<6, 1>(6 * t, j) = toEigen(Jsys(touched_[t], j));
            // M^-1 restricted to the free mobilities: the inverse of M's
            // free-free block, zero rows for prescribed or locked ones. M by
            // nu passes of Simbody's M v (cheaper than its M^-1 v), then a
            // small Cholesky solve.
            SimTK::Matrix& M = ws.Minv;
            mat.calcM(s, M);
            const SimTK::Array_<SimTK::UIndex>& freeU = mat.getFreeUDotIndex(s);
            const int nf = int(freeU.size());
            Eigen::MatrixXd& Mff = ws.Me;
            Mff.resize(nf, nf);
            for (int i = 0; i < nf; ++i)
                for (int j = 0; j < nf; ++j)
                    Mff(i, j) = M(freeU[i], freeU[j]);
            Eigen::MatrixXd& X = ws.work;
            X.resize(nf, 6 * T);
            for (int i = 0; i < nf; ++i)
                X.row(i) = Je.col(freeU[i]).transpose();
            solveSpdInPlace(Mff, X);
            MinvJt.setZero();
            for (int i = 0; i < nf; ++i)
                MinvJt.row(freeU[i]) = X.row(i);
        } else {
            const SimTK::Array_<MobilizedBodyIndex> bodies(touched_.begin(),
                                                           touched_.end());
            const SimTK::Array_<Vec3> origins(T, Vec3(0));
            SimTK::Matrix J;
            mat.calcFrameJacobian(s, bodies, origins,
                                  J); // 6T x nu, rows (angular; linear)
            for (int i = 0; i < 6 * T; ++i)
                for (int j = 0; j < nu; ++j)
                    Je(i, j) = J(i, j);
            Vector f(nu), x;
            for (int c = 0; c < 6 * T; ++c) {
                for (int j = 0; j < nu; ++j)
                    f[j] = Je(c, j);
                mat.multiplyByMInv(s, f, x);
                for (int j = 0; j < nu; ++j)
                    MinvJt(j, c) = x[j];
            }
        }
        // Small dense products: coefficient-based (Eigen's blocked GEMM
        // costs more in packing than in arithmetic at these sizes).
        PhiSys = Je.lazyProduct(MinvJt);
    } else {
        // Constraints: probe the full constrained forward dynamics with unit
        // spatial forces, 6 per touched body (calcAcceleration is affine in
        // them).
        Vector_<SpatialVec> probe = bodyForces;
        for (int t = 0; t < T; ++t) {
            for (int i = 0; i < 6; ++i) {
                Real& entry = probe[touched_[t]][i / 3][i % 3];
                const Real saved = entry;
                entry += 1.0;
                mat.calcAcceleration(s, mobilityForces, probe, udot, A_GB);
                entry = saved;
                for (int k = 0; k < T; ++k)
                    PhiSys.block<6, 1>(6 * k, 6 * t + i) =
                        toEigen(A_GB[touched_[k]]) - A0.segment<6>(6 * k);
            }
        }
    }

    // One solve: A_T - PhiSys (Fc + L y) = A0 and the attachment rows.
    Eigen::MatrixXd& S = ws.S;
    S.resize(N, N);
    S.topRows(6 * T) = -PhiSys * L;
    S.topLeftCorner(6 * T, 6 * T) += Eigen::MatrixXd::Identity(6 * T, 6 * T);
    S.bottomRows(nRows) = Gatt;
    Eigen::VectorXd& rhs = ws.rhs;
    rhs.resize(N);
    rhs.head(6 * T) = A0 + PhiSys * Fc;
    rhs.tail(nRows) = gatt;
    // The damping share's right-hand side (zero, and not solved, when no
    // beam is damped).
    Eigen::VectorXd& rhsd = ws.rhsd;
    rhsd.resize(N);
    if (damped) {
        rhsd.head(6 * T).noalias() = PhiSys * Fcd;
        rhsd.tail(nRows) = gattd;
    }
    // Solved equilibrated: diag(r) S diag(c) y' = diag(r) rhs, y = diag(c) y'
    // (equilibrate() above). Unscaled, the pivot test and the rank-deficient
    // solve's threshold, both relative to S's largest entry, took genuine
    // directions of a split beam carrying a light body for null ones: its
    // accelerations were wrong and its rest unstable.
    Eigen::VectorXd& rs = ws.rowScale;
    Eigen::VectorXd& cs = ws.colScale;
    equilibrate(S, rs, cs);
    Eigen::VectorXd& y = ws.y;
    Eigen::VectorXd& yd = ws.yd;
    y = rs.cwiseProduct(rhs);
    yd.setZero(N);
    if (damped)
        yd = rs.cwiseProduct(rhsd);
    bool solved = false;
    if (!hasEnabledConstraints(s)) {
        scaledCopy(S, rs, cs, ws.work);
        solved = solveInPlace(ws.work, y, damped ? &yd : nullptr);
        if (!solved) { // A, y and yd unusable: start again
            y = rs.cwiseProduct(rhs);
            if (damped)
                yd = rs.cwiseProduct(rhsd);
        }
    }
    if (!solved) {
        scaledCopy(S, rs, cs, ws.work);
        y = solveRankDeficient(ws.work, y);
        if (damped)
            yd = solveRankDeficient(ws.work, yd);
    }
    y.array() *= cs.array();
    if (damped)
        yd.array() *= cs.array();
    Eigen::VectorXd& F = ws.F;
    F.noalias() = L * y;
    F += Fc;
    if (damped) {
        Eigen::VectorXd& Fd = ws.Fd;
        Fd.noalias() = L * yd;
        Fd += Fcd;
        F += Fd;
    }
    for (int t = 0; t < T; ++t)
        if (!F.segment<6>(6 * t).allFinite()) {
            std::ostringstream os;
            os << "flexbeam::BeamSubsystem: non-finite beam force on body "
               << int(touched_[t]) << " at t = " << s.getTime()
               << " s; the integration has blown up (deformation too large for the "
                  "model?)";
            throw std::runtime_error(os.str());
        }
    Vector_<SpatialVec>& out = mbs.updRigidBodyForces(s, Stage::Dynamics);
    for (int t = 0; t < T; ++t)
        out[touched_[t]] += toSpatialVec(F.segment<6>(6 * t));
    for (int b = 0; b < nb; ++b) {
        const int np = int(cache.beams[b].dynamics.ports.size());
        BeamCache& bc = cache.beams[b];
        if (rootAt[b] >= 0) {
            bc.rootRest = y.segment<6>(rootAt[b]);
            bc.rootDamping = yd.segment<6>(rootAt[b]);
        }
        bc.portWrench.resize(np);
        bc.restWrench.resize(np);
        bc.dampingWrench.resize(np);
        for (int m = 0; m < np; ++m) {
            const Eigen::Matrix<double, 6, Eigen::Dynamic> D = directions(b, m);
            bc.restWrench[m] = D * y.segment(lambdaAt[b][m], D.cols());
            bc.dampingWrench[m] = D * yd.segment(lambdaAt[b][m], D.cols());
            bc.portWrench[m] = bc.restWrench[m] + bc.dampingWrench[m];
        }
    }
    return 0;
}

int BeamSubsystem::Guts::realizeSubsystemAccelerationImpl(const State& s) const {
    if (beams_.empty())
        return 0;
    const DynamicsCache& cache =
        Value<DynamicsCache>::downcast(getCacheEntry(s, dynamicsCache_)).get();
    Vector& zdot = updZDot(s);
    for (int b = 0; b < numBeams(); ++b) {
        const BeamCache& bc = cache.beams[b];
        // The two shares apart (BeamDynamics::Share), summed last.
        Vector6d Ar, Ad;
        rootAccelerationShares(s, b, Ar, Ad);
        const Eigen::VectorXd qdd =
            bc.dynamics.accelerations(Ar, bc.restWrench, Ad, bc.dampingWrench);
        const Eigen::VectorXd v = qd(s, b);
        const int n = int(v.size());
        for (int i = 0; i < n; ++i) {
            zdot[zOffset_[b] + i] = v[i];
            zdot[zOffset_[b] + n + i] = qdd[i];
        }
    }
    checkRange(s, false);
    return 0;
}

Vector6d BeamSubsystem::Guts::rootAcceleration(const State& s, int b) const {
    Vector6d rest, damping;
    rootAccelerationShares(s, b, rest, damping);
    return rest + damping;
}

void BeamSubsystem::Guts::rootAccelerationShares(const State& s, int b, Vector6d& rest,
                                                 Vector6d& damping) const {
    const DynamicsCache& cache =
        Value<DynamicsCache>::downcast(getCacheEntry(s, dynamicsCache_)).get();
    const BeamCache& bc = cache.beams[b];
    const int p = beams_[b].parent;
    if (p < 0) {
        rest = bc.Phi * toEigen(matter().getMobilizedBody(beams_[b].hub).getBodyAcceleration(s)) +
               bc.kappa;
        damping.setZero();
        return;
    }
    // A child's: its parent's section acceleration, from the parent's root
    // acceleration as the coupled solve found it (a hub beam's: from
    // Simbody's hub acceleration) and the solved port wrenches. One
    // transmission P, not the product of every ancestor's (each multiplies
    // the round-off by about 2 for one-element pieces); and not the solved
    // unknowns of the child's own root, which for two-element pieces left
    // the static solve a residual of 1e-3 of the loads (DESIGN.md, "The
    // coupled solve's scaling").
    const BeamCache& pc = cache.beams[p];
    const BeamDynamics& pd = pc.dynamics;
    const int j = portInParent(b);
    const PortDynamics& port = pd.ports[j];
    Vector6d Ar = pc.rootRest, Ad = pc.rootDamping;
    if (beams_[p].parent < 0)
        rootAccelerationShares(s, p, Ar, Ad);
    Vector6d Sr = pd.restA0(j) + port.P * Ar;
    Vector6d Sd = pd.dampingA0(j) + port.P * Ad;
    for (std::size_t m = 0; m < pc.restWrench.size(); ++m) {
        Sr += pd.C.block<6, 6>(6 * j, 6 * int(m)) * pc.restWrench[m];
        Sd += pd.C.block<6, 6>(6 * j, 6 * int(m)) * pc.dampingWrench[m];
    }
    for (Vector6d* A : {&rest, &damping}) {
        const Vector6d& S = A == &rest ? Sr : Sd;
        A->head<3>() = bc.R_FP * S.head<3>();
        A->tail<3>() = bc.R_FP * S.tail<3>();
    }
}

void BeamSubsystem::Guts::requireStage(const State& s, Stage needed, const char* caller) const {
    const Stage stage = std::min(s.getSubsystemStage(matter().getMySubsystemIndex()),
                                 s.getSubsystemStage(getMySubsystemIndex()));
    if (stage < needed)
        throw std::logic_error(std::string("flexbeam::") + caller +
                               ": the state must be realized to Stage::" + needed.getName() +
                               " (it is at Stage::" + stage.getName() +
                               "); call system.realize(state, SimTK::Stage::" +
                               needed.getName() + ")");
}

BeamSubsystem::Guts::LoadState BeamSubsystem::Guts::loadState(const State& s, int b,
                                                            const char* caller) const {
    requireStage(s, Stage::Acceleration, (std::string("Beam::") + caller).c_str());
    const DynamicsCache& cache =
        Value<DynamicsCache>::downcast(getCacheEntry(s, dynamicsCache_)).get();
    const BeamCache& bc = cache.beams[b];
    LoadState l;
    l.x = q(s, b);
    l.xd = qd(s, b);
    l.V = frameMotion(s, b);
    l.A = rootAcceleration(s, b);
    l.ports = bc.portWrench;
    l.xdd = bc.dynamics.accelerations(l.A, l.ports);
    l.Phi = bc.Phi;
    l.dynamics = &bc.dynamics;
    return l;
}

} // namespace flexbeam
