// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright froth authors
// The Baraff-Witkin system: assembled in place equals a dense reference,
// is SPD, and every preconditioner solves it.
#include <cmath>
#include <gtest/gtest.h>

#include <random>

#include <Eigen/Dense>
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>

#include "froth/LinearSystem.h"

using namespace froth;

namespace {

struct Chain
{
    Bubbles b;
    Topology t;
    ForceAccumulator f;
    std::vector<Scalar> mass;
    Parameters p;

    explicit Chain(int n, Scalar kSpread = 1)
    {
        std::mt19937 rng(3);
        std::uniform_real_distribution<Scalar> U(-1, 1);
        for (int i = 0; i < n; ++i)
            b.push(i, Vec3(i * 1.5e-3 + 2e-4 * U(rng), 2e-4 * U(rng), 2e-4 * U(rng)), Vec3(U(rng), U(rng), U(rng)) * 0.1, 1e-3, 4.19e-9, -1);
        for (int i = 0; i + 1 < n; ++i) t.contacts.push_back({i, i + 1});
        for (int i = 0; i + 3 < n; i += 3) t.contacts.push_back({i, i + 3});
        p.stiffness = 4;
        p.laplacianDamping = 1e-3;
        p.dragCoefficient = 0;
        p.buoyancy = p.gravity = false;
        p.liquidAdhesion = 0;
        BubbleSamples s;
        s.phi.assign(n, INFINITY); s.psi.assign(n, INFINITY);
        s.submerged.assign(n, 0); s.surfaceWeight.assign(n, 0);
        s.gradPhi.assign(n, Vec3::Zero()); s.gradPsi.assign(n, Vec3::Zero());
        ForceInput in{b, t, s, p, b.V0};
        computeForces(in, f);
        // A stiffness spread: scale every other spring block.
        for (std::size_t e = 0; e < t.contacts.size(); e += 2)
        {
            const auto [i, j] = t.contacts[e];
            f.dfdx[i] += (kSpread - 1) * -f.dfdxEdge[e];
            f.dfdx[j] += (kSpread - 1) * -f.dfdxEdge[e];
            f.dfdxEdge[e] *= kSpread;
        }
        mass.assign(n, 4.19e-9 * 500);
    }
};

} // namespace

TEST(LinearSystem, MatchesDenseReference)
{
    Chain c(10);
    const Scalar h = 0.01;
    LinearSystem sys;
    sys.assemble(c.b, c.t, c.f, c.mass, h);
    const int N = 30;
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(N, N);
    Eigen::VectorXd rhs(N), v0(N);
    Eigen::MatrixXd Kx = Eigen::MatrixXd::Zero(N, N);
    for (int i = 0; i < 10; ++i)
    {
        A.block<3, 3>(3 * i, 3 * i) = c.mass[i] * Mat3::Identity() - h * c.f.dfdv[i] - h * h * c.f.dfdx[i];
        Kx.block<3, 3>(3 * i, 3 * i) = c.f.dfdx[i];
        rhs.segment<3>(3 * i) = h * c.f.f[i];
        v0.segment<3>(3 * i) = c.b.v[i];
    }
    for (std::size_t e = 0; e < c.t.contacts.size(); ++e)
    {
        const auto [i, j] = c.t.contacts[e];
        const Mat3 O = -h * c.f.dfdvEdge[e] * Mat3::Identity() - h * h * c.f.dfdxEdge[e];
        A.block<3, 3>(3 * i, 3 * j) = O;
        A.block<3, 3>(3 * j, 3 * i) = O.transpose();
        Kx.block<3, 3>(3 * i, 3 * j) = c.f.dfdxEdge[e];
        Kx.block<3, 3>(3 * j, 3 * i) = c.f.dfdxEdge[e].transpose();
    }
    rhs += h * h * Kx * v0;
    const Eigen::MatrixXd As = Eigen::MatrixXd(sys.matrix());
    // Diagonal blocks in double; off-diagonal ones in float (half the
    // solve's memory traffic): each entry to its float rounding, 2^-24.
    for (int r = 0; r < N; ++r)
        for (int k = 0; k < N; ++k)
        {
            const double tol = r / 3 == k / 3 ? 1e-12 * A.norm() : std::ldexp(std::abs(A(r, k)), -24);
            EXPECT_LE(std::abs(As(r, k) - A(r, k)), tol) << r << ", " << k;
        }
    EXPECT_LT((sys.rhs() - rhs).norm(), 1e-12 * rhs.norm());
    EXPECT_LT((A - A.transpose()).norm(), 1e-14 * A.norm());
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(A);
    EXPECT_GT(es.eigenvalues().minCoeff(), 0);

    // Same contacts: the pattern is kept and refilled.
    sys.assemble(c.b, c.t, c.f, c.mass, h);
    EXPECT_FALSE(sys.patternRebuilt());
}

