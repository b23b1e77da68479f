// The definitions of PrimitiveDisplay, instantiated once per message in displays.cpp.
#pragma once

#include <OgreCamera.h>
#include <OgreSceneNode.h>
#include <ros/console.h>
#include <rviz/frame_manager.h>
#include <rviz/properties/bool_property.h>
#include <rviz/properties/color_property.h>
#include <rviz/properties/enum_property.h>
#include <rviz/properties/float_property.h>
#include <rviz/properties/int_property.h>
#include <rviz/view_controller.h>
#include <rviz/view_manager.h>

#include "primitive_display.hpp"

namespace gafro_rviz_plugins
{
    /// The payload of each Stamped message.
    inline const gafro_msgs::Point &payload(const gafro_msgs::PointStamped &m) { return m.point; }
    inline const gafro_msgs::PointPair &payload(const gafro_msgs::PointPairStamped &m) { return m.point_pair; }
    inline const gafro_msgs::Line &payload(const gafro_msgs::LineStamped &m) { return m.line; }
    inline const gafro_msgs::Circle &payload(const gafro_msgs::CircleStamped &m) { return m.circle; }
    inline const gafro_msgs::Plane &payload(const gafro_msgs::PlaneStamped &m) { return m.plane; }
    inline const gafro_msgs::Sphere &payload(const gafro_msgs::SphereStamped &m) { return m.sphere; }
    inline const gafro_msgs::Multivector &payload(const gafro_msgs::MultivectorStamped &m) { return m.multivector; }
    inline const gafro_msgs::Primitives &payload(const gafro_msgs::PrimitivesStamped &m) { return m.primitives; }

    template <class StampedMessage>
    PrimitiveDisplay<StampedMessage>::PrimitiveDisplay(unsigned features, const QColor &default_color)
      : features_(features)
    {
        // Properties call back through lambdas: moc does not see templates, so this class has no slots.
        auto on_color = [this] { recolorAll(); };
        auto on_geometry = [this] { rebuildAll(); };
        color_property_ = new rviz::ColorProperty("Color", default_color, "Colour of the primitives.", this);
        QObject::connect(color_property_, &rviz::Property::changed, this, on_color);
        alpha_property_ = new rviz::FloatProperty("Alpha", 1.0f, "0 is fully transparent, 1 is opaque.", this);
        alpha_property_->setMin(0.0f);
        alpha_property_->setMax(1.0f);
        QObject::connect(alpha_property_, &rviz::Property::changed, this, on_color);
        history_property_ = new rviz::IntProperty("History Length", 1, "Number of messages drawn: the last N.", this);
        history_property_->setMin(1);
        history_property_->setMax(100000);
        QObject::connect(history_property_, &rviz::Property::changed, this, [this] {
            trimHistory();
            if (wantBillboards() != billboards_)
            {
                rebuildAll();
            }
        });

        auto length = [this, &on_geometry](const char *name, float value, const char *description) {
            auto *p = new rviz::FloatProperty(name, value, description, this);
            p->setMin(0.0f);
            QObject::connect(p, &rviz::Property::changed, this, on_geometry);
            return p;
        };
        if (features & Feature::point_size)
        {
            point_size_property_ = length("Point Size", 0.05f, "Diameter of the sphere a point is drawn as (m).");
        }
        if (features & Feature::line_length)
        {
            line_length_property_ = length("Line Length", 2.0f,
                                           "Length of the segment drawn of an infinite line (m), centred on the line's point nearest "
                                           "to the camera's line of sight (with Follow Camera off: near the origin of the message's frame).");
        }
        if (features & Feature::line_width)
        {
            line_width_property_ = length("Line Width", 0.01f, "Width of lines, circles and the segment between a pair's points (m).");
        }
        if (features & Feature::plane_size)
        {
            plane_size_property_ = length("Plane Size", 1.0f,
                                          "Side of the square drawn of an infinite plane (m), centred where the camera's line of sight "
                                          "meets the plane (with Follow Camera off: near the origin of the message's frame).");
        }
        if (features & Feature::resolution)
        {
            resolution_property_ = new rviz::IntProperty("Resolution", 32, "Segments of a circle, and of a sphere around its axis.", this);
            resolution_property_->setMin(minimum_resolution);
            resolution_property_->setMax(1024);
            QObject::connect(resolution_property_, &rviz::Property::changed, this, on_geometry);
        }
        if (features & Feature::sphere_style)
        {
            sphere_style_property_ = new rviz::EnumProperty(
              "Sphere Style", "Auto",
              "How spheres and points are drawn: Meshes (tessellated at Resolution), Billboards (a shaded disc facing the "
              "camera, two triangles each), or Auto: meshes, and billboards once the display holds more than " +
                QString::number(auto_billboard_threshold) + " of them.",
              this);
            sphere_style_property_->addOption("Auto", 0);
            sphere_style_property_->addOption("Meshes", 1);
            sphere_style_property_->addOption("Billboards", 2);
            QObject::connect(sphere_style_property_, &rviz::Property::changed, this, on_geometry);
        }
        if (features & (Feature::line_length | Feature::plane_size))
        {
            follow_focus_property_ = new rviz::BoolProperty(
              "Follow Camera", true,
              "Centre the drawn pieces of lines and planes where the camera looks; otherwise near the origin of the message's frame.", this);
            QObject::connect(follow_focus_property_, &rviz::Property::changed, this, on_geometry);
        }
    }

