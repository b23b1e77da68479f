// The YAML robot-file reader of gafro::io (schema: gafro/robots/README.md).
#include "RobotFileReader.hpp"

#include <fstream>
#include <gafro/robot/System.hxx>
#include <gafro/robot/SystemLoader.hxx>

namespace gafro
{
    namespace detail
    {
        /// One visual shape: `type` and its parameters (box: size [x, y, z]; cylinder: radius, length;
        /// sphere: radius; mesh: filename, optional scale [x, y, z]), each a number or a list of numbers.
        template <class T>
        LinkVisual<T> readVisual(const YAML::Node &visual, int line, const RobotFileReader &r, const std::string &where)
        {
            const Fields f = r.map(visual, line, where, "a map with 'type' and the parameters of the shape");
            LinkVisual<T> v;
            const Field &type = r.require(f, "type", where);
            v.type = r.text(type, where);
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
                r.fail(RobotFileReader::lineOf(type), where + ": key 'type': unknown type '" + v.type + "' (expected box, cylinder, sphere or mesh)");
            }
            std::vector<std::string> valid = { "type", "origin" };
            for (const auto &[key, count] : kind->second)
            {
                valid.push_back(key);
            }
            r.checkKeys(f, valid, where + " (a " + v.type + ")", "origin", originKeys());
            v.origin = r.origin<T>(f, where);
            const NumberRange size = sizeRange(), scale = scaleRange();
            for (const auto &[key, count] : kind->second)
            {
                const Field *field = f.find(key);
                if (field == nullptr)
                {
                    if (key != "scale")
                    {
                        r.fail(f.line, where + ": missing key '" + key + "' (a " + v.type + " needs it)");
                    }
                    continue;
                }
                const NumberRange *range = key == "scale" ? &scale : &size;
                if (count == 0)
                {
                    v.filename = r.text(*field, where);
                }
                else if (count == 1)
                {
                    v.parameters[key] = { T(r.number(*field, where, key, range)) };
                }
                else
                {
                    const Eigen::Vector3d x = r.numbers<3>(*field, where, key, range);
                    v.parameters[key] = { T(x.x()), T(x.y()), T(x.z()) };
                }
            }
            return v;
        }

        /// A link's inertial block: mass, tensor about the centre of mass and the frame of both, under the
        /// inertia policy of `options`.
        template <class T>
        Inertia<T> readInertial(const Field &field, const RobotFileReader &r, const std::string &link, const RobotFileOptions &options,
                                std::vector<std::string> &warnings)
        {
            const std::string where = "the inertial of " + link;
            const Fields f = r.map(field.value, field.line, link + ": key 'inertial'", "a map with 'mass', 'inertia' and 'origin'");
            r.checkKeys(f, { "origin", "mass", "inertia" }, where, "origin", originKeys());
            const NumberRange mass_range = massRange(), inertia_range = inertiaRange();
            const double mass = r.number(r.require(f, "mass", where), where, "mass", &mass_range);
            const Eigen::Matrix<double, 6, 1> i = r.numbers<6>(r.require(f, "inertia", where), where, "inertia", &inertia_range);
            Eigen::Matrix<T, 3, 3> tensor;
            tensor << T(i(0)), T(i(1)), T(i(2)), T(i(1)), T(i(3)), T(i(4)), T(i(2)), T(i(4)), T(i(5));
            const Inertia<T> local(T(mass), Eigen::Matrix<T, 3, 1>::Zero(), tensor);
            const Inertia<T> inertia = local.transformed(r.origin<T>(f, where));
            return applyInertiaPolicy(inertia, options.inertia, r.source() + ":" + std::to_string(field.line), link, warnings);
        }

        /// The line of the first content of a second YAML document in `text` ("---" or "..." after content, then
        /// more content), 0 when it holds one document. Comments, blank lines and directives are no content.
        inline int secondDocumentLine(const std::string &text)
        {
            const auto marker = [](const std::string &line, const char *m) {
                return line.rfind(m, 0) == 0 && (line.size() == 3 || line[3] == ' ' || line[3] == '\t' || line[3] == '\r');
            };
            const auto contentFrom = [](const std::string &line, std::size_t from) {
                const std::size_t at = line.find_first_not_of(" \t\r", from);
                return at != std::string::npos && line[at] != '#';
            };
            bool content = false, opened = false, separated = false;  // opened: a "---" started the first document
            int number = 0;
            std::istringstream in(text);
            std::string line;
            while (std::getline(in, line))
            {
                ++number;
                if (marker(line, "---") || marker(line, "..."))
                {
                    separated = separated || content || opened;
                    opened = opened || marker(line, "---");
                    if (marker(line, "---") && contentFrom(line, 3))
                    {
                        if (separated)
                        {
                            return number;
                        }
                        content = true;
                    }
                    continue;
                }
                if (!contentFrom(line, 0) || (!content && line[0] == '%'))
                {
                    continue;
                }
                if (separated)
                {
                    return number;
                }
                content = true;
            }
            return 0;
        }

