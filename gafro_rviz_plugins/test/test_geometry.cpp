// The geometry behind the visuals, checked against closed forms: orthogonality, distances, the volume a
// closed surface encloses (divergence theorem), the winding seen from outside.
#include <gtest/gtest.h>

#include <random>

#include "geometry.hpp"

using namespace gafro_rviz_plugins;

namespace
{
    std::vector<Vector3> testNormals()
    {
        std::vector<Vector3> normals = { Vector3::UnitX(), -Vector3::UnitX(), Vector3::UnitY(), -Vector3::UnitY(), Vector3::UnitZ(),
                                         -Vector3::UnitZ(),
                                         // Just off the pole the basis branch switches at.
                                         Vector3(1e-7, 0, -1).normalized(), Vector3(0, 1e-12, -1).normalized(), Vector3(1e-6, -1e-6, -1).normalized() };
        std::mt19937 rng(7);
        std::normal_distribution<double> g;
        for (int k = 0; k < 50; ++k)
        {
            normals.push_back(Vector3(g(rng), g(rng), g(rng)).normalized());
        }
        return normals;
    }

    double signedVolume(const Mesh &mesh)
    {
        double v = 0;
        for (const auto &t : mesh.triangles)
        {
            v += mesh.positions[t[0]].dot(mesh.positions[t[1]].cross(mesh.positions[t[2]])) / 6.0;
        }
        return v;
    }
}  // namespace

TEST(Geometry, TangentBasisIsRightHandedAndOrthonormalForEveryNormal)
{
    for (const Vector3 &n : testNormals())
    {
        const auto [u, v] = tangentBasis(n);
        EXPECT_NEAR(u.norm(), 1.0, 1e-12) << n.transpose();
        EXPECT_NEAR(v.norm(), 1.0, 1e-12) << n.transpose();
        EXPECT_NEAR(u.dot(v), 0.0, 1e-12) << n.transpose();
        EXPECT_NEAR(u.dot(n), 0.0, 1e-12) << n.transpose();
        EXPECT_LT((u.cross(v) - n).norm(), 1e-12) << n.transpose();
    }
}

TEST(Geometry, LineSegmentIsCentredOnThePointNearestTheViewLine)
{
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-2, 2);
    for (int k = 0; k < 200; ++k)
    {
        const Vector3 p(u(rng), u(rng), u(rng));
        const Vector3 d = Vector3(u(rng), u(rng), u(rng)).normalized();
        const Ray ray{ Vector3(u(rng), u(rng), u(rng)), Vector3(u(rng), u(rng), u(rng)) };
        const Vector3 q = closestPointOnLine(p, d, ray);
        // On the line.
        EXPECT_LT((q - p).cross(d).norm(), 1e-9);
        // No point of the line is nearer to the ray (brute force around q, near and far).
        const Vector3 e = ray.direction.normalized();
        auto distance = [&](const Vector3 &x) {
            const Vector3 w = x - ray.origin;
            return (w - std::max(0.0, w.dot(e)) * e).norm();
        };
        for (double s : { -1e-4, 1e-4, -1e-2, 1e-2, -0.5, 0.5, -10.0, 10.0 })
        {
            EXPECT_GE(distance(q + s * d), distance(q) - 1e-12) << k;
        }
        const auto segment = lineSegment(p, d, ray, 3.0);
        EXPECT_NEAR((segment[1] - segment[0]).norm(), 3.0, 1e-12);
        EXPECT_LT((0.5 * (segment[0] + segment[1]) - q).norm(), 1e-12);
        EXPECT_LT(((segment[1] - segment[0]).normalized() - d).norm(), 1e-12);
    }
    // A line behind the camera: centred on its point nearest to the camera, not behind it.
    const Ray forward{ Vector3(0, 0, 0), Vector3(1, 0, 0) };
    EXPECT_LT((closestPointOnLine(Vector3(-5, 0, 1), Vector3(0.6, 0.8, 0), forward) - Vector3(-5, 0, 1) - 3.0 * Vector3(0.6, 0.8, 0)).norm(), 1e-12);
    // A line parallel to the view line: centred on the foot of the ray's origin.
    const Ray down{ Vector3(1, 2, 10), Vector3(0, 0, -1) };
    EXPECT_LT((closestPointOnLine(Vector3(1, 2, 0), Vector3::UnitZ(), down) - Vector3(1, 2, 10)).norm(), 1e-12);
    // The default focus (origin, looking down): the foot of the origin.
    EXPECT_LT((closestPointOnLine(Vector3(5, 1, 0), Vector3::UnitX(), defaultFocusRay()) - Vector3(0, 1, 0)).norm(), 1e-12);
}

