// Biot-Savart kernels (docs/validation.md items 9, 10 and the no-NaN part of 13) and the thread
// pool that runs them.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>
#include <numbers>
#include <random>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "rotorstudio/inflow/biot_savart.hpp"
#include "rotorstudio/numerics/thread_pool.hpp"

namespace {

namespace inflow = rotorstudio::inflow;
namespace numerics = rotorstudio::numerics;
using Eigen::Vector3d;
using std::numbers::pi;

inflow::SegmentBuffer toBuffer(const std::vector<inflow::VortexSegment>& segments) {
  inflow::SegmentBuffer buffer;
  for (const inflow::VortexSegment& s : segments)
    buffer.add(s.start, s.end, s.circulation, s.core_radius);
  return buffer;
}

inflow::PointBuffer toBuffer(const std::vector<Vector3d>& points) {
  inflow::PointBuffer buffer;
  for (const Vector3d& p : points)
    buffer.add(p);
  return buffer;
}

std::vector<Vector3d> fastVelocity(const std::vector<inflow::VortexSegment>& segments,
                                   const std::vector<Vector3d>& points,
                                   numerics::ThreadPool* pool = nullptr) {
  inflow::VelocityBuffer out;
  inflow::inducedVelocity(toBuffer(segments), toBuffer(points), out, pool);
  std::vector<Vector3d> v;
  for (std::size_t i = 0; i < out.size(); ++i)
    v.push_back(out.at(i));
  return v;
}

// Regular N-gon of circumradius 1 in the plane z = 0, counter-clockwise seen from above.
std::vector<inflow::VortexSegment> polygon(int n, double core = 0.0) {
  std::vector<inflow::VortexSegment> segments;
  for (int k = 0; k < n; ++k) {
    const double a0 = 2.0 * pi * k / n, a1 = 2.0 * pi * (k + 1) / n;
    segments.push_back(
        {{std::cos(a0), std::sin(a0), 0.0}, {std::cos(a1), std::sin(a1), 0.0}, 1.0, core});
  }
  return segments;
}

TEST(BiotSavart, StraightSegmentItem9) {
  const inflow::VortexSegment segment{{0.0, 0.0, -1.0}, {0.0, 0.0, 1.0}, 1.0, 0.0};
  const Vector3d point(0.5, 0.0, 0.0);
  const Vector3d reference = inflow::segmentVelocity(segment, point);
  // Gamma / (4 pi h) (cos theta_1 - cos theta_2) = 1 / (pi sqrt(1.25)).
  EXPECT_NEAR(reference.norm(), 0.2847050, 5e-8);
  EXPECT_NEAR(reference.y(), 1.0 / (pi * std::sqrt(1.25)), 1e-15);
  EXPECT_EQ(reference.x(), 0.0);
  EXPECT_EQ(reference.z(), 0.0);
  const Vector3d fast = fastVelocity({segment}, {point})[0];
  EXPECT_NEAR((fast - reference).norm(), 0.0, 1e-15);
}

TEST(BiotSavart, PolygonCentreItem10) {
  for (const auto& [n, published] : {std::pair{8, 0.527393}, std::pair{72, 0.500318}}) {
    const double exact = n / (2.0 * pi) * std::tan(pi / n);
    EXPECT_NEAR(exact, published, 5e-7);
    const Vector3d reference = inflow::inducedVelocityReference(polygon(n), {Vector3d::Zero()})[0];
    const Vector3d fast = fastVelocity(polygon(n), {Vector3d::Zero()})[0];
    EXPECT_NEAR(reference.z(), exact, 1e-9 * exact) << n;
    EXPECT_NEAR(fast.z(), exact, 1e-9 * exact) << n;
    EXPECT_NEAR(reference.head<2>().norm(), 0.0, 1e-14);
  }
}

TEST(BiotSavart, PolygonOnTheAxisMatchesItsClosedForm) {
  // Each side of the N-gon is at distance rho = sqrt(a^2 + z^2) from the axis point (a the
  // apothem, s the half side): axial velocity N a s / (2 pi rho^2 sqrt(s^2 + rho^2)).
  for (const int n : {3, 8, 72}) {
    const double a = std::cos(pi / n), s = std::sin(pi / n);
    for (const double z : {0.0, 0.3, -1.0, 4.0}) {
      const double rho2 = a * a + z * z;
      const double exact = n * a * s / (2.0 * pi * rho2 * std::sqrt(s * s + rho2));
      const Vector3d point(0.0, 0.0, z);
      const Vector3d reference = inflow::inducedVelocityReference(polygon(n), {point})[0];
      const Vector3d fast = fastVelocity(polygon(n), {point})[0];
      EXPECT_NEAR(reference.z(), exact, 1e-13 * exact) << n << " " << z;
      EXPECT_NEAR(fast.z(), exact, 1e-13 * exact) << n << " " << z;
    }
  }
}

TEST(BiotSavart, FinePolygonOnTheAxisMatchesTheRingItem10) {
  // The N-gon differs from the ring by O((pi / N)^2) relative (1/3 of it at the centre, about
  // 0.6 of it at z = 3): 1.4e-10 for N = 2^18.
  const int n = 1 << 18;
  const std::vector<inflow::VortexSegment> ring = polygon(n);
  std::vector<Vector3d> points;
  for (const double z : {0.0, 0.25, -0.5, 1.0, 3.0})
    points.emplace_back(0.0, 0.0, z);
  const std::vector<Vector3d> fast = fastVelocity(ring, points);
  const std::vector<Vector3d> reference = inflow::inducedVelocityReference(ring, points);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double z = points[i].z();
    const double axis = 1.0 / (2.0 * std::pow(1.0 + z * z, 1.5));
    EXPECT_NEAR(fast[i].z(), axis, 1e-9 * axis) << z;
    EXPECT_NEAR(reference[i].z(), axis, 1e-9 * axis) << z;
  }
  EXPECT_NEAR(fast[0].z(), 0.5, 1e-9 * 0.5);  // Gamma / (2 R)
}

