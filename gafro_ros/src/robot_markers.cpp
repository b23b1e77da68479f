#include <algorithm>
#include <cmath>
#include <cstdint>
#include <gafro/gafro.hpp>
#include <gafro/robot/System.hxx>
#include <gafro_ros/conversions.hpp>
#include <gafro_ros/robot_markers.hpp>
#include <utility>

namespace gafro_ros
{
    std_msgs::ColorRGBA colour(double r, double g, double b, double a)
    {
        std_msgs::ColorRGBA c;
        c.r = static_cast<float>(r);
        c.g = static_cast<float>(g);
        c.b = static_cast<float>(b);
        c.a = static_cast<float>(a);
        return c;
    }

    namespace
    {
        /// The values of a visual's parameter `key` when it has `count` of them, else nullptr.
        const std::vector<double> *values(const gafro::LinkVisual<double> &visual, const char *key, std::size_t count)
        {
            const auto found = visual.parameters.find(key);
            return found != visual.parameters.end() && found->second.size() == count ? &found->second : nullptr;
        }

        geometry_msgs::Vector3 vector3(double x, double y, double z)
        {
            geometry_msgs::Vector3 v;
            v.x = x;
            v.y = y;
            v.z = z;
            return v;
        }

        /// What rviz loads a mesh from: a file path (robot_description's package:// URIs resolved by the loader) as a
        /// file:// URI, a URI as it is.
        std::string meshResource(const std::string &filename)
        {
            return !filename.empty() && filename.front() == '/' ? "file://" + filename : filename;
        }

    }  // namespace

    std::optional<visualization_msgs::Marker> visualMarker(const gafro::LinkVisual<double> &visual, const gafro::Motor<double> &pose,
                                                           const std_msgs::ColorRGBA &color)
    {
        using visualization_msgs::Marker;
        Marker marker;
        marker.action = Marker::ADD;
        marker.pose = toMsg(pose);
        marker.color = color;
        if (visual.type == "box")
        {
            const std::vector<double> *size = values(visual, "size", 3);
            if (size == nullptr)
            {
                return std::nullopt;
            }
            marker.type = Marker::CUBE;
            marker.scale = vector3((*size)[0], (*size)[1], (*size)[2]);
        }
        else if (visual.type == "cylinder" || visual.type == "sphere")
        {
            const std::vector<double> *radius = values(visual, "radius", 1);
            const std::vector<double> *length = values(visual, "length", 1);
            const bool cylinder = visual.type == "cylinder";
            if (radius == nullptr || (cylinder && length == nullptr))
            {
                return std::nullopt;
            }
            const double diameter = 2.0 * radius->front();
            // URDF's cylinders are along their z, as rviz's are.
            marker.type = cylinder ? Marker::CYLINDER : Marker::SPHERE;
            marker.scale = vector3(diameter, diameter, cylinder ? length->front() : diameter);
        }
        else if (visual.type == "mesh" && !visual.filename.empty())
        {
            const std::vector<double> *scale = values(visual, "scale", 3);
            marker.type = Marker::MESH_RESOURCE;
            marker.mesh_resource = meshResource(visual.filename);
            marker.mesh_use_embedded_materials = false;
            marker.scale = scale != nullptr ? vector3((*scale)[0], (*scale)[1], (*scale)[2]) : vector3(1, 1, 1);
        }
        else
        {
            return std::nullopt;
        }
        return marker;
    }

    visualization_msgs::MarkerArray robotPoseMarkers(const gafro::System<double> &robot, const Eigen::VectorXd &q, const std::string &ns,
                                                     const std_msgs::ColorRGBA &color)
    {
        const std::vector<gafro::Motor<double>> poses = robot.computeLinkMotors(q);
        const std::vector<gafro::Link<double>> &links = robot.getLinks();
        visualization_msgs::MarkerArray markers;
        for (std::size_t i = 0; i < links.size() && i < poses.size(); ++i)
        {
            for (const gafro::LinkVisual<double> &visual : links[i].getVisuals())
            {
                std::optional<visualization_msgs::Marker> marker = visualMarker(visual, gafro::Motor<double>(poses[i] * visual.origin), color);
                if (!marker)
                {
                    continue;
                }
                marker->header.frame_id = robot.getRootLink();
                marker->ns = ns;
                marker->id = static_cast<std::int32_t>(markers.markers.size());
                markers.markers.push_back(std::move(*marker));
            }
        }
        return markers;
    }

    std::vector<Eigen::Index> evenlySpacedColumns(Eigen::Index columns, int count)
    {
        std::vector<Eigen::Index> chosen;
        if (columns <= 0 || count <= 0)
        {
            return chosen;
        }
        const Eigen::Index n = std::min<Eigen::Index>(columns, count);
        if (n == 1)
        {
            chosen.push_back(columns - 1);
            return chosen;
        }
        // A step of (columns - 1) / (n - 1) >= 1: the rounded columns are distinct, 0 and columns - 1 among them.
        const double step = static_cast<double>(columns - 1) / static_cast<double>(n - 1);
        for (Eigen::Index k = 0; k < n; ++k)
        {
            chosen.push_back(std::min<Eigen::Index>(columns - 1, static_cast<Eigen::Index>(std::llround(static_cast<double>(k) * step))));
        }
        return chosen;
    }

    std_msgs::ColorRGBA ghostColour(double t)
    {
        t = t >= 0 ? std::min(t, 1.0) : 0.0;
        const auto mix = [t](double start, double end) { return start + t * (end - start); };
        return colour(mix(0.55, 1.0), mix(0.68, 0.5), mix(0.92, 0.05), mix(0.4, 0.6));
    }

    visualization_msgs::MarkerArray ghostMarkers(const gafro::System<double> &robot, const Eigen::MatrixXd &configurations)
    {
        visualization_msgs::MarkerArray ghosts;
        visualization_msgs::Marker clear;
        clear.header.frame_id = robot.getRootLink();
        clear.action = visualization_msgs::Marker::DELETEALL;
        clear.pose.orientation.w = 1;
        ghosts.markers.push_back(clear);
        const Eigen::Index count = configurations.cols();
        for (Eigen::Index k = 0; k < count; ++k)
        {
            const double t = count > 1 ? static_cast<double>(k) / static_cast<double>(count - 1) : 1.0;
            const Eigen::VectorXd q = configurations.col(k);
            const visualization_msgs::MarkerArray pose = robotPoseMarkers(robot, q, "pose_" + std::to_string(k), ghostColour(t));
            ghosts.markers.insert(ghosts.markers.end(), pose.markers.begin(), pose.markers.end());
        }
        return ghosts;
    }

}  // namespace gafro_ros
