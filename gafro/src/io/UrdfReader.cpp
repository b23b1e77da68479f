// The URDF reader of gafro::io (urdfdom and tinyxml2): the description's elements with their lines, then the
// system urdfdom reads, checked as the YAML reader checks.
#include "RobotFileReader.hpp"

#include <algorithm>
#include <cmath>
#include <console_bridge/console.h>
#include <fstream>
#include <gafro/robot/System.hxx>
#include <gafro/robot/UrdfLoader.hpp>
#include <map>
#include <mutex>
#include <sstream>
#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>
#include <vector>

namespace gafro
{
    namespace detail
    {
        /// Collects what urdfdom reports through console_bridge while it parses, instead of printing it.
        class UrdfMessageCollector : public console_bridge::OutputHandler
        {
          public:
            /// console_bridge's handler is one per process: one collector at a time.
            UrdfMessageCollector() : lock_(mutex())
            {
                console_bridge::useOutputHandler(this);
            }
            ~UrdfMessageCollector() override
            {
                console_bridge::restorePreviousOutputHandler();
            }
            UrdfMessageCollector(const UrdfMessageCollector &) = delete;
            UrdfMessageCollector &operator=(const UrdfMessageCollector &) = delete;

            void log(const std::string &text, console_bridge::LogLevel level, const char *, int) override
            {
                if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR)
                {
                    errors_ += (errors_.empty() ? "" : "; ") + text;
                }
            }
            const std::string &errors() const
            {
                return errors_;
            }

          private:
            static std::mutex &mutex()
            {
                static std::mutex m;
                return m;
            }
            std::lock_guard<std::mutex> lock_;
            std::string errors_;
        };

        /// The elements of a URDF document in document order, with their lines, read with tinyxml2 before
        /// urdfdom sees the text: urdfdom neither reports lines nor keeps the order of links and joints.
        struct UrdfOutline
        {
            int robot_line = 1;
            std::vector<std::pair<std::string, int>> links, joints;
            std::map<std::string, int> line;  // "link 'x'", "joint 'x'", and their parts "joint 'x'/limit", "link 'x'/inertial/mass" -> line

            /// The line of `element` ("joint 'x'") or of its part `path` ("limit", "inertial/mass") when the
            /// document has it, else of the element, else of <robot>.
            int lineOf(const std::string &element, const std::string &path = "") const
            {
                if (const auto part = line.find(element + "/" + path); !path.empty() && part != line.end())
                {
                    return part->second;
                }
                const auto whole = line.find(element);
                return whole != line.end() ? whole->second : robot_line;
            }
        };

        [[noreturn]] inline void failUrdf(const std::string &source, int line, const std::string &message)
        {
            throw RobotFileError(source + ":" + std::to_string(std::max(line, 1)) + ": " + message);
        }

