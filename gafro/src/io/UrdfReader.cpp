// The URDF reader of gafro::io: one reading of the XML (tinyxml2), an element reader per part of the format
// (origin, inertial, visual, limit, safety controller, mimic, joint, link), every problem at the line of the element
// it is about.
#include "RobotFileReader.hpp"

#include <algorithm>
#include <cmath>
#include <gafro/robot/System.hxx>
#include <gafro/robot/UrdfLoader.hpp>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <tinyxml2.h>
#include <vector>

namespace gafro
{
    namespace detail
    {
        using XmlElement = tinyxml2::XMLElement;

        [[noreturn]] inline void failUrdf(const std::string &source, int line, const std::string &message)
        {
            throw RobotFileError(source + ":" + std::to_string(std::max(line, 1)) + ": " + message);
        }

        /// Unexpanded xacro is an error at its element: elements or attributes in the xacro namespace, or ${...}
        /// expressions.
        inline void refuseXacro(const XmlElement *robot, const std::string &source)
        {
            std::vector<const XmlElement *> stack = { robot };
            while (!stack.empty())
            {
                const XmlElement *e = stack.back();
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
                for (const XmlElement *c = e->LastChildElement(); c != nullptr; c = c->PreviousSiblingElement())
                {
                    stack.push_back(c);
                }
            }
        }

        /// UTF-8 of a character reference (&#233; &#xE9;); false for a code point XML does not allow.
        inline bool appendCodePoint(unsigned long c, std::string &out)
        {
            if (c == 0 || c > 0x10FFFF || (c >= 0xD800 && c <= 0xDFFF))
            {
                return false;
            }
            if (c < 0x80)
            {
                out += static_cast<char>(c);
            }
            else if (c < 0x800)
            {
                out += static_cast<char>(0xC0 | (c >> 6));
                out += static_cast<char>(0x80 | (c & 0x3F));
            }
            else if (c < 0x10000)
            {
                out += static_cast<char>(0xE0 | (c >> 12));
                out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
                out += static_cast<char>(0x80 | (c & 0x3F));
            }
            else
            {
                out += static_cast<char>(0xF0 | (c >> 18));
                out += static_cast<char>(0x80 | ((c >> 12) & 0x3F));
                out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
                out += static_cast<char>(0x80 | (c & 0x3F));
            }
            return true;
        }

        /// An attribute's text as XML means it: the five named entities and character references replaced. The
        /// document is parsed without entity processing because tinyxml2 keeps a bare '&' as it stands, which
        /// XML forbids and other URDF readers read differently: nullopt for such a value.
        inline std::optional<std::string> decodeXmlText(const std::string &raw)
        {
            static const std::pair<const char *, char> named[] = { { "amp", '&' }, { "lt", '<' }, { "gt", '>' }, { "quot", '"' }, { "apos", '\'' } };
            std::string out;
            out.reserve(raw.size());
            for (std::size_t i = 0; i < raw.size(); ++i)
            {
                if (raw[i] != '&')
                {
                    out += raw[i];
                    continue;
                }
                const std::size_t end = raw.find(';', i);
                if (end == std::string::npos || end == i + 1)
                {
                    return std::nullopt;
                }
                const std::string entity = raw.substr(i + 1, end - i - 1);
                bool known = false;
                for (const auto &[name, c] : named)
                {
                    if (entity == name)
                    {
                        out += c;
                        known = true;
                    }
                }
                if (!known && entity.size() > 1 && entity[0] == '#')
                {
                    const bool hex = entity[1] == 'x';
                    const std::string digits = entity.substr(hex ? 2 : 1);
                    const bool valid = !digits.empty() && digits.size() <= 8 &&
                                       digits.find_first_not_of(hex ? "0123456789abcdefABCDEF" : "0123456789") == std::string::npos;
                    known = valid && appendCodePoint(std::stoul(digits, nullptr, hex ? 16 : 10), out);
                }
                if (!known)
                {
                    return std::nullopt;
                }
                i = end;
            }
            return out;
        }

