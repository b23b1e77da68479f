#pragma once

#include <cmath>
#include <gafro/robot/System.hxx>
#include <gafro/robot/SystemLoader.hpp>
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>
#include <yaml-cpp/yaml.h>

#ifndef GAFRO_ROBOT_DIRECTORY
#define GAFRO_ROBOT_DIRECTORY ""
#endif

namespace gafro
{
    inline std::string robotDirectory()
    {
        namespace fs = std::filesystem;
        // Where the shipped robots are, in order: the environment's choice; the directory the CMake target
        // names (the source tree when built, the install prefix when installed, wherever it was moved to);
        // beside this header, as <prefix>/include/gafro/robot/ relates to <prefix>/share/gafro/robots when
        // installed and to gafro/robots in the source tree (what a build with pkg-config or -I finds).
        std::vector<std::string> tried;
        auto holds_robots = [&tried](const fs::path &directory) {
            std::error_code error;
            tried.push_back(directory.string());
            return fs::is_regular_file(directory / "panda.yaml", error);
        };
        if (const char *environment = std::getenv("GAFRO_ROBOT_DIRECTORY"); environment && *environment)
        {
            if (holds_robots(environment))
            {
                return environment;
            }
            throw RobotFileError(std::string("GAFRO_ROBOT_DIRECTORY is '") + environment +
                                 "': expected a directory holding gafro's robot files (panda.yaml, ur5.yaml)");
        }
        if (const std::string configured = GAFRO_ROBOT_DIRECTORY; !configured.empty() && holds_robots(configured))
        {
            return configured;
        }
        const fs::path header = fs::path(__FILE__).parent_path();
        for (const fs::path candidate : { header / ".." / ".." / ".." / "share" / "gafro" / "robots", header / ".." / ".." / ".." / "robots" })
        {
            if (holds_robots(candidate))
            {
                return candidate.lexically_normal().string();
            }
        }
        std::string list;
        for (const std::string &t : tried)
        {
            list += (list.empty() ? "" : ", ") + t;
        }
        throw RobotFileError("gafro's robot files (panda.yaml, ur5.yaml) were not found; tried: " + list +
                             ". Set the environment variable GAFRO_ROBOT_DIRECTORY to the directory that holds them "
                             "(<prefix>/share/gafro/robots of an installed gafro)");
    }

    namespace detail
    {
        class RobotFileReader
        {
          public:
            explicit RobotFileReader(std::string source) : source_(std::move(source))
            {}

            [[noreturn]] void fail(const YAML::Node &node, const std::string &message) const
            {
                const YAML::Mark mark = node.Mark();
                const std::string line = mark.line >= 0 ? ":" + std::to_string(mark.line + 1) : "";
                throw RobotFileError(source_ + line + ": " + message);
            }

            [[noreturn]] void failAt(int line, const std::string &message) const
            {
                throw RobotFileError(source_ + (line > 0 ? ":" + std::to_string(line) : "") + ": " + message);
            }

            YAML::Node require(const YAML::Node &map, const std::string &key, const std::string &where) const
            {
                if (!map.IsMap())
                {
                    fail(map, where + ": expected a map with the key '" + key + "'");
                }
                const YAML::Node value = map[key];
                if (!value)
                {
                    fail(map, where + ": missing key '" + key + "'");
                }
                return value;
            }

            double number(const YAML::Node &node, const std::string &key) const
            {
                if (!node.IsScalar())
                {
                    fail(node, "key '" + key + "': expected a number");
                }
                double value = 0;
                try
                {
                    value = node.as<double>();
                }
                catch (const YAML::Exception &)
                {
                    fail(node, "key '" + key + "': expected a number, got '" + node.Scalar() + "'");
                }
                if (!std::isfinite(value))
                {
                    fail(node, "key '" + key + "': expected a finite number, got '" + node.Scalar() + "'");
                }
                return value;
            }

            template <int n>
            Eigen::Matrix<double, n, 1> numbers(const YAML::Node &node, const std::string &key) const
            {
                if (!node.IsSequence() || node.size() != n)
                {
                    fail(node, "key '" + key + "': expected a list of " + std::to_string(n) + " numbers");
                }
                Eigen::Matrix<double, n, 1> v;
                for (int k = 0; k < n; ++k)
                {
                    v(k) = number(node[k], key);
                }
                return v;
            }

            std::string text(const YAML::Node &node, const std::string &key) const
            {
                if (!node.IsScalar() || node.Scalar().empty())
                {
                    fail(node, "key '" + key + "': expected a name");
                }
                return node.Scalar();
            }

