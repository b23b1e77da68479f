// The Ogre side of the displays: one PrimitiveVisual draws the shapes of one message, all surfaces (point
// and sphere tessellations, plane squares) in one mesh and all curves (lines, circles, pair segments) in
// one billboard line, so that a message of a thousand spheres is two batches, not a thousand.
#pragma once

#include <OgreColourValue.h>
#include <OgreQuaternion.h>
#include <OgreVector3.h>

#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "primitive_shape.hpp"

namespace Ogre
{
    class BillboardSet;
    class SceneManager;
    class SceneNode;
}  // namespace Ogre

namespace rviz
{
    class BillboardLine;
    class MeshShape;
}  // namespace rviz

namespace gafro_rviz_plugins
{
    /// How shapes are drawn (the displays' properties). Lengths in metres.
    struct Style
    {
        Ogre::ColourValue color = Ogre::ColourValue(1.0f, 1.0f, 1.0f, 1.0f);
        double point_size = 0.05;   // diameter of a point
        double line_length = 2.0;   // the piece of an infinite line that is drawn
        double line_width = 0.01;   // lines, circles and the segment of a point pair
        double plane_size = 1.0;    // side of the square drawn of a plane
        int resolution = 32;        // segments of a circle, of a sphere around its axis
        /// Spheres (and points) as camera-facing billboards wearing a shaded disc (2 triangles each) instead
        /// of tessellated meshes: what keeps thousands of them interactive on a software renderer.
        bool sphere_billboards = false;
    };

    class PrimitiveVisual
    {
      public:
        PrimitiveVisual(Ogre::SceneManager *scene_manager, Ogre::SceneNode *parent);
        ~PrimitiveVisual();
        PrimitiveVisual(const PrimitiveVisual &) = delete;
        PrimitiveVisual &operator=(const PrimitiveVisual &) = delete;

        /// The pose of the message's frame in rviz's fixed frame.
        void setFramePose(const Ogre::Vector3 &position, const Ogre::Quaternion &orientation);
        void setShapes(std::vector<Shape> shapes);
        /// Builds the Ogre geometry; `focus` (in the fixed frame) centres the pieces of lines and planes,
        /// without one they are centred near the origin of the message's frame (defaultFocusRay there).
        void build(const Style &style, const std::optional<Ray> &focus);
        /// Whether the pieces of its lines and planes were centred for a focus within `tolerance` of this one.
        bool builtFor(const std::optional<Ray> &focus, double tolerance) const;
        void setColor(const Ogre::ColourValue &color);
        /// True when it holds a line or a plane, whose drawn piece follows the focus.
        bool followsFocus() const;
        /// The spheres and points it draws (what decides between meshes and billboards).
        std::size_t roundShapeCount() const;

      private:
        Ray toFrame(const Ray &focus) const;
        void destroyBillboards();
        // The steps of build: the one mesh of all surfaces, the billboards of the round shapes (centre and
        // radius of each) when they are drawn as billboards, the one billboard line of all curves.
        void buildSurfaces(const Mesh &mesh);
        void buildBillboards(const std::vector<std::pair<Vector3, double>> &discs, const Style &style);
        void buildCurves(const Polylines &curves, const Style &style);

        Ogre::SceneManager *scene_manager_;
        Ogre::SceneNode *node_;
        std::unique_ptr<rviz::MeshShape> surfaces_;
        std::unique_ptr<rviz::BillboardLine> curves_;
        Ogre::BillboardSet *billboards_ = nullptr;
        std::vector<Shape> shapes_;
        Ogre::ColourValue color_;
        std::optional<Ray> built_focus_;
    };
}  // namespace gafro_rviz_plugins
