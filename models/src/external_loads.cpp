// OpenSim ExternalLoads reader, column matching and interpolation (rules in
// sinew/models/external_loads.hpp).
#include <sinew/models/external_loads.hpp>

#include <algorithm>
#include <filesystem>
#include <pugixml.hpp>
#include <set>
#include <sstream>

#include "osim_xml.hpp"
#include "sinew/models/errors.hpp"
#include "sinew/models/io.hpp"

namespace sinew::models {
namespace {

namespace fs = std::filesystem;
using detail::XmlContext;

const char* const kWhich[3] = {"force", "point", "torque"};

std::string dataName(const ExternalLoads& L) {
  if (!L.data.source_file.empty()) return L.data.source_file;
  if (!L.datafile_path.empty()) return L.datafile_path;
  return L.data.name.empty() ? std::string("<external loads data>") : L.data.name;
}

// Columns whose label begins with `id` (OpenSim's prefix rule), exactly 3.
std::array<int, 3> matchColumns(const ExternalLoads& L, const ExternalForce& f, const char* which,
                                const std::string& id) {
  std::vector<int> found;
  for (size_t c = 0; c < L.data.labels.size(); ++c) {
    if (L.data.labels[c].compare(0, id.size(), id) == 0) found.push_back(static_cast<int>(c));
  }
  if (found.size() != 3) {
    std::ostringstream os;
    os << dataName(L) << ": ExternalForce '" << f.name << "': " << which << "_identifier '" << id << "' ";
    if (found.empty()) {
      os << "matches no column";
    } else {
      os << "matches " << found.size() << " columns (";
      for (size_t k = 0; k < found.size(); ++k) os << (k ? ", " : "") << L.data.labels[found[k]];
      os << ")";
    }
    // Name the conventional columns that are absent.
    std::vector<std::string> missing;
    for (const char* axis : {"x", "y", "z"}) {
      if (L.data.columnIndex(id + axis) < 0) missing.push_back(id + axis);
    }
    os << "; expected exactly 3 columns beginning with it (" << id << "x " << id << "y " << id << "z)";
    if (!missing.empty()) {
      os << ", missing column" << (missing.size() > 1 ? "s " : " ");
      for (size_t k = 0; k < missing.size(); ++k) os << (k ? ", " : "") << "'" << missing[k] << "'";
    }
    throw ParseError(os.str());
  }
  return {found[0], found[1], found[2]};
}

// Natural cubic spline second derivatives through (x, y) (n >= 4).
std::vector<double> naturalSpline(const std::vector<double>& x, const std::vector<double>& y) {
  const size_t n = x.size();
  std::vector<double> m(n, 0.0), c(n, 0.0), d(n, 0.0);
  // Tridiagonal system for m[1..n-2]; m[0] = m[n-1] = 0 (Thomas algorithm).
  for (size_t i = 1; i + 1 < n; ++i) {
    const double h0 = x[i] - x[i - 1], h1 = x[i + 1] - x[i];
    const double a = h0, b = 2 * (h0 + h1), cc = h1;
    const double r = 6 * ((y[i + 1] - y[i]) / h1 - (y[i] - y[i - 1]) / h0);
    const double denom = b - (i > 1 ? a * c[i - 1] : 0.0);
    c[i] = cc / denom;
    d[i] = (r - (i > 1 ? a * d[i - 1] : 0.0)) / denom;
  }
  for (size_t i = n - 2; i >= 1; --i) {
    m[i] = d[i] - (i + 2 < n ? c[i] * m[i + 1] : 0.0);
    if (i == 1) break;
  }
  return m;
}

std::string cleanPath(std::string p) {
  std::replace(p.begin(), p.end(), '\\', '/');
  return p;
}

bool isUnassigned(const std::string& s) { return s.empty() || s == "Unassigned"; }

}  // namespace

int ExternalLoads::findForce(const std::string& force_name) const {
  for (size_t i = 0; i < forces.size(); ++i)
    if (forces[i].name == force_name) return static_cast<int>(i);
  return -1;
}

void ExternalLoads::resolve() {
  if (data.rows() == 0) throw ParseError(dataName(*this) + ": no data rows (ExternalLoads '" + name + "')");
  const size_t nc = data.labels.size();
  std::vector<bool> used(nc, false);
  for (ExternalForce& f : forces) {
    if (!f.appliesForce() && !f.appliesTorque()) {
      throw ParseError((source_file.empty() ? dataName(*this) : source_file) + ": ExternalForce '" + f.name +
                       "': no force or torque identified (force_identifier and torque_identifier both empty)");
    }
    if (!f.appliesForce() && f.specifiesPoint()) {
      throw ParseError((source_file.empty() ? dataName(*this) : source_file) + ": ExternalForce '" + f.name +
                       "': point_identifier given without a force_identifier");
    }
    const std::string* ids[3] = {&f.force_identifier, &f.point_identifier, &f.torque_identifier};
    std::array<int, 3>* cols[3] = {&f.force_columns, &f.point_columns, &f.torque_columns};
    for (int k = 0; k < 3; ++k) {
      *cols[k] = {-1, -1, -1};
      if (ids[k]->empty()) continue;
      *cols[k] = matchColumns(*this, f, kWhich[k], *ids[k]);
      static const char kAxes[3] = {'x', 'y', 'z'};
      for (int a = 0; a < 3; ++a) {
        const std::string& label = data.labels[(*cols[k])[a]];
        used[(*cols[k])[a]] = true;
        if (label.empty() || (label.back() != kAxes[a] && label.back() != kAxes[a] - 'a' + 'A')) {
          warnings.push_back(dataName(*this) + ": ExternalForce '" + f.name + "': " + kWhich[k] +
                             " component " + kAxes[a] + " is column '" + label +
                             "' (OpenSim takes the matching columns in file order)");
        }
      }
    }
  }
  second_derivatives.assign(nc, {});
  if (data.rows() >= 4) {
    std::vector<double> y(data.rows());
    for (size_t c = 0; c < nc; ++c) {
      if (!used[c]) continue;
      for (size_t r = 0; r < data.rows(); ++r) y[r] = data.data[r][c];
      second_derivatives[c] = naturalSpline(data.time, y);
    }
  }
}

double ExternalLoads::valueAt(int column, double t) const {
  const std::vector<double>& x = data.time;
  const size_t n = x.size();
  const auto y = [&](size_t r) { return data.data[r][static_cast<size_t>(column)]; };
  if (n == 1) return y(0);
  if (n < 4) {  // PiecewiseLinearFunction, extrapolating the end segments
    size_t i = 0;
    if (t >= x[n - 1]) i = n - 2;
    else if (t > x[0]) i = static_cast<size_t>(std::upper_bound(x.begin(), x.end(), t) - x.begin()) - 1;
    if (t == x[i]) return y(i);
    if (t == x[i + 1]) return y(i + 1);
    return y(i) + (t - x[i]) * (y(i + 1) - y(i)) / (x[i + 1] - x[i]);
  }
  const std::vector<double>& m = second_derivatives.at(static_cast<size_t>(column));
  if (m.size() != n) throw Error("ExternalLoads::valueAt: column " + std::to_string(column) + " not resolved (call resolve())");
  if (t < x[0]) {
    const double h = x[1] - x[0];
    const double slope = (y(1) - y(0)) / h - h * (2 * m[0] + m[1]) / 6;
    return y(0) + slope * (t - x[0]);
  }
  if (t > x[n - 1]) {
    const double h = x[n - 1] - x[n - 2];
    const double slope = (y(n - 1) - y(n - 2)) / h + h * (m[n - 2] + 2 * m[n - 1]) / 6;
    return y(n - 1) + slope * (t - x[n - 1]);
  }
  size_t i = static_cast<size_t>(std::upper_bound(x.begin(), x.end(), t) - x.begin());
  i = i == 0 ? 0 : i - 1;
  if (i > n - 2) i = n - 2;
  const double h = x[i + 1] - x[i];
  const double A = (x[i + 1] - t) / h, B = (t - x[i]) / h;
  return A * y(i) + B * y(i + 1) + ((A * A * A - A) * m[i] + (B * B * B - B) * m[i + 1]) * h * h / 6;
}

ExternalLoadSample ExternalLoads::sample(size_t i, double t) const {
  const ExternalForce& f = forces.at(i);
  ExternalLoadSample s;
  const auto fill = [&](const std::array<int, 3>& cols, Vec3& out) {
    if (cols[0] < 0) return;
    for (int k = 0; k < 3; ++k) out[k] = valueAt(cols[k], t);
  };
  fill(f.force_columns, s.force);
  fill(f.point_columns, s.point);
  fill(f.torque_columns, s.torque);
  return s;
}

ExternalLoads readExternalLoads(const std::string& xml_path) {
  const std::string text = readTextFile(xml_path);
  pugi::xml_document doc;
  const pugi::xml_parse_result res = doc.load_buffer(text.data(), text.size());
  if (!res) {
    int line = 1;
    for (ptrdiff_t k = 0; k < res.offset && k < static_cast<ptrdiff_t>(text.size()); ++k) line += text[k] == '\n';
    throw ParseError(xml_path + ":" + std::to_string(line) + ": XML error: " + res.description());
  }
  XmlContext ctx(xml_path, text);
  pugi::xml_node el = doc.document_element();
  if (std::string(el.name()) == "OpenSimDocument") {
    pugi::xml_node inner = el.child("ExternalLoads");
    if (!inner) ctx.fail(el, "expected an <ExternalLoads> element, found none");
    el = inner;
  } else if (std::string(el.name()) != "ExternalLoads") {
    ctx.fail(el, std::string("expected root <OpenSimDocument> or <ExternalLoads>, got <") + el.name() + ">");
  }

  ExternalLoads L;
  L.source_file = xml_path;
  L.name = el.attribute("name").value();
  L.datafile = ctx.childText(el, "datafile");
  L.model_kinematics_file = ctx.childText(el, "external_loads_model_kinematics_file");
  if (el.child("lowpass_cutoff_frequency_for_load_kinematics")) {
    L.lowpass_cutoff_frequency_for_load_kinematics =
        ctx.childDouble(el, "lowpass_cutoff_frequency_for_load_kinematics", -1);
  }
  if (!isUnassigned(L.model_kinematics_file)) {
    L.warnings.push_back(xml_path + ": external_loads_model_kinematics_file '" + L.model_kinematics_file +
                         "' ignored (as OpenSim >= 4.2): points expressed in ground are applied at that ground "
                         "point with the analysed kinematics");
  }

  std::set<std::string> names;
  for (const pugi::xml_node& f_el : detail::setObjects(el)) {
    if (std::string(f_el.name()) != "ExternalForce") {
      ctx.fail(f_el, std::string("unsupported object <") + f_el.name() + "> in ExternalLoads (expected ExternalForce)");
    }
    ExternalForce f;
    f.name = f_el.attribute("name").value();
    if (f.name.empty()) f.name = "ExternalForce_" + std::to_string(L.forces.size() + 1);
    if (!names.insert(f.name).second) ctx.fail(f_el, "duplicate ExternalForce name '" + f.name + "'");
    f.applied_to_body = ctx.childText(f_el, "applied_to_body");
    if (f.applied_to_body.empty()) ctx.fail(f_el, "ExternalForce '" + f.name + "': missing or empty <applied_to_body>");
    f.force_expressed_in_body = ctx.childText(f_el, "force_expressed_in_body", "ground");
    f.point_expressed_in_body = ctx.childText(f_el, "point_expressed_in_body", "ground");
    if (f.force_expressed_in_body.empty()) f.force_expressed_in_body = "ground";
    if (f.point_expressed_in_body.empty()) f.point_expressed_in_body = "ground";
    f.force_identifier = ctx.childText(f_el, "force_identifier");
    f.point_identifier = ctx.childText(f_el, "point_identifier");
    f.torque_identifier = ctx.childText(f_el, "torque_identifier");
    f.data_source_name = ctx.childText(f_el, "data_source_name");
    if (f_el.child("isDisabled") && ctx.childBool(f_el, "isDisabled", false)) f.enabled = false;
    if (f_el.child("appliesForce") && !ctx.childBool(f_el, "appliesForce", true)) f.enabled = false;
    L.forces.push_back(std::move(f));
  }
  if (L.forces.empty()) L.warnings.push_back(xml_path + ": ExternalLoads '" + L.name + "' has no ExternalForce");

  if (isUnassigned(L.datafile)) ctx.fail(el, "missing or empty <datafile> (the force data file)");
  fs::path p(cleanPath(L.datafile));
  if (p.is_relative()) p = fs::path(xml_path).parent_path() / p;
  L.datafile_path = p.lexically_normal().string();
  std::error_code ec;
  if (!fs::is_regular_file(L.datafile_path, ec)) {
    throw ParseError(xml_path + ": datafile '" + L.datafile + "' not found (looked for " + L.datafile_path + ")");
  }
  L.data = readStorage(L.datafile_path);
  for (const std::string& n : L.data.notices) L.warnings.push_back(n);
  L.resolve();
  return L;
}

void checkExternalLoads(const ExternalLoads& loads, const Model& model) {
  const auto known = [&](const std::string& b) { return b == model.ground_name || model.findBody(b) != nullptr; };
  const auto bodyList = [&]() {
    std::string s = model.ground_name;
    for (const Body& b : model.bodies) s += ", " + b.name;
    return s;
  };
  const std::string where = loads.source_file.empty() ? std::string("external loads") : loads.source_file;
  for (const ExternalForce& f : loads.forces) {
    const std::pair<const char*, const std::string*> props[3] = {{"applied_to_body", &f.applied_to_body},
                                                                 {"force_expressed_in_body", &f.force_expressed_in_body},
                                                                 {"point_expressed_in_body", &f.point_expressed_in_body}};
    for (int k = 0; k < 3; ++k) {
      if (k == 2 && !f.specifiesPoint()) continue;
      if (!known(*props[k].second)) {
        throw ParseError(where + ": ExternalForce '" + f.name + "': " + props[k].first + " '" + *props[k].second +
                         "' is not a body of model '" + model.name + "' (bodies: " + bodyList() + ")");
      }
    }
  }
}

}  // namespace sinew::models
