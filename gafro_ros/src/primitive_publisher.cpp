#include <cmath>
#include <gafro/gafro.hpp>
#include <gafro_ros/conversions.hpp>
#include <gafro_ros/primitive_publisher.hpp>
#include <gafro_ros/primitives.hpp>
#include <map>
#include <set>
#include <yaml-cpp/yaml.h>

namespace gafro_ros
{
    namespace
    {
        class EntryReader
        {
          public:
            EntryReader(const XmlRpc::XmlRpcValue &entry, std::string where) : entry_(entry), where_(std::move(where))
            {}

            [[noreturn]] void fail(const std::string &message) const
            {
                throw std::invalid_argument(where_ + ": " + message);
            }

            bool has(const std::string &key) const
            {
                return const_cast<XmlRpc::XmlRpcValue &>(entry_).hasMember(key);
            }

            const XmlRpc::XmlRpcValue &get(const std::string &key) const
            {
                if (!has(key))
                {
                    fail("missing key '" + key + "'");
                }
                return const_cast<XmlRpc::XmlRpcValue &>(entry_)[key];
            }

            static bool isNumber(const XmlRpc::XmlRpcValue &v)
            {
                return v.getType() == XmlRpc::XmlRpcValue::TypeDouble || v.getType() == XmlRpc::XmlRpcValue::TypeInt;
            }

            static double toNumber(const XmlRpc::XmlRpcValue &v)
            {
                auto &x = const_cast<XmlRpc::XmlRpcValue &>(v);
                return v.getType() == XmlRpc::XmlRpcValue::TypeInt ? double(int(x)) : double(x);
            }

            double number(const std::string &key) const
            {
                const XmlRpc::XmlRpcValue &v = get(key);
                if (!isNumber(v))
                {
                    fail("key '" + key + "': expected a number");
                }
                return toNumber(v);
            }

            std::vector<double> numbers(const std::string &key, int count) const
            {
                const XmlRpc::XmlRpcValue &v = get(key);
                if (v.getType() != XmlRpc::XmlRpcValue::TypeArray || (count >= 0 && v.size() != count))
                {
                    fail("key '" + key + "': expected a list of " + (count >= 0 ? std::to_string(count) + " numbers" : std::string("numbers")));
                }
                std::vector<double> x;
                for (int k = 0; k < v.size(); ++k)
                {
                    const XmlRpc::XmlRpcValue &e = const_cast<XmlRpc::XmlRpcValue &>(v)[k];
                    if (!isNumber(e))
                    {
                        fail("key '" + key + "': entry " + std::to_string(k) + " is not a number");
                    }
                    x.push_back(toNumber(e));
                }
                return x;
            }

            geometry_msgs::Point point(const std::string &key) const
            {
                const std::vector<double> x = numbers(key, 3);
                geometry_msgs::Point p;
                p.x = x[0];
                p.y = x[1];
                p.z = x[2];
                return p;
            }

            geometry_msgs::Vector3 vector(const std::string &key) const
            {
                const std::vector<double> x = numbers(key, 3);
                geometry_msgs::Vector3 v;
                v.x = x[0];
                v.y = x[1];
                v.z = x[2];
                return v;
            }

            std::string text(const std::string &key, const std::string &fallback) const
            {
                if (!has(key))
                {
                    return fallback;
                }
                const XmlRpc::XmlRpcValue &v = get(key);
                if (v.getType() != XmlRpc::XmlRpcValue::TypeString || std::string(const_cast<XmlRpc::XmlRpcValue &>(v)).empty())
                {
                    fail("key '" + key + "': expected a name");
                }
                return std::string(const_cast<XmlRpc::XmlRpcValue &>(v));
            }

            void onlyKeys(const std::set<std::string> &allowed) const
            {
                for (const auto &[key, value] : const_cast<XmlRpc::XmlRpcValue &>(entry_))
                {
                    if (allowed.count(key) == 0)
                    {
                        std::string names;
                        for (const auto &a : allowed)
                        {
                            names += (names.empty() ? "" : ", ") + a;
                        }
                        fail("unknown key '" + key + "' (expected " + names + ")");
                    }
                }
            }