    template <class StampedMessage>
    PrimitiveDisplay<StampedMessage>::~PrimitiveDisplay() = default;

    template <class StampedMessage>
    void PrimitiveDisplay<StampedMessage>::onInitialize()
    {
        rviz::MessageFilterDisplay<StampedMessage>::onInitialize();
    }

    template <class StampedMessage>
    void PrimitiveDisplay<StampedMessage>::reset()
    {
        rviz::MessageFilterDisplay<StampedMessage>::reset();
        visuals_.clear();
    }

    template <class StampedMessage>
    Style PrimitiveDisplay<StampedMessage>::style() const
    {
        Style s;
        s.color = color_property_->getOgreColor();
        s.color.a = alpha_property_->getFloat();
        if (point_size_property_) s.point_size = point_size_property_->getFloat();
        if (line_length_property_) s.line_length = line_length_property_->getFloat();
        if (line_width_property_) s.line_width = line_width_property_->getFloat();
        if (plane_size_property_) s.plane_size = plane_size_property_->getFloat();
        if (resolution_property_) s.resolution = resolution_property_->getInt();
        s.sphere_billboards = billboards_;
        return s;
    }

    template <class StampedMessage>
    std::optional<Ray> PrimitiveDisplay<StampedMessage>::focus() const
    {
        if (!follow_focus_property_ || !follow_focus_property_->getBool() || !this->context_ || !this->context_->getViewManager())
        {
            return std::nullopt;
        }
        rviz::ViewController *view = this->context_->getViewManager()->getCurrent();
        Ogre::Camera *camera = view ? view->getCamera() : nullptr;
        if (!camera)
        {
            return std::nullopt;
        }
        const Ogre::Vector3 o = camera->getDerivedPosition();
        const Ogre::Vector3 d = camera->getDerivedDirection();
        return Ray{ Vector3(o.x, o.y, o.z), Vector3(d.x, d.y, d.z) };
    }

    template <class StampedMessage>
    void PrimitiveDisplay<StampedMessage>::report(rviz::StatusProperty::Level level, const std::string &name, const std::string &text)
    {
        this->setStatusStd(level, name, text);
        if (level != rviz::StatusProperty::Ok)
        {
            ROS_DEBUG_NAMED("status", "display '%s': %s: %s", this->getNameStd().c_str(), name.c_str(), text.c_str());
        }
    }