TEST(BiotSavart, FastMatchesReferenceOnRandomSegments) {
  std::mt19937_64 rng(20240611);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_real_distribution<double> positive(0.0, 1.0);
  const auto randomPoint = [&] { return Vector3d(unit(rng), unit(rng), unit(rng)); };
  std::vector<inflow::VortexSegment> segments;
  for (int k = 0; k < 257; ++k) {
    const Vector3d a = randomPoint();
    const Vector3d b = a + 0.3 * randomPoint();
    const double core = k % 5 == 0 ? 0.0 : 0.05 * positive(rng);
    segments.push_back({a, b, unit(rng), core});
  }
  std::vector<Vector3d> points;
  for (int k = 0; k < 1003; ++k)
    points.push_back(1.5 * randomPoint());
  // Points exactly at segment end points of cored segments (finite, on the line: no
  // contribution from that segment).
  for (int k = 1; k < 257; k += 37)
    points.push_back(segments[static_cast<std::size_t>(k)].end);
  const std::vector<Vector3d> reference = inflow::inducedVelocityReference(segments, points);
  const std::vector<Vector3d> fast = fastVelocity(segments, points);
  double worst = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    ASSERT_TRUE(fast[i].allFinite()) << i;
    const double error = (fast[i] - reference[i]).norm() / reference[i].norm();
    worst = std::max(worst, error);
  }
  EXPECT_LT(worst, 1e-12);
  std::ostringstream worst_text;
  worst_text << worst;
  RecordProperty("worst_relative_error", worst_text.str());
}

