// The geometry behind the displays, as plain functions of Eigen vectors: no OGRE, no ROS, unit-tested.
// Infinite primitives (lines, planes) are drawn as a finite piece centred on a focus: the point of the
// primitive nearest to the ray the camera looks along (or the origin without a camera).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <utility>
#include <vector>

namespace gafro_rviz_plugins
{
    using Vector3 = Eigen::Vector3d;

    /// The fewest segments a circle or sphere is drawn with; smaller resolutions are raised to it.
    inline constexpr int minimum_resolution = 3;

    /// A ray: the points origin + t direction, t >= 0 (direction need not be unit, must be non-zero).
    struct Ray
    {
        Vector3 origin;
        Vector3 direction;
    };

    /// Triangles with per-vertex normals, counter-clockwise seen from the side the normal points to.
    struct Mesh
    {
        std::vector<Vector3> positions;
        std::vector<Vector3> normals;
        std::vector<std::array<std::uint32_t, 3>> triangles;

        void clear();
    };

    /// Polylines: each a list of points drawn joined (a closed curve repeats its first point).
    using Polylines = std::vector<std::vector<Vector3>>;

    /// Two unit vectors (u, v) with (u, v, normal) a right-handed orthonormal frame (normal unit), accurate
    /// to roundoff for every normal; the choice is continuous on either side of the plane z = 0, and for
    /// normal = +z or -z it is (x, y) or (x, -y).
    std::pair<Vector3, Vector3> tangentBasis(const Vector3 &normal);

    /// The point of the line through `point` along the unit `direction` nearest to the ray (the foot of the
    /// ray's origin when the nearest points of the two lines would lie behind the ray's origin, or when line and
    /// ray are parallel to within a milliradian).
    Vector3 closestPointOnLine(const Vector3 &point, const Vector3 &direction, const Ray &ray);

    /// The point of the plane normal . x = distance (normal unit) where the ray meets it, or the foot of
    /// the ray's origin when the ray runs parallel to it or points away from it.
    Vector3 closestPointOnPlane(const Vector3 &normal, double distance, const Ray &ray);

    /// The segment of the given length of the line, centred on closestPointOnLine(point, direction, ray).
    std::array<Vector3, 2> lineSegment(const Vector3 &point, const Vector3 &direction, const Ray &ray, double length);

    /// The circle as a closed polyline of `resolution` segments (resolution + 1 points, the last equal to
    /// the first), travelled counter-clockwise about the unit normal.
    std::vector<Vector3> circlePolyline(const Vector3 &center, const Vector3 &normal, double radius, int resolution);

    /// Appends a sphere: `resolution` segments around its z axis, resolution / 2 (at least 2) rings from
    /// pole to pole, outward normals. (resolution + 1) * (rings + 1) vertices, 2 * resolution * (rings - 1) triangles.
    void appendSphere(Mesh &mesh, const Vector3 &center, double radius, int resolution);

    /// Appends the square of side `size` in the plane normal . x = distance, centred on
    /// closestPointOnPlane(normal, distance, ray), edges along tangentBasis(normal); both faces (8 vertices,
    /// 4 triangles), so that it is seen from either side.
    void appendPlaneSquare(Mesh &mesh, const Vector3 &normal, double distance, const Ray &ray, double size);

    /// The RGBA texture (size x size, rows from the top) of a sphere seen from anywhere: a disc, opaque inside
    /// the circle of radius size / 2 and transparent outside, white shaded by the light of the viewer (the
    /// cosine between the view and the normal, with an ambient floor). Spheres drawn as billboards wear it.
    std::vector<std::uint8_t> sphereImpostorTexture(int size);

    /// The ray through the origin looking down -z: the focus used when no camera is known.
    Ray defaultFocusRay();
}  // namespace gafro_rviz_plugins
