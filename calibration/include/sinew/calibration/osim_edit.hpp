// Editing muscle paths of an OpenSim 4 .osim in place (XML kept, comments too):
// shared by both calibration methods' writers (osim_output.hpp for obstacle-set
// paths, calibration/tool/calibrate_ngv_osim.cpp for NGV paths).
#pragma once

#include <pugixml.hpp>

#include <string>
#include <vector>

namespace sinew::calibration {

class OsimEditor {
 public:
  /// Parses `in_osim`; throws CalibrationError naming the file when it is not
  /// XML or has no <OpenSimDocument><Model>.
  explicit OsimEditor(std::string in_osim);

  pugi::xml_node model() const { return model_; }
  const std::string& file() const { return file_; }

  struct MusclePath {
    std::string who;                   ///< "<file>: muscle '<name>'" for error messages
    pugi::xml_node muscle, geometry_path, points_parent;
    std::vector<pugi::xml_node> points;  ///< PathPointSet/objects elements, in path order
  };
  /// The muscle under ForceSet/objects and its GeometryPath/PathPointSet/objects;
  /// throws naming the file and muscle when either is missing.
  MusclePath musclePath(const std::string& muscle) const;

  /// Writes the document to `out_osim` atomically (temp file in the same
  /// directory, then rename); throws naming out_osim on failure.
  void save(const std::string& out_osim) const;

 private:
  std::string file_;
  pugi::xml_document doc_;
  pugi::xml_node model_;
};

/// First node matching `xpath` under root, where `$name` in the expression stands
/// for `name` as an XPath string variable (so a name with quotes still matches),
/// e.g. selectNamed(model, "BodySet/objects/Body[@name=$name]", "r_humerus").
pugi::xml_node selectNamed(pugi::xml_node root, const char* xpath, const std::string& name);

/// Sets (creating if needed) the text of child element `name` of n.
void setXmlChild(pugi::xml_node n, const char* name, const std::string& text);
/// x with 17 significant digits (round-trips doubles).
std::string xmlNumber(double x);
/// "a b c" with xmlNumber each.
std::string xmlVec3(double a, double b, double c);

}  // namespace sinew::calibration