          private:
            const XmlRpc::XmlRpcValue &entry_;
            std::string where_;
        };

        /// A type of the list: its name, its keys besides type, frame and topic, and how its message is read.
        struct EntryType
        {
            const char *name;
            std::set<std::string> keys;
            void (*read)(const EntryReader &typed, gafro_msgs::Primitives &primitive);
        };

        void readPoint(const EntryReader &typed, gafro_msgs::Primitives &primitive)
        {
            gafro_msgs::Point m;
            m.position = typed.point("position");
            appendEntry(primitive, m);
        }

        void readPointPair(const EntryReader &typed, gafro_msgs::Primitives &primitive)
        {
            gafro_msgs::PointPair m;
            m.first = typed.point("first");
            m.second = typed.point("second");
            appendEntry(primitive, m);
        }

        void readLine(const EntryReader &typed, gafro_msgs::Primitives &primitive)
        {
            gafro_msgs::Line m;
            m.point = typed.point("point");
            m.direction = typed.vector("direction");
            appendEntry(primitive, m);
        }

        void readCircle(const EntryReader &typed, gafro_msgs::Primitives &primitive)
        {
            gafro_msgs::Circle m;
            m.center = typed.point("center");
            m.normal = typed.vector("normal");
            m.radius = typed.number("radius");
            appendEntry(primitive, m);
        }

        void readPlane(const EntryReader &typed, gafro_msgs::Primitives &primitive)
        {
            gafro_msgs::Plane m;
            m.normal = typed.vector("normal");
            m.distance = typed.number("distance");
            appendEntry(primitive, m);
        }

        void readSphere(const EntryReader &typed, gafro_msgs::Primitives &primitive)
        {
            gafro_msgs::Sphere m;
            m.center = typed.point("center");
            m.radius = typed.number("radius");
            appendEntry(primitive, m);
        }

        void readMultivector(const EntryReader &typed, gafro_msgs::Primitives &primitive)
        {
            gafro_msgs::Multivector m;
            for (double b : typed.numbers("blades", -1))
            {
                if (b != std::floor(b) || b < 0 || b > 31)
                {
                    typed.fail("key 'blades': expected blade bitmasks, whole numbers in [0, 31]");
                }
                m.blades.push_back(static_cast<std::uint8_t>(b));
            }
            m.values = typed.numbers("values", -1);
            appendEntry(primitive, m);
        }

        /// The types of the list, in the order of the message's lists.
        const std::vector<EntryType> &entryTypes()
        {
            static const std::vector<EntryType> types = {
                { "point", { "position" }, readPoint },
                { "point_pair", { "first", "second" }, readPointPair },
                { "line", { "point", "direction" }, readLine },
                { "circle", { "center", "normal", "radius" }, readCircle },
                { "plane", { "normal", "distance" }, readPlane },
                { "sphere", { "center", "radius" }, readSphere },
                { "multivector", { "blades", "values" }, readMultivector },
            };
            return types;
        }

        /// The type named `type`; fails naming the types there are when there is none.
        const EntryType &entryType(const EntryReader &r, const std::string &type)
        {
            const std::vector<EntryType> &types = entryTypes();
            std::string names;
            for (std::size_t k = 0; k < types.size(); ++k)
            {
                if (type == types[k].name)
                {
                    return types[k];
                }
                names += std::string(k == 0 ? "" : (k + 1 == types.size() ? " or " : ", ")) + types[k].name;
            }
            r.fail("key 'type': unknown type '" + type + "' (expected " + names + ")");
        }

