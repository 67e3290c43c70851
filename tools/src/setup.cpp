// Reading OpenSim tool setup files (see setup.hpp). Property names and their
// meaning follow OpenSim's InverseDynamicsTool, AnalyzeTool, ForwardTool and the
// StaticOptimization / JointReaction / MuscleAnalysis / InverseDynamics analyses.
#include <sinew/models/errors.hpp>
#include <sinew/tools/setup.hpp>

#include <pugixml.hpp>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <sstream>

namespace sinew::tools {

namespace fs = std::filesystem;
using models::ParseError;

namespace {

std::string trim(const std::string& s) {
  size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return s.substr(a, b - a);
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

std::vector<std::string> words(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> w;
  for (std::string t; in >> t;) w.push_back(t);
  return w;
}

// One property element: its text, line for messages.
class Reader {
 public:
  Reader(const std::string& setup, const std::string& text) : setup_(setup), text_(text) {}

  std::string where(const pugi::xml_node& n) const {
    const ptrdiff_t off = n.offset_debug();
    int line = 1;
    for (ptrdiff_t i = 0; i < off && i < static_cast<ptrdiff_t>(text_.size()); ++i) line += text_[i] == '\n';
    return setup_ + ":" + std::to_string(line) + ": <" + n.name() + ">";
  }
  std::string text(const pugi::xml_node& n) const { return trim(n.child_value()); }

  double number(const pugi::xml_node& n) const {
    const std::string t = lower(text(n));
    if (t == "inf" || t == "infinity") return HUGE_VAL;
    if (t == "-inf" || t == "-infinity") return -HUGE_VAL;
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(t.c_str(), &end);
    if (t.empty() || *end != '\0' || errno == ERANGE || v != v)
      throw ParseError(where(n) + ": expected a number, got '" + text(n) + "'");
    return v;
  }
  int integer(const pugi::xml_node& n) const {
    const double v = number(n);
    if (v != static_cast<int>(v)) throw ParseError(where(n) + ": expected an integer, got '" + text(n) + "'");
    return static_cast<int>(v);
  }
  bool boolean(const pugi::xml_node& n) const {
    const std::string t = lower(text(n));
    if (t == "true" || t == "1") return true;
    if (t == "false" || t == "0") return false;
    throw ParseError(where(n) + ": expected true or false, got '" + text(n) + "'");
  }
  // A file property: resolved against the setup's folder; empty text = none.
  std::string file(const pugi::xml_node& n) const {
    const std::string t = text(n);
    if (t.empty() || lower(t) == "unassigned") return "";
    std::string p = resolveSetupPath(setup_, t);
    std::error_code ec;
    if (!fs::is_regular_file(p, ec))
      throw ParseError(where(n) + ": file '" + t + "' not found (resolved against the setup's folder: " + p + ")");
    return p;
  }

 private:
  const std::string& setup_;
  const std::string& text_;
};

const std::set<std::string>& commonIgnored() {
  static const std::set<std::string> s{"output_precision", "defaults", "input_directory",
                                       "maximum_number_of_integrator_steps", "maximum_integrator_step_size",
                                       "minimum_integrator_step_size", "coordinates_in_degrees",
                                       "use_specified_dt", "print_result_files"};
  return s;
}

std::optional<double> lowpass(const Reader& r, const pugi::xml_node& n) {
  const double v = r.number(n);
  if (v < 0) return std::nullopt;  // OpenSim: a negative value = no filtering
  if (v == 0) throw ParseError(r.where(n) + ": expected a cut-off > 0 Hz or a negative value (no filter), got 0");
  return v;
}

// Properties every tool shares. Returns false when `n` is not one of them.
bool readCommon(const Reader& r, const pugi::xml_node& n, ToolSetup& s) {
  const std::string tag = n.name();
  if (tag == "model_file") s.model_file = r.file(n);
  else if (tag == "results_directory") {
    const std::string t = r.text(n);
    s.results_directory = resolveSetupPath(s.setup_file, t.empty() ? "." : t);
  } else if (tag == "replace_force_set") s.replace_force_set = r.boolean(n);
  else if (tag == "force_set_files") {
    for (const auto& w : words(r.text(n))) {
      const std::string p = resolveSetupPath(s.setup_file, w);
      std::error_code ec;
      if (!fs::is_regular_file(p, ec))
        throw ParseError(r.where(n) + ": file '" + w + "' not found (resolved against the setup's folder: " + p + ")");
      s.force_set_files.push_back(p);
    }
  } else if (tag == "initial_time") s.initial_time = r.number(n);
  else if (tag == "final_time") s.final_time = r.number(n);
  else if (tag == "external_loads_file") s.external_loads_file = r.file(n);
  else if (tag == "coordinates_file") s.coordinates_file = r.file(n);
  else if (tag == "states_file") s.states_file = r.file(n);
  else if (tag == "speeds_file") s.speeds_file = r.file(n);
  else if (tag == "lowpass_cutoff_frequency_for_coordinates") s.lowpass_hz = lowpass(r, n);
  else if (tag == "solve_for_equilibrium_for_auxiliary_states") s.solve_for_equilibrium = r.boolean(n);
  else if (tag == "integrator_error_tolerance") s.integrator_error_tolerance = r.number(n);
  else if (tag == "ControllerSet") {
    // OpenSim 4 ForwardTool: the controls come from a ControlSetController's controls_file.
    for (const auto& c : n.child("objects").children()) {
      if (c.type() != pugi::node_element) continue;
      const pugi::xml_node f = c.child("controls_file");
      if (std::string(c.name()) == "ControlSetController" && f && s.kind == ToolKind::Forward)
        s.controls_file = r.file(f);
      else
        s.ignored.push_back(std::string("ControllerSet: ") + c.name() + " (not used by this tool in Sinew)");
    }
  } else if (commonIgnored().count(tag)) {
  } else return false;
  return true;
}

AnalysisSetup readAnalysis(const Reader& r, const pugi::xml_node& a, ToolSetup& s) {
  AnalysisSetup an;
  an.type = a.name();
  an.name = a.attribute("name").as_string(an.type.c_str());
  static const std::set<std::string> supported{"StaticOptimization", "JointReaction", "MuscleAnalysis",
                                               "InverseDynamics"};
  if (!supported.count(an.type))
    throw ParseError(r.where(a) + ": the analysis " + an.type +
                     " is not supported (supported: StaticOptimization, JointReaction, MuscleAnalysis, "
                     "InverseDynamics)");
  for (const auto& n : a.children()) {
    if (n.type() != pugi::node_element) continue;
    const std::string tag = n.name();
    if (tag == "on") an.on = r.boolean(n);
    else if (tag == "start_time") an.start_time = r.number(n);
    else if (tag == "end_time") an.end_time = r.number(n);
    else if (tag == "step_interval") {
      an.step_interval = r.integer(n);
      if (an.step_interval < 1) throw ParseError(r.where(n) + ": expected an integer >= 1");
    } else if (tag == "in_degrees") {
      if (!r.boolean(n)) s.ignored.push_back(an.name + ".in_degrees=false (results are written in degrees)");
    } else if (tag == "use_model_force_set") an.use_model_force_set = r.boolean(n);
    else if (tag == "activation_exponent") an.activation_exponent = r.number(n);
    else if (tag == "use_muscle_physiology") an.use_muscle_physiology = r.boolean(n);
    else if (tag == "optimizer_convergence_criterion") an.convergence_criterion = r.number(n);
    else if (tag == "optimizer_max_iterations") an.max_iterations = r.integer(n);
    else if (tag == "joint_names") an.joint_names = words(r.text(n));
    else if (tag == "apply_on_bodies") an.apply_on_bodies = words(r.text(n));
    else if (tag == "express_in_frame") an.express_in_frame = words(r.text(n));
    else if (tag == "forces_file") an.forces_file = r.file(n);
    else if (tag == "muscle_list" || tag == "moment_arm_coordinate_list") {
      const auto w = words(r.text(n));
      if (!(w.empty() || (w.size() == 1 && lower(w[0]) == "all")))
        s.ignored.push_back(an.name + "." + tag + " (all muscles and coordinates are written)");
    } else if (tag == "compute_moments") {
      if (r.boolean(n)) s.ignored.push_back(an.name + ".compute_moments (moments are not written)");
    } else s.unknown.push_back(an.name + "." + tag);
  }
  if (an.joint_names.empty()) an.joint_names = {"all"};
  if (an.apply_on_bodies.empty()) an.apply_on_bodies = {"child"};
  if (an.express_in_frame.empty()) an.express_in_frame = {"ground"};
  return an;
}

void readAnalysisSet(const Reader& r, const pugi::xml_node& set, ToolSetup& s) {
  for (const auto& a : set.child("objects").children())
    if (a.type() == pugi::node_element) s.analyses.push_back(readAnalysis(r, a, s));
}

}  // namespace

std::string resolveSetupPath(const std::string& setup_file, const std::string& p) {
  std::string q = p;
  std::replace(q.begin(), q.end(), '\\', '/');
  const fs::path path(q);
  if (path.is_absolute()) return path.lexically_normal().string();
  const fs::path base = fs::path(setup_file).parent_path();
  return (base / path).lexically_normal().string();
}

ToolSetup readSetup(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw ParseError(path + ": setup file not found");
  if (!fs::is_regular_file(path, ec)) throw ParseError(path + ": is not a regular file (expected an OpenSim setup XML)");
  pugi::xml_document doc;
  const pugi::xml_parse_result res = doc.load_file(path.c_str(), pugi::parse_default & ~pugi::parse_escapes);
  if (!res) throw ParseError(path + ": not an XML file: " + res.description() + " at byte " + std::to_string(res.offset));
  std::string text;
  {
    FILE* f = std::fopen(path.c_str(), "rb");
    if (f) {
      char buf[65536];
      for (size_t k; (k = std::fread(buf, 1, sizeof buf, f)) > 0;) text.append(buf, k);
      std::fclose(f);
    }
  }
  const Reader r(path, text);
  pugi::xml_node tool = doc.document_element();
  if (std::string(tool.name()) == "OpenSimDocument") tool = tool.find_child([](const pugi::xml_node& n) {
    return n.type() == pugi::node_element;
  });
  ToolSetup s;
  s.setup_file = path;
  s.element = tool ? tool.name() : "";
  s.name = tool.attribute("name").as_string();
  if (s.element == "InverseDynamicsTool") s.kind = ToolKind::InverseDynamics;
  else if (s.element == "AnalyzeTool") s.kind = ToolKind::Analyze;
  else if (s.element == "ForwardTool") s.kind = ToolKind::Forward;
  else if (s.element == "CMCTool")
    throw ParseError(r.where(tool) + ": ComputedMuscleControl is not supported (yet); supported tools: "
                     "InverseDynamicsTool, AnalyzeTool (StaticOptimization, JointReaction, MuscleAnalysis, "
                     "InverseDynamics), ForwardTool");
  else
    throw ParseError(path + ": the tool element <" + s.element +
                     "> is not supported; supported tools: InverseDynamicsTool, AnalyzeTool, ForwardTool");
  // results_directory first: other properties do not depend on it, but its default does on the setup.
  s.results_directory = resolveSetupPath(path, "Results");
  for (const auto& n : tool.children()) {
    if (n.type() != pugi::node_element) continue;
    if (readCommon(r, n, s)) continue;
    const std::string tag = n.name();
    if (s.kind == ToolKind::InverseDynamics && tag == "time_range") {
      const auto w = words(r.text(n));
      if (w.size() != 2) throw ParseError(r.where(n) + ": expected two times (start end), got '" + r.text(n) + "'");
      char* e0 = nullptr;
      char* e1 = nullptr;
      const double t0 = std::strtod(w[0].c_str(), &e0), t1 = std::strtod(w[1].c_str(), &e1);
      if (*e0 || *e1) throw ParseError(r.where(n) + ": expected two numbers, got '" + r.text(n) + "'");
      s.initial_time = t0;
      s.final_time = t1;
    } else if (s.kind == ToolKind::InverseDynamics && tag == "forces_to_exclude") {
      s.forces_to_exclude = words(r.text(n));
    } else if (s.kind == ToolKind::InverseDynamics && tag == "output_gen_force_file") {
      const std::string t = r.text(n);
      if (!t.empty()) s.output_gen_force_file = t;
    } else if (s.kind == ToolKind::InverseDynamics &&
               (tag == "joints_to_report_body_forces" || tag == "output_body_forces_file")) {
      if (!r.text(n).empty()) s.ignored.push_back(tag + " (body forces at joints are not written)");
    } else if (tag == "AnalysisSet") {
      readAnalysisSet(r, n, s);
    } else if (s.kind == ToolKind::Forward && tag == "controls_file") {
      s.controls_file = r.file(n);
    } else {
      s.unknown.push_back(tag);
    }
  }
  if (s.model_file.empty()) throw ParseError(r.where(tool) + ": model_file is empty (expected an .osim file)");
  if (s.kind == ToolKind::Forward && s.controls_file.empty())
    throw ParseError(r.where(tool) + ": no controls (expected controls_file or a ControlSetController's controls_file)");
  if (s.kind != ToolKind::Forward && s.coordinates_file.empty() && s.states_file.empty())
    throw ParseError(r.where(tool) + ": neither coordinates_file nor states_file is given");
  return s;
}

}  // namespace sinew::tools