TEST(LinearSystem, EveryPreconditionerSolves)
{
    for (Scalar spread : {1.0, 1e3})
    {
        Chain c(300, spread);
        LinearSystem sys;
        sys.assemble(c.b, c.t, c.f, c.mass, 0.02);
        Eigen::SimplicialLDLT<SparseMatrix> direct(sys.matrix());
        const Vector ref = direct.solve(sys.rhs());
        for (auto pc : {Preconditioner::jacobi, Preconditioner::blockJacobi, Preconditioner::incompleteCholesky})
        {
            Parameters p = c.p;
            p.preconditioner = pc;
            p.pcgTolerance = 1e-10;
            p.pcgMaxIterations = 20000; // a 1e3 stiffness spread on a chain is ill conditioned
            Vector dv;
            const SolveReport r = sys.solve(p, Vector(), dv);
            EXPECT_TRUE(r.converged) << int(pc) << " spread " << spread;
            EXPECT_LT((dv - ref).norm(), 1e-6 * ref.norm()) << int(pc) << " spread " << spread;
            // Warm start from the answer: (almost) no iterations.
            const SolveReport w = sys.solve(p, ref, dv);
            EXPECT_LE(w.iterations, 2) << int(pc);
        }
    }
}

// The upper-block PCG against Eigen's ConjugateGradient on the full CSR
// matrix: the same product, the same answer, and (same algorithm, same
// stopping rule) the same iteration count up to round-off.
TEST(LinearSystem, UpperBlockPCGMatchesEigen)
{
    Chain c(600, 30.0);
    LinearSystem sys;
    sys.assemble(c.b, c.t, c.f, c.mass, 0.02);
    const SparseMatrix& A = sys.matrix();

    SymmetricBlockMatrix U;
    {
        // Upper blocks straight from the CSR, independently of LinearSystem.
        const Eigen::Index nb = A.rows() / 3;
        U.rowStart.push_back(0);
        for (Eigen::Index i = 0; i < nb; ++i)
        {
            for (auto [a, b] : {std::pair{0, 0}, {0, 1}, {0, 2}, {1, 1}, {1, 2}, {2, 2}})
                U.diag.push_back(A.coeff(3 * i + a, 3 * i + b));
            for (SparseMatrix::InnerIterator it(A, 3 * i); it; ++it)
            {
                const Eigen::Index j = it.index() / 3;
                if (it.index() % 3 != 0 || j <= i) continue;
                U.col.push_back(std::int32_t(j));
                for (auto [a, b] : {std::pair{0, 0}, {0, 1}, {0, 2}, {1, 1}, {1, 2}, {2, 2}})
                    U.off.push_back(A.coeff(3 * i + a, 3 * j + b));
            }
            U.rowStart.push_back(std::int32_t(U.col.size()));
        }
    }
    std::mt19937 rng(5);
    std::uniform_real_distribution<Scalar> R(-1, 1);
    Vector x(A.rows()), y(A.rows());
    for (Eigen::Index k = 0; k < x.size(); ++k) x[k] = R(rng);
    const double xy = U.multiply(x.data(), y.data());
    const Vector ref = A * x;
    EXPECT_LT((y - ref).norm(), 1e-14 * ref.norm());
    EXPECT_NEAR(xy, x.dot(ref), 1e-12 * std::abs(x.dot(ref)));
    // The portable kernel (the vector one is chosen where the CPU has AVX2).
    Vector yp(A.rows());
    const double xyp = U.multiplyPortable(x.data(), yp.data());
    EXPECT_LT((yp - ref).norm(), 1e-14 * ref.norm());
    EXPECT_NEAR(xyp, x.dot(ref), 1e-12 * std::abs(x.dot(ref)));

    const Scalar tol = 1e-8;
    Eigen::ConjugateGradient<SparseMatrix, Eigen::Lower | Eigen::Upper, Eigen::DiagonalPreconditioner<Scalar>> cg;
    cg.setTolerance(tol);
    cg.setMaxIterations(20000);
    cg.compute(A);
    const Vector eigenDv = cg.solve(sys.rhs());
    Vector dv;
    const SolveReport r = conjugateGradient(U, blockJacobiInverse(U, true), sys.rhs(), tol, 20000, dv);
    EXPECT_TRUE(r.converged);
    EXPECT_LE(r.error, tol);
    EXPECT_NEAR(r.iterations, int(cg.iterations()), 2 + 0.02 * cg.iterations());
    EXPECT_LT((dv - eigenDv).norm(), 1e-6 * eigenDv.norm());

    // Through LinearSystem, both preconditioners, cold and warm.
    for (auto pc : {Preconditioner::jacobi, Preconditioner::blockJacobi})
    {
        Parameters p = c.p;
        p.preconditioner = pc;
        p.pcgTolerance = tol;
        p.pcgMaxIterations = 20000;
        Vector d;
        const SolveReport s = sys.solve(p, Vector(), d);
        EXPECT_TRUE(s.converged);
        // What PCG promises: the relative residual (the error in d is up to
        // the condition number times larger, and depends on the path).
        EXPECT_LE((sys.rhs() - A * d).norm(), tol * sys.rhs().norm()) << int(pc);
        // The same algorithm, blocks summed in another order.
        if (pc == Preconditioner::jacobi) EXPECT_NEAR(s.iterations, r.iterations, 2 + 0.02 * r.iterations);
        const SolveReport w = sys.solve(p, d, d);
        EXPECT_LE(w.iterations, 1);
    }
    // A zero right-hand side: zero, no iterations.
    Vector d0;
    const SolveReport z = conjugateGradient(U, blockJacobiInverse(U, false), Vector::Zero(A.rows()), tol, 100, d0);
    EXPECT_TRUE(z.converged);
    EXPECT_EQ(z.iterations, 0);
    EXPECT_EQ(d0.norm(), 0.0);
}