TEST(BiotSavart, AxialInfluenceIsTheZVelocityPerUnitCirculation) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<inflow::VortexSegment> segments;
  for (int k = 0; k < 40; ++k) {
    const Vector3d a(unit(rng), unit(rng), unit(rng));
    segments.push_back({a, a + Vector3d(unit(rng), unit(rng), unit(rng)), 3.0 * unit(rng), 0.02});
  }
  std::vector<Vector3d> points;
  for (int k = 0; k < 37; ++k)
    points.emplace_back(unit(rng), unit(rng), unit(rng));
  Eigen::MatrixXd influence;
  inflow::axialInfluence(toBuffer(segments), toBuffer(points), influence);
  ASSERT_EQ(influence.rows(), 37);
  ASSERT_EQ(influence.cols(), 40);
  for (std::size_t s = 0; s < segments.size(); ++s) {
    inflow::VortexSegment unit_segment = segments[s];
    unit_segment.circulation = 1.0;
    for (std::size_t p = 0; p < points.size(); ++p) {
      const double w = inflow::segmentVelocity(unit_segment, points[p]).z();
      EXPECT_NEAR(influence(static_cast<Eigen::Index>(p), static_cast<Eigen::Index>(s)), w,
                  1e-12 * std::max(std::abs(w), 1e-3));
    }
  }
}

TEST(BiotSavart, OneAndTwoThreadsGiveIdenticalResults) {
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<inflow::VortexSegment> segments;
  for (int k = 0; k < 300; ++k) {
    const Vector3d a(unit(rng), unit(rng), unit(rng));
    segments.push_back({a, a + 0.2 * Vector3d(unit(rng), unit(rng), unit(rng)), unit(rng), 0.01});
  }
  std::vector<Vector3d> points;
  for (int k = 0; k < 1001; ++k)  // odd: the chunks end in a partial SIMD vector
    points.emplace_back(unit(rng), unit(rng), unit(rng));
  numerics::ThreadPool one(1), two(2), three(3);
  const std::vector<Vector3d> serial = fastVelocity(segments, points);
  for (numerics::ThreadPool* pool : {&one, &two, &three}) {
    const std::vector<Vector3d> parallel = fastVelocity(segments, points, pool);
    for (std::size_t i = 0; i < points.size(); ++i)
      ASSERT_EQ(parallel[i], serial[i]) << pool->threads() << " threads, point " << i;
  }
  Eigen::MatrixXd a, b;
  inflow::axialInfluence(toBuffer(segments), toBuffer(points), a);
  inflow::axialInfluence(toBuffer(segments), toBuffer(points), b, &two);
  EXPECT_EQ(a, b);
}

TEST(BiotSavart, PointOnTheVortexIsFiniteItem13) {
  // A vortex passing exactly through a collocation point: its middle, its end points, with a
  // core and without one; and a zero-length segment. Never NaN or infinity.
  const Vector3d a(0.0, 0.0, -1.0), b(0.0, 0.0, 1.0);
  const std::vector<Vector3d> points = {{0.0, 0.0, 0.0}, a, b, {0.0, 0.0, 0.5}, {0.0, 0.0, 3.0}};
  for (const double core : {0.0, 0.01}) {
    const std::vector<inflow::VortexSegment> segments = {{a, b, 1.0, core}, {a, a, 1.0, core}};
    const std::vector<Vector3d> reference = inflow::inducedVelocityReference(segments, points);
    const std::vector<Vector3d> fast = fastVelocity(segments, points);
    for (std::size_t i = 0; i < points.size(); ++i) {
      EXPECT_EQ(reference[i], Vector3d::Zero()) << core << " " << i;
      EXPECT_TRUE(fast[i].allFinite()) << core << " " << i;
      EXPECT_EQ(fast[i], Vector3d::Zero()) << core << " " << i;
    }
  }
  // A tilted vortex through a point that lies on its line only to rounding: the core keeps the
  // velocity below the peak Vatistas swirl, Gamma / (2 sqrt(2) pi r_c).
  const inflow::VortexSegment tilted{{-0.3, 0.1, -0.2}, {0.7, 0.4, 0.35}, 1.0, 0.005};
  const Vector3d on_line = tilted.start + 0.37 * (tilted.end - tilted.start);
  const Vector3d v = fastVelocity({tilted}, {on_line})[0];
  EXPECT_TRUE(v.allFinite());
  EXPECT_LT(v.norm(), 1.0 / (2.0 * std::sqrt(2.0) * pi * 0.005));
  EXPECT_NEAR((v - inflow::segmentVelocity(tilted, on_line)).norm(), 0.0, 1e-12);
}

