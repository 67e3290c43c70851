// OpenSim ExternalLoads reader: the two bundled gait GRF setups, identifier ->
// column matching, interpolation (exact at rows, natural cubic spline between,
// linear outside), and bad input named in the messages.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "sinew/models/errors.hpp"
#include "sinew/models/external_loads.hpp"
#include "sinew/models/io.hpp"

namespace sm = sinew::models;
namespace fs = std::filesystem;

namespace {

const std::string kGait2392 = std::string(SINEW_DATA_DIR) + "/gait/gait2392/subject01_walk1_grf.xml";
const std::string kGait10 = std::string(SINEW_DATA_DIR) + "/gait/gait10dof18musc/subject01_walk_grf.xml";
const std::string kGrfMot = std::string(SINEW_DATA_DIR) + "/gait/gait2392/subject01_walk1_grf.mot";

fs::path tempDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("sinew_extloads_" + std::to_string(::getpid()) + "_" + name);
  fs::create_directories(d);
  return d;
}

void writeFile(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
}

std::string forceXml(const std::string& name, const std::string& body, const std::string& fid, const std::string& pid,
                     const std::string& tid, const std::string& expressed = "ground") {
  return "<ExternalForce name=\"" + name + "\"><applied_to_body>" + body + "</applied_to_body>" +
         "<force_expressed_in_body>" + expressed + "</force_expressed_in_body>" +
         "<point_expressed_in_body>ground</point_expressed_in_body>" + "<force_identifier>" + fid +
         "</force_identifier><point_identifier>" + pid + "</point_identifier><torque_identifier>" + tid +
         "</torque_identifier></ExternalForce>";
}

std::string loadsXml(const std::string& forces, const std::string& datafile) {
  return "<?xml version=\"1.0\"?>\n<OpenSimDocument Version=\"40000\">\n<ExternalLoads name=\"L\">\n<objects>" + forces +
         "</objects>\n<datafile>" + datafile + "</datafile>\n</ExternalLoads>\n</OpenSimDocument>\n";
}

void expectThrowsWith(const std::function<void()>& f, const std::vector<std::string>& fragments) {
  try {
    f();
    FAIL() << "no ParseError";
  } catch (const sm::ParseError& e) {
    const std::string msg = e.what();
    for (const auto& s : fragments) EXPECT_NE(msg.find(s), std::string::npos) << "'" << msg << "' lacks '" << s << "'";
  }
}

sm::Model feetModel() {
  sm::Model m;
  m.name = "feet";
  m.bodies = {{"pelvis", 10, {0, 0, 0}, {1, 1, 1, 0, 0, 0}}, {"calcn_r", 1, {0, 0, 0}, {1, 1, 1, 0, 0, 0}}};
  return m;
}

}  // namespace

TEST(ExternalLoads, ReadsGait2392Setup) {
  const sm::ExternalLoads L = sm::readExternalLoads(kGait2392);
  EXPECT_EQ(L.name, "Ex2");
  EXPECT_EQ(L.datafile, "subject01_walk1_grf.mot");
  EXPECT_TRUE(fs::equivalent(L.datafile_path, kGrfMot));
  ASSERT_EQ(L.forces.size(), 2u);
  EXPECT_EQ(L.forces[0].name, "ExternalForce_1");
  EXPECT_EQ(L.forces[0].applied_to_body, "calcn_r");
  EXPECT_EQ(L.forces[1].name, "ExternalForce_2");
  EXPECT_EQ(L.forces[1].applied_to_body, "calcn_l");
  for (const auto& f : L.forces) {
    EXPECT_EQ(f.force_expressed_in_body, "ground");
    EXPECT_EQ(f.point_expressed_in_body, "ground");
    EXPECT_TRUE(f.enabled);
    EXPECT_TRUE(f.appliesForce() && f.specifiesPoint() && f.appliesTorque());
  }
  EXPECT_EQ(L.forces[1].force_identifier, "1_ground_force_v");
  EXPECT_EQ(L.forces[1].torque_identifier, "1_ground_torque_");
  EXPECT_EQ(L.data.rows(), 1501u);
  // Prefix rule: "ground_force_v" takes ground_force_vx/vy/vz, not 1_ground_force_v*.
  const char* axes = "xyz";
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(L.data.labels[L.forces[0].force_columns[k]], std::string("ground_force_v") + axes[k]);
    EXPECT_EQ(L.data.labels[L.forces[0].point_columns[k]], std::string("ground_force_p") + axes[k]);
    EXPECT_EQ(L.data.labels[L.forces[0].torque_columns[k]], std::string("ground_torque_") + axes[k]);
    EXPECT_EQ(L.data.labels[L.forces[1].force_columns[k]], std::string("1_ground_force_v") + axes[k]);
    EXPECT_EQ(L.data.labels[L.forces[1].point_columns[k]], std::string("1_ground_force_p") + axes[k]);
    EXPECT_EQ(L.data.labels[L.forces[1].torque_columns[k]], std::string("1_ground_torque_") + axes[k]);
  }
  EXPECT_TRUE(L.warnings.empty()) << L.warnings.front();
}

