#include "frame_rate_display.hpp"

#include <OgreRoot.h>
#include <pluginlib/class_list_macros.hpp>
#include <rviz/display_context.h>
#include <rviz/properties/float_property.h>
#include <rviz/properties/string_property.h>
#include <std_msgs/Float32.h>

#include <cstdio>

namespace gafro_rviz_plugins
{
    FrameRateDisplay::FrameRateDisplay()
    {
        topic_property_ = new rviz::StringProperty("Topic", "/rviz_frame_rate", "std_msgs/Float32 topic the frame rate is published on.", this);
        QObject::connect(topic_property_, &rviz::Property::changed, this, [this] { advertise(); });
        window_property_ = new rviz::FloatProperty("Window", 2.0f, "Seconds over which frames are counted.", this);
        window_property_->setMin(0.1f);
    }

    FrameRateDisplay::~FrameRateDisplay()
    {
        if (Ogre::Root *root = Ogre::Root::getSingletonPtr())
        {
            root->removeFrameListener(this);
        }
    }

    void FrameRateDisplay::onInitialize()
    {
        advertise();
    }

    void FrameRateDisplay::advertise()
    {
        publisher_.shutdown();
        try
        {
            publisher_ = update_nh_.advertise<std_msgs::Float32>(topic_property_->getStdString(), 1);
            deleteStatus("Topic");
        }
        catch (const ros::Exception &e)
        {
            setStatus(rviz::StatusProperty::Error, "Topic",
                      QString("'%1' is not a valid topic name (letters, digits, _ and /, not starting with a digit): %2")
                        .arg(topic_property_->getString(), e.what()));
        }
    }

    void FrameRateDisplay::onEnable()
    {
        frames_.clear();
        render_times_.clear();
        render_seconds_ = 0;
        Ogre::Root::getSingleton().addFrameListener(this);
    }

    void FrameRateDisplay::onDisable()
    {
        Ogre::Root::getSingleton().removeFrameListener(this);
        setStatus(rviz::StatusProperty::Warn, "Frame Rate", "disabled");
    }

    bool FrameRateDisplay::frameStarted(const Ogre::FrameEvent &)
    {
        started_ = Clock::now();
        return true;
    }

    bool FrameRateDisplay::frameEnded(const Ogre::FrameEvent &)
    {
        const Clock::time_point now = Clock::now();
        frames_.push_back(now);
        const double seconds = std::chrono::duration<double>(now - started_).count();
        render_times_.push_back(seconds);
        render_seconds_ += seconds;
        const auto window = std::chrono::duration<double>(window_property_->getFloat());
        while (!frames_.empty() && now - frames_.front() > window)
        {
            frames_.pop_front();
            render_seconds_ -= render_times_.front();
            render_times_.pop_front();
        }
        return true;
    }

    void FrameRateDisplay::update(float, float)
    {
        context_->queueRender();
        const Clock::time_point now = Clock::now();
        if (frames_.size() < 2 || now - last_report_ < std::chrono::milliseconds(500))
        {
            return;
        }
        last_report_ = now;
        const double span = std::chrono::duration<double>(frames_.back() - frames_.front()).count();
        const double fps = span > 0 ? (frames_.size() - 1) / span : 0.0;
        const double render_ms = 1e3 * render_seconds_ / frames_.size();
        char text[128];
        std::snprintf(text, sizeof text, "%.1f fps, %.1f ms per frame rendering (over %zu frames)", fps, render_ms, frames_.size());
        setStatus(rviz::StatusProperty::Ok, "Frame Rate", text);
        std_msgs::Float32 message;
        message.data = static_cast<float>(fps);
        publisher_.publish(message);
        ROS_DEBUG_NAMED("frame_rate", "%s", text);
    }
}  // namespace gafro_rviz_plugins

PLUGINLIB_EXPORT_CLASS(gafro_rviz_plugins::FrameRateDisplay, rviz::Display)