// Walls as Baraff and Witkin's filter: the operator equals the dense
// S A S + m (I - S), the right-hand side S (b - A z), and the solve gives
// Δv = y + z with no velocity left into the walls (a corner: two normals).
TEST(LinearSystem, WallFilterMatchesDenseReference)
{
    Chain c(40);
    const Scalar h = 0.01;
    LinearSystem sys;
    sys.assemble(c.b, c.t, c.f, c.mass, h);
    const Eigen::MatrixXd A = Eigen::MatrixXd(sys.matrix());
    const Vector rhs = sys.rhs();
    const int n = 40;
    std::vector<Mat3> P(n, Mat3::Zero());
    const Vec3 a = Vec3(1, 2, -1).normalized(), b = Vec3(0, 0, 1);
    for (int i : {0, 7, 8, 21}) P[i] = a * a.transpose();
    P[30] = a * a.transpose() + b * b.transpose(); // not orthogonal: S is symmetric, no projector
    sys.constrain(c.b, P, c.mass);
    Eigen::MatrixXd S = Eigen::MatrixXd::Identity(3 * n, 3 * n), Mm = Eigen::MatrixXd::Zero(3 * n, 3 * n);
    Vector z = Vector::Zero(3 * n);
    for (int i = 0; i < n; ++i)
    {
        S.block<3, 3>(3 * i, 3 * i) -= P[i];
        Mm.block<3, 3>(3 * i, 3 * i) = c.mass[i] * Mat3::Identity();
        z.segment<3>(3 * i) = -(P[i] * c.b.v[i]);
    }
    const Eigen::MatrixXd Af = S * A * S + Mm * (Eigen::MatrixXd::Identity(3 * n, 3 * n) - S);
    const Vector bf = S * (rhs - A * z);
    EXPECT_LT((Eigen::MatrixXd(sys.matrix()) - Af).norm(), 1e-12 * Af.norm());
    EXPECT_LT((sys.rhs() - bf).norm(), 1e-12 * bf.norm());
    const Vector y = Af.ldlt().solve(bf);
    for (auto pc : {Preconditioner::jacobi, Preconditioner::blockJacobi, Preconditioner::incompleteCholesky})
    {
        Parameters p = c.p;
        p.preconditioner = pc;
        p.pcgTolerance = 1e-12;
        p.pcgMaxIterations = 5000;
        Vector dv;
        const SolveReport r = sys.solve(p, Vector(), dv);
        EXPECT_TRUE(r.converged) << int(pc);
        EXPECT_LT((dv - (y + z)).norm(), 1e-8 * (y + z).norm()) << int(pc);
        for (int i : {0, 7, 8, 21})
            EXPECT_NEAR(a.dot(c.b.v[i] + dv.segment<3>(3 * i)), 0.0, 1e-9) << int(pc) << " bubble " << i;
    }
}