TEST(ExternalLoads, ReadsGait10dofSetup) {
  const sm::ExternalLoads L = sm::readExternalLoads(kGait10);
  EXPECT_EQ(L.name, "WalkingGRF");
  ASSERT_EQ(L.forces.size(), 2u);
  EXPECT_EQ(L.forces[0].name, "right");
  EXPECT_EQ(L.forces[0].applied_to_body, "calcn_r");
  EXPECT_EQ(L.forces[1].name, "left");
  EXPECT_EQ(L.forces[1].applied_to_body, "calcn_l");
  EXPECT_EQ(L.data.rows(), 1501u);
  EXPECT_EQ(L.forces[1].point_identifier, "1_ground_force_p");
}

TEST(ExternalLoads, SampleAtRowTimesIsThatRow) {
  const sm::ExternalLoads L = sm::readExternalLoads(kGait2392);
  const sm::Storage& D = L.data;
  for (size_t r : {size_t(0), size_t(1), size_t(2), size_t(377), size_t(750), size_t(1499), D.rows() - 1}) {
    for (size_t i = 0; i < L.forces.size(); ++i) {
      const sm::ExternalLoadSample s = L.sample(i, D.time[r]);
      for (int k = 0; k < 3; ++k) {
        EXPECT_EQ(s.force[k], D.data[r][L.forces[i].force_columns[k]]) << "row " << r;
        EXPECT_EQ(s.point[k], D.data[r][L.forces[i].point_columns[k]]) << "row " << r;
        EXPECT_EQ(s.torque[k], D.data[r][L.forces[i].torque_columns[k]]) << "row " << r;
      }
    }
  }
  // Known values of the first row (file text).
  const sm::ExternalLoadSample s0 = L.sample(0, 0.0);
  EXPECT_EQ(s0.force[1], 745.4661142);
  EXPECT_EQ(s0.point[0], 0.37898285);
  EXPECT_EQ(s0.torque[1], 13.53783445);
}

TEST(ExternalLoads, InterpolatesBetweenNeighbours) {
  const sm::ExternalLoads L = sm::readExternalLoads(kGait2392);
  const sm::Storage& D = L.data;
  int checked = 0;
  for (size_t r = 1; r + 2 < D.rows(); ++r) {
    const double tm = 0.5 * (D.time[r] + D.time[r + 1]);
    const sm::ExternalLoadSample s = L.sample(0, tm);
    for (int k = 0; k < 3; ++k) {
      const int c = L.forces[0].force_columns[k];
      const double a = D.data[r][c], b = D.data[r + 1][c];
      // Monotone neighbourhood (no extremum in the interval): the spline stays
      // between the neighbours, up to a small overshoot at kinks of the data
      // (foot strike) that a cubic spline cannot follow.
      const double prev = D.data[r - 1][c], next = D.data[r + 2][c];
      if ((a - prev) * (b - a) > 0 && (b - a) * (next - b) > 0) {
        double jump = 0;  // largest step within two rows either side
        for (size_t q = (r >= 2 ? r - 2 : 0); q + 1 < D.rows() && q <= r + 2; ++q)
          jump = std::max(jump, std::abs(D.data[q + 1][c] - D.data[q][c]));
        const double slack = 0.25 * jump + 1e-12;
        EXPECT_GE(s.force[k], std::min(a, b) - slack) << "rows " << r << "," << r + 1;
        EXPECT_LE(s.force[k], std::max(a, b) + slack) << "rows " << r << "," << r + 1;
        ++checked;
      }
      // And it is close to the chord everywhere (smooth data at 600 Hz).
      EXPECT_NEAR(s.force[k], 0.5 * (a + b), 0.02 * (std::abs(a) + std::abs(b)) + 2.0);
    }
  }
  EXPECT_GT(checked, 1000);
}

