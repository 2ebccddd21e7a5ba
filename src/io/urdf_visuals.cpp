// A URDF's visual geometry (urdf_visuals.hpp), read by urdfdom.
#include "heeltoe/io/urdf_visuals.hpp"

#include "heeltoe/core/error.hpp"
#include "urdf_document.hpp"

namespace heeltoe {

UrdfDrawing read_urdf_drawing(const std::string& xml, const std::string& source) {
  const detail::UrdfDocument document(xml, source);
  const urdf::ModelInterfaceSharedPtr& urdf = document.model;
  if (!urdf) throw ModelError("URDF '" + source + "': failed to parse its visual geometry");
  UrdfDrawing drawing;
  std::vector<UrdfVisual>& out = drawing.visuals;
  std::vector<urdf::LinkSharedPtr> links;
  urdf->getLinks(links);
  for (const urdf::LinkSharedPtr& link : links) {
    drawing.links.push_back(link->name);
    for (const urdf::VisualSharedPtr& v : link->visual_array) {
      if (!v || !v->geometry) continue;
      UrdfVisual visual;
      visual.link = link->name;
      visual.origin = detail::to_transform(v->origin);
      switch (v->geometry->type) {
        case urdf::Geometry::BOX: {
          const auto& box = static_cast<const urdf::Box&>(*v->geometry);
          visual.shape = UrdfVisual::Shape::Box;
          visual.size = Vector3(box.dim.x, box.dim.y, box.dim.z);
          break;
        }
        case urdf::Geometry::CYLINDER: {
          const auto& c = static_cast<const urdf::Cylinder&>(*v->geometry);
          visual.shape = UrdfVisual::Shape::Cylinder;
          visual.radius = c.radius;
          visual.length = c.length;
          break;
        }
        case urdf::Geometry::SPHERE:
          visual.shape = UrdfVisual::Shape::Sphere;
          visual.radius = static_cast<const urdf::Sphere&>(*v->geometry).radius;
          break;
        case urdf::Geometry::MESH:
          visual.shape = UrdfVisual::Shape::Mesh;
          visual.mesh = static_cast<const urdf::Mesh&>(*v->geometry).filename;
          break;
      }
      urdf::MaterialSharedPtr material = v->material;
      if (!material && !v->material_name.empty()) material = urdf->getMaterial(v->material_name);
      if (material) {
        visual.has_color = true;
        visual.rgba[0] = material->color.r;
        visual.rgba[1] = material->color.g;
        visual.rgba[2] = material->color.b;
        visual.rgba[3] = material->color.a;
      }
      out.push_back(std::move(visual));
    }
  }
  // urdfdom's links own their children through shared pointers; the tree is freed with the model (no loops: the
  // caller's load_urdf_string has refused those).
  return drawing;
}

}  // namespace heeltoe