        /// A joint's mimic block: {joint: master, multiplier: 1, offset: 0} (multiplier and offset optional).
        template <class T>
        JointMimic<T> readMimic(const Field &field, const RobotFileReader &r, const std::string &joint)
        {
            const std::string where = "the mimic of " + joint;
            const Fields f = r.map(field.value, field.line, joint + ": key 'mimic'", "a map with 'joint' and optional 'multiplier' and 'offset'");
            r.checkKeys(f, { "joint", "multiplier", "offset" }, where);
            JointMimic<T> mimic;
            mimic.joint = r.text(r.require(f, "joint", where), where);
            const NumberRange multiplier = mimicMultiplierRange(), offset = positionRange("rad or m");
            if (const Field *m = f.find("multiplier"))
            {
                mimic.multiplier = T(r.number(*m, where, "multiplier", &multiplier));
            }
            if (const Field *o = f.find("offset"))
            {
                mimic.offset = T(r.number(*o, where, "offset", &offset));
            }
            return mimic;
        }

        /// What the reader keeps while it reads one file: the lines of links and joints (for the errors that
        /// finalize() finds) and the warnings to hand to the system.
        struct ReadState
        {
            std::map<std::string, int> link_lines;
            std::map<std::string, int> joint_lines;
            std::vector<std::string> warnings;
        };

        /// One entry of 'links': name, inertial, visuals.
        Link<double> readLink(const YAML::Node &l, int line, const std::string &entry, const RobotFileReader &r, const RobotFileOptions &options,
                              ReadState &state)
        {
            const Fields f = r.map(l, line, entry, "a map with the key 'name'");
            const std::string name = r.text(r.require(f, "name", entry), entry);
            const std::string where = "link '" + name + "'";
            r.checkKeys(f, { "name", "inertial", "visual" }, where);
            if (state.link_lines.count(name))
            {
                r.fail(line, where + " is defined twice (first at line " + std::to_string(state.link_lines[name]) + ")");
            }
            state.link_lines[name] = line;
            Link<double> link(name);
            if (const Field *inertial = f.find("inertial"))
            {
                link.setInertia(readInertial<double>(*inertial, r, where, options, state.warnings));
            }
            if (const Field *visual = f.find("visual"))
            {
                if (visual->value.IsSequence())
                {
                    int k = 0;
                    for (const YAML::Node &v : visual->value)
                    {
                        link.addVisual(
                          readVisual<double>(v, RobotFileReader::lineOf(v, visual->line), r, "visual " + std::to_string(++k) + " of " + where));
                    }
                }
                else
                {
                    link.addVisual(readVisual<double>(visual->value, visual->line, r, "the visual of " + where));
                }
            }
            return link;
        }

        /// A joint's type, one of the four modelled.
        JointType readJointType(const Fields &f, const RobotFileReader &r, const std::string &where)
        {
            const Field &type_field = r.require(f, "type", where);
            const std::string type = r.text(type_field, where);
            static const std::map<std::string, JointType> types = {
                { "fixed", JointType::fixed },
                { "revolute", JointType::revolute },
                { "continuous", JointType::continuous },
                { "prismatic", JointType::prismatic },
            };
            const auto t = types.find(type);
            if (t == types.end())
            {
                r.fail(RobotFileReader::lineOf(type_field),
                       where + ": key 'type': unknown joint type '" + type + "' (expected fixed, revolute, continuous or prismatic)");
            }
            return t->second;
        }

        /// The axis, normalised by setAxis; a fixed joint may keep an axis, read and unused.
        void readAxis(const Fields &f, int line, const RobotFileReader &r, const std::string &where, Joint<double> &joint)
        {
            const Field *axis = f.find("axis");
            if (axis == nullptr && joint.isMoving())
            {
                r.fail(line, where + ": missing key 'axis' (a " + toString(joint.getType()) + " joint turns about or slides along it)");
            }
            if (axis != nullptr)
            {
                const Eigen::Vector3d a = r.numbers<3>(*axis, where, "axis", nullptr);
                if (a.isZero(0))
                {
                    r.fail(RobotFileReader::lineOf(*axis), where + ": the axis must be a non-zero finite vector, got (0, 0, 0)");
                }
                joint.setAxis(a);
            }
        }