        inline UrdfOutline outlineUrdf(const std::string &xml, const std::string &source)
        {
            tinyxml2::XMLDocument document;
            if (document.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS)
            {
                failUrdf(source, document.ErrorLineNum(), std::string("not well-formed XML: ") + document.ErrorStr());
            }
            const tinyxml2::XMLElement *robot = document.RootElement();
            if (robot == nullptr || std::string(robot->Name()) != "robot")
            {
                failUrdf(source, robot ? robot->GetLineNum() : 0,
                         std::string("expected the root element <robot>, got <") + (robot ? robot->Name() : "") + ">");
            }
            UrdfOutline outline;
            outline.robot_line = robot->GetLineNum();
            // Unexpanded xacro: elements or attributes in the xacro namespace, or ${...} expressions.
            std::vector<const tinyxml2::XMLElement *> stack = { robot };
            while (!stack.empty())
            {
                const tinyxml2::XMLElement *e = stack.back();
                stack.pop_back();
                const std::string name = e->Name();
                bool xacro = name.rfind("xacro:", 0) == 0;
                for (const tinyxml2::XMLAttribute *a = e->FirstAttribute(); a != nullptr && !xacro; a = a->Next())
                {
                    const std::string value = a->Value();
                    xacro = value.find("${") != std::string::npos || value.find("$(") != std::string::npos ||
                            std::string(a->Name()).rfind("xacro:", 0) == 0;
                }
                if (xacro)
                {
                    failUrdf(source, e->GetLineNum(),
                             "<" + name + "> is xacro, not URDF: expand the file first (xacro robot.urdf.xacro > robot.urdf)");
                }
                for (const tinyxml2::XMLElement *c = e->LastChildElement(); c != nullptr; c = c->PreviousSiblingElement())
                {
                    stack.push_back(c);
                }
            }
            for (const tinyxml2::XMLElement *e = robot->FirstChildElement(); e != nullptr; e = e->NextSiblingElement())
            {
                const std::string kind = e->Name();
                if (kind != "link" && kind != "joint")
                {
                    continue;
                }
                const char *name = e->Attribute("name");
                if (name == nullptr || std::string(name).empty())
                {
                    failUrdf(source, e->GetLineNum(), "<" + kind + "> without a name");
                }
                const std::string key = kind + " '" + name + "'";
                if (outline.line.count(key) != 0)
                {
                    failUrdf(source, e->GetLineNum(), key + " is defined twice (first at line " + std::to_string(outline.line[key]) + ")");
                }
                outline.line[key] = e->GetLineNum();
                (kind == "link" ? outline.links : outline.joints).emplace_back(name, e->GetLineNum());
                // The lines of the parts that values are read from (the first of each, as urdfdom reads it;
                // visuals numbered from 1 in order).
                int visual = 0;
                for (const tinyxml2::XMLElement *c = e->FirstChildElement(); c != nullptr; c = c->NextSiblingElement())
                {
                    const std::string part = std::string(c->Name()) == "visual" ? "visual" + std::to_string(++visual) : c->Name();
                    outline.line.emplace(key + "/" + part, c->GetLineNum());
                    for (const tinyxml2::XMLElement *g = c->FirstChildElement(); g != nullptr; g = g->NextSiblingElement())
                    {
                        outline.line.emplace(key + "/" + part + "/" + g->Name(), g->GetLineNum());
                    }
                }
                if (kind == "joint")
                {
                    const char *type = e->Attribute("type");
                    const std::string t = type ? type : "";
                    if (t == "floating" || t == "planar")
                    {
                        failUrdf(source, e->GetLineNum(),
                                 key + ": " + t + " joints are not supported (gafro models fixed, revolute, continuous and prismatic joints)");
                    }
                }
            }
            return outline;
        }

        template <class T>
        Motor<T> motorFromUrdf(const urdf::Pose &pose)
        {
            Eigen::Quaterniond q(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z);
            q.normalize();
            const Eigen::Quaternion<T> qt(T(q.w()), T(q.x()), T(q.y()), T(q.z()));
            return Motor<T>(Translator<T>(Eigen::Matrix<T, 3, 1>(T(pose.position.x), T(pose.position.y), T(pose.position.z))), Rotor<T>(qt));
        }