            template <class T>
            Motor<T> origin(const YAML::Node &parent, const std::string &where) const
            {
                const YAML::Node o = parent["origin"];
                if (!o)
                {
                    return Motor<T>();
                }
                if (!o.IsMap())
                {
                    fail(o, where + ": key 'origin': expected a map with 'xyz' and 'rpy'");
                }
                const Eigen::Vector3d xyz = o["xyz"] ? numbers<3>(o["xyz"], "xyz") : Eigen::Vector3d::Zero();
                const Eigen::Vector3d rpy = o["rpy"] ? numbers<3>(o["rpy"], "rpy") : Eigen::Vector3d::Zero();
                // URDF: R = Rz(yaw) Ry(pitch) Rx(roll).
                const Eigen::Quaterniond q = Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                                             Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                                             Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX());
                const Eigen::Quaternion<T> qt(T(q.w()), T(q.x()), T(q.y()), T(q.z()));
                return Motor<T>(Translator<T>(Eigen::Matrix<T, 3, 1>(T(xyz.x()), T(xyz.y()), T(xyz.z()))), Rotor<T>(qt));
            }

            const std::string &source() const
            {
                return source_;
            }

          private:
            std::string source_;
        };

        /// One visual shape: `type` and its parameters (box: size [x, y, z]; cylinder: radius, length;
        /// sphere: radius; mesh: filename, optional scale [x, y, z]), each a number or a list of numbers.
        template <class T>
        LinkVisual<T> readVisual(const YAML::Node &visual, const RobotFileReader &r, const std::string &where)
        {
            if (!visual.IsMap())
            {
                r.fail(visual, where + " visual: expected a map with 'type' (or a list of such maps)");
            }
            LinkVisual<T> v;
            const YAML::Node type = r.require(visual, "type", where + " visual");
            v.type = r.text(type, "type");
            v.origin = r.origin<T>(visual, where + " visual");
            // Expected parameters per type: name and count of numbers (0: a file name).
            static const std::map<std::string, std::vector<std::pair<std::string, int>>> expected = {
                { "box", { { "size", 3 } } },
                { "cylinder", { { "radius", 1 }, { "length", 1 } } },
                { "sphere", { { "radius", 1 } } },
                { "mesh", { { "filename", 0 }, { "scale", 3 } } },
            };
            const auto kind = expected.find(v.type);
            if (kind == expected.end())
            {
                r.fail(type, where + " visual: key 'type': unknown type '" + v.type + "' (expected box, cylinder, sphere or mesh)");
            }
            for (const auto &entry : visual)
            {
                const std::string key = entry.first.Scalar();
                if (key == "type" || key == "origin")
                {
                    continue;
                }
                const auto parameter = std::find_if(kind->second.begin(), kind->second.end(), [&](const auto &p) { return p.first == key; });
                if (parameter == kind->second.end())
                {
                    std::string names;
                    for (const auto &p : kind->second)
                    {
                        names += (names.empty() ? "'" : ", '") + p.first + "'";
                    }
                    r.fail(entry.first, where + " visual: unknown key '" + key + "' for a " + v.type + " (expected type, origin, " + names + ")");
                }
                if (parameter->second == 0)
                {
                    v.filename = r.text(entry.second, key);
                    continue;
                }
                std::vector<T> values;
                if (parameter->second == 1)
                {
                    values.push_back(T(r.number(entry.second, key)));
                }
                else
                {
                    const Eigen::Vector3d x = r.numbers<3>(entry.second, key);
                    values = { T(x.x()), T(x.y()), T(x.z()) };
                }
                v.parameters[key] = values;
            }
            for (const auto &[key, count] : kind->second)
            {
                if (key != "scale" && (count == 0 ? v.filename.empty() : v.parameters.count(key) == 0))
                {
                    r.fail(visual, where + " visual: missing key '" + key + "' (a " + v.type + " needs it)");
                }
            }
            return v;
        }