        /// One entry of the list (`at` names it), checked as fromMsg checks a message.
        ListedPrimitive parseEntry(const XmlRpc::XmlRpcValue &entry, const std::string &at, const std::string &default_frame)
        {
            if (entry.getType() != XmlRpc::XmlRpcValue::TypeStruct)
            {
                throw std::invalid_argument(at + ": expected a map with 'type' and the primitive's fields");
            }
            const EntryReader r(entry, at);
            const std::string type = r.text("type", "");
            if (type.empty())
            {
                r.fail("missing key 'type'");
            }
            ListedPrimitive listed;
            listed.frame = r.text("frame", default_frame);
            listed.topic = r.text("topic", type);
            const EntryReader typed(entry, at + " (" + type + ")");
            try
            {
                const EntryType &t = entryType(r, type);
                std::set<std::string> allowed = { "type", "frame", "topic" };
                allowed.insert(t.keys.begin(), t.keys.end());
                typed.onlyKeys(allowed);
                t.read(typed, listed.primitive);
                // Checked as the conversions check a message, by converting it.
                std::vector<Primitive> checked;
                fromMsg(listed.primitive, checked);
            }
            catch (const std::invalid_argument &e)
            {
                const std::string message = e.what();
                if (message.rfind(at, 0) == 0)
                {
                    throw;
                }
                throw std::invalid_argument(at + " (" + type + "): " + message);
            }
            return listed;
        }
    }  // namespace

    std::vector<ListedPrimitive> parsePrimitiveList(const XmlRpc::XmlRpcValue &list, const std::string &default_frame, const std::string &where)
    {
        if (list.getType() != XmlRpc::XmlRpcValue::TypeArray)
        {
            throw std::invalid_argument(where + ": expected a list of primitives");
        }
        std::vector<ListedPrimitive> out;
        for (int k = 0; k < list.size(); ++k)
        {
            out.push_back(parseEntry(const_cast<XmlRpc::XmlRpcValue &>(list)[k], where + "[" + std::to_string(k) + "]", default_frame));
        }
        return out;
    }

    namespace
    {
        /// A YAML node as the parameter server would hold it: maps, lists, numbers (integers as ints), booleans, strings.
        XmlRpc::XmlRpcValue xmlRpcFromYaml(const YAML::Node &node, const std::string &where, int depth = 0)
        {
            if (depth > 16)
            {
                throw std::invalid_argument(where + ": nested deeper than 16 levels");
            }
            XmlRpc::XmlRpcValue value;
            switch (node.Type())
            {
                case YAML::NodeType::Sequence:
                    value.setSize(static_cast<int>(node.size()));
                    for (std::size_t k = 0; k < node.size(); ++k)
                    {
                        value[static_cast<int>(k)] = xmlRpcFromYaml(node[k], where, depth + 1);
                    }
                    return value;
                case YAML::NodeType::Map:
                    if (node.size() == 0)
                    {
                        throw std::invalid_argument(where + ": an empty map {} (expected an entry with a type and its keys)");
                    }
                    for (const auto &entry : node)
                    {
                        if (!entry.first.IsScalar())
                        {
                            // A key that is itself a list or a map ({[1]: 2}): not a field name.
                            throw std::invalid_argument(where + ": line " + std::to_string(entry.first.Mark().line + 1) +
                                                        ": a key that is not a name (expected keys such as type, center, radius)");
                        }
                        value[entry.first.Scalar()] = xmlRpcFromYaml(entry.second, where, depth + 1);
                    }
                    return value;
                case YAML::NodeType::Scalar: {
                    const std::string text = node.Scalar();
                    if (node.Tag() != "!")  // a quoted scalar is a string
                    {
                        int i;
                        double d;
                        bool b;
                        if (YAML::convert<int>::decode(node, i) && text.find_first_of(".eE") == std::string::npos)
                            return XmlRpc::XmlRpcValue(i);
                        if (YAML::convert<double>::decode(node, d))
                            return XmlRpc::XmlRpcValue(d);
                        if (YAML::convert<bool>::decode(node, b))
                            return XmlRpc::XmlRpcValue(b);
                    }
                    return XmlRpc::XmlRpcValue(text);
                }
                default:
                    return XmlRpc::XmlRpcValue(std::string());
            }
        }
    }  // namespace

