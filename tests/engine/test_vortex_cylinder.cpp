// The semi-infinite vortex cylinder of the far wake (vortex_cylinder.hpp; docs/validation.md,
// item 14): its closed form against a stack of vortex rings built from the Biot-Savart reference
// kernel, and its limits.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "rotorstudio/inflow/biot_savart.hpp"
#include "rotorstudio/inflow/vortex_cylinder.hpp"

namespace {

namespace inflow = rotorstudio::inflow;
using Eigen::Vector3d;
using std::numbers::pi;

// The velocity of the finite cylinder radius a, axis z, between s0 and s1, gamma = 1: rings of
// circulation ds (N-gons, right-handed about z) at Gauss-Legendre points of 100 panels, summed by
// the fast Biot-Savart kernel (itself checked against the reference one, test_biot_savart).
Vector3d polygonStack(double a, double s0, double s1, const Vector3d& point, int sides) {
  constexpr int kPanels = 100;
  const std::array<double, 3> node = {-std::sqrt(0.6), 0.0, std::sqrt(0.6)};
  const std::array<double, 3> weight = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
  const double h = (s1 - s0) / kPanels;
  inflow::SegmentBuffer rings;
  for (int p = 0; p < kPanels; ++p) {
    for (std::size_t g = 0; g < 3; ++g) {
      const double s = s0 + (p + 0.5 + 0.5 * node[g]) * h;
      for (int k = 0; k < sides; ++k) {
        const double t0 = 2.0 * pi * k / sides, t1 = 2.0 * pi * (k + 1) / sides;
        rings.add({a * std::cos(t0), a * std::sin(t0), s}, {a * std::cos(t1), a * std::sin(t1), s},
                  0.5 * h * weight[g], 0.0);
      }
    }
  }
  inflow::PointBuffer points;
  points.add(point);
  inflow::VelocityBuffer velocity;
  inflow::inducedVelocity(rings, points, velocity);
  return velocity.at(0);
}

// The rings' limit: an N-gon's field differs from the ring's by O(N^-2), so the 1000- and 500-gons
// extrapolate (Richardson) to O(N^-4).
Vector3d ringStack(double a, double s0, double s1, const Vector3d& point) {
  return (4.0 * polygonStack(a, s0, s1, point, 1000) - polygonStack(a, s0, s1, point, 500)) / 3.0;
}

inflow::VortexCylinder zCylinder(double a, double start, double smoothing = 0.0) {
  inflow::VortexCylinder c;
  c.start = {0.0, 0.0, start};
  c.axis = Vector3d::UnitZ();
  c.radius = a;
  c.smoothing = smoothing;
  return c;
}

// Two semi-infinite cylinders, one started L further, make the finite one: the closed form
// against the ring stack at points inside, outside, before and beside the sheet (0.1 a or more
// from it), to the ring stack's accuracy.
TEST(VortexCylinder, MatchesAStackOfRingsItem14) {
  const double a = 0.8, length = 2.0;
  const std::vector<Vector3d> points = {{0.0, 0.0, -0.5}, {0.3, 0.0, 0.0},   {0.5, 0.4, 0.7},
                                        {0.0, 0.72, 1.0}, {1.2, 0.0, 0.5},   {0.6, -0.9, -0.3},
                                        {-0.4, 0.1, 2.6}, {0.9, 0.0, -0.05}, {2.0, 1.0, 1.0}};
  for (const Vector3d& p : points) {
    const Vector3d exact = inflow::cylinderVelocity(zCylinder(a, 0.0), p) -
                           inflow::cylinderVelocity(zCylinder(a, length), p);
    const Vector3d rings = ringStack(a, 0.0, length, p);
    EXPECT_LT((exact - rings).norm(), 1e-5 * std::max(1.0, rings.norm()))
        << p.transpose() << ": closed form " << exact.transpose() << ", rings "
        << rings.transpose();
  }
}

TEST(VortexCylinder, HasTheSolenoidsLimits) {
  const inflow::VortexCylinder c = zCylinder(1.0, 0.0);
  // Deep inside: gamma along the axis; far outside the sheet: nothing; on the start disk's
  // centre: half.
  EXPECT_NEAR(inflow::cylinderVelocity(c, {0.3, 0.2, 400.0}).z(), 1.0, 1e-5);
  EXPECT_NEAR(inflow::cylinderVelocity(c, {0.3, 0.2, 400.0}).head<2>().norm(), 0.0, 1e-5);
  EXPECT_NEAR(inflow::cylinderVelocity(c, {1.6, 0.0, 400.0}).norm(), 0.0, 1e-5);
  EXPECT_NEAR(inflow::cylinderVelocity(c, {0.0, 0.0, 0.0}).z(), 0.5, 1e-14);
  // On the axis, s before the start: (1 + s / sqrt(a^2 + s^2)) / 2; continuous off the axis.
  for (const double s : {-2.0, -0.5, 0.5, 3.0}) {
    const double axis = 0.5 * (1.0 + s / std::sqrt(1.0 + s * s));
    EXPECT_NEAR(inflow::cylinderVelocity(c, {0.0, 0.0, s}).z(), axis, 1e-14);
    EXPECT_NEAR(inflow::cylinderVelocity(c, {1e-6, 0.0, s}).z(), axis, 1e-9);
  }
  // Across the sheet the axial velocity jumps by gamma; on it, the mean. (Closer than about
  // 1e-5 a to the exact sheet, Pi(m0 | m) with 1 - m0 ~ 1e-10 loses digits.)
  const double inside = inflow::cylinderVelocity(c, {1.0 - 1e-5, 0.0, 2.0}).z();
  const double outside = inflow::cylinderVelocity(c, {1.0 + 1e-5, 0.0, 2.0}).z();
  EXPECT_NEAR(inside - outside, 1.0, 1e-4);
  EXPECT_NEAR(inflow::cylinderVelocity(c, {1.0, 0.0, 2.0}).z(), 0.5 * (inside + outside), 1e-4);
}

// The smoothing removes the start circle's singularity, leaves the field a few eps away as it
// was, and a cylinder along another axis is the same field turned.
TEST(VortexCylinder, SmoothingAndOrientation) {
  const inflow::VortexCylinder exact = zCylinder(1.0, 0.0), smooth = zCylinder(1.0, 0.0, 0.05);
  const Vector3d edge = inflow::cylinderVelocity(smooth, {1.0, 0.0, 0.0});
  EXPECT_TRUE(edge.allFinite());
  EXPECT_NEAR(edge.z(), 0.25, 1e-12);
  EXPECT_LT(std::abs(edge.x()), 1.0);
  for (const Vector3d& p : {Vector3d(0.2, 0.1, 0.3), Vector3d(1.0, 0.0, -1.0),
                            Vector3d(0.0, 2.0, 1.0), Vector3d(0.5, 0.0, 3.0)}) {
    EXPECT_LT((inflow::cylinderVelocity(smooth, p) - inflow::cylinderVelocity(exact, p)).norm(),
              5e-3)
        << p.transpose();
  }
  inflow::VortexCylinder turned = exact;
  turned.start = {0.3, -0.2, 0.1};
  turned.axis = Vector3d(1.0, 0.0, -1.0).normalized();
  // The frame that takes z to the turned axis: a rotation of 135 deg about y, then the shift.
  const Eigen::Matrix3d rotation =
      Eigen::AngleAxisd(0.75 * pi, Vector3d::UnitY()).toRotationMatrix();
  ASSERT_LT((rotation * Vector3d::UnitZ() - turned.axis).norm(), 1e-14);
  const Vector3d local(0.4, 0.5, 0.6);
  const Vector3d v = inflow::cylinderVelocity(turned, turned.start + rotation * local);
  EXPECT_LT((v - rotation * inflow::cylinderVelocity(exact, local)).norm(), 1e-13);
}

}  // namespace
