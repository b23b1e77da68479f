// Publishing primitives listed in a parameter, at a rate.
#pragma once

#include <gafro_msgs/PrimitivesStamped.h>
#include <map>
#include <ros/ros.h>
#include <string>
#include <vector>
#include <xmlrpcpp/XmlRpcValue.h>

namespace gafro_ros
{
    /// One entry of the list: a single primitive in a frame, published on its own topic.
    struct ListedPrimitive
    {
        std::string frame;
        std::string topic;
        gafro_msgs::Primitives primitive;  // exactly one entry
    };

    /// Reads a list like
    ///   - {type: sphere, frame: world, center: [0.5, 0, 0.4], radius: 0.1}
    ///   - {type: line, point: [0, 0, 0.3], direction: [1, 0, 0], topic: edge}
    /// Types and their fields: point (position), point_pair (first, second), line (point, direction),
    /// circle (center, normal, radius), plane (normal, distance), sphere (center, radius), multivector
    /// (blades, values); `frame` defaults to `default_frame`, `topic` to the type's name. Every entry is
    /// checked as fromMsg checks a message. Throws std::invalid_argument naming the entry and key.
    std::vector<ListedPrimitive> parsePrimitiveList(const XmlRpc::XmlRpcValue &list, const std::string &default_frame,
                                                    const std::string &where = "primitives");

    /// The same list written as YAML text (rosrun passes `_primitives:="[{type: sphere, ...}]"` as a string), as the
    /// parameter server would hold it. Throws std::invalid_argument naming `where` and the line of a YAML error.
    XmlRpc::XmlRpcValue primitiveListFromYaml(const std::string &text, const std::string &where = "primitives");

    /// Parameters: ~primitives (the list, or the list as YAML text), ~frame (default "world"), ~rate (Hz, default 1). Publishes each
    /// entry as its Stamped message on its own topic (latched; two entries on one topic are an error) and,
    /// each period, all entries of a frame together as a PrimitivesStamped on `primitives`.
    class PrimitivePublisher
    {
      public:
        PrimitivePublisher(ros::NodeHandle node, ros::NodeHandle private_node);

        void publish();

      private:
        ros::NodeHandle node_;
        std::vector<ListedPrimitive> entries_;
        std::map<std::string, ros::Publisher> publishers_;
        ros::Publisher scene_publisher_;
        ros::Timer timer_;
    };

}  // namespace gafro_ros
