// The frames per second rviz renders: counted by an Ogre frame listener, shown in the display's status and
// published (std_msgs/Float32) so that a script can measure a scene. While enabled it asks rviz to render
// every tick, so that the figure is what the machine sustains up to Global Options' Frame Rate.
#pragma once

#ifndef Q_MOC_RUN
#include <OgreFrameListener.h>
#include <ros/publisher.h>
#include <rviz/display.h>

#include <chrono>
#include <deque>
#endif

namespace rviz
{
    class FloatProperty;
    class StringProperty;
}  // namespace rviz

namespace gafro_rviz_plugins
{
    class FrameRateDisplay : public rviz::Display, public Ogre::FrameListener
    {
      public:
        FrameRateDisplay();
        ~FrameRateDisplay() override;

      protected:
        void onInitialize() override;
        void onEnable() override;
        void onDisable() override;
        void update(float wall_dt, float ros_dt) override;

        bool frameStarted(const Ogre::FrameEvent &event) override;
        bool frameEnded(const Ogre::FrameEvent &event) override;

      private:
        void advertise();

        using Clock = std::chrono::steady_clock;
        rviz::StringProperty *topic_property_;
        rviz::FloatProperty *window_property_;
        ros::Publisher publisher_;
        std::deque<Clock::time_point> frames_;
        Clock::time_point started_;
        double render_seconds_ = 0;  // sum over the frames in the window
        std::deque<double> render_times_;
        Clock::time_point last_report_;
    };
}  // namespace gafro_rviz_plugins
