#include <gafro/urdf.hpp>
#include <gafro_ros/robot_description.hpp>
#include <ros/package.h>

namespace gafro_ros
{
    std::optional<std::string> resolvePackageUri(const std::string &uri)
    {
        const std::string package_scheme = "package://", file_scheme = "file://";
        if (uri.rfind(file_scheme, 0) == 0)
        {
            return uri.substr(file_scheme.size());
        }
        if (uri.rfind(package_scheme, 0) != 0)
        {
            return uri;
        }
        const std::string rest = uri.substr(package_scheme.size());
        const std::size_t slash = rest.find('/');
        const std::string package = rest.substr(0, slash);
        const std::string path = ros::package::getPath(package);
        if (package.empty() || path.empty())
        {
            return std::nullopt;
        }
        return slash == std::string::npos ? path : path + rest.substr(slash);
    }

    std::string resolvePackageUris(const std::string &urdf, std::vector<std::string> *unresolved)
    {
        const std::string attribute = "filename=\"package://";
        std::string out;
        out.reserve(urdf.size());
        std::size_t at = 0;
        while (true)
        {
            const std::size_t found = urdf.find(attribute, at);
            if (found == std::string::npos)
            {
                break;
            }
            const std::size_t begin = found + std::string("filename=\"").size();
            const std::size_t end = urdf.find('"', begin);
            if (end == std::string::npos)
            {
                break;  // not well formed; the loader reports it
            }
            const std::string uri = urdf.substr(begin, end - begin);
            const std::optional<std::string> path = resolvePackageUri(uri);
            if (!path && unresolved != nullptr)
            {
                unresolved->push_back(uri);
            }
            out.append(urdf, at, begin - at);
            out += path ? *path : uri;
            at = end;
        }
        out.append(urdf, at, std::string::npos);
        return out;
    }

    gafro::System<double> loadSystemFromParameter(const ros::NodeHandle &node, const std::string &parameter, std::vector<std::string> *unresolved)
    {
        const std::string name = node.resolveName(parameter);
        std::string urdf;
        if (!node.hasParam(parameter))
        {
            throw gafro::RobotFileError("parameter " + name + ": not set (expected the robot's URDF text)");
        }
        if (!node.getParam(parameter, urdf))
        {
            throw gafro::RobotFileError("parameter " + name + ": not a string (expected the robot's URDF text)");
        }
        return gafro::loadSystemFromUrdfString<double>(resolvePackageUris(urdf, unresolved), "parameter " + name);
    }

}  // namespace gafro_ros
