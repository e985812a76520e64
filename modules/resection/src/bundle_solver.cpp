// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// The bundle adjustment on Ceres: one residual block per image point (eq. 36 + collinearity,
// automatic derivatives), Levenberg-Marquardt with the Schur complement, and the covariance of
// the unknowns. Compiled only with Ceres (RESECTION_HAVE_CERES).
#include "precomp.hpp"

#ifdef RESECTION_HAVE_CERES

#include <limits>

#include <ceres/ceres.h>
#include <ceres/rotation.h>

#include "bundle_solver.hpp"

namespace cv {
namespace resection {
namespace bundle {
namespace {

//! One image point: the collinearity residual of bundle_model.hpp, weighted by 1 / imageSigma.
struct ImagePointCost
{
    double photo[2];
    double upp[2];
    double radius;
    double weight;

    template <typename T>
    bool operator()(const T* interior, const T* pose, const T* X, T* residual) const
    {
        const T d[3] = {X[0] - pose[3], X[1] - pose[4], X[2] - pose[5]};
        T Xc[3];
        ceres::AngleAxisRotatePoint(pose, d, Xc);
        if (!collinearityResidual(interior, radius, photo, upp, Xc, residual))
            return false;
        residual[0] *= weight;
        residual[1] *= weight;
        return true;
    }
};

//! A weighted control point: (X - X_control) / sigma.
struct ControlCost
{
    double xyz[3];
    double weight;

