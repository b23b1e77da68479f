#include "primitive_visual.hpp"

#include <OgreBillboard.h>
#include <OgreBillboardSet.h>
#include <OgreHardwarePixelBuffer.h>
#include <OgreMaterial.h>
#include <OgreMaterialManager.h>
#include <OgreTechnique.h>
#include <OgreTextureManager.h>
#include <OgreSceneManager.h>
#include <OgreSceneNode.h>
#include <rviz/ogre_helpers/billboard_line.h>
#include <rviz/ogre_helpers/mesh_shape.h>

#include <algorithm>

namespace gafro_rviz_plugins
{
    namespace
    {
        Ogre::Vector3 ogre(const Vector3 &v)
        {
            return { static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z()) };
        }

        Vector3 eigen(const Ogre::Vector3 &v)
        {
            return { v.x, v.y, v.z };
        }

        /// Points are small spheres: a coarse tessellation is enough.
        int pointResolution(const Style &style)
        {
            return std::min(style.resolution, 12);
        }

        /// A sphere in the billboard set: its centre and radius.
        using Disc = std::pair<Vector3, double>;

        /// The billboard material (opaque: alpha-tested, depth-writing; or blended for Alpha < 1), made once.
        const std::string &impostorMaterial(bool transparent)
        {
            static const std::string opaque = "gafro_rviz_plugins/SphereImpostor", blended = "gafro_rviz_plugins/SphereImpostorBlended";
            auto &materials = Ogre::MaterialManager::getSingleton();
            if (!materials.resourceExists(opaque, Ogre::ResourceGroupManager::DEFAULT_RESOURCE_GROUP_NAME))
            {
                constexpr int size = 128;
                const std::vector<std::uint8_t> texels = sphereImpostorTexture(size);
                Ogre::TexturePtr texture = Ogre::TextureManager::getSingleton().createManual(
                  "gafro_rviz_plugins/SphereImpostorTexture", Ogre::ResourceGroupManager::DEFAULT_RESOURCE_GROUP_NAME, Ogre::TEX_TYPE_2D, size, size,
                  0, Ogre::PF_BYTE_RGBA);
                const Ogre::PixelBox box(size, size, 1, Ogre::PF_BYTE_RGBA, const_cast<std::uint8_t *>(texels.data()));
                texture->getBuffer()->blitFromMemory(box);
                for (const std::string *name : { &opaque, &blended })
                {
                    Ogre::MaterialPtr m = materials.create(*name, Ogre::ResourceGroupManager::DEFAULT_RESOURCE_GROUP_NAME);
                    Ogre::Pass *pass = m->getTechnique(0)->getPass(0);
                    pass->setLightingEnabled(false);
                    pass->createTextureUnitState()->setTexture(texture);
                    if (name == &opaque)
                    {
                        pass->setAlphaRejectSettings(Ogre::CMPF_GREATER_EQUAL, 128);
                    }
                    else
                    {
                        pass->setSceneBlending(Ogre::SBT_TRANSPARENT_ALPHA);
                        pass->setDepthWriteEnabled(false);
                    }
                }
            }
            return transparent ? blended : opaque;
        }

        struct Builder
        {
            const Style &style;
            const Ray &focus;
            Mesh &mesh;
            Polylines &curves;
            std::vector<Disc> &discs;

            void round(const Vector3 &centre, double radius, int resolution) const
            {
                if (style.sphere_billboards)
                {
                    discs.emplace_back(centre, radius);
                }
                else
                {
                    appendSphere(mesh, centre, radius, resolution);
                }
            }

            void operator()(const PointShape &s) const
            {
                round(s.position, 0.5 * style.point_size, pointResolution(style));
            }

            void operator()(const PointPairShape &s) const
            {
                round(s.first, 0.5 * style.point_size, pointResolution(style));
                round(s.second, 0.5 * style.point_size, pointResolution(style));
                curves.push_back({ s.first, s.second });
            }

            void operator()(const LineShape &s) const
            {
                const auto segment = lineSegment(s.point, s.direction, focus, style.line_length);
                curves.push_back({ segment[0], segment[1] });
            }

            void operator()(const CircleShape &s) const
            {
                curves.push_back(circlePolyline(s.center, s.normal, s.radius, style.resolution));
            }

            void operator()(const PlaneShape &s) const
            {
                appendPlaneSquare(mesh, s.normal, s.distance, focus, style.plane_size);
            }