        /// Limits: revolute and prismatic joints need lower and upper; a missing, empty or partial 'limits' is one
        /// error. A fixed or continuous joint may have any of them.
        JointLimits<double> readLimits(const Fields &f, int line, const RobotFileReader &r, const std::string &where, JointType type)
        {
            const bool bounded = type == JointType::revolute || type == JointType::prismatic;
            const std::string needed = std::string(" (a ") + toString(type) +
                                       " joint needs limits: {lower: ..., upper: ...}; velocity and effort are optional)";
            const Field *limits_field = f.find("limits");
            JointLimits<double> limits;
            if (limits_field == nullptr)
            {
                if (bounded)
                {
                    r.fail(line, where + ": missing key 'limits'" + needed);
                }
                return limits;
            }
            const YAML::Node &value = limits_field->value;
            if (bounded && !value.IsMap())
            {
                const std::string got = !value.IsDefined() || value.IsNull() ? "is empty"
                                        : value.IsSequence()                 ? "is a list"
                                                                             : "is '" + value.Scalar() + "'";
                r.fail(limits_field->line, where + ": key 'limits' " + got + needed);
            }
            const std::string limits_where = "the limits of " + where;
            const Fields l = r.map(value, limits_field->line, where + ": key 'limits'", "a map with lower, upper, velocity and effort");
            r.checkKeys(l, { "lower", "upper", "velocity", "effort" }, limits_where);
            const Field *lower = l.find("lower");
            const Field *upper = l.find("upper");
            if (bounded && (lower == nullptr || upper == nullptr))
            {
                const std::string missing = lower == nullptr && upper == nullptr ? "has no 'lower' and no 'upper'"
                                            : lower == nullptr                   ? "has no 'lower'"
                                                                                 : "has no 'upper'";
                r.fail(limits_field->line, where + ": key 'limits' " + missing + needed);
            }
            const NumberRange position = positionRange(type == JointType::prismatic ? "m" : "rad"), rate = rateRange();
            const std::pair<const char *, double JointLimits<double>::*> entries[] = { { "lower", &JointLimits<double>::lower },
                                                                                       { "upper", &JointLimits<double>::upper },
                                                                                       { "velocity", &JointLimits<double>::velocity },
                                                                                       { "effort", &JointLimits<double>::effort } };
            for (const auto &[key, member] : entries)
            {
                if (const Field *entry = l.find(key))
                {
                    const bool is_position = member == &JointLimits<double>::lower || member == &JointLimits<double>::upper;
                    limits.*member = r.number(*entry, limits_where, std::string(key) + " limit", is_position ? &position : &rate,
                                              is_position ? !bounded : true);
                }
            }
            return limits;
        }

        /// One entry of 'joints': name, type, links, origin, axis, limits, mimic.
        Joint<double> readJoint(const YAML::Node &j, int line, const std::string &entry, const RobotFileReader &r, ReadState &state)
        {
            const Fields f = r.map(j, line, entry, "a map with the keys 'name', 'type', 'parent' and 'child'");
            const std::string name = r.text(r.require(f, "name", entry), entry);
            const std::string where = "joint '" + name + "'";
            r.checkKeys(f, { "name", "type", "parent", "child", "origin", "axis", "limits", "mimic" }, where, "origin", originKeys());
            if (state.joint_lines.count(name))
            {
                r.fail(line, where + " is defined twice (first at line " + std::to_string(state.joint_lines[name]) + ")");
            }
            state.joint_lines[name] = line;
            const JointType type = readJointType(f, r, where);
            Joint<double> joint(name, type);
            joint.setParentLink(r.text(r.require(f, "parent", where), where));
            joint.setChildLink(r.text(r.require(f, "child", where), where));
            joint.setFrame(r.origin<double>(f, where));
            readAxis(f, line, r, where, joint);
            joint.setLimits(readLimits(f, line, r, where, type));
            if (const Field *mimic = f.find("mimic"))
            {
                joint.setMimic(readMimic<double>(*mimic, r, where));
            }
            return joint;
        }

        /// The list under `key` ('links', 'joints'), each entry read by `read(node, line, "link 3")`.
        template <class Read>
        void readList(const Fields &top, const char *key, const char *singular, bool at_least_one, const RobotFileReader &r, Read read)
        {
            const Field &list = r.require(top, key, "the robot file");
            if (!list.value.IsSequence() || (at_least_one && list.value.size() == 0))
            {
                r.fail(RobotFileReader::lineOf(list), std::string("key '") + key + "': expected a list of " + key +
                                                        (at_least_one ? " (at least one)" : "") + ", got " + RobotFileReader::describe(list.value));
            }
            int index = 0;
            for (const YAML::Node &node : list.value)
            {
                read(node, RobotFileReader::lineOf(node, list.line), std::string(singular) + " " + std::to_string(++index));
            }
        }