TEST(ExternalLoads, SplineAndLinearRules) {
  sm::ExternalLoads L;
  L.data.labels = {"fx", "fy", "fz", "cx", "cy", "cz"};
  L.data.time = {0.0, 0.1, 0.25, 0.3, 0.5};
  for (double t : L.data.time) {
    L.data.data.push_back({2 * t + 1, -3 * t, 5.0, t * t, std::sin(10 * t), t * t * t});
  }
  sm::ExternalForce f;
  f.name = "F";
  f.applied_to_body = "b";
  f.force_identifier = "f";
  sm::ExternalForce g = f;
  g.name = "G";
  g.force_identifier = "c";
  L.forces = {f, g};
  L.resolve();
  // A straight line is reproduced exactly, inside and outside the time range.
  for (double t : {-0.3, 0.0, 0.05, 0.17, 0.3, 0.41, 0.5, 0.9}) {
    const auto s = L.sample(0, t);
    EXPECT_NEAR(s.force[0], 2 * t + 1, 1e-12);
    EXPECT_NEAR(s.force[1], -3 * t, 1e-12);
    EXPECT_NEAR(s.force[2], 5.0, 1e-12);
    EXPECT_EQ(L.sample(0, t).torque[0], 0.0);  // no torque identifier: zero
  }
  // Natural end condition: zero curvature at the ends, linear continuation outside.
  const double t0 = 0.0, t1 = 0.5, d = 0.01;
  for (int k = 0; k < 3; ++k) {
    const double y0 = L.sample(1, t0).force[k], ym = L.sample(1, t0 - d).force[k], ymm = L.sample(1, t0 - 2 * d).force[k];
    EXPECT_NEAR(ymm - 2 * ym + y0, 0.0, 1e-12);
    const double z0 = L.sample(1, t1).force[k], zp = L.sample(1, t1 + d).force[k], zpp = L.sample(1, t1 + 2 * d).force[k];
    EXPECT_NEAR(zpp - 2 * zp + z0, 0.0, 1e-12);
    // Continuous first derivative across the end knot.
    const double eps = 1e-6;
    const double in = (L.sample(1, t1).force[k] - L.sample(1, t1 - eps).force[k]) / eps;
    const double out = (L.sample(1, t1 + eps).force[k] - L.sample(1, t1).force[k]) / eps;
    EXPECT_NEAR(in, out, 1e-4);
  }
  // 2 or 3 rows: piecewise linear with linear extrapolation; 1 row: constant.
  sm::ExternalLoads P = L;
  P.data.time = {0.0, 0.1, 0.3};
  P.data.data = {{0, 0, 0, 0, 0, 0}, {1, 1, 1, 1, 1, 1}, {0, 0, 0, 0, 0, 0}};
  P.resolve();
  EXPECT_DOUBLE_EQ(P.sample(0, 0.05).force[0], 0.5);
  EXPECT_DOUBLE_EQ(P.sample(0, 0.2).force[0], 0.5);
  EXPECT_DOUBLE_EQ(P.sample(0, -0.1).force[0], -1.0);
  EXPECT_DOUBLE_EQ(P.sample(0, 0.4).force[0], -0.5);
  P.data.time = {0.2};
  P.data.data = {{7, 8, 9, 0, 0, 0}};
  P.resolve();
  EXPECT_EQ(P.sample(0, -5).force[1], 8.0);
  EXPECT_EQ(P.sample(0, 5).force[2], 9.0);
}