TEST(Geometry, PlaneSquareIsCentredWhereTheViewRayMeetsThePlane)
{
    const Vector3 n = Vector3(1, 2, 3).normalized();
    const Ray ray{ Vector3(4, 5, 6), Vector3(-1, -1, -1.5) };
    const Vector3 c = closestPointOnPlane(n, 0.5, ray);
    EXPECT_NEAR(n.dot(c), 0.5, 1e-12);
    EXPECT_LT((c - ray.origin).cross(ray.direction).norm(), 1e-9);  // on the ray
    // A ray pointing away from the plane, or along it: the foot of its origin.
    const Ray away{ Vector3(0, 0, 2), Vector3(0, 0, 1) };
    EXPECT_LT((closestPointOnPlane(Vector3::UnitZ(), 1.0, away) - Vector3(0, 0, 1)).norm(), 1e-12);
    const Ray along{ Vector3(3, 0, 2), Vector3(1, 0, 0) };
    EXPECT_LT((closestPointOnPlane(Vector3::UnitZ(), 1.0, along) - Vector3(3, 0, 1)).norm(), 1e-12);

    Mesh mesh;
    appendPlaneSquare(mesh, n, 0.5, ray, 2.0);
    ASSERT_EQ(mesh.positions.size(), 8u);
    ASSERT_EQ(mesh.triangles.size(), 4u);
    Vector3 centre = Vector3::Zero();
    for (int k = 0; k < 4; ++k)
    {
        EXPECT_NEAR(n.dot(mesh.positions[k]), 0.5, 1e-12);
        EXPECT_NEAR((mesh.positions[(k + 1) % 4] - mesh.positions[k]).norm(), 2.0, 1e-12);
        centre += mesh.positions[k] / 4;
    }
    EXPECT_LT((centre - c).norm(), 1e-12);
    // One face towards the normal, one away: each triangle's winding agrees with its vertices' normal.
    for (const auto &t : mesh.triangles)
    {
        const Vector3 area = (mesh.positions[t[1]] - mesh.positions[t[0]]).cross(mesh.positions[t[2]] - mesh.positions[t[0]]);
        EXPECT_NEAR(area.norm(), 4.0, 1e-12);  // twice the triangle's area: the 2 x 2 square's
        EXPECT_GT(area.dot(mesh.normals[t[0]]), 0.0);
    }
}

TEST(Geometry, CirclePolylineIsClosedOnTheCircleAndCounterClockwise)
{
    for (const Vector3 &n : testNormals())
    {
        const Vector3 c(0.3, -1, 2);
        const auto points = circlePolyline(c, n, 0.7, 48);
        ASSERT_EQ(points.size(), 49u);
        EXPECT_EQ(points.front(), points.back());
        for (std::size_t k = 0; k + 1 < points.size(); ++k)
        {
            EXPECT_NEAR((points[k] - c).norm(), 0.7, 1e-12);
            EXPECT_NEAR((points[k] - c).dot(n), 0.0, 1e-12);
            EXPECT_GT((points[k] - c).cross(points[k + 1] - c).dot(n), 0.0);
            EXPECT_NEAR((points[k + 1] - points[k]).norm(), 2 * 0.7 * std::sin(M_PI / 48), 1e-12);  // chord of 2 pi / 48
        }
    }
    EXPECT_EQ(circlePolyline(Vector3::Zero(), Vector3::UnitZ(), 1.0, 1).size(), static_cast<std::size_t>(minimum_resolution) + 1);
}