    template <class StampedMessage>
    void PrimitiveDisplay<StampedMessage>::processMessage(const typename StampedMessage::ConstPtr &message)
    {
        const Reading reading = read(payload(*message));
        if (!reading.description.empty())
        {
            report(reading.shapes.empty() ? rviz::StatusProperty::Warn : rviz::StatusProperty::Ok, "Recognised", reading.description);
        }
        if (reading.shapes.empty() && !reading.problems.empty())
        {
            report(rviz::StatusProperty::Error, "Message", "not drawn: " + reading.problems.front());
            return;
        }
        Ogre::Vector3 position;
        Ogre::Quaternion orientation;
        if (!this->context_->getFrameManager()->getTransform(message->header, position, orientation))
        {
            report(rviz::StatusProperty::Error, "Message",
                   "not drawn: no transform from its frame '" + message->header.frame_id + "' to the fixed frame '" +
                     this->fixed_frame_.toStdString() + "'");
            return;
        }
        if (reading.problems.empty())
        {
            // An empty scene is a scene: it replaces what the history held before.
            report(rviz::StatusProperty::Ok, "Message", std::to_string(reading.shapes.size()) + (reading.shapes.size() == 1 ? " primitive" : " primitives") + " drawn");
        }
        else
        {
            report(rviz::StatusProperty::Warn, "Message",
                   std::to_string(reading.shapes.size()) + " primitives drawn, " + std::to_string(reading.problems.size()) +
                     " not: " + reading.problems.front() + (reading.problems.size() > 1 ? " (and more)" : ""));
        }

        auto visual = std::make_unique<PrimitiveVisual>(this->context_->getSceneManager(), this->scene_node_);
        visual->setFramePose(position, orientation);
        visual->setShapes(reading.shapes);
        PrimitiveVisual &added = *visual;
        visuals_.push_back(std::move(visual));
        trimHistory();
        if (wantBillboards() != billboards_)
        {
            rebuildAll();  // builds the new visual too
        }
        else
        {
            added.build(style(), focus());
        }
        this->context_->queueRender();
    }

    template <class StampedMessage>
    void PrimitiveDisplay<StampedMessage>::update(float, float)
    {
        if (!follow_focus_property_ || !follow_focus_property_->getBool())
        {
            return;
        }
        // Rebuild what holds lines and planes when the camera has moved by more than a hundredth of the
        // drawn size since that visual was built.
        const std::optional<Ray> f = focus();
        const Style s = style();
        const double tolerance = 0.01 * std::max(s.line_length, s.plane_size);
        for (auto &visual : visuals_)
        {
            if (visual->followsFocus() && !visual->builtFor(f, tolerance))
            {
                visual->build(s, f);
            }
        }
    }

    template <class StampedMessage>
    bool PrimitiveDisplay<StampedMessage>::wantBillboards() const
    {
        const int style = sphere_style_property_ ? sphere_style_property_->getOptionInt() : 1;
        if (style != 0)
        {
            return style == 2;
        }
        std::size_t n = 0;
        for (const auto &visual : visuals_)
        {
            n += visual->roundShapeCount();
        }
        return n > auto_billboard_threshold;
    }

    template <class StampedMessage>
    void PrimitiveDisplay<StampedMessage>::rebuildAll()
    {
        billboards_ = wantBillboards();
        const Style s = style();
        const std::optional<Ray> f = focus();
        for (auto &visual : visuals_)
        {
            visual->build(s, f);
        }
        if (this->context_)
        {
            this->context_->queueRender();
        }
    }

    template <class StampedMessage>
    void PrimitiveDisplay<StampedMessage>::recolorAll()
    {
        const Style s = style();
        for (auto &visual : visuals_)
        {
            visual->setColor(s.color);
        }
        if (this->context_)
        {
            this->context_->queueRender();
        }
    }

    template <class StampedMessage>
    void PrimitiveDisplay<StampedMessage>::trimHistory()
    {
        const auto length = static_cast<std::size_t>(history_property_->getInt());
        while (visuals_.size() > length)
        {
            visuals_.pop_front();
        }
    }
}  // namespace gafro_rviz_plugins
