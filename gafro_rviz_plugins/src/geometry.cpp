#include "geometry.hpp"

#include <algorithm>
#include <cmath>

namespace gafro_rviz_plugins
{
    void Mesh::clear()
    {
        positions.clear();
        normals.clear();
        triangles.clear();
    }

    std::pair<Vector3, Vector3> tangentBasis(const Vector3 &normal)
    {
        // The branch on the sign of z keeps 1 / (sign + z) away from a division by a small number (the
        // orthonormal basis of Duff et al., JCGT 6(1), 2017).
        const double sign = std::copysign(1.0, normal.z());
        const double a = -1.0 / (sign + normal.z());
        const double b = normal.x() * normal.y() * a;
        const Vector3 u(1.0 + sign * normal.x() * normal.x() * a, sign * b, -sign * normal.x());
        const Vector3 v(b, sign + normal.y() * normal.y() * a, -normal.y());
        return { u, v };
    }

    Vector3 closestPointOnLine(const Vector3 &point, const Vector3 &direction, const Ray &ray)
    {
        // Minimise |point + s direction - (origin + t d)| over s and t >= 0. Without the bound, the nearest
        // points of the two lines; with t < 0 there, the bound is active and the nearest point of the line to
        // the origin is the answer (as it is for parallel lines).
        const Vector3 d = ray.direction.normalized();
        const Vector3 w = point - ray.origin;
        const double b = direction.dot(d);
        const double denominator = 1.0 - b * b;
        const double foot = -w.dot(direction);
        if (denominator < 1e-6)
        {
            return point + foot * direction;
        }
        const double s = (b * w.dot(d) - w.dot(direction)) / denominator;
        const double t = (w + s * direction).dot(d);
        return point + (t >= 0.0 ? s : foot) * direction;
    }

    Vector3 closestPointOnPlane(const Vector3 &normal, double distance, const Ray &ray)
    {
        const double height = normal.dot(ray.origin) - distance;
        const Vector3 foot = ray.origin - height * normal;
        const Vector3 d = ray.direction.normalized();
        const double approach = normal.dot(d);
        // The ray meets the plane at t = -height / approach when that is ahead of the origin and the ray is
        // not nearly parallel (|approach| small would put the centre far away).
        if (std::abs(approach) < 1e-3 || -height / approach < 0.0)
        {
            return foot;
        }
        return ray.origin + (-height / approach) * d;
    }

    std::array<Vector3, 2> lineSegment(const Vector3 &point, const Vector3 &direction, const Ray &ray, double length)
    {
        const Vector3 centre = closestPointOnLine(point, direction, ray);
        const Vector3 half = 0.5 * length * direction;
        return { centre - half, centre + half };
    }

    std::vector<Vector3> circlePolyline(const Vector3 &center, const Vector3 &normal, double radius, int resolution)
    {
        resolution = std::max(resolution, minimum_resolution);
        const auto [u, v] = tangentBasis(normal);
        std::vector<Vector3> points;
        points.reserve(static_cast<std::size_t>(resolution) + 1);
        for (int k = 0; k < resolution; ++k)
        {
            const double angle = 2.0 * M_PI * k / resolution;
            points.push_back(center + radius * (std::cos(angle) * u + std::sin(angle) * v));
        }
        points.push_back(points.front());
        return points;
    }

    void appendSphere(Mesh &mesh, const Vector3 &center, double radius, int resolution)
    {
        const int segments = std::max(resolution, minimum_resolution);
        const int rings = std::max(segments / 2, 2);
        const auto first = static_cast<std::uint32_t>(mesh.positions.size());
        for (int i = 0; i <= rings; ++i)
        {
            const double polar = M_PI * i / rings;
            for (int j = 0; j <= segments; ++j)
            {
                const double azimuth = 2.0 * M_PI * j / segments;
                const Vector3 n(std::sin(polar) * std::cos(azimuth), std::sin(polar) * std::sin(azimuth), std::cos(polar));
                mesh.positions.push_back(center + radius * n);
                mesh.normals.push_back(n);
            }
        }
        const auto row = static_cast<std::uint32_t>(segments + 1);
        for (int i = 0; i < rings; ++i)
        {
            for (int j = 0; j < segments; ++j)
            {
                const std::uint32_t a = first + static_cast<std::uint32_t>(i) * row + static_cast<std::uint32_t>(j);
                const std::uint32_t b = a + row;
                // Seen from outside, (a, b + 1, a + 1) and (a, b, b + 1) turn counter-clockwise; the triangles
                // that collapse at the poles are left out.
                if (i != 0)
                {
                    mesh.triangles.push_back({ a, b + 1, a + 1 });
                }
                if (i != rings - 1)
                {
                    mesh.triangles.push_back({ a, b, b + 1 });
                }
            }
        }
    }

    void appendPlaneSquare(Mesh &mesh, const Vector3 &normal, double distance, const Ray &ray, double size)
    {
        const Vector3 centre = closestPointOnPlane(normal, distance, ray);
        const auto [u, v] = tangentBasis(normal);
        const double h = 0.5 * size;
        const std::array<Vector3, 4> corners = { centre - h * u - h * v, centre + h * u - h * v, centre + h * u + h * v,
                                                 centre - h * u + h * v };
        for (int side = 0; side < 2; ++side)
        {
            const auto first = static_cast<std::uint32_t>(mesh.positions.size());
            const Vector3 n = side == 0 ? normal : Vector3(-normal);
            for (const Vector3 &c : corners)
            {
                mesh.positions.push_back(c);
                mesh.normals.push_back(n);
            }
            if (side == 0)
            {
                mesh.triangles.push_back({ first, first + 1, first + 2 });
                mesh.triangles.push_back({ first, first + 2, first + 3 });
            }
            else
            {
                mesh.triangles.push_back({ first, first + 2, first + 1 });
                mesh.triangles.push_back({ first, first + 3, first + 2 });
            }
        }
    }

    std::vector<std::uint8_t> sphereImpostorTexture(int size)
    {
        std::vector<std::uint8_t> texels(static_cast<std::size_t>(4 * size * size));
        for (int row = 0; row < size; ++row)
        {
            for (int column = 0; column < size; ++column)
            {
                // The texel's centre in the unit disc.
                const double x = (column + 0.5) / size * 2.0 - 1.0;
                const double y = (row + 0.5) / size * 2.0 - 1.0;
                const double r2 = x * x + y * y;
                std::uint8_t *t = &texels[static_cast<std::size_t>(4 * (row * size + column))];
                if (r2 > 1.0)
                {
                    t[0] = t[1] = t[2] = t[3] = 0;
                    continue;
                }
                const double shade = 0.3 + 0.7 * std::sqrt(1.0 - r2);
                t[0] = t[1] = t[2] = static_cast<std::uint8_t>(std::lround(255.0 * shade));
                t[3] = 255;
            }
        }
        return texels;
    }

    Ray defaultFocusRay()
    {
        return { Vector3::Zero(), Vector3(0.0, 0.0, -1.0) };
    }
}  // namespace gafro_rviz_plugins
