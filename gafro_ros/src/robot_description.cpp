#include <gafro/urdf.hpp>
#include <gafro_ros/robot_description.hpp>
#include <mutex>
#include <ros/package.h>
#include <set>

namespace gafro_ros
{
    namespace
    {
        /// Whether rospack lists `package` (the list is read once per process).
        bool isInstalledPackage(const std::string &package)
        {
            static std::mutex mutex;
            static std::set<std::string> packages;
            static bool read = false;
            const std::lock_guard<std::mutex> lock(mutex);
            if (!read)
            {
                std::vector<std::string> all;
                ros::package::getAll(all);
                packages = std::set<std::string>(all.begin(), all.end());
                read = true;
            }
            return packages.count(package) > 0;
        }
    }  // namespace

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
        // rospack prints an error line for every package it does not find: ask only for packages it lists.
        if (package.empty() || !isInstalledPackage(package))
        {
            return std::nullopt;
        }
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
