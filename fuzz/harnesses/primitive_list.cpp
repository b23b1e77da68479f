// libFuzzer harness: the primitive publisher's list as YAML text (primitiveListFromYaml, then parsePrimitiveList).
// The contract: a list that is read gives entries of exactly one primitive each, with a frame and a topic; a
// refusal is std::invalid_argument naming the parameter.
#include "contract.hpp"

#include <gafro_ros/primitive_publisher.hpp>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const std::string text(reinterpret_cast<const char *>(data), size);
    try
    {
        const std::vector<gafro_ros::ListedPrimitive> entries =
          gafro_ros::parsePrimitiveList(gafro_ros::primitiveListFromYaml(text, "~primitives"), "world", "~primitives");
        for (const gafro_ros::ListedPrimitive &e : entries)
        {
            const gafro_msgs::Primitives &p = e.primitive;
            const std::size_t count =
              p.points.size() + p.point_pairs.size() + p.lines.size() + p.circles.size() + p.planes.size() + p.spheres.size() + p.multivectors.size();
            gafro_fuzz::require(count == 1, "an entry holds exactly one primitive");
            gafro_fuzz::require(!e.frame.empty() && !e.topic.empty(), "an entry has a frame and a topic");
        }
    }
    catch (const std::invalid_argument &e)
    {
        gafro_fuzz::require(gafro_fuzz::startsWith(e.what(), "~primitives"), std::string("a refusal names the parameter: ") + e.what());
    }
    return 0;
}