        /// finalize(), its errors at the line of the link or joint they are about; about the system as a whole, the
        /// line of 'joints'.
        void finalizeAtLines(System<double> &system, const ReadState &state, int joints_line, const RobotFileReader &r)
        {
            try
            {
                system.finalize();
            }
            catch (const SystemError &e)
            {
                int line = joints_line;
                const std::map<std::string, int> &lines = e.element() == SystemError::Element::joint ? state.joint_lines : state.link_lines;
                if (e.element() != SystemError::Element::system && lines.count(e.elementName()))
                {
                    line = lines.at(e.elementName());
                }
                r.fail(line, e.what());
            }
        }

        /// 'configurations': named joint positions (SRDF's group states), {name: {joint: position, ...}, ...}. Each
        /// joint must move independently in the system and each position lie within its limits.
        void readConfigurations(const Field &field, const RobotFileReader &r, System<double> &system)
        {
            const Fields configurations = r.map(field.value, field.line, "key 'configurations'", "a map from names to maps {joint: position}");
            std::map<std::string, int> seen;
            for (const Field &c : configurations.entries)
            {
                if (!seen.emplace(c.key, c.line).second)
                {
                    r.fail(c.line, "configuration '" + c.key + "' is defined twice (first at line " + std::to_string(seen[c.key]) + ")");
                }
                const std::string where = "configuration '" + c.key + "'";
                const Fields positions = r.map(c.value, c.line, where, "a map {joint: position}");
                std::map<std::string, double> values;
                for (const Field &p : positions.entries)
                {
                    if (values.count(p.key))
                    {
                        r.fail(p.line, where + ": joint '" + p.key + "' is given twice");
                    }
                    const NumberRange range = positionRange("rad or m");
                    values[p.key] = r.number(p, where, "the position of joint '" + p.key + "'", &range);
                }
                try
                {
                    system.setNamedConfiguration(c.key, values);
                }
                catch (const SystemError &e)
                {
                    const Field *p = e.element() == SystemError::Element::joint ? positions.find(e.elementName()) : nullptr;
                    r.fail(p != nullptr ? p->line : c.line, e.what());
                }
            }
        }

        System<double> readSystem(const YAML::Node &root, const RobotFileReader &r, const RobotFileOptions &options)
        {
            const Fields top = r.map(root, 1, "the robot file", "a map with the keys 'links' and 'joints'");
            r.checkKeys(top, { "name", "links", "joints", "configurations" }, "the robot file");
            const Field *system_name = top.find("name");
            System<double> system(system_name ? r.text(*system_name, "the robot file") : std::string("robot"));
            ReadState state;
            readList(top, "links", "link", true, r, [&](const YAML::Node &node, int line, const std::string &entry) {
                system.addLink(readLink(node, line, entry, r, options, state));
            });
            readList(top, "joints", "joint", false, r,
                     [&](const YAML::Node &node, int line, const std::string &entry) { system.addJoint(readJoint(node, line, entry, r, state)); });
            system.setInertiaPolicy(options.inertia);
            finalizeAtLines(system, state, r.require(top, "joints", "the robot file").line, r);
            if (const Field *configurations = top.find("configurations"))
            {
                readConfigurations(*configurations, r, system);
            }
            for (std::string &w : state.warnings)
            {
                system.addWarning(std::move(w));
            }
            return system;
        }
    }  // namespace detail

    template <>
    System<double> loadSystemFromString<double>(const std::string &yaml, const std::string &source, const RobotFileOptions &options)
    {
        const detail::RobotFileReader reader(source);
        // YAML::Load reads the first document only; YAML::LoadAll, which would find the others, never returns on
        // some inputs in yaml-cpp 0.7 (the one-byte file ","), so a second document is found in the text.
        YAML::Node document;
        try
        {
            document = YAML::Load(yaml);
        }
        catch (const YAML::Exception &e)
        {
            reader.fail(e.mark.line + 1, "not valid YAML: " + e.msg);
        }
        if (const int second = detail::secondDocumentLine(yaml); second > 0)
        {
            reader.fail(second, "a robot file is one YAML document; this is a second one");
        }
        try
        {
            return detail::readSystem(document, reader, options);
        }
        catch (const YAML::Exception &e)
        {
            // Whatever yaml-cpp itself rejects while the file is read, with its position.
            reader.fail(e.mark.line + 1, "not a valid robot file: " + e.msg);
        }
    }

    template <>
    System<double> loadSystem<double>(const std::string &path, const RobotFileOptions &options)
    {
        return loadSystemFromString<double>(detail::fileText(path, "robot file"), path, options);
    }

}  // namespace gafro
