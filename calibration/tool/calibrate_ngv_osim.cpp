// Calibrated .osim of `sinew calibrate --method ngv` (see calibrate_ngv.hpp).
#include <sinew/calibration/errors.hpp>
#include "calibrate_ngv.hpp"

#include <sinew/calibration/osim_edit.hpp>
#include <sinew/wrapping/surfaces_shapes.hpp>

#include <stdexcept>

namespace sinew::calibration::tool {

namespace {

using calibration::setXmlChild;
using calibration::xmlNumber;
std::string vec3(const Eigen::Vector3d& v) { return calibration::xmlVec3(v[0], v[1], v[2]); }

}  // namespace

void writeNgvCalibratedOsim(const std::string& in_osim, const std::vector<wrapping::MuscleDescription>& muscles,
                            const std::string& out_osim) {
  const calibration::OsimEditor ed(in_osim);
  const pugi::xml_node model = ed.model();
  for (const wrapping::MuscleDescription& d : muscles) {
    const calibration::OsimEditor::MusclePath xp = ed.musclePath(d.muscle);
    const std::string& who = xp.who;
    const pugi::xml_node gp = xp.geometry_path;
    const std::vector<pugi::xml_node>& points = xp.points;
    if (points.size() != d.points.size())
      throw CalibrationError(who + ": " + std::to_string(points.size()) + " path points in the file, " +
                               std::to_string(d.points.size()) + " calibrated");
    for (std::size_t i = 0; i < points.size(); ++i) setXmlChild(points[i], "location", vec3(d.points[i].p_B));
    pugi::xml_node pwo = gp.child("PathWrapSet").child("objects");
    for (std::size_t oi = 0; oi < d.obstacles.size(); ++oi) {
      const wrapping::MuscleObstacle& o = d.obstacles[oi];
      int seg = -1;
      for (std::size_t k = 0; k < d.segment_obstacles.size(); ++k)
        for (int x : d.segment_obstacles[k])
          if (std::size_t(x) == oi) seg = int(k);
      pugi::xml_node src = calibration::selectNamed(model, "//WrapObjectSet/objects/*[@name=$name]", o.name);
      if (!src) throw CalibrationError(who + ": wrap object '" + o.name + "' not found under a WrapObjectSet");
      const std::string copy_name = o.name + "_" + d.muscle;
      if (pugi::xml_node prev = src.parent().find_child_by_attribute("name", copy_name.c_str()))
        src.parent().remove_child(prev);
      pugi::xml_node w = src.parent().insert_copy_after(src, src);
      w.attribute("name").set_value(copy_name.c_str());
      setXmlChild(w, "translation", vec3(o.translation_B));
      setXmlChild(w, "xyz_body_rotation", vec3(o.euler_xyz));
      const wrapping::Surface* s = o.surface.get();
      if (const auto* c = dynamic_cast<const wrapping::CylinderSurface*>(s))
        setXmlChild(w, "radius", xmlNumber(c->radius()));
      if (const auto* sp = dynamic_cast<const wrapping::SphereSurface*>(s))
        setXmlChild(w, "radius", xmlNumber(sp->radius()));
      if (const auto* e = dynamic_cast<const wrapping::EllipsoidSurface*>(s))
        setXmlChild(w, "dimensions", vec3(e->radii()));
      if (const auto* t = dynamic_cast<const wrapping::TorusSurface*>(s)) {
        setXmlChild(w, "outer_radius", xmlNumber(t->majorRadius()));
        setXmlChild(w, "inner_radius", xmlNumber(t->minorRadius()));
      }
      pugi::xml_node pw;
      for (pugi::xml_node c : pwo.children())
        if (o.name == c.child_value("wrap_object")) pw = c;
      if (!pw) throw CalibrationError(who + ": no PathWrap uses wrap object '" + o.name + "'");
      setXmlChild(pw, "wrap_object", copy_name);
      if (seg >= 0) setXmlChild(pw, "range", std::to_string(seg + 1) + " " + std::to_string(seg + 2));
    }
  }
  ed.save(out_osim);
}

}  // namespace sinew::calibration::tool
