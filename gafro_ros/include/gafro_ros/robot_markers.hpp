// A robot drawn as rviz markers: the visual shapes of its links at a configuration, and a motion as several robot poses
// ("ghosts") fading from its start to its end.
#pragma once

#include <Eigen/Core>
#include <gafro/robot/System.hpp>
#include <optional>
#include <std_msgs/ColorRGBA.h>
#include <string>
#include <vector>
#include <visualization_msgs/Marker.h>
#include <visualization_msgs/MarkerArray.h>

namespace gafro_ros
{
    /// A marker's colour, each component in [0, 1].
    std_msgs::ColorRGBA colour(double r, double g, double b, double a);

    /// The marker of a link's visual shape whose frame is at `pose` in the marker's frame: a box as a CUBE (scale: its
    /// size), a cylinder as a CYLINDER (2 r, 2 r, its length: both along their z), a sphere as a SPHERE (2 r), a mesh as
    /// a MESH_RESOURCE (its filename, an absolute path as a file:// URI; its scale, default 1; its own materials not
    /// used), of colour `color`. Type, action ADD, pose, scale, colour and mesh only: the header, namespace and id are
    /// the caller's. None for another type, or a shape without its sizes.
    std::optional<visualization_msgs::Marker> visualMarker(const gafro::LinkVisual<double> &visual, const gafro::Motor<double> &pose,
                                                           const std_msgs::ColorRGBA &color);

    /// The robot's visual shapes at its joint vector q (the independent joints in getJointNames() order, those off a
    /// chain too: see wholeRobotConfiguration), one marker per visual, in the order of getLinks() and of each link's
    /// getVisuals(): frame the root link, stamp 0 (rviz's latest transform), namespace `ns`, ids 0, 1, ... Each is
    /// the link's pose (computeLinkMotors) composed with its visual's origin. Throws what computeLinkMotors throws (a q
    /// of another size than getDoF()).
    visualization_msgs::MarkerArray robotPoseMarkers(const gafro::System<double> &robot, const Eigen::VectorXd &q, const std::string &ns,
                                                     const std_msgs::ColorRGBA &color);

    /// `count` columns of a motion of `columns` points evenly spaced, in order: the first, the last and the nearest
    /// between; every column once when there are no more than `count`; none for a count <= 0 or no columns; the last
    /// for a count of 1.
    std::vector<Eigen::Index> evenlySpacedColumns(Eigen::Index columns, int count);

    /// The colour of a ghost at `t` along a motion (clamped into [0, 1]): light grey-blue, alpha 0.4, at the start
    /// (t = 0), a stronger orange, alpha 0.6, at the end (t = 1), linearly between.
    std_msgs::ColorRGBA ghostColour(double t);

    /// A motion drawn as ghosts: a DELETEALL marker first (the ghosts of an earlier motion disappear), then
    /// robotPoseMarkers of each column k of `configurations` (the robot's joint vectors, getDoF() x count) in namespace
    /// "pose_<k>", coloured ghostColour(k / (count - 1)) (a single pose: the end's colour).
    visualization_msgs::MarkerArray ghostMarkers(const gafro::System<double> &robot, const Eigen::MatrixXd &configurations);

}  // namespace gafro_ros