TEST(Geometry, SphereMeshIsClosedOutwardAndEnclosesTheBall)
{
    for (int resolution : { 3, 4, 8, 32, 128 })
    {
        Mesh mesh;
        const Vector3 c(1, -2, 0.5);
        appendSphere(mesh, c, 0.8, resolution);
        const int rings = std::max(resolution / 2, 2);
        EXPECT_EQ(mesh.positions.size(), static_cast<std::size_t>((resolution + 1) * (rings + 1)));
        EXPECT_EQ(mesh.triangles.size(), static_cast<std::size_t>(2 * resolution * (rings - 1)));
        for (std::size_t k = 0; k < mesh.positions.size(); ++k)
        {
            EXPECT_NEAR((mesh.positions[k] - c).norm(), 0.8, 1e-12);
            EXPECT_LT((mesh.normals[k] - (mesh.positions[k] - c) / 0.8).norm(), 1e-12);
        }
        for (const auto &t : mesh.triangles)
        {
            const Vector3 area = (mesh.positions[t[1]] - mesh.positions[t[0]]).cross(mesh.positions[t[2]] - mesh.positions[t[0]]);
            EXPECT_GT(area.norm(), 0.0) << "degenerate triangle";
            EXPECT_GT(area.dot(mesh.positions[t[0]] + mesh.positions[t[1]] + mesh.positions[t[2]] - 3 * c), 0.0) << "inward triangle";
        }
        // Closed and outward: the enclosed volume does not depend on the origin and tends to the ball's.
        const double volume = signedVolume(mesh);
        const double ball = 4.0 / 3.0 * M_PI * 0.8 * 0.8 * 0.8;
        EXPECT_GT(volume, 0.0);
        EXPECT_LE(volume, ball * (1 + 1e-12));  // inscribed
        if (resolution == 128)
        {
            EXPECT_NEAR(volume / ball, 1.0, 2e-3);
        }
        Mesh moved = mesh;
        for (Vector3 &p : moved.positions)
        {
            p += Vector3(10, 20, 30);
        }
        EXPECT_NEAR(signedVolume(moved), volume, 1e-9);
    }
    // Appending keeps earlier geometry and indexes the new vertices.
    Mesh two;
    appendSphere(two, Vector3::Zero(), 1.0, 8);
    const std::size_t first = two.positions.size();
    appendSphere(two, Vector3(5, 0, 0), 1.0, 8);
    EXPECT_EQ(two.positions.size(), 2 * first);
    EXPECT_GE(two.triangles.back()[0], first);
}

TEST(Geometry, SphereImpostorIsAShadedDisc)
{
    const int n = 64;
    const auto t = sphereImpostorTexture(n);
    ASSERT_EQ(t.size(), static_cast<std::size_t>(4 * n * n));
    int opaque = 0;
    for (int row = 0; row < n; ++row)
    {
        for (int column = 0; column < n; ++column)
        {
            const std::uint8_t *p = &t[static_cast<std::size_t>(4 * (row * n + column))];
            const double x = column + 0.5 - n / 2.0, y = row + 0.5 - n / 2.0;
            const bool inside = x * x + y * y <= n * n / 4.0;
            EXPECT_EQ(p[3], inside ? 255 : 0);
            EXPECT_TRUE(p[0] == p[1] && p[1] == p[2]);  // white: the colour comes from the primitive
            opaque += inside;
            if (inside && column + 1 < n && column + 0.5 >= n / 2.0 && p[7] == 255)
            {
                EXPECT_GE(p[0], p[4]);  // darker towards the rim
            }
        }
    }
    EXPECT_NEAR(opaque, M_PI * n * n / 4.0, 2.0 * n);  // the disc's area
    const std::uint8_t *centre = &t[static_cast<std::size_t>(4 * (n / 2 * n + n / 2))];
    EXPECT_GE(centre[0], 250);
}
