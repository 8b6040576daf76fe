// The Baraff-Witkin system: assembled in place equals a dense reference,
// is SPD, and every preconditioner solves it.
#include <gtest/gtest.h>

#include <random>

#include <Eigen/Dense>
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
    EXPECT_LT((As - A).norm(), 1e-12 * A.norm());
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
