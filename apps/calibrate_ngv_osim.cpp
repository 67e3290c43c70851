// Calibrated .osim of `sinew calibrate --method ngv` (see calibrate_ngv.hpp).
#include "calibrate_ngv.hpp"

#include <sinew/wrapping/surfaces_shapes.hpp>

#include <pugixml.hpp>

#include <unistd.h>

#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace sinew::app::calib {

namespace {

std::string num(double x) {
  std::ostringstream os;
  os.precision(17);
  os << x;
  return os.str();
}
std::string vec3(const Eigen::Vector3d& v) { return num(v[0]) + " " + num(v[1]) + " " + num(v[2]); }

void setChild(pugi::xml_node n, const char* name, const std::string& text) {
  pugi::xml_node c = n.child(name);
  if (!c) c = n.append_child(name);
  c.text().set(text.c_str());
}

}  // namespace

void writeNgvCalibratedOsim(const std::string& in_osim, const std::vector<wrapping::MuscleDescription>& muscles,
                            const std::string& out_osim) {
  pugi::xml_document doc;
  const pugi::xml_parse_result pr = doc.load_file(in_osim.c_str(), pugi::parse_default | pugi::parse_comments);
  if (!pr) throw std::runtime_error(in_osim + ": cannot parse XML: " + pr.description());
  pugi::xml_node model = doc.child("OpenSimDocument").child("Model");
  if (!model) throw std::runtime_error(in_osim + ": no <OpenSimDocument><Model>");
  for (const wrapping::MuscleDescription& d : muscles) {
    const std::string who = in_osim + ": muscle '" + d.muscle + "'";
    pugi::xml_node mus;
    for (pugi::xml_node c : model.child("ForceSet").child("objects").children())
      if (d.muscle == c.attribute("name").value()) mus = c;
    if (!mus) throw std::runtime_error(who + ": not found under ForceSet/objects");
    pugi::xml_node gp = mus.child("GeometryPath");
    pugi::xml_node pts = gp.child("PathPointSet").child("objects");
    if (!pts) throw std::runtime_error(who + ": no GeometryPath/PathPointSet/objects (OpenSim 4 layout expected)");
    std::vector<pugi::xml_node> points;
    for (pugi::xml_node c = pts.first_child(); c; c = c.next_sibling())
      if (c.type() == pugi::node_element) points.push_back(c);
    if (points.size() != d.points.size())
      throw std::runtime_error(who + ": " + std::to_string(points.size()) + " path points in the file, " +
                               std::to_string(d.points.size()) + " calibrated");
    for (std::size_t i = 0; i < points.size(); ++i) setChild(points[i], "location", vec3(d.points[i].p_B));
    pugi::xml_node pwo = gp.child("PathWrapSet").child("objects");
    for (std::size_t oi = 0; oi < d.obstacles.size(); ++oi) {
      const wrapping::MuscleObstacle& o = d.obstacles[oi];
      int seg = -1;
      for (std::size_t k = 0; k < d.segment_obstacles.size(); ++k)
        for (int x : d.segment_obstacles[k])
          if (std::size_t(x) == oi) seg = int(k);
      pugi::xml_node src = model.select_node(("//WrapObjectSet/objects/*[@name='" + o.name + "']").c_str()).node();
      if (!src) throw std::runtime_error(who + ": wrap object '" + o.name + "' not found under a WrapObjectSet");
      const std::string copy_name = o.name + "_" + d.muscle;
      if (pugi::xml_node prev = src.parent().find_child_by_attribute("name", copy_name.c_str()))
        src.parent().remove_child(prev);
      pugi::xml_node w = src.parent().insert_copy_after(src, src);
      w.attribute("name").set_value(copy_name.c_str());
      setChild(w, "translation", vec3(o.translation_B));
      setChild(w, "xyz_body_rotation", vec3(o.euler_xyz));
      const wrapping::Surface* s = o.surface.get();
      if (const auto* c = dynamic_cast<const wrapping::CylinderSurface*>(s)) setChild(w, "radius", num(c->radius()));
      if (const auto* sp = dynamic_cast<const wrapping::SphereSurface*>(s)) setChild(w, "radius", num(sp->radius()));
      if (const auto* e = dynamic_cast<const wrapping::EllipsoidSurface*>(s)) setChild(w, "dimensions", vec3(e->radii()));
      if (const auto* t = dynamic_cast<const wrapping::TorusSurface*>(s)) {
        setChild(w, "outer_radius", num(t->majorRadius()));
        setChild(w, "inner_radius", num(t->minorRadius()));
      }
      pugi::xml_node pw;
      for (pugi::xml_node c : pwo.children())
        if (o.name == c.child_value("wrap_object")) pw = c;
      if (!pw) throw std::runtime_error(who + ": no PathWrap uses wrap object '" + o.name + "'");
      setChild(pw, "wrap_object", copy_name);
      if (seg >= 0) setChild(pw, "range", std::to_string(seg + 1) + " " + std::to_string(seg + 2));
    }
  }
  const std::string tmp = out_osim + ".tmp-" + std::to_string(::getpid());
  if (!doc.save_file(tmp.c_str(), "\t")) throw std::runtime_error(out_osim + ": write failed");
  if (std::rename(tmp.c_str(), out_osim.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw std::runtime_error(out_osim + ": rename failed");
  }
}

}  // namespace sinew::app::calib