        template <class T>
        System<T> readSystem(const YAML::Node &root, const RobotFileReader &r)
        {
            if (!root.IsMap())
            {
                r.fail(root, "expected a map with the keys 'links' and 'joints'");
            }
            System<T> system(root["name"] ? r.text(root["name"], "name") : std::string("robot"));
            const YAML::Node links = r.require(root, "links", "robot file");
            if (!links.IsSequence())
            {
                r.fail(links, "key 'links': expected a list of links");
            }
            std::map<std::string, int> lines;
            for (const YAML::Node &l : links)
            {
                const std::string name = r.text(r.require(l, "name", "link"), "name");
                const std::string where = "link '" + name + "'";
                Link<T> link(name);
                if (const YAML::Node inertial = l["inertial"])
                {
                    const double mass = r.number(r.require(inertial, "mass", where + " inertial"), "mass");
                    const Eigen::Matrix<double, 6, 1> i = r.numbers<6>(r.require(inertial, "inertia", where + " inertial"), "inertia");
                    Eigen::Matrix<T, 3, 3> tensor;
                    tensor << T(i(0)), T(i(1)), T(i(2)), T(i(1)), T(i(3)), T(i(4)), T(i(2)), T(i(4)), T(i(5));
                    const Motor<T> frame = r.origin<T>(inertial, where + " inertial");
                    const Inertia<T> local(T(mass), Eigen::Matrix<T, 3, 1>::Zero(), tensor);
                    link.setInertia(local.transformed(frame));
                }
                if (const YAML::Node visual = l["visual"])
                {
                    if (visual.IsSequence())
                    {
                        for (const YAML::Node &v : visual)
                        {
                            link.addVisual(readVisual<T>(v, r, where));
                        }
                    }
                    else
                    {
                        link.addVisual(readVisual<T>(visual, r, where));
                    }
                }
                if (system.hasLink(name))
                {
                    r.fail(l, "link '" + name + "' is defined twice");
                }
                system.addLink(link);
            }
            const YAML::Node joints = r.require(root, "joints", "robot file");
            if (!joints.IsSequence())
            {
                r.fail(joints, "key 'joints': expected a list of joints");
            }
            for (const YAML::Node &j : joints)
            {
                const std::string name = r.text(r.require(j, "name", "joint"), "name");
                const std::string where = "joint '" + name + "'";
                const YAML::Node type_node = r.require(j, "type", where);
                const std::string type = r.text(type_node, "type");
                JointType t;
                if (type == "fixed")
                {
                    t = JointType::fixed;
                }
                else if (type == "revolute")
                {
                    t = JointType::revolute;
                }
                else if (type == "continuous")
                {
                    t = JointType::continuous;
                }
                else if (type == "prismatic")
                {
                    t = JointType::prismatic;
                }
                else
                {
                    r.fail(type_node, where + ": key 'type': unknown joint type '" + type + "' (expected fixed, revolute, continuous or prismatic)");
                }
                Joint<T> joint(name, t);
                joint.setParentLink(r.text(r.require(j, "parent", where), "parent"));
                joint.setChildLink(r.text(r.require(j, "child", where), "child"));
                joint.setFrame(r.origin<T>(j, where));
                if (joint.isMoving())
                {
                    const Eigen::Vector3d axis = r.numbers<3>(r.require(j, "axis", where), "axis");
                    joint.setAxis(Eigen::Matrix<T, 3, 1>(T(axis.x()), T(axis.y()), T(axis.z())));
                    JointLimits<T> limits;
                    if (const YAML::Node l = j["limits"])
                    {
                        for (const char *key : { "lower", "upper", "velocity", "effort" })
                        {
                            if (l[key])
                            {
                                const T value = T(r.number(l[key], key));
                                std::string k(key);
                                (k == "lower" ? limits.lower : k == "upper" ? limits.upper : k == "velocity" ? limits.velocity : limits.effort) = value;
                            }
                        }
                    }
                    else if (t == JointType::revolute || t == JointType::prismatic)
                    {
                        r.fail(j, where + ": missing key 'limits' (a " + type + " joint needs lower and upper limits)");
                    }
                    joint.setLimits(limits);
                }
                if (system.hasJoint(name))
                {
                    r.fail(j, "joint '" + name + "' is defined twice");
                }
                lines[name] = j.Mark().line + 1;
                system.addJoint(joint);
            }
            try
            {
                system.finalize();
            }
            catch (const std::invalid_argument &e)
            {
                // Name the line of the joint the message is about, when it is one.
                const std::string message = e.what();
                int line = 0;
                for (const auto &[name, l] : lines)
                {
                    if (message.find("joint '" + name + "'") != std::string::npos)
                    {
                        line = l;
                        break;
                    }
                }
                r.failAt(line, message);
            }
            return system;
        }
    }  // namespace detail

    template <class T>
    System<T> loadSystemFromString(const std::string &yaml, const std::string &source)
    {
        const detail::RobotFileReader reader(source);
        YAML::Node root;
        try
        {
            root = YAML::Load(yaml);
        }
        catch (const YAML::ParserException &e)
        {
            throw RobotFileError(source + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
        }
        return detail::readSystem<T>(root, reader);
    }

    template <class T>
    System<T> loadSystem(const std::string &path)
    {
        std::ifstream file(path);
        if (!file)
        {
            throw RobotFileError(path + ": cannot open the robot file");
        }
        std::stringstream content;
        content << file.rdbuf();
        return loadSystemFromString<T>(content.str(), path);
    }

}  // namespace gafro