    XmlRpc::XmlRpcValue primitiveListFromYaml(const std::string &text, const std::string &where)
    {
        YAML::Node document;
        try
        {
            // YAML::Load, not LoadAll: Debian's yaml-cpp 0.7 does not return from LoadAll on some inputs (",").
            document = YAML::Load(text);
        }
        catch (const YAML::Exception &e)
        {
            throw std::invalid_argument(where + ": not YAML (line " + std::to_string(e.mark.line + 1) + ", column " + std::to_string(e.mark.column + 1) +
                                        "): " + e.msg);
        }
        if (!document.IsSequence())
        {
            throw std::invalid_argument(where + ": expected a list of primitives, e.g. \"[{type: sphere, center: [0.5, 0, 0.4], radius: 0.1}]\"");
        }
        try
        {
            return xmlRpcFromYaml(document, where);
        }
        catch (const YAML::Exception &e)
        {
            // Whatever yaml-cpp refuses while the list is converted is the text's problem too.
            throw std::invalid_argument(where + ": line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
        }
    }

    PrimitivePublisher::PrimitivePublisher(ros::NodeHandle node, ros::NodeHandle private_node) : node_(node)
    {
        XmlRpc::XmlRpcValue list;
        if (!private_node.getParam("primitives", list))
        {
            throw std::invalid_argument("parameter " + private_node.resolveName("primitives") + ": not set (expected a list of primitives)");
        }
        // rosrun's _primitives:="[...]" arrives as a string: the list as YAML text.
        if (list.getType() == XmlRpc::XmlRpcValue::TypeString)
        {
            list = primitiveListFromYaml(static_cast<std::string>(list), private_node.resolveName("primitives"));
        }
        const std::string frame = private_node.param<std::string>("frame", "world");
        entries_ = parsePrimitiveList(list, frame, private_node.resolveName("primitives"));
        const double rate = private_node.param<double>("rate", 1.0);
        if (!(rate > 0) || !std::isfinite(rate))
        {
            throw std::invalid_argument("parameter " + private_node.resolveName("rate") + ": expected a positive rate in Hz");
        }
        std::map<std::string, std::size_t> first_on_topic;
        for (std::size_t k = 0; k < entries_.size(); ++k)
        {
            const ListedPrimitive &e = entries_[k];
            const auto [at, inserted] = first_on_topic.emplace(e.topic, k);
            if (!inserted)
            {
                // A latched topic keeps one message: two entries on one topic would hide one of them, or send
                // two message types on one publisher.
                throw std::invalid_argument(private_node.resolveName("primitives") + "[" + std::to_string(k) + "]: topic '" + e.topic +
                                            "' is already the topic of entry " + std::to_string(at->second) +
                                            ": give each entry its own topic (the key 'topic')");
            }
            // The entry's own Stamped message.
            forEachEntry(e.primitive, [&](const auto &entry, const char *, std::size_t) {
                using Entry = std::decay_t<decltype(entry)>;
                publishers_[e.topic] = node_.advertise<typename Stamped<Entry>::type>(e.topic, 10, true);
            });
        }
        // Not latched: one scene per frame is published each period, and a latched topic would keep only the last.
        scene_publisher_ = node_.advertise<gafro_msgs::PrimitivesStamped>("primitives", 10);
        timer_ = node_.createTimer(ros::Duration(1.0 / rate), [this](const ros::TimerEvent &) { publish(); });
        publish();
    }

    void PrimitivePublisher::publish()
    {
        std_msgs::Header header;
        header.stamp = ros::Time::now();
        std::map<std::string, gafro_msgs::PrimitivesStamped> scenes;
        for (const ListedPrimitive &e : entries_)
        {
            header.frame_id = e.frame;
            ros::Publisher &publisher = publishers_[e.topic];
            gafro_msgs::PrimitivesStamped &scene = scenes[e.frame];
            scene.header = header;
            forEachEntry(e.primitive, [&](const auto &entry, const char *, std::size_t) {
                using Entry = std::decay_t<decltype(entry)>;
                typename Stamped<Entry>::type stamped;
                stamped.header = header;
                stamped.*Stamped<Entry>::entry = entry;
                publisher.publish(stamped);
                appendEntry(scene.primitives, entry);
            });
        }
        for (const auto &[frame, scene] : scenes)
        {
            scene_publisher_.publish(scene);
        }
    }

}  // namespace gafro_ros
