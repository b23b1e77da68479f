// One display template for the family: properties, subscription through rviz's message filter (so the
// header's frame goes through the frame manager), a history of the last N messages, and a status that says
// why a message was not drawn. Each display class is this template on one Stamped message.
#pragma once

#ifndef Q_MOC_RUN
#include <rviz/message_filter_display.h>

#include <deque>
#include <memory>

#include "primitive_visual.hpp"
#endif

namespace rviz
{
    class BoolProperty;
    class EnumProperty;
    class ColorProperty;
    class FloatProperty;
    class IntProperty;
}  // namespace rviz

namespace gafro_rviz_plugins
{
    /// The properties a display has besides Color, Alpha and History Length.
    enum Feature : unsigned
    {
        point_size = 1u << 0,
        line_length = 1u << 1,
        line_width = 1u << 2,
        plane_size = 1u << 3,
        resolution = 1u << 4,
        sphere_style = 1u << 5,
        all_features = (1u << 6) - 1,
    };

    /// With Sphere Style "Auto", a display draws its spheres and points as billboards once its history holds
    /// more than this many of them (meshes of that many spheres are slow on software renderers).
    inline constexpr std::size_t auto_billboard_threshold = 200;

    template <class StampedMessage>
    class PrimitiveDisplay : public rviz::MessageFilterDisplay<StampedMessage>
    {
      public:
        PrimitiveDisplay(unsigned features, const QColor &default_color);
        ~PrimitiveDisplay() override;

      protected:
        void onInitialize() override;
        void reset() override;
        void processMessage(const typename StampedMessage::ConstPtr &message) override;
        void update(float wall_dt, float ros_dt) override;

      private:
        Style style() const;
        /// Where the camera looks, in the fixed frame; none when Follow Camera is off.
        std::optional<Ray> focus() const;
        void rebuildAll();
        void recolorAll();
        void trimHistory();
        /// Whether spheres are billboards, from the Sphere Style and the number of spheres held.
        bool wantBillboards() const;
        void report(rviz::StatusProperty::Level level, const std::string &name, const std::string &text);

        unsigned features_;
        rviz::ColorProperty *color_property_;
        rviz::FloatProperty *alpha_property_;
        rviz::IntProperty *history_property_;
        rviz::FloatProperty *point_size_property_ = nullptr;
        rviz::FloatProperty *line_length_property_ = nullptr;
        rviz::FloatProperty *line_width_property_ = nullptr;
        rviz::FloatProperty *plane_size_property_ = nullptr;
        rviz::IntProperty *resolution_property_ = nullptr;
        rviz::BoolProperty *follow_focus_property_ = nullptr;
        rviz::EnumProperty *sphere_style_property_ = nullptr;
        bool billboards_ = false;

        std::deque<std::unique_ptr<PrimitiveVisual>> visuals_;
    };
}  // namespace gafro_rviz_plugins
