// .osim path editing (see osim_edit.hpp).
#include <sinew/calibration/errors.hpp>
#include <sinew/models/io.hpp>
#include <sinew/calibration/osim_edit.hpp>

#include <unistd.h>

#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace sinew::calibration {

OsimEditor::OsimEditor(std::string in_osim) : file_(std::move(in_osim)) {
  const pugi::xml_parse_result pr = doc_.load_file(file_.c_str(), pugi::parse_default | pugi::parse_comments);
  if (!pr) throw CalibrationError(file_ + ": cannot parse XML: " + pr.description());
  model_ = doc_.child("OpenSimDocument").child("Model");
  if (!model_) throw CalibrationError(file_ + ": no <OpenSimDocument><Model>");
}

OsimEditor::MusclePath OsimEditor::musclePath(const std::string& muscle) const {
  MusclePath mp;
  mp.who = file_ + ": muscle '" + muscle + "'";
  for (pugi::xml_node c : model_.child("ForceSet").child("objects").children())
    if (muscle == c.attribute("name").value()) mp.muscle = c;
  if (!mp.muscle) throw CalibrationError(mp.who + ": not found under ForceSet/objects");
  mp.geometry_path = mp.muscle.child("GeometryPath");
  mp.points_parent = mp.geometry_path.child("PathPointSet").child("objects");
  if (!mp.points_parent)
    throw CalibrationError(mp.who + ": no GeometryPath/PathPointSet/objects (OpenSim 4 layout expected)");
  for (pugi::xml_node c = mp.points_parent.first_child(); c; c = c.next_sibling())
    if (c.type() == pugi::node_element) mp.points.push_back(c);
  return mp;
}

void OsimEditor::save(const std::string& out_osim) const {
  std::ostringstream text;
  doc_.save(text, "\t");
  models::writeTextFileAtomically(out_osim, text.str());
}

void setXmlChild(pugi::xml_node n, const char* name, const std::string& text) {
  pugi::xml_node c = n.child(name);
  if (!c) c = n.append_child(name);
  c.text().set(text.c_str());
}

std::string xmlNumber(double x) {
  std::ostringstream os;
  os.precision(17);
  os << x;
  return os.str();
}

std::string xmlVec3(double a, double b, double c) { return xmlNumber(a) + " " + xmlNumber(b) + " " + xmlNumber(c); }

pugi::xml_node selectNamed(pugi::xml_node root, const char* xpath, const std::string& name) {
  pugi::xpath_variable_set vars;
  vars.set("name", name.c_str());
  const pugi::xpath_query query(xpath, &vars);
  return root.select_node(query).node();
}

}  // namespace sinew::calibration
