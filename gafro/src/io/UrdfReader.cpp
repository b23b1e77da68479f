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

        /// Unexpanded xacro is an error at its element: elements or attributes in the xacro namespace, or ${...}
        /// expressions.
        inline void refuseXacro(const tinyxml2::XMLElement *robot, const std::string &source)
        {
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
            refuseXacro(robot, source);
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

    namespace detail
    {
        /// One reading of a URDF text: the outline (elements and lines), urdfdom's model, and the system built from it
        /// step by step, every problem at the line of its element.
        class UrdfReading
        {
          public:
            UrdfReading(const std::string &xml, const std::string &source, const RobotFileOptions &options)
              : source_(source), options_(options), outline_(outlineUrdf(xml, source)), model_(parseModel(xml))
            {}

            System<double> system()
            {
                System<double> system(model_->getName());
                for (const auto &[name, line] : outline_.links)
                {
                    system.addLink(link(name, line));
                }
                for (const auto &[name, line] : outline_.joints)
                {
                    system.addJoint(joint(name, line));
                }
                finalizeAtLines(system);
                for (std::string &w : warnings_)
                {
                    system.addWarning(std::move(w));
                }
                return system;
            }

          private:
            /// urdfdom's model; what it rejects, at the line of the first element its messages name.
            urdf::ModelInterfaceSharedPtr parseModel(const std::string &xml) const
            {
                urdf::ModelInterfaceSharedPtr model;
                std::string errors;
                {
                    UrdfMessageCollector collector;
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
                    for (const auto *elements : { &outline_.joints, &outline_.links })
                    {
                        for (const auto &[name, l] : *elements)
                        {
                            if (line == 0 && errors.find("[" + name + "]") != std::string::npos)
                            {
                                line = l;
                            }
                        }
                    }
                    // urdfdom's messages do not name the element for every problem (two roots): then the <robot> line.
                    failUrdf(source_, line > 0 ? line : outline_.robot_line,
                             "not a valid URDF robot: " + (errors.empty() ? std::string("urdfdom rejected it") : errors));
                }
                return model;
            }

            /// A value urdfdom accepts but a robot cannot have (RobotFileLimits), at the line of its element.
            void check(double value, const NumberRange &range, const std::string &element, const std::string &path, const std::string &label) const
            {
                if (!std::isfinite(value) || !inRange(value, range))
                {
                    failUrdf(source_, outline_.lineOf(element, path), element + ": " + rangeProblem(label, range, boundText(value)));
                }
            }

            void checkPosition(const urdf::Vector3 &p, const std::string &element, const std::string &path, const std::string &label) const
            {
                for (const double x : { p.x, p.y, p.z })
                {
                    check(x, coordinateRange(), element, path, label);
                }
            }

            [[noreturn]] void nameReadDifferently(int line, const std::string &element) const
            {
                failUrdf(source_, line,
                         element + ": urdfdom reads this name differently (an unescaped '&' or '<' in it?): write the name with "
                                   "XML escapes (&amp;) or without such characters");
            }

            /// The inertial block: mass and tensor checked, the origin's rotation applied, the inertia policy.
            Inertia<double> inertia(const urdf::Inertial &i, const std::string &element)
            {
                check(i.mass, massRange(), element, "inertial/mass", "mass");
                for (const double x : { i.ixx, i.ixy, i.ixz, i.iyy, i.iyz, i.izz })
                {
                    check(x, inertiaRange(), element, "inertial/inertia", "inertia");
                }
                checkPosition(i.origin.position, element, "inertial/origin", "inertial origin xyz");
                Eigen::Matrix3d tensor;
                tensor << i.ixx, i.ixy, i.ixz, i.ixy, i.iyy, i.iyz, i.ixz, i.iyz, i.izz;
                const Inertia<double> local(i.mass, Eigen::Vector3d::Zero(), tensor);
                const Inertia<double> inertia = local.transformed(motorFromUrdf<double>(i.origin));
                return applyInertiaPolicy(inertia, options_.inertia, source_ + ":" + std::to_string(outline_.lineOf(element, "inertial")), element,
                                          warnings_);
            }

            /// The visual shapes with geometry, in order, their sizes checked.
            void visuals(const urdf::Link &l, const std::string &element, Link<double> &link) const
            {
                int index = 0;
                for (const urdf::VisualSharedPtr &visual : l.visual_array)
                {
                    const std::string part = "visual" + std::to_string(++index);
                    if (!visual || !visual->geometry)
                    {
                        continue;
                    }
                    checkPosition(visual->origin.position, element, part + "/origin", "visual origin xyz");
                    const LinkVisual<double> v = visualFromUrdf<double>(*visual);
                    for (const auto &[key, values] : v.parameters)
                    {
                        for (const double x : values)
                        {
                            check(x, key == "scale" ? scaleRange() : sizeRange(), element, part + "/geometry", "visual " + key);
                        }
                    }
                    link.addVisual(v);
                }
            }

            Link<double> link(const std::string &name, int line)
            {
                const urdf::LinkConstSharedPtr l = model_->getLink(name);
                const std::string element = "link '" + name + "'";
                if (!l)
                {
                    nameReadDifferently(line, element);
                }
                Link<double> link(name);
                if (l->inertial)
                {
                    link.setInertia(inertia(*l->inertial, element));
                }
                visuals(*l, element, link);
                return link;
            }

            JointType jointType(const urdf::Joint &j, int line, const std::string &where) const
            {
                switch (j.type)
                {
                    case urdf::Joint::FIXED:
                        return JointType::fixed;
                    case urdf::Joint::REVOLUTE:
                        return JointType::revolute;
                    case urdf::Joint::CONTINUOUS:
                        return JointType::continuous;
                    case urdf::Joint::PRISMATIC:
                        return JointType::prismatic;
                    default:
                        failUrdf(source_, line, where + ": unsupported joint type (gafro models fixed, revolute, continuous and prismatic joints)");
                }
            }

            /// <limit>: position limits (not for a continuous joint), velocity and effort, each checked.
            JointLimits<double> limits(const urdf::Joint &j, JointType type, const std::string &where) const
            {
                JointLimits<double> limits;
                if (!j.limits)
                {
                    return limits;
                }
                if (type != JointType::continuous)
                {
                    const NumberRange position = positionRange(type == JointType::prismatic ? "m" : "rad");
                    check(j.limits->lower, position, where, "limit", "lower limit");
                    check(j.limits->upper, position, where, "limit", "upper limit");
                    limits.lower = j.limits->lower;
                    limits.upper = j.limits->upper;
                }
                check(j.limits->velocity, rateRange(), where, "limit", "velocity limit");
                check(j.limits->effort, rateRange(), where, "limit", "effort limit");
                limits.velocity = j.limits->velocity;
                limits.effort = j.limits->effort;
                return limits;
            }

            /// The soft range of <safety_controller> a real robot's controller accepts, within the hard one.
            void softLimits(const urdf::Joint &j, JointType type, const std::string &where, JointLimits<double> &limits)
            {
                const NumberRange position = positionRange(type == JointType::prismatic ? "m" : "rad");
                check(j.safety->soft_lower_limit, position, where, "safety_controller", "soft lower limit");
                check(j.safety->soft_upper_limit, position, where, "safety_controller", "soft upper limit");
                const int line = outline_.lineOf(where, "safety_controller");
                if (!(j.safety->soft_lower_limit < j.safety->soft_upper_limit))
                {
                    warnings_.push_back(source_ + ":" + std::to_string(line) + ": " + where + ": the safety controller's soft range [" +
                                        boundText(j.safety->soft_lower_limit) + ", " + boundText(j.safety->soft_upper_limit) +
                                        "] is empty (missing soft_lower_limit/soft_upper_limit read as 0); the <limit> range is used");
                    return;
                }
                const double hard_lower = j.limits ? j.limits->lower : -std::numeric_limits<double>::infinity();
                const double hard_upper = j.limits ? j.limits->upper : std::numeric_limits<double>::infinity();
                const double lower = std::max(hard_lower, j.safety->soft_lower_limit);
                const double upper = std::min(hard_upper, j.safety->soft_upper_limit);
                if (!(lower <= upper))
                {
                    failUrdf(source_, line,
                             where + ": the soft range [" + boundText(j.safety->soft_lower_limit) + ", " + boundText(j.safety->soft_upper_limit) +
                               "] lies outside the limit range [" + boundText(hard_lower) + ", " + boundText(hard_upper) + "]");
                }
                limits.lower = lower;
                limits.upper = upper;
            }

            /// A moving joint's axis (normalised by setAxis, as URDF parsers and KDL do; only a zero or non-finite axis
            /// is an error), limits and mimic.
            void motion(const urdf::Joint &j, JointType type, const std::string &where, Joint<double> &joint)
            {
                const Eigen::Vector3d axis(j.axis.x, j.axis.y, j.axis.z);
                if (!axis.allFinite() || axis.isZero(0))
                {
                    failUrdf(source_, outline_.lineOf(where, "axis"),
                             where + ": the axis must be a non-zero finite vector, got (" + boundText(axis.x()) + ", " + boundText(axis.y()) + ", " +
                               boundText(axis.z()) + ")");
                }
                joint.setAxis(axis);
                JointLimits<double> l = limits(j, type, where);
                if (options_.soft_limits && j.safety && type != JointType::continuous)
                {
                    softLimits(j, type, where, l);
                }
                joint.setLimits(l);
                if (j.mimic)
                {
                    // A follower: multiplier * q_master + offset (URDF's defaults 1 and 0). On a fixed joint a
                    // mimic has nothing to couple and is ignored, as urdfdom and KDL do.
                    check(j.mimic->multiplier, mimicMultiplierRange(), where, "mimic", "mimic multiplier");
                    check(j.mimic->offset, positionRange(type == JointType::prismatic ? "m" : "rad"), where, "mimic", "mimic offset");
                    joint.setMimic(JointMimic<double>{ j.mimic->joint_name, j.mimic->multiplier, j.mimic->offset });
                }
            }

            Joint<double> joint(const std::string &name, int line)
            {
                const urdf::JointConstSharedPtr j = model_->getJoint(name);
                const std::string where = "joint '" + name + "'";
                if (!j)
                {
                    nameReadDifferently(line, where);
                }
                const JointType type = jointType(*j, line, where);
                Joint<double> joint(name, type);
                joint.setParentLink(j->parent_link_name);
                joint.setChildLink(j->child_link_name);
                checkPosition(j->parent_to_joint_origin_transform.position, where, "origin", "origin xyz");
                joint.setFrame(motorFromUrdf<double>(j->parent_to_joint_origin_transform));
                if (joint.isMoving())
                {
                    motion(*j, type, where, joint);
                }
                return joint;
            }

            /// What finalize() finds is about a link, a joint or the whole system: the line of its element.
            void finalizeAtLines(System<double> &system) const
            {
                system.setInertiaPolicy(options_.inertia);
                try
                {
                    system.finalize();
                }
                catch (const SystemError &e)
                {
                    const char *kind = e.element() == SystemError::Element::joint ? "joint '" : "link '";
                    failUrdf(source_,
                             e.element() == SystemError::Element::system ? outline_.robot_line : outline_.lineOf(kind + e.elementName() + "'"),
                             e.what());
                }
            }

            const std::string &source_;
            const RobotFileOptions &options_;
            const UrdfOutline outline_;
            const urdf::ModelInterfaceSharedPtr model_;
            std::vector<std::string> warnings_;
        };
    }  // namespace detail

    template <>
    System<double> loadSystemFromUrdfString<double>(const std::string &xml, const std::string &source, const RobotFileOptions &options)
    {
        return detail::UrdfReading(xml, source, options).system();
    }

    template <>
    System<double> loadSystemFromUrdf<double>(const std::string &path, const RobotFileOptions &options)
    {
        return loadSystemFromUrdfString<double>(detail::fileText(path, "URDF file"), path, options);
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
            detail::failUrdf(source, robot ? robot->GetLineNum() : 1,
                             std::string("expected the root element <robot> of an SRDF, got <") + (robot ? robot->Name() : "") + ">");
        }
        // Group states of the same name (one per group: the arm's "ready", the hand's "open") are one configuration.
        std::map<std::string, std::map<std::string, std::pair<double, int>>> states;
        for (const tinyxml2::XMLElement *state = robot->FirstChildElement("group_state"); state != nullptr;
             state = state->NextSiblingElement("group_state"))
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
                    detail::failUrdf(source, joint->GetLineNum(),
                                     std::string("group state '") + name + "': expected <joint name=\"...\" value=\"number\"/>");
                }
                auto &positions = states[name];
                if (const auto seen = positions.find(joint_name); seen != positions.end() && seen->second.first != value)
                {
                    detail::failUrdf(source, joint->GetLineNum(),
                                     std::string("group state '") + name + "': joint '" + joint_name + "' is given " +
                                       detail::boundText(seen->second.first) + " at line " + std::to_string(seen->second.second) + " and " +
                                       detail::boundText(value) + " here");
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
        addNamedConfigurationsFromSrdfString(system, detail::fileText(path, "SRDF file"), path);
    }

}  // namespace gafro