    template <typename T>
    bool operator()(const T* X, T* residual) const
    {
        for (int k = 0; k < 3; ++k)
            residual[k] = (X[k] - xyz[k]) * weight;
        return true;
    }
};

ceres::LossFunction* lossOf(const Network& net)
{
    const double scale = net.lossScale / net.imageSigma;  // in units of the weighted residual
    switch (net.loss)
    {
    case BUNDLE_LOSS_HUBER: return new ceres::HuberLoss(scale);
    case BUNDLE_LOSS_CAUCHY: return new ceres::CauchyLoss(scale);
    default: return nullptr;
    }
}

//! Interior parameters held fixed: the whole block constant, or a subset manifold.
void fixInterior(ceres::Problem& problem, Network& net, int k)
{
    std::vector<int> fixed;
    for (int j = 0; j < kInteriorSize; ++j)
        if (!(net.freeInterior[k] & kInteriorBits[j]))
            fixed.push_back(j);
    double* block = net.interior[k].data();
    if ((int)fixed.size() == kInteriorSize)
        problem.SetParameterBlockConstant(block);
    else if (!fixed.empty())
        problem.SetManifold(block, new ceres::SubsetManifold(kInteriorSize, fixed));
}

/** The problem over the network's values. With `gauge` false the datum constraints of the
 *  minimal-constraints network (fixed points, fixed height) are left out: the free network. */
void buildProblem(ceres::Problem& problem, Network& net, bool gauge)
{
    for (auto& in : net.interior)
        problem.AddParameterBlock(in.data(), kInteriorSize);
    for (const ImagePoint& o : net.obs)
    {
        const int cam = net.imageCamera[o.image];
        const InteriorOrientation& io = net.cameras[cam];
        const Vec2d upp = unitsPerPixel(io);
        auto* cost = new ceres::AutoDiffCostFunction<ImagePointCost, 2, kInteriorSize, 6, 3>(
            new ImagePointCost{{o.photo[0], o.photo[1]},
                               {upp[0], upp[1]},
                               normalisingRadius(io),
                               1 / net.imageSigma});
        problem.AddResidualBlock(cost, lossOf(net), net.interior[cam].data(),
                                 net.pose[o.image].data(), net.points[o.point].data());
    }
    for (size_t k = 0; k < net.interior.size(); ++k)
        fixInterior(problem, net, (int)k);
    for (size_t k = 0; k < net.controlPoint.size(); ++k)
    {
        double* X = net.points[net.controlPoint[k]].data();
        if (net.controlSigma > 0)
        {
            const auto& c = net.controlXYZ[k];
            problem.AddResidualBlock(new ceres::AutoDiffCostFunction<ControlCost, 3, 3>(
                                         new ControlCost{{c[0], c[1], c[2]}, 1 / net.controlSigma}),
                                     nullptr, X);
        }
        else
            problem.SetParameterBlockConstant(X);
    }
    if (!gauge)
        return;
    for (int p : net.fixedPoints)
        problem.SetParameterBlockConstant(net.points[p].data());
    if (net.heightPoint >= 0)
        problem.SetManifold(net.points[net.heightPoint].data(),
                            new ceres::SubsetManifold(3, std::vector<int>{2}));
}

ceres::LinearSolverType solverOf(int choice, size_t photographs)
{
    if (choice == BUNDLE_SOLVER_DENSE_SCHUR)
        return ceres::DENSE_SCHUR;
    if (choice == BUNDLE_SOLVER_SPARSE_SCHUR)
        return ceres::SPARSE_SCHUR;
    return photographs <= 60 ? ceres::DENSE_SCHUR : ceres::SPARSE_SCHUR;
}

}  // namespace

SolverOutcome solveNetwork(Network& net, const SolverSettings& s)
{
    ceres::Problem problem;
    buildProblem(problem, net, true);
    ceres::Solver::Options options;
    options.linear_solver_type = solverOf(s.linearSolver, net.pose.size());
    options.max_num_iterations = s.maxIterations;
    options.function_tolerance = s.functionTolerance;
    options.gradient_tolerance = 1e-14;
    options.parameter_tolerance = 1e-12;
    options.num_threads = s.threads;
    options.minimizer_progress_to_stdout = s.verbose;
    options.logging_type = s.verbose ? ceres::PER_MINIMIZER_ITERATION : ceres::SILENT;
    ceres::Solver::Summary summary;
    ceres::Solve(options, &problem, &summary);
    SolverOutcome out;
    out.usable = summary.IsSolutionUsable();
    out.converged = summary.termination_type == ceres::CONVERGENCE;
    out.iterations = (int)summary.iterations.size() - 1;
    out.message = summary.message;
    out.linearSolver = ceres::LinearSolverTypeToString(options.linear_solver_type);
    return out;
}

Precisions networkPrecisions(Network& net, bool pseudoInverse, int threads)
{
    ceres::Problem problem;
    buildProblem(problem, net, !pseudoInverse);
    ceres::Covariance::Options options;
    options.num_threads = threads;
    if (pseudoInverse)
    {
        options.algorithm_type = ceres::DENSE_SVD;
        options.null_space_rank = 7;
    }
    ceres::Covariance covariance(options);
    std::vector<std::pair<const double*, const double*>> blocks;
    for (auto& in : net.interior)
        if (!problem.IsParameterBlockConstant(in.data()))
            blocks.emplace_back(in.data(), in.data());
    for (auto& p : net.pose)
        blocks.emplace_back(p.data(), p.data());
    for (auto& X : net.points)
        if (!problem.IsParameterBlockConstant(X.data()))
            blocks.emplace_back(X.data(), X.data());
    Precisions out;
    if (!covariance.Compute(blocks, &problem))
    {
        out.message =
            "the covariance could not be computed: the normal equations are rank-"
            "deficient (a datum defect or parameters the block cannot determine)";
        return out;
    }
    out.interior.assign(net.interior.size(), {});
    out.pose.assign(net.pose.size(), {});
    out.points.assign(net.points.size(), {});
    for (size_t k = 0; k < net.interior.size(); ++k)
        if (!problem.IsParameterBlockConstant(net.interior[k].data()))
            covariance.GetCovarianceBlock(net.interior[k].data(), net.interior[k].data(),
                                          out.interior[k].data());
    for (size_t k = 0; k < net.pose.size(); ++k)
        covariance.GetCovarianceBlock(net.pose[k].data(), net.pose[k].data(), out.pose[k].data());
    for (size_t k = 0; k < net.points.size(); ++k)
        if (!problem.IsParameterBlockConstant(net.points[k].data()))
            covariance.GetCovarianceBlock(net.points[k].data(), net.points[k].data(),
                                          out.points[k].data());
    out.computed = true;
    return out;
}

std::vector<Vec2d> imageResiduals(const Network& net)
{
    std::vector<Vec2d> r(net.obs.size());
    for (size_t i = 0; i < net.obs.size(); ++i)
    {
        const ImagePoint& o = net.obs[i];
        const int cam = net.imageCamera[o.image];
        const InteriorOrientation& io = net.cameras[cam];
        const Vec2d upp = unitsPerPixel(io);
        const ImagePointCost cost{
            {o.photo[0], o.photo[1]}, {upp[0], upp[1]}, normalisingRadius(io), 1.0};
        double v[2] = {0, 0};
        if (!cost(net.interior[cam].data(), net.pose[o.image].data(), net.points[o.point].data(),
                  v))
            v[0] = v[1] = std::numeric_limits<double>::infinity();
        r[i] = Vec2d(v[0], v[1]);
    }
    return r;
}

}  // namespace bundle
}  // namespace resection
}  // namespace cv

#endif  // RESECTION_HAVE_CERES