            void operator()(const SphereShape &s) const
            {
                round(s.center, s.radius, style.resolution);
            }
        };
    }  // namespace

    PrimitiveVisual::PrimitiveVisual(Ogre::SceneManager *scene_manager, Ogre::SceneNode *parent)
      : scene_manager_(scene_manager), node_(parent->createChildSceneNode())
    {}

    PrimitiveVisual::~PrimitiveVisual()
    {
        surfaces_.reset();
        curves_.reset();
        destroyBillboards();
        scene_manager_->destroySceneNode(node_);
    }

    void PrimitiveVisual::destroyBillboards()
    {
        if (billboards_)
        {
            scene_manager_->destroyBillboardSet(billboards_);
            billboards_ = nullptr;
        }
    }

    void PrimitiveVisual::setFramePose(const Ogre::Vector3 &position, const Ogre::Quaternion &orientation)
    {
        node_->setPosition(position);
        node_->setOrientation(orientation);
    }

    void PrimitiveVisual::setShapes(std::vector<Shape> shapes)
    {
        shapes_ = std::move(shapes);
    }

    Ray PrimitiveVisual::toFrame(const Ray &focus) const
    {
        const Ogre::Quaternion inverse = node_->getOrientation().Inverse();
        return { eigen(inverse * (ogre(focus.origin) - node_->getPosition())), eigen(inverse * ogre(focus.direction)) };
    }

    bool PrimitiveVisual::builtFor(const std::optional<Ray> &focus, double tolerance) const
    {
        if (focus.has_value() != built_focus_.has_value())
        {
            return false;
        }
        return !focus || ((focus->origin - built_focus_->origin).norm() <= tolerance &&
                          (focus->direction.normalized() - built_focus_->direction.normalized()).norm() <= 1e-3);
    }

    void PrimitiveVisual::build(const Style &style, const std::optional<Ray> &focus)
    {
        built_focus_ = focus;
        Mesh mesh;
        Polylines curves;
        std::vector<Disc> discs;
        const Ray local = focus ? toFrame(*focus) : defaultFocusRay();
        const Builder builder{ style, local, mesh, curves, discs };
        for (const Shape &shape : shapes_)
        {
            std::visit(builder, shape);
        }
        buildSurfaces(mesh);
        buildBillboards(discs, style);
        buildCurves(curves, style);
        setColor(style.color);
    }

    void PrimitiveVisual::buildSurfaces(const Mesh &mesh)
    {
        if (mesh.triangles.empty())
        {
            surfaces_.reset();
            return;
        }
        if (!surfaces_)
        {
            surfaces_ = std::make_unique<rviz::MeshShape>(scene_manager_, node_);
            // Every surface is closed (spheres) or has a face each way (planes): back faces are hidden,
            // otherwise a plane's two coincident faces fight over the depth buffer.
            surfaces_->getMaterial()->setCullingMode(Ogre::CULL_CLOCKWISE);
        }
        else
        {
            surfaces_->clear();
        }
        surfaces_->estimateVertexCount(mesh.positions.size());
        surfaces_->beginTriangles();
        for (std::size_t k = 0; k < mesh.positions.size(); ++k)
        {
            surfaces_->addVertex(ogre(mesh.positions[k]), ogre(mesh.normals[k]));
        }
        for (const auto &t : mesh.triangles)
        {
            surfaces_->addTriangle(t[0], t[1], t[2]);
        }
        surfaces_->endTriangles();
    }

    void PrimitiveVisual::buildBillboards(const std::vector<std::pair<Vector3, double>> &discs, const Style &style)
    {
        destroyBillboards();
        if (discs.empty())
        {
            return;
        }
        billboards_ = scene_manager_->createBillboardSet(discs.size());
        billboards_->setMaterialName(impostorMaterial(style.color.a < 1.0f));
        billboards_->setCullIndividually(false);
        for (const auto &[centre, radius] : discs)
        {
            Ogre::Billboard *b = billboards_->createBillboard(ogre(centre), style.color);
            b->setDimensions(static_cast<float>(2 * radius), static_cast<float>(2 * radius));
        }
        node_->attachObject(billboards_);
    }

    void PrimitiveVisual::buildCurves(const Polylines &curves, const Style &style)
    {
        if (curves.empty())
        {
            curves_.reset();
            return;
        }
        if (!curves_)
        {
            curves_ = std::make_unique<rviz::BillboardLine>(scene_manager_, node_);
        }
        curves_->clear();
        std::size_t longest = 0;
        for (const auto &c : curves)
        {
            longest = std::max(longest, c.size());
        }
        curves_->setNumLines(static_cast<std::uint32_t>(curves.size()));
        curves_->setMaxPointsPerLine(static_cast<std::uint32_t>(longest));
        curves_->setLineWidth(static_cast<float>(style.line_width));
        for (std::size_t k = 0; k < curves.size(); ++k)
        {
            if (k != 0)
            {
                curves_->newLine();
            }
            for (const Vector3 &p : curves[k])
            {
                curves_->addPoint(ogre(p), style.color);
            }
        }
    }

    void PrimitiveVisual::setColor(const Ogre::ColourValue &color)
    {
        color_ = color;
        if (surfaces_)
        {
            surfaces_->setColor(color.r, color.g, color.b, color.a);
        }
        if (curves_)
        {
            curves_->setColor(color.r, color.g, color.b, color.a);
        }
        if (billboards_)
        {
            billboards_->setMaterialName(impostorMaterial(color.a < 1.0f));
            for (unsigned k = 0; k < billboards_->getNumBillboards(); ++k)
            {
                billboards_->getBillboard(k)->setColour(color);
            }
        }
    }

    std::size_t PrimitiveVisual::roundShapeCount() const
    {
        std::size_t n = 0;
        for (const Shape &s : shapes_)
        {
            n += std::holds_alternative<PointShape>(s) || std::holds_alternative<SphereShape>(s) ? 1 : std::holds_alternative<PointPairShape>(s) ? 2 : 0;
        }
        return n;
    }

    bool PrimitiveVisual::followsFocus() const
    {
        return std::any_of(shapes_.begin(), shapes_.end(), [](const Shape &s) {
            return std::holds_alternative<LineShape>(s) || std::holds_alternative<PlaneShape>(s);
        });
    }
}  // namespace gafro_rviz_plugins