TEST(ExternalLoads, MissingColumnNamed) {
  const fs::path d = tempDir("missing_column");
  std::string mot = sm::readTextFile(kGrfMot);
  const size_t at = mot.find("\t1_ground_force_vz");
  ASSERT_NE(at, std::string::npos);
  mot.replace(at, 18, "\t1_ground_force_wz");
  writeFile(d / "grf.mot", mot);
  writeFile(d / "loads.xml",
            loadsXml(forceXml("right", "calcn_r", "ground_force_v", "ground_force_p", "ground_torque_") +
                         forceXml("left", "calcn_l", "1_ground_force_v", "1_ground_force_p", "1_ground_torque_"),
                     "grf.mot"));
  expectThrowsWith([&] { sm::readExternalLoads((d / "loads.xml").string()); },
                   {"grf.mot", "'left'", "force_identifier '1_ground_force_v'", "'1_ground_force_vz'"});
  // An identifier matching more than 3 columns is an error too ("ground_" matches 9).
  writeFile(d / "loads2.xml", loadsXml(forceXml("wide", "calcn_r", "ground_", "", ""), "grf.mot"));
  expectThrowsWith([&] { sm::readExternalLoads((d / "loads2.xml").string()); }, {"'wide'", "matches 9 columns"});
  fs::remove_all(d);
}

TEST(ExternalLoads, DatafileResolution) {
  const fs::path d = tempDir("datafile");
  fs::create_directories(d / "sub");
  fs::copy_file(kGrfMot, d / "sub" / "grf.mot", fs::copy_options::overwrite_existing);
  // Relative to the XML's folder, with Windows separators; an empty torque identifier = no torque.
  writeFile(d / "loads.xml", loadsXml(forceXml("right", "calcn_r", "ground_force_v", "ground_force_p", ""), ".\\sub\\grf.mot"));
  const sm::ExternalLoads L = sm::readExternalLoads((d / "loads.xml").string());
  ASSERT_EQ(L.forces.size(), 1u);
  EXPECT_FALSE(L.forces[0].appliesTorque());
  EXPECT_EQ(L.sample(0, 0.0).torque, (sm::Vec3{0, 0, 0}));
  EXPECT_EQ(L.sample(0, 0.0).force[0], 101.5119767);
  // Missing data file: named.
  writeFile(d / "nofile.xml", loadsXml(forceXml("right", "calcn_r", "ground_force_v", "", ""), "absent_grf.mot"));
  expectThrowsWith([&] { sm::readExternalLoads((d / "nofile.xml").string()); }, {"nofile.xml", "absent_grf.mot"});
  writeFile(d / "nodata.xml", loadsXml(forceXml("right", "calcn_r", "ground_force_v", "", ""), ""));
  expectThrowsWith([&] { sm::readExternalLoads((d / "nodata.xml").string()); }, {"nodata.xml", "datafile"});
  // No force nor torque.
  writeFile(d / "none.xml", loadsXml(forceXml("idle", "calcn_r", "", "", ""), "sub/grf.mot"));
  expectThrowsWith([&] { sm::readExternalLoads((d / "none.xml").string()); }, {"'idle'", "no force or torque"});
  fs::remove_all(d);
}

TEST(ExternalLoads, UnknownBodyNamed) {
  const sm::ExternalLoads L = sm::readExternalLoads(kGait2392);
  const sm::Model m = feetModel();  // has calcn_r, not calcn_l
  expectThrowsWith([&] { sm::checkExternalLoads(L, m); },
                   {"subject01_walk1_grf.xml", "ExternalForce_2", "applied_to_body 'calcn_l'", "ground, pelvis, calcn_r"});
  sm::ExternalLoads R = L;
  R.forces.resize(1);
  EXPECT_NO_THROW(sm::checkExternalLoads(R, m));
  R.forces[0].point_expressed_in_body = "femur_r";
  expectThrowsWith([&] { sm::checkExternalLoads(R, m); }, {"point_expressed_in_body 'femur_r'"});
}

TEST(ExternalLoads, NotAnExternalLoadsFile) {
  const fs::path d = tempDir("notloads");
  writeFile(d / "x.xml", "<OpenSimDocument><Model name=\"m\"/></OpenSimDocument>");
  expectThrowsWith([&] { sm::readExternalLoads((d / "x.xml").string()); }, {"x.xml", "ExternalLoads"});
  expectThrowsWith([&] { sm::readExternalLoads((d / "absent.xml").string()); }, {"absent.xml"});
  fs::remove_all(d);
}
