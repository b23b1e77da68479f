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

    namespace
    {
        /// Text for an XML attribute value.
        std::string escaped(const std::string &text)
        {
            std::string out;
            for (char c : text)
            {
                switch (c)
                {
                    case '&':
                        out += "&amp;";
                        break;
                    case '"':
                        out += "&quot;";
                        break;
                    case '\'':
                        out += "&apos;";
                        break;
                    case '<':
                        out += "&lt;";
                        break;
                    default:
                        out += c;
                }
            }
            return out;
        }
    }  // namespace

    std::string resolvePackageUris(const std::string &urdf, std::vector<std::string> *unresolved)
    {
        // filename="package://..." or filename='package://...' (URIs need no unescaping: they hold no & or quotes).
        std::string out;
        out.reserve(urdf.size());
        std::size_t at = 0;
        while (true)
        {
            const std::size_t found = urdf.find("filename=", at);
            if (found == std::string::npos || found + 10 > urdf.size())
            {
                break;
            }
            const char quote = urdf[found + 9];
            const std::size_t begin = found + 10;
            const std::size_t end = quote == '"' || quote == '\'' ? urdf.find(quote, begin) : std::string::npos;
            if (end == std::string::npos)
            {
                out.append(urdf, at, begin - at);
                at = begin;
                continue;  // not an attribute value; the loader reports malformed XML
            }
            const std::string uri = urdf.substr(begin, end - begin);
            std::optional<std::string> path;
            if (uri.rfind("package://", 0) == 0)
            {
                path = resolvePackageUri(uri);
                if (!path && unresolved != nullptr)
                {
                    unresolved->push_back(uri);
                }
            }
            out.append(urdf, at, begin - at);
            out += path ? escaped(*path) : uri;
            at = end;
        }
        out.append(urdf, at, std::string::npos);
        return out;
    }

    gafro::System<double> loadSystemFromParameter(const ros::NodeHandle &node, const std::string &parameter, std::vector<std::string> *unresolved,
                                                  const gafro::RobotFileOptions &options)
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
        return gafro::loadSystemFromUrdfString<double>(resolvePackageUris(urdf, unresolved), "parameter " + name, options);
    }

}  // namespace gafro_ros
