// Calibrated .osim output (see osim_output.hpp).
#include <sinew/calibration/errors.hpp>
#include <sinew/calibration/osim_output.hpp>
#include <sinew/calibration/osim_edit.hpp>

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace sinew::calibration {


void writeCalibratedOsim(const std::string& in_osim, const std::vector<CalibratedMuscle>& muscles,
                         const std::vector<std::string>& body_names, const std::string& out_osim) {
  const OsimEditor ed(in_osim);
  const pugi::xml_node model = ed.model();
  for (const auto& cm : muscles) {
    const MusclePath& mp = *cm.path;
    const OsimEditor::MusclePath xp = ed.musclePath(mp.muscle);
    const std::string& who = xp.who;
    pugi::xml_node gp = xp.geometry_path;
    pugi::xml_node pts = xp.points_parent;
    const std::vector<pugi::xml_node>& points = xp.points;
    for (const auto& a : mp.anchors) {
      if (a.model_point < 0 || a.model_point >= static_cast<int>(points.size()))
        throw CalibrationError(who + ": path point " + std::to_string(a.model_point + 1) + " not in the file");
      const Eigen::Vector3d u = 1e-3 * cm.p.segment<3>(a.param);
      setXmlChild(points[a.model_point], "location", xmlVec3(u[0], u[1], u[2]));
    }
    const bool drop_via = mp.kind != StructureKind::Original;
    if (drop_via)
      for (size_t i = 1; i + 1 < points.size(); ++i) pts.remove_child(points[i]);
    // PathWraps: replaced by one per calibrated cylinder; others of the model stay
    // only if their segment was not calibrated (original structure, rigid segments).
    pugi::xml_node pws = gp.child("PathWrapSet");
    if (!pws) pws = gp.append_child("PathWrapSet");
    pugi::xml_node pwo = pws.child("objects");
    if (!pwo) pwo = pws.append_child("objects");
    std::vector<pugi::xml_node> old;
    for (pugi::xml_node c = pwo.first_child(); c; c = c.next_sibling())
      if (c.type() == pugi::node_element) old.push_back(c);
    for (auto& c : old) {
      const std::string wo = c.child_value("wrap_object");
      bool replaced = drop_via || std::count(mp.idle_wrap_objects.begin(), mp.idle_wrap_objects.end(), wo) > 0;
      for (const auto& cd : mp.cylinders) replaced = replaced || cd.source == wo;
      if (replaced) pwo.remove_child(c);
    }
    for (size_t ci = 0; ci < mp.cylinders.size(); ++ci) {
      const CylinderDef& cd = mp.cylinders[ci];
      const std::string& bname = body_names.at(static_cast<size_t>(cd.body));
      pugi::xml_node body = selectNamed(model, "BodySet/objects/Body[@name=$name]", bname);
      if (!body) body = selectNamed(model, "Ground[@name=$name]", bname);
      if (!body) throw CalibrationError(in_osim + ": body '" + bname + "' not found (for " + cd.name + ")");
      pugi::xml_node wos = body.child("WrapObjectSet");
      if (!wos) {
        wos = body.append_child("WrapObjectSet");
        wos.append_attribute("name") = "wrapobjectset";
      }
      pugi::xml_node wobj = wos.child("objects");
      if (!wobj) wobj = wos.append_child("objects");
      if (pugi::xml_node prev = selectNamed(wobj, "WrapCylinder[@name=$name]", cd.name)) wobj.remove_child(prev);
      pugi::xml_node wc = wobj.append_child("WrapCylinder");
      wc.append_attribute("name") = cd.name.c_str();
      const double* q = cm.p.data() + cd.param;
      const WrittenCylinder wcyl = ci < cm.cylinders.size() ? cm.cylinders[ci] : WrittenCylinder{};
      setXmlChild(wc, "active", "true");
      // Body-fixed XYZ (alpha, beta, gamma) = Rx(alpha) Ry(beta) Rz(gamma): gamma
      // turns the frame about the cylinder's own axis (path_structure's frame is
      // Rx(alpha) Ry(beta), see cylinderFrame).
      const bool one_sided = wcyl.wraps > 0 && wcyl.one_sided;
      setXmlChild(wc, "xyz_body_rotation", xmlVec3(q[4], q[5], one_sided ? wcyl.gamma : 0.0));
      setXmlChild(wc, "translation", xmlVec3(1e-3 * q[1], 1e-3 * q[2], 1e-3 * q[3]));
      setXmlChild(wc, "quadrant", one_sided ? "x" : "all");
      std::ostringstream len;  // default precision: "0.1"
      len << std::max(kWrittenCylinderLength, wcyl.length);
      setXmlChild(wc, "radius", xmlNumber(1e-3 * q[0]));
      setXmlChild(wc, "length", len.str());
      pugi::xml_node pw = pwo.append_child("PathWrap");
      pw.append_attribute("name") = ("pathwrap_" + cd.name).c_str();
      setXmlChild(pw, "wrap_object", cd.name);
      setXmlChild(pw, "method", "hybrid");
      const int a = drop_via ? 1 : cd.segment_first_point;
      setXmlChild(pw, "range", std::to_string(a) + " " + std::to_string(a + 1));
    }
  }
  ed.save(out_osim);
}

}  // namespace sinew::calibration
