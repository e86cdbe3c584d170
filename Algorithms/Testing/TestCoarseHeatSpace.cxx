#include "CoarseHeatSpace.h"

#include "LaplaceBeltrami.h"
#include "SyntheticMeshes.h"

#include <Eigen/SparseCholesky>
#include <gtest/gtest.h>

#include <cmath>

namespace lps
{
namespace
{

struct Built
{
  test::Mesh mesh;
  SparseMatrix L;
  Eigen::VectorXd mass;
  CoarseHeatSpace space;
};

Built build(const test::Mesh& mesh, double spacing)
{
  Built b{ mesh, cotangentStiffness(mesh.positions, mesh.triangles), lumpedMass(mesh.positions, mesh.triangles), {} };
  b.space = buildCoarseHeatSpace(mesh.positions, mesh.triangles, b.L, b.mass, spacing, 1.5);
  return b;
}

TEST(CoarseHeatSpace, PartitionOfUnityWithGalerkinOperators)
{
  const Built b = build(test::icosphere(4), 0.2); // 2562 vertices, edges about 0.08
  const auto& P = b.space.prolongation;
  const Eigen::Index nc = P.cols();
  EXPECT_GT(nc, 50);
  EXPECT_LT(nc, b.mesh.positions.rows() / 4);
  for (Eigen::Index i = 0; i < P.rows(); ++i)
  {
    double sum = 0.0;
    bool own = false;
    for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(P, i); it; ++it)
    {
      EXPECT_GE(it.value(), 0.0);
      sum += it.value();
      own = own || it.col() == b.space.aggregateOf[static_cast<std::size_t>(i)];
    }
    EXPECT_NEAR(sum, 1.0, 1e-12) << "row " << i;
    EXPECT_TRUE(own) << "row " << i << " has no weight on its own aggregate";
  }
  // P 1 = 1: the coarse mass holds the whole area, and constants stay in the coarse stiffness's null space.
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(nc);
  EXPECT_NEAR(ones.dot(b.space.mass * ones), b.mass.sum(), 1e-10 * b.mass.sum());
  EXPECT_LT((b.space.stiffness * ones).lpNorm<Eigen::Infinity>(), 1e-10);
  EXPECT_LT((Eigen::MatrixXd(b.space.stiffness) - Eigen::MatrixXd(b.space.stiffness).transpose()).norm(), 1e-10);
}

TEST(CoarseHeatSpace, VerticesLieNearTheirAggregate)
{
  const double spacing = 0.25;
  const Built b = build(test::icosphere(4), spacing);
  // Aggregates are edge-path Voronoi cells of the seeds: their centroids lie within the spacing of their
  // vertices, up to the sphere's curvature (chords are shorter than paths).
  const Eigen::Index nc = b.space.prolongation.cols();
  Eigen::MatrixXd centroid = Eigen::MatrixXd::Zero(nc, 3);
  Eigen::VectorXd count = Eigen::VectorXd::Zero(nc);
  for (Eigen::Index i = 0; i < b.mesh.positions.rows(); ++i)
  {
    centroid.row(b.space.aggregateOf[i]) += b.mesh.positions.row(i);
    count[b.space.aggregateOf[i]] += 1.0;
  }
  for (Eigen::Index a = 0; a < nc; ++a)
  {
    ASSERT_GT(count[a], 0.0) << "aggregate " << a << " is empty";
    centroid.row(a) /= count[a];
  }
  for (Eigen::Index i = 0; i < b.mesh.positions.rows(); ++i)
  {
    EXPECT_LT((b.mesh.positions.row(i) - centroid.row(b.space.aggregateOf[i])).norm(), 2.0 * spacing);
  }
}

TEST(CoarseHeatSpace, RigidMotionGivesTheSameAggregates)
{
  // A bumpy sphere: the icosphere's symmetry makes exact distance ties that rounding would break either way.
  test::Mesh mesh = test::icosphere(3);
  for (Eigen::Index i = 0; i < mesh.positions.rows(); ++i)
  {
    const Eigen::RowVector3d p = mesh.positions.row(i);
    mesh.positions.row(i) *= 1.0 + 0.05 * std::sin(3.0 * p[0] + 5.0 * p[1] + 7.0 * p[2]);
  }
  test::Mesh moved = mesh;
  const Eigen::Matrix3d rotation = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  moved.positions = (mesh.positions * rotation.transpose()).rowwise() + Eigen::RowVector3d(5, -3, 2);
  const Built a = build(mesh, 0.3), b = build(moved, 0.3);
  EXPECT_EQ(a.space.aggregateOf, b.space.aggregateOf);
}

TEST(CoarseHeatSpace, CoarseHeatStepIsCloseToTheExactOne)
{
  // A smooth field, one heat step of time s = 4e-3 A with aggregates 0.015 √A apart, as in the robust context.
  const test::Mesh mesh = test::icosphere(5); // 10242 vertices
  const SparseMatrix L = cotangentStiffness(mesh.positions, mesh.triangles);
  const Eigen::VectorXd mass = lumpedMass(mesh.positions, mesh.triangles);
  const double area = mass.sum(), s = 4e-3 * area;
  const CoarseHeatSpace space =
    buildCoarseHeatSpace(mesh.positions, mesh.triangles, L, mass, 0.015 * std::sqrt(area), 1.5);
  Eigen::VectorXd u(mesh.positions.rows());
  for (Eigen::Index i = 0; i < u.size(); ++i)
  {
    u[i] = 1.0 + (mesh.positions(i, 2) > 0.5 ? 1.0 : 0.0); // a cap: a step the heat smooths
  }
  const SparseMatrix fine = SparseMatrix(mass.asDiagonal()) + s * L;
  const Eigen::VectorXd exact = Eigen::SimplicialLDLT<SparseMatrix>(fine).solve(mass.asDiagonal() * u);
  const SparseMatrix coarse = space.mass + s * space.stiffness;
  const Eigen::SparseMatrix<double> P = space.prolongation;
  const Eigen::VectorXd y = Eigen::SimplicialLDLT<SparseMatrix>(coarse).solve(P.transpose() * (mass.asDiagonal() * u));
  const Eigen::VectorXd approximate = P * y;
  EXPECT_LT((approximate - exact).norm() / exact.norm(), 0.01);
  // It is a smoothing: no new extremes beyond rounding.
  EXPECT_GT(approximate.minCoeff(), 1.0 - 1e-3);
  EXPECT_LT(approximate.maxCoeff(), 2.0 + 1e-3);
}

TEST(CoarseHeatSpace, RefusesBadInput)
{
  const test::Mesh mesh = test::icosphere(2);
  const SparseMatrix L = cotangentStiffness(mesh.positions, mesh.triangles);
  const Eigen::VectorXd mass = lumpedMass(mesh.positions, mesh.triangles);
  EXPECT_THROW(buildCoarseHeatSpace(mesh.positions, mesh.triangles, L, mass, 0.0, 1.5), std::invalid_argument);
  EXPECT_THROW(buildCoarseHeatSpace(mesh.positions, mesh.triangles, L, mass, NAN, 1.5), std::invalid_argument);
  EXPECT_THROW(buildCoarseHeatSpace(mesh.positions, mesh.triangles, L, mass, 0.1, 0.5), std::invalid_argument);
  EXPECT_THROW(
    buildCoarseHeatSpace(mesh.positions, mesh.triangles, L, Eigen::VectorXd(3), 0.1, 1.5), std::invalid_argument);
}

} // namespace
} // namespace lps