// The off-diagonal blocks are stored in float: what that does to the step,
// on the hardest stiffness (k = 8 N/m on 0.15 mm bubbles, whose mass
// with added mass is 7e-9 kg) at h = 0.02 s and 1 ms.  The step from the
// stored matrix against a double dense solve of the exact one: measured
// 1.5e-5 relative at most, and a residual in the exact matrix of 6e-7 at
// most, both below the default PCG tolerance (1e-4) that bounds the solve's
// own error.
TEST(LinearSystem, FloatBlocksMoveTheStepLessThanTheTolerance)
{
    for (double h : {0.001, 0.02})
        for (int n : {30, 300})
        {
            Chain c(n);
            for (auto& K : c.f.dfdxEdge) K *= 2; // Chain's 4 N/m -> 8 N/m
            for (auto& K : c.f.dfdx) K *= 2;
            c.mass.assign(std::size_t(n), 1000 * 4.0 / 3.0 * pi * std::pow(1.5e-4, 3) * 0.5);
            LinearSystem sys;
            sys.assemble(c.b, c.t, c.f, c.mass, h);
            const int N = 3 * n;
            Eigen::MatrixXd A = Eigen::MatrixXd::Zero(N, N);
            for (int i = 0; i < n; ++i)
                A.block<3, 3>(3 * i, 3 * i) = c.mass[std::size_t(i)] * Mat3::Identity() - h * c.f.dfdv[std::size_t(i)] -
                                              h * h * c.f.dfdx[std::size_t(i)];
            for (std::size_t e = 0; e < c.t.contacts.size(); ++e)
            {
                const auto [i, j] = c.t.contacts[e];
                const Mat3 O = -h * c.f.dfdvEdge[e] * Mat3::Identity() - h * h * c.f.dfdxEdge[e];
                A.block<3, 3>(3 * i, 3 * j) = O;
                A.block<3, 3>(3 * j, 3 * i) = O.transpose();
            }
            const Vector exact = A.ldlt().solve(sys.rhs());
            const Vector stored = Eigen::MatrixXd(sys.matrix()).ldlt().solve(sys.rhs());
            EXPECT_LT((stored - exact).norm(), 0.25e-4 * exact.norm()) << "h " << h << " n " << n;
            EXPECT_LT((sys.rhs() - A * stored).norm(), 1e-5 * sys.rhs().norm()) << "h " << h << " n " << n;
        }
}