        template <class T>
        LinkVisual<T> visualFromUrdf(const urdf::Visual &visual)
        {
            LinkVisual<T> v;
            v.origin = motorFromUrdf<T>(visual.origin);
            const urdf::Geometry &g = *visual.geometry;
            switch (g.type)
            {
                case urdf::Geometry::BOX: {
                    const auto &box = static_cast<const urdf::Box &>(g);
                    v.type = "box";
                    v.parameters["size"] = { T(box.dim.x), T(box.dim.y), T(box.dim.z) };
                    break;
                }
                case urdf::Geometry::CYLINDER: {
                    const auto &cylinder = static_cast<const urdf::Cylinder &>(g);
                    v.type = "cylinder";
                    v.parameters["radius"] = { T(cylinder.radius) };
                    v.parameters["length"] = { T(cylinder.length) };
                    break;
                }
                case urdf::Geometry::SPHERE: {
                    v.type = "sphere";
                    v.parameters["radius"] = { T(static_cast<const urdf::Sphere &>(g).radius) };
                    break;
                }
                case urdf::Geometry::MESH: {
                    const auto &mesh = static_cast<const urdf::Mesh &>(g);
                    v.type = "mesh";
                    v.filename = mesh.filename;
                    if (mesh.scale.x != 1 || mesh.scale.y != 1 || mesh.scale.z != 1)
                    {
                        v.parameters["scale"] = { T(mesh.scale.x), T(mesh.scale.y), T(mesh.scale.z) };
                    }
                    break;
                }
            }
            return v;
        }
    }  // namespace detail

    template <>
    System<double> loadSystemFromUrdfString<double>(const std::string &xml, const std::string &source, const RobotFileOptions &options)
    {
        using T = double;
        std::vector<std::string> warnings;
        const detail::UrdfOutline outline = detail::outlineUrdf(xml, source);
        urdf::ModelInterfaceSharedPtr model;
        std::string errors;
        {
            detail::UrdfMessageCollector collector;
            try
            {
                model = urdf::parseURDF(xml);
            }
            catch (const std::exception &e)
            {
                model.reset();
                errors = e.what();
            }
            errors = collector.errors() + (errors.empty() || collector.errors().empty() ? "" : "; ") + errors;
        }
        if (!model)
        {
            // urdfdom names elements as "Link [x]" or "joint [x]"; find the line of the first one it names.
            int line = 0;
            for (const auto &[name, l] : outline.joints)
            {
                if (line == 0 && errors.find("[" + name + "]") != std::string::npos)
                {
                    line = l;
                }
            }
            for (const auto &[name, l] : outline.links)
            {
                if (line == 0 && errors.find("[" + name + "]") != std::string::npos)
                {
                    line = l;
                }
            }
            // urdfdom's messages do not name the element for every problem (two roots): then the <robot> line.
            detail::failUrdf(source, line > 0 ? line : outline.robot_line,
                             "not a valid URDF robot: " + (errors.empty() ? std::string("urdfdom rejected it") : errors));
        }

        // The values urdfdom accepts but a robot cannot have (RobotFileLimits), at the line of their element.
        const auto check = [&](double value, const detail::NumberRange &range, const std::string &element, const std::string &path,
                               const std::string &label) {
            if (!std::isfinite(value) || !detail::inRange(value, range))
            {
                detail::failUrdf(source, outline.lineOf(element, path), element + ": " + detail::rangeProblem(label, range, detail::boundText(value)));
            }
        };
        const auto checkPosition = [&](const urdf::Vector3 &p, const std::string &element, const std::string &path, const std::string &label) {
            for (const double x : { p.x, p.y, p.z })
            {
                check(x, detail::coordinateRange(), element, path, label);
            }
        };

        System<T> system(model->getName());
        for (const auto &[name, line] : outline.links)
        {
            const urdf::LinkConstSharedPtr l = model->getLink(name);
            const std::string element = "link '" + name + "'";
            if (!l)
            {
                detail::failUrdf(source, line, element + ": urdfdom reads this name differently (an unescaped '&' or '<' in it?): write the name with "
                                                          "XML escapes (&amp;) or without such characters");
            }
            Link<T> link(name);
            if (l->inertial)
            {
                const urdf::Inertial &i = *l->inertial;
                check(i.mass, detail::massRange(), element, "inertial/mass", "mass");
                for (const double x : { i.ixx, i.ixy, i.ixz, i.iyy, i.iyz, i.izz })
                {
                    check(x, detail::inertiaRange(), element, "inertial/inertia", "inertia");
                }
                checkPosition(i.origin.position, element, "inertial/origin", "inertial origin xyz");
                Eigen::Matrix<T, 3, 3> tensor;
                tensor << T(i.ixx), T(i.ixy), T(i.ixz), T(i.ixy), T(i.iyy), T(i.iyz), T(i.ixz), T(i.iyz), T(i.izz);
                const Inertia<T> local(T(i.mass), Eigen::Matrix<T, 3, 1>::Zero(), tensor);
                const Inertia<T> inertia = local.transformed(detail::motorFromUrdf<T>(i.origin));
                link.setInertia(detail::applyInertiaPolicy(inertia, options.inertia, source + ":" + std::to_string(outline.lineOf(element, "inertial")),
                                                           element, warnings));
            }
            int index = 0;
            for (const urdf::VisualSharedPtr &visual : l->visual_array)
            {
                const std::string part = "visual" + std::to_string(++index);
                if (visual && visual->geometry)
                {
                    checkPosition(visual->origin.position, element, part + "/origin", "visual origin xyz");
                    const LinkVisual<T> v = detail::visualFromUrdf<T>(*visual);
                    for (const auto &[key, values] : v.parameters)
                    {
                        for (const T &x : values)
                        {
                            check(double(valueOf(x)), key == "scale" ? detail::scaleRange() : detail::sizeRange(), element, part + "/geometry",
                                  "visual " + key);
                        }
                    }
                    link.addVisual(v);
                }
            }
            system.addLink(link);
        }
        for (const auto &[name, line] : outline.joints)
        {
            const urdf::JointConstSharedPtr j = model->getJoint(name);
            const std::string where = "joint '" + name + "'";
            if (!j)
            {
                detail::failUrdf(source, line, where + ": urdfdom reads this name differently (an unescaped '&' or '<' in it?): write the name with "
                                                        "XML escapes (&amp;) or without such characters");
            }
            JointType type = JointType::fixed;
            switch (j->type)
            {
                case urdf::Joint::FIXED:
                    type = JointType::fixed;
                    break;
                case urdf::Joint::REVOLUTE:
                    type = JointType::revolute;
                    break;
                case urdf::Joint::CONTINUOUS:
                    type = JointType::continuous;
                    break;
                case urdf::Joint::PRISMATIC:
                    type = JointType::prismatic;
                    break;
                default:
                    detail::failUrdf(source, line, where + ": unsupported joint type (gafro models fixed, revolute, continuous and prismatic joints)");
            }
            Joint<T> joint(name, type);
            joint.setParentLink(j->parent_link_name);
            joint.setChildLink(j->child_link_name);
            checkPosition(j->parent_to_joint_origin_transform.position, where, "origin", "origin xyz");
            joint.setFrame(detail::motorFromUrdf<T>(j->parent_to_joint_origin_transform));
            if (joint.isMoving())
            {
                // Normalised by setAxis (as URDF parsers and KDL do); only a zero or non-finite axis is an error.
                const Eigen::Vector3d axis(j->axis.x, j->axis.y, j->axis.z);
                if (!axis.allFinite() || axis.isZero(0))
                {
                    detail::failUrdf(source, outline.lineOf(where, "axis"),
                                     where + ": the axis must be a non-zero finite vector, got (" + detail::boundText(axis.x()) + ", " +
                                       detail::boundText(axis.y()) + ", " + detail::boundText(axis.z()) + ")");
                }
                joint.setAxis(Eigen::Matrix<T, 3, 1>(T(axis.x()), T(axis.y()), T(axis.z())));
                JointLimits<T> limits;
                if (j->limits)
                {
                    if (type != JointType::continuous)
                    {
                        const detail::NumberRange position = detail::positionRange(type == JointType::prismatic ? "m" : "rad");
                        check(j->limits->lower, position, where, "limit", "lower limit");
                        check(j->limits->upper, position, where, "limit", "upper limit");
                        limits.lower = T(j->limits->lower);
                        limits.upper = T(j->limits->upper);
                    }
                    check(j->limits->velocity, detail::rateRange(), where, "limit", "velocity limit");
                    check(j->limits->effort, detail::rateRange(), where, "limit", "effort limit");
                    limits.velocity = T(j->limits->velocity);
                    limits.effort = T(j->limits->effort);
                }
                if (options.soft_limits && j->safety && type != JointType::continuous)
                {
                    // The soft range a real robot's controller accepts, within the hard one.
                    const detail::NumberRange position = detail::positionRange(type == JointType::prismatic ? "m" : "rad");
                    check(j->safety->soft_lower_limit, position, where, "safety_controller", "soft lower limit");
                    check(j->safety->soft_upper_limit, position, where, "safety_controller", "soft upper limit");
                    const int line = outline.lineOf(where, "safety_controller");
                    if (!(j->safety->soft_lower_limit < j->safety->soft_upper_limit))
                    {
                        warnings.push_back(source + ":" + std::to_string(line) + ": " + where + ": the safety controller's soft range [" +
                                           detail::boundText(j->safety->soft_lower_limit) + ", " + detail::boundText(j->safety->soft_upper_limit) +
                                           "] is empty (missing soft_lower_limit/soft_upper_limit read as 0); the <limit> range is used");
                    }
                    else
                    {
                        const double hard_lower = j->limits ? j->limits->lower : -std::numeric_limits<double>::infinity();
                        const double hard_upper = j->limits ? j->limits->upper : std::numeric_limits<double>::infinity();
                        const double lower = std::max(hard_lower, j->safety->soft_lower_limit);
                        const double upper = std::min(hard_upper, j->safety->soft_upper_limit);
                        if (!(lower <= upper))
                        {
                            detail::failUrdf(source, line,
                                             where + ": the soft range [" + detail::boundText(j->safety->soft_lower_limit) + ", " +
                                               detail::boundText(j->safety->soft_upper_limit) + "] lies outside the limit range [" +
                                               detail::boundText(hard_lower) + ", " + detail::boundText(hard_upper) + "]");
                        }
                        limits.lower = T(lower);
                        limits.upper = T(upper);
                    }
                }
                joint.setLimits(limits);
                if (j->mimic)
                {
                    // A follower: multiplier * q_master + offset (URDF's defaults 1 and 0). On a fixed joint a
                    // mimic has nothing to couple and is ignored, as urdfdom and KDL do.
                    check(j->mimic->multiplier, detail::mimicMultiplierRange(), where, "mimic", "mimic multiplier");
                    check(j->mimic->offset, detail::positionRange(type == JointType::prismatic ? "m" : "rad"), where, "mimic", "mimic offset");
                    joint.setMimic(JointMimic<T>{ j->mimic->joint_name, T(j->mimic->multiplier), T(j->mimic->offset) });
                }
            }
            system.addJoint(joint);
        }
        // What finalize() finds is about a link, a joint or the whole system: the line of its element.
        system.setInertiaPolicy(options.inertia);
        try
        {
            system.finalize();
        }
        catch (const SystemError &e)
        {
            const char *kind = e.element() == SystemError::Element::joint ? "joint '" : "link '";
            detail::failUrdf(source, e.element() == SystemError::Element::system ? outline.robot_line : outline.lineOf(kind + e.elementName() + "'"), e.what());
        }
        for (std::string &w : warnings)
        {
            system.addWarning(std::move(w));
        }
        return system;
    }

    template <>
    System<double> loadSystemFromUrdf<double>(const std::string &path, const RobotFileOptions &options)
    {
        std::ifstream file(path);
        if (!file)
        {
            throw RobotFileError(path + ": cannot open the URDF file");
        }
        std::stringstream content;
        content << file.rdbuf();
        return loadSystemFromUrdfString<double>(content.str(), path, options);
    }

    void addNamedConfigurationsFromSrdfString(System<double> &system, const std::string &xml, const std::string &source)
    {
        tinyxml2::XMLDocument document;
        if (document.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS)
        {
            detail::failUrdf(source, document.ErrorLineNum(), std::string("not well-formed XML: ") + document.ErrorStr());
        }
        const tinyxml2::XMLElement *robot = document.RootElement();
        if (robot == nullptr || std::string(robot->Name()) != "robot")
        {
            detail::failUrdf(source, robot ? robot->GetLineNum() : 1, std::string("expected the root element <robot> of an SRDF, got <") + (robot ? robot->Name() : "") + ">");
        }
        // Group states of the same name (one per group: the arm's "ready", the hand's "open") are one configuration.
        std::map<std::string, std::map<std::string, std::pair<double, int>>> states;
        for (const tinyxml2::XMLElement *state = robot->FirstChildElement("group_state"); state != nullptr; state = state->NextSiblingElement("group_state"))
        {
            const char *name = state->Attribute("name");
            if (name == nullptr || *name == '\0')
            {
                detail::failUrdf(source, state->GetLineNum(), "<group_state> without a name");
            }
            for (const tinyxml2::XMLElement *joint = state->FirstChildElement("joint"); joint != nullptr; joint = joint->NextSiblingElement("joint"))
            {
                const char *joint_name = joint->Attribute("name");
                double value = 0;
                if (joint_name == nullptr || joint->QueryDoubleAttribute("value", &value) != tinyxml2::XML_SUCCESS || !std::isfinite(value))
                {
                    detail::failUrdf(source, joint->GetLineNum(), std::string("group state '") + name + "': expected <joint name=\"...\" value=\"number\"/>");
                }
                auto &positions = states[name];
                if (const auto seen = positions.find(joint_name); seen != positions.end() && seen->second.first != value)
                {
                    detail::failUrdf(source, joint->GetLineNum(), std::string("group state '") + name + "': joint '" + joint_name + "' is given " +
                                                                    detail::boundText(seen->second.first) + " at line " + std::to_string(seen->second.second) +
                                                                    " and " + detail::boundText(value) + " here");
                }
                positions[joint_name] = { value, joint->GetLineNum() };
            }
        }
        for (const auto &[name, positions] : states)
        {
            std::map<std::string, double> values;
            for (const auto &[joint, entry] : positions)
            {
                values[joint] = entry.first;
            }
            try
            {
                system.setNamedConfiguration(name, values);
            }
            catch (const SystemError &e)
            {
                const auto p = positions.find(e.elementName());
                detail::failUrdf(source, p != positions.end() ? p->second.second : robot->GetLineNum(), e.what());
            }
        }
    }

    void addNamedConfigurationsFromSrdf(System<double> &system, const std::string &path)
    {
        std::ifstream file(path);
        if (!file)
        {
            throw RobotFileError(path + ": cannot open the SRDF file");
        }
        std::stringstream content;
        content << file.rdbuf();
        addNamedConfigurationsFromSrdfString(system, content.str(), path);
    }

}  // namespace gafro