        template <class T>
        Motor<T> motorFromPose(const Eigen::Vector3d &xyz, const Eigen::Vector3d &rpy)
        {
            // URDF's roll, pitch, yaw: about the fixed x, y, z axes in that order.
            const Eigen::Quaterniond q = Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                                         Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX());
            const Eigen::Quaternion<T> qt(T(q.w()), T(q.x()), T(q.y()), T(q.z()));
            return Motor<T>(Translator<T>(Eigen::Matrix<T, 3, 1>(T(xyz.x()), T(xyz.y()), T(xyz.z()))), Rotor<T>(qt));
        }
    }  // namespace detail

    namespace detail
    {
        /// One reading of a URDF text: the document, its links and joints in order with their lines, and the
        /// system built from them element by element. What is not URDF (a missing required attribute, a word
        /// where a number belongs, a joint to a link that does not exist) is "not a valid URDF robot: ...";
        /// what URDF allows but a robot cannot have (RobotFileLimits, inertias, what finalize finds) names the
        /// link or joint. <collision>, <material>, <gazebo> and <transmission> are not read.
        class UrdfReading
        {
          public:
            UrdfReading(const std::string &xml, const std::string &source, const RobotFileOptions &options)
              : source_(source), options_(options), document_(false, tinyxml2::PRESERVE_WHITESPACE)
            {
                if (document_.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS)
                {
                    failUrdf(source_, document_.ErrorLineNum(), std::string("not well-formed XML: ") + document_.ErrorStr());
                }
                requireOneRoot();
                robot_ = document_.RootElement();
                if (robot_ == nullptr || std::string(robot_->Name()) != "robot")
                {
                    failUrdf(source_, robot_ ? robot_->GetLineNum() : 0,
                             std::string("expected the root element <robot>, got <") + (robot_ ? robot_->Name() : "") + ">");
                }
                refuseXacro(robot_, source_);
                outline();
            }

            System<double> system()
            {
                System<double> system(requiredText(robot_, "name", "<robot>"));
                for (const XmlElement *e : links_)
                {
                    system.addLink(link(e));
                }
                for (const XmlElement *e : joints_)
                {
                    system.addJoint(joint(e));
                }
                checkTree();
                finalizeAtLines(system);
                for (std::string &w : warnings_)
                {
                    system.addWarning(std::move(w));
                }
                return system;
            }

          private:
            /// XML has one element at the top, and nothing but comments, declarations and white space beside it
            /// (tinyxml2 lets text or a second element pass).
            void requireOneRoot() const
            {
                int elements = 0;
                for (const tinyxml2::XMLNode *n = document_.FirstChild(); n != nullptr; n = n->NextSibling())
                {
                    const tinyxml2::XMLText *text = n->ToText();
                    if (text != nullptr && std::string(text->Value()).find_first_not_of(" \t\r\n") != std::string::npos)
                    {
                        failUrdf(source_, n->GetLineNum(), "not well-formed XML: text outside the root element");
                    }
                    if (n->ToElement() != nullptr && ++elements > 1)
                    {
                        failUrdf(source_, n->GetLineNum(), std::string("not well-formed XML: a second root element <") + n->Value() + ">");
                    }
                }
            }

            /// The <link> and <joint> elements of <robot> in document order, each name once, with its line.
            void outline()
            {
                for (const XmlElement *e = robot_->FirstChildElement(); e != nullptr; e = e->NextSiblingElement())
                {
                    const std::string kind = e->Name();
                    if (kind != "link" && kind != "joint")
                    {
                        continue;
                    }
                    const std::optional<std::string> name = text(e, "name", "<" + kind + ">");
                    if (!name || name->empty())
                    {
                        failUrdf(source_, e->GetLineNum(), "<" + kind + "> without a name");
                    }
                    const std::string key = kind + " '" + *name + "'";
                    if (const auto seen = line_.find(key); seen != line_.end())
                    {
                        failUrdf(source_, e->GetLineNum(), key + " is defined twice (first at line " + std::to_string(seen->second) + ")");
                    }
                    line_[key] = e->GetLineNum();
                    (kind == "link" ? links_ : joints_).push_back(e);
                }
                if (links_.empty())
                {
                    invalid(robot_, "<robot>", "it has no <link>");
                }
            }

            [[noreturn]] void invalid(const XmlElement *e, const std::string &element, const std::string &problem) const
            {
                failUrdf(source_, e->GetLineNum(), "not a valid URDF robot: " + element + ": " + problem);
            }

            /// An attribute's text, XML entities replaced; nullopt when absent. A bare '&' is an error.
            std::optional<std::string> text(const XmlElement *e, const char *attribute, const std::string &element) const
            {
                const char *raw = e->Attribute(attribute);
                if (raw == nullptr)
                {
                    return std::nullopt;
                }
                std::optional<std::string> decoded = decodeXmlText(raw);
                if (!decoded)
                {
                    const bool name = std::string(attribute) == "name";
                    const std::string what = name ? std::string(e->Name()) + " '" + raw + "'" : element + ": <" + e->Name() + " " + attribute + ">";
                    failUrdf(source_, e->GetLineNum(),
                             what + ": urdfdom reads this " + (name ? "name" : "value") +
                               " differently (a bare '&' is not XML, so robot_state_publisher and KDL would see another text): write it with XML "
                               "escapes (&amp;) or without such characters");
                }
                return decoded;
            }

            std::string requiredText(const XmlElement *e, const char *attribute, const std::string &element) const
            {
                std::optional<std::string> value = text(e, attribute, element);
                if (!value)
                {
                    invalid(e, element, "<" + std::string(e->Name()) + "> without its " + attribute + " attribute");
                }
                return *value;
            }

            /// The numbers of an attribute ("0 0.1 0.2"), exactly `count` of them, finite; `fallback` when absent
            /// (none: the attribute is required).
            std::vector<double> numbers(const XmlElement *e, const char *attribute, std::size_t count, const std::string &element,
                                        const std::optional<std::vector<double>> &fallback = std::nullopt) const
            {
                const std::optional<std::string> value = text(e, attribute, element);
                const std::string tag = "<" + std::string(e->Name()) + " " + attribute + ">";
                if (!value)
                {
                    if (!fallback)
                    {
                        invalid(e, element,
                                tag + " is missing (" + (count == 1 ? std::string("a number") : std::to_string(count) + " numbers") + ")");
                    }
                    return *fallback;
                }
                std::vector<double> result;
                // One number is the whole attribute; several are separated by white space (as urdfdom reads them).
                std::istringstream words(*value);
                if (count == 1 && value->find_first_of(" \t\r\n") != std::string::npos)
                {
                    invalid(e, element, tag + ": expected a number, got '" + *value + "'");
                }
                for (std::string word; words >> word;)
                {
                    double x = 0;
                    if (parseNumber(word, x) != NumberText::number || !std::isfinite(x))
                    {
                        invalid(e, element, tag + ": expected a finite number, got '" + word + "'");
                    }
                    result.push_back(x);
                }
                if (result.size() != count)
                {
                    invalid(e, element,
                            tag + ": expected " + std::to_string(count) + (count == 1 ? " number" : " numbers") + ", got '" + *value + "'");
                }
                return result;
            }

            double number(const XmlElement *e, const char *attribute, const std::string &element, std::optional<double> fallback = std::nullopt) const
            {
                return numbers(e, attribute, 1, element,
                               fallback ? std::optional<std::vector<double>>(std::vector<double>{ *fallback }) : std::nullopt)
                  .front();
            }

            /// A value URDF allows but a robot cannot have (RobotFileLimits), at the line of its element.
            void check(double value, const NumberRange &range, const XmlElement *e, const std::string &element, const std::string &label) const
            {
                if (!std::isfinite(value) || !inRange(value, range))
                {
                    failUrdf(source_, e->GetLineNum(), element + ": " + rangeProblem(label, range, boundText(value)));
                }
            }

            /// The first <origin> of `e` (xyz and rpy, each 0 0 0 when absent), its position checked; identity without one.
            Motor<double> origin(const XmlElement *e, const std::string &element, const std::string &label) const
            {
                const XmlElement *o = e->FirstChildElement("origin");
                if (o == nullptr)
                {
                    return Motor<double>();
                }
                const std::vector<double> xyz = numbers(o, "xyz", 3, element, std::vector<double>{ 0, 0, 0 });
                const std::vector<double> rpy = numbers(o, "rpy", 3, element, std::vector<double>{ 0, 0, 0 });
                for (const double x : xyz)
                {
                    check(x, coordinateRange(), o, element, label);
                }
                return motorFromPose<double>(Eigen::Vector3d(xyz[0], xyz[1], xyz[2]), Eigen::Vector3d(rpy[0], rpy[1], rpy[2]));
            }

            /// <inertial>: <mass value> and the six moments of <inertia>, required and checked, about the origin's
            /// frame; the inertia policy applied.
            Inertia<double> inertia(const XmlElement *inertial, const std::string &element)
            {
                const XmlElement *mass = inertial->FirstChildElement("mass");
                const XmlElement *moments = inertial->FirstChildElement("inertia");
                if (mass == nullptr || moments == nullptr)
                {
                    invalid(inertial, element, std::string("<inertial> without <") + (mass == nullptr ? "mass" : "inertia") + ">");
                }
                const double m = number(mass, "value", element);
                check(m, massRange(), mass, element, "mass");
                double i[6];
                const char *names[6] = { "ixx", "ixy", "ixz", "iyy", "iyz", "izz" };
                for (int k = 0; k < 6; ++k)
                {
                    i[k] = number(moments, names[k], element);
                    check(i[k], inertiaRange(), moments, element, "inertia");
                }
                const Motor<double> frame = origin(inertial, element, "inertial origin xyz");
                Eigen::Matrix3d tensor;
                tensor << i[0], i[1], i[2], i[1], i[3], i[4], i[2], i[4], i[5];
                const Inertia<double> local(m, Eigen::Vector3d::Zero(), tensor);
                return applyInertiaPolicy(local.transformed(frame), options_.inertia, source_ + ":" + std::to_string(inertial->GetLineNum()), element,
                                          warnings_);
            }

            /// A <visual>'s shape (box size, cylinder radius and length, sphere radius, mesh filename and scale),
            /// sizes checked; nullopt with a warning for a shape URDF does not define (a <capsule>).
            std::optional<LinkVisual<double>> visual(const XmlElement *v, const std::string &element, int index)
            {
                const XmlElement *geometry = v->FirstChildElement("geometry");
                const XmlElement *shape = geometry ? geometry->FirstChildElement() : nullptr;
                if (shape == nullptr)
                {
                    invalid(geometry ? geometry : v, element, "visual " + std::to_string(index) + " has no shape (<geometry> with a <box>, ...)");
                }
                LinkVisual<double> visual;
                visual.origin = origin(v, element, "visual origin xyz");
                visual.type = shape->Name();
                const auto size = [&](const char *key, const char *attribute, std::size_t count) {
                    visual.parameters[key] = numbers(shape, attribute, count, element);
                };
                if (visual.type == "box")
                {
                    size("size", "size", 3);
                }
                else if (visual.type == "cylinder")
                {
                    size("radius", "radius", 1);
                    size("length", "length", 1);
                }
                else if (visual.type == "sphere")
                {
                    size("radius", "radius", 1);
                }
                else if (visual.type == "mesh")
                {
                    visual.filename = requiredText(shape, "filename", element);
                    const std::vector<double> scale = numbers(shape, "scale", 3, element, std::vector<double>{ 1, 1, 1 });
                    if (scale != std::vector<double>{ 1, 1, 1 })
                    {
                        visual.parameters["scale"] = scale;
                    }
                }
                else
                {
                    warnings_.push_back(source_ + ":" + std::to_string(shape->GetLineNum()) + ": " + element + ": visual " + std::to_string(index) +
                                        ": <" + visual.type + "> is not a URDF shape (box, cylinder, sphere, mesh); the visual is left out");
                    return std::nullopt;
                }
                for (const auto &[key, values] : visual.parameters)
                {
                    for (const double x : values)
                    {
                        check(x, key == "scale" ? scaleRange() : sizeRange(), shape, element, "visual " + key);
                    }
                }
                return visual;
            }

            Link<double> link(const XmlElement *e)
            {
                const std::string name = *text(e, "name", "<link>");
                const std::string element = "link '" + name + "'";
                Link<double> link(name);
                if (const XmlElement *inertial = e->FirstChildElement("inertial"))
                {
                    link.setInertia(inertia(inertial, element));
                }
                int index = 0;
                for (const XmlElement *v = e->FirstChildElement("visual"); v != nullptr; v = v->NextSiblingElement("visual"))
                {
                    if (std::optional<LinkVisual<double>> shape = visual(v, element, ++index))
                    {
                        link.addVisual(*shape);
                    }
                }
                return link;
            }

            JointType jointType(const XmlElement *e, const std::string &where) const
            {
                const std::string type = requiredText(e, "type", where);
                if (type == "fixed")
                {
                    return JointType::fixed;
                }
                if (type == "revolute")
                {
                    return JointType::revolute;
                }
                if (type == "continuous")
                {
                    return JointType::continuous;
                }
                if (type == "prismatic")
                {
                    return JointType::prismatic;
                }
                if (type == "floating" || type == "planar")
                {
                    failUrdf(source_, e->GetLineNum(),
                             where + ": " + type + " joints are not supported (gafro models fixed, revolute, continuous and prismatic joints)");
                }
                invalid(e, where, "unknown joint type '" + type + "' (URDF's are fixed, revolute, continuous, prismatic, floating and planar)");
            }

            /// The link named by <parent link> or <child link>.
            std::string linkOf(const XmlElement *e, const char *tag, const std::string &where) const
            {
                const XmlElement *c = e->FirstChildElement(tag);
                if (c == nullptr)
                {
                    invalid(e, where, std::string("no <") + tag + " link=\"...\"/>");
                }
                return requiredText(c, "link", where);
            }

            /// <limit>: effort and velocity required, lower and upper 0 when absent (as URDF says); positions
            /// are not kept for a continuous joint. Every value checked.
            JointLimits<double> limits(const XmlElement *limit, JointType type, const std::string &where) const
            {
                JointLimits<double> limits;
                const double lower = number(limit, "lower", where, 0.0), upper = number(limit, "upper", where, 0.0);
                const double effort = number(limit, "effort", where), velocity = number(limit, "velocity", where);
                if (type != JointType::continuous)
                {
                    const NumberRange position = positionRange(type == JointType::prismatic ? "m" : "rad");
                    check(lower, position, limit, where, "lower limit");
                    check(upper, position, limit, where, "upper limit");
                    limits.lower = lower;
                    limits.upper = upper;
                }
                check(velocity, rateRange(), limit, where, "velocity limit");
                check(effort, rateRange(), limit, where, "effort limit");
                limits.velocity = velocity;
                limits.effort = effort;
                return limits;
            }

            /// The soft range of <safety_controller> a real robot's controller accepts, within the hard one.
            void softLimits(const XmlElement *safety, JointType type, const std::string &where, bool has_limit, JointLimits<double> &limits)
            {
                const double soft_lower = number(safety, "soft_lower_limit", where, 0.0), soft_upper = number(safety, "soft_upper_limit", where, 0.0);
                const NumberRange position = positionRange(type == JointType::prismatic ? "m" : "rad");
                check(soft_lower, position, safety, where, "soft lower limit");
                check(soft_upper, position, safety, where, "soft upper limit");
                const std::string line = std::to_string(safety->GetLineNum());
                if (!(soft_lower < soft_upper))
                {
                    warnings_.push_back(source_ + ":" + line + ": " + where + ": the safety controller's soft range [" + boundText(soft_lower) +
                                        ", " + boundText(soft_upper) +
                                        "] is empty (missing soft_lower_limit/soft_upper_limit read as 0); the <limit> range is used");
                    return;
                }
                const double hard_lower = has_limit ? limits.lower : -std::numeric_limits<double>::infinity();
                const double hard_upper = has_limit ? limits.upper : std::numeric_limits<double>::infinity();
                const double lower = std::max(hard_lower, soft_lower);
                const double upper = std::min(hard_upper, soft_upper);
                if (!(lower <= upper))
                {
                    failUrdf(source_, safety->GetLineNum(),
                             where + ": the soft range [" + boundText(soft_lower) + ", " + boundText(soft_upper) +
                               "] lies outside the limit range [" + boundText(hard_lower) + ", " + boundText(hard_upper) + "]");
                }
                limits.lower = lower;
                limits.upper = upper;
            }

            /// The parts of a joint gafro does not model, read as URDF defines them so that a file other URDF readers
            /// refuse is refused here too: <safety_controller k_velocity>, <calibration>, <dynamics damping|friction>.
            void checkUnmodelledParts(const XmlElement *e, const std::string &where) const
            {
                if (const XmlElement *safety = e->FirstChildElement("safety_controller"))
                {
                    number(safety, "k_velocity", where);
                    number(safety, "k_position", where, 0.0);
                    number(safety, "soft_lower_limit", where, 0.0);
                    number(safety, "soft_upper_limit", where, 0.0);
                }
                if (const XmlElement *calibration = e->FirstChildElement("calibration"))
                {
                    number(calibration, "rising", where, 0.0);
                    number(calibration, "falling", where, 0.0);
                }
                if (const XmlElement *dynamics = e->FirstChildElement("dynamics"))
                {
                    if (dynamics->Attribute("damping") == nullptr && dynamics->Attribute("friction") == nullptr)
                    {
                        invalid(dynamics, where, "<dynamics> with neither damping nor friction");
                    }
                    number(dynamics, "damping", where, 0.0);
                    number(dynamics, "friction", where, 0.0);
                }
            }

            /// A moving joint's axis (1 0 0 without <axis>; normalised by setAxis, as URDF parsers and KDL do; only
            /// a zero or non-finite axis is an error), limits, soft limits and mimic.
            void motion(const XmlElement *e, JointType type, const std::string &where, Joint<double> &joint)
            {
                // An <axis> without xyz is read as 0 0 0 by urdfdom: the zero axis it is.
                const XmlElement *axis_element = e->FirstChildElement("axis");
                const std::vector<double> a = axis_element ? numbers(axis_element, "xyz", 3, where, std::vector<double>{ 0, 0, 0 })
                                                           : std::vector<double>{ 1, 0, 0 };
                const Eigen::Vector3d axis(a[0], a[1], a[2]);
                if (axis.isZero(0))
                {
                    failUrdf(source_, axis_element->GetLineNum(),
                             where + ": the axis must be a non-zero finite vector, got (0, 0, 0)" +
                               (axis_element->Attribute("xyz") ? "" : " (<axis> without xyz)"));
                }
                joint.setAxis(axis);
                const XmlElement *limit = e->FirstChildElement("limit");
                JointLimits<double> l = limit ? limits(limit, type, where) : JointLimits<double>();
                const XmlElement *safety = e->FirstChildElement("safety_controller");
                if (options_.soft_limits && safety && type != JointType::continuous)
                {
                    softLimits(safety, type, where, limit != nullptr, l);
                }
                joint.setLimits(l);
                if (const XmlElement *mimic = e->FirstChildElement("mimic"))
                {
                    // A follower: multiplier * q_master + offset (URDF's defaults 1 and 0).
                    const std::string master = requiredText(mimic, "joint", where);
                    const double multiplier = number(mimic, "multiplier", where, 1.0), offset = number(mimic, "offset", where, 0.0);
                    check(multiplier, mimicMultiplierRange(), mimic, where, "mimic multiplier");
                    check(offset, positionRange(type == JointType::prismatic ? "m" : "rad"), mimic, where, "mimic offset");
                    joint.setMimic(JointMimic<double>{ master, multiplier, offset });
                }
            }

            Joint<double> joint(const XmlElement *e)
            {
                const std::string name = *text(e, "name", "<joint>");
                const std::string where = "joint '" + name + "'";
                const JointType type = jointType(e, where);
                Joint<double> joint(name, type);
                joint.setParentLink(linkOf(e, "parent", where));
                joint.setChildLink(linkOf(e, "child", where));
                joint.setFrame(origin(e, where, "origin xyz"));
                if ((type == JointType::revolute || type == JointType::prismatic) && e->FirstChildElement("limit") == nullptr)
                {
                    invalid(e, where,
                            std::string("a ") + (type == JointType::revolute ? "revolute" : "prismatic") + " joint needs <limit effort velocity>");
                }
                if (const XmlElement *limit = e->FirstChildElement("limit"); limit != nullptr && !joint.isMoving())
                {
                    limits(limit, JointType::continuous, where);  // read as URDF defines it; a fixed joint does not use it
                }
                checkUnmodelledParts(e, where);
                if (joint.isMoving())
                {
                    motion(e, type, where, joint);
                }
                else if (const XmlElement *mimic = e->FirstChildElement("mimic"))
                {
                    requiredText(mimic, "joint", where);  // on a fixed joint a mimic couples nothing and is ignored, as KDL does
                }
                return joint;
            }

            /// URDF's tree: every joint between links of the robot, one root. (finalize checks the rest: a link
            /// with two parents, mimics.)
            void checkTree() const
            {
                std::set<std::string> links, children;
                for (const XmlElement *e : links_)
                {
                    links.insert(*text(e, "name", "<link>"));
                }
                for (const XmlElement *e : joints_)
                {
                    const std::string where = "joint '" + *text(e, "name", "<joint>") + "'";
                    for (const char *tag : { "parent", "child" })
                    {
                        const std::string l = linkOf(e, tag, where);
                        if (links.count(l) == 0)
                        {
                            invalid(e, where,
                                    std::string("its ") + tag + " link '" + l + "' is not a <link> of the robot" +
                                      nearestNote(l, std::vector<std::string>(links.begin(), links.end())));
                        }
                    }
                    children.insert(linkOf(e, "child", where));
                }
                std::vector<const XmlElement *> roots;
                for (const XmlElement *e : links_)
                {
                    if (children.count(*text(e, "name", "<link>")) == 0)
                    {
                        roots.push_back(e);
                    }
                }
                if (roots.empty())
                {
                    invalid(robot_, "<robot>", "no root link: every link is the child of a joint, so the joints form a cycle");
                }
                if (roots.size() > 1)
                {
                    failUrdf(source_, roots[0]->GetLineNum(),
                             "not a valid URDF robot: Failed to find root link: Two root links found: [" + *text(roots[0], "name", "<link>") +
                               "] and [" + *text(roots[1], "name", "<link>") + "]");
                }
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
                    const auto line = line_.find(kind + e.elementName() + "'");
                    failUrdf(source_, e.element() != SystemError::Element::system && line != line_.end() ? line->second : robot_->GetLineNum(),
                             e.what());
                }
            }

            const std::string &source_;
            const RobotFileOptions &options_;
            tinyxml2::XMLDocument document_;
            const XmlElement *robot_ = nullptr;
            std::vector<const XmlElement *> links_, joints_;
            std::map<std::string, int> line_;  // "link 'x'", "joint 'x'" -> line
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