TEST(ThreadPool, StaticPartitionCoversTheRangeInOrder) {
  for (const std::size_t chunks : {1u, 2u, 3u, 7u}) {
    for (const std::size_t grain : {1u, 4u, 8u}) {
      for (const std::size_t n : {0u, 1u, 5u, 8u, 17u, 100u, 1001u}) {
        std::size_t next = 10;
        for (std::size_t i = 0; i < chunks; ++i) {
          const numerics::IndexRange r =
              numerics::ThreadPool::chunkRange(10, 10 + n, chunks, i, grain);
          if (r.empty())
            continue;
          EXPECT_EQ(r.begin, next);
          if (r.end != 10 + n) {
            EXPECT_EQ((r.end - 10) % grain, 0u);
          }
          next = r.end;
        }
        EXPECT_EQ(next, 10 + n) << chunks << " " << grain << " " << n;
      }
    }
  }
  EXPECT_TRUE(numerics::ThreadPool::chunkRange(0, 10, 2, 2).empty());
  // Balanced: 100 indices over 3 chunks.
  EXPECT_EQ(numerics::ThreadPool::chunkRange(0, 100, 3, 0).size(), 33u);
  EXPECT_EQ(numerics::ThreadPool::chunkRange(0, 100, 3, 2).size(), 34u);
}

TEST(ThreadPool, EachIndexRunsOnceAndOneThreadRunsInline) {
  for (const std::size_t threads : {1u, 2u, 4u}) {
    numerics::ThreadPool pool(threads);
    std::vector<std::atomic<int>> hits(1000);
    std::set<std::thread::id> ids;
    std::mutex ids_mutex;
    for (int repeat = 0; repeat < 20; ++repeat) {
      pool.parallelFor(
          0, hits.size(),
          [&](std::size_t begin, std::size_t end) {
            for (std::size_t i = begin; i < end; ++i)
              ++hits[i];
            std::lock_guard lock(ids_mutex);
            ids.insert(std::this_thread::get_id());
          },
          8);
    }
    for (const std::atomic<int>& h : hits)
      ASSERT_EQ(h.load(), 20);
    EXPECT_LE(ids.size(), threads);
    if (threads == 1) {
      ASSERT_EQ(ids.size(), 1u);
      EXPECT_EQ(*ids.begin(), std::this_thread::get_id());
    }
  }
  EXPECT_THROW(numerics::ThreadPool(0), std::invalid_argument);
}

TEST(ThreadPool, ExceptionsPropagateAndNestedCallsRunInline) {
  numerics::ThreadPool pool(2);
  EXPECT_THROW(pool.parallelFor(0, 100,
                                [](std::size_t begin, std::size_t) {
                                  if (begin > 0)
                                    throw std::runtime_error("second chunk");
                                }),
               std::runtime_error);
  // The pool still works after a failure, and a nested parallelFor does not deadlock.
  std::atomic<int> inner{0};
  pool.parallelFor(0, 4, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      pool.parallelFor(0, 10,
                       [&](std::size_t b, std::size_t e) { inner += static_cast<int>(e - b); });
    }
  });
  EXPECT_EQ(inner.load(), 40);
  // Several outside threads sharing one pool are served one after another.
  std::atomic<long> total{0};
  std::vector<std::jthread> callers;
  for (int c = 0; c < 3; ++c) {
    callers.emplace_back([&] {
      for (int r = 0; r < 50; ++r) {
        pool.parallelFor(0, 64,
                         [&](std::size_t b, std::size_t e) { total += static_cast<long>(e - b); });
      }
    });
  }
  callers.clear();
  EXPECT_EQ(total.load(), 3L * 50L * 64L);
}

}  // namespace
