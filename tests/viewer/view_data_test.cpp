// The data `sinew view` draws, checked against the result folder it came from
// and against the model: frame count and times of the id folder, body poses
// against the .osim's path points, muscle path lengths against the folder's
// MuscleAnalysis length table (1e-9 m), geodesic samples on their surfaces,
// joint reactions as written, and the errors for folders that are not results.
#include <sinew/engine/kinematics.hpp>
#include <sinew/models/io.hpp>
#include <sinew/models/model.hpp>
#include <sinew/models/storage.hpp>
#include <sinew/viewer/view.hpp>

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
using namespace sinew;

namespace {

const std::string kData = std::string(SINEW_DATA_DIR) + "/arm26/";
constexpr double kStart = 0.2, kEnd = 0.6;  // [s] the id run's --start / --end

fs::path tempDir(const std::string& what) {
  const fs::path d = fs::temp_directory_path() / ("sinew_viewer_" + what + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

void run(const std::string& cmd) { ASSERT_EQ(std::system((cmd + " > /dev/null").c_str()), 0) << cmd; }

// One `sinew id` folder on arm26 over [kStart, kEnd], shared by the tests.
const fs::path& idFolder() {
  static const fs::path dir = [] {
    const fs::path d = tempDir("id");
    run(std::string("\"") + SINEW_CLI + "\" id --model " + kData + "arm26.osim --motion " + kData +
        "arm26_InverseKinematics.mot --start " + std::to_string(kStart) + " --end " + std::to_string(kEnd) +
        " --out " + d.string());
    static const fs::path* const kept = new fs::path(d);  // outlives the static being built
    std::atexit([] {
      std::error_code ec;
      fs::remove_all(*kept, ec);
    });
    return d;
  }();
  return dir;
}

const viewer::ViewData& idView() {
  static const viewer::ViewData d = viewer::extractViewData(viewer::openResultFolder(idFolder().string()));
  return d;
}

Eigen::Vector3d apply(const viewer::Pose& X, const std::array<double, 3>& p) {
  return {X[0] * p[0] + X[1] * p[1] + X[2] * p[2] + X[9], X[3] * p[0] + X[4] * p[1] + X[5] * p[2] + X[10],
          X[6] * p[0] + X[7] * p[1] + X[8] * p[2] + X[11]};
}

int bodyIndex(const viewer::ViewData& d, const std::string& name) {
  for (size_t i = 0; i < d.bodies.size(); ++i)
    if (d.bodies[i].name == name) return int(i);
  return -1;
}

}  // namespace

TEST(ViewData, IdFolderHasTheMotionsFramesInTheTimeRange) {
  const viewer::ViewData& d = idView();
  EXPECT_EQ(d.kind, viewer::ResultKind::Id);
  // Independently of the viewer: the motion's rows within [start, end], plus the
  // one OpenSim's frame rule adds when no row falls exactly on start.
  const models::Storage mot = models::readStorage(kData + "arm26_InverseKinematics.mot");
  size_t inside = 0;
  bool on_start = false;
  for (double t : mot.time) {
    inside += t >= kStart - 1e-9 && t <= kEnd + 1e-9;
    on_start = on_start || std::abs(t - kStart) < 1e-9;
  }
  EXPECT_EQ(d.frames.size(), inside + (on_start ? 0 : 1));
  const models::Storage id = models::readStorage((idFolder() / "inverse_dynamics.sto").string());
  ASSERT_EQ(d.frames.size(), id.time.size());
  for (size_t k = 0; k < id.time.size(); ++k) EXPECT_EQ(d.frames[k].time, id.time[k]);
  EXPECT_LE(d.frames.front().time, kStart + 1e-9);
  EXPECT_GE(d.frames.back().time, kEnd - 0.01);
}

TEST(ViewData, BodyPosesCarryTheModelsPathPoints) {
  // Each muscle's first drawn point is its origin path point, fixed on its body:
  // the body pose applied to the .osim's location (no engine involved).
  const viewer::ViewData& d = idView();
  const models::Model m = models::readOsim(kData + "arm26.osim");
  ASSERT_EQ(d.muscles.size(), m.muscles.size());
  int checked = 0;
  for (size_t i = 0; i < m.muscles.size(); ++i) {
    const auto& p0 = m.muscles[i].path.front();
    const int b = bodyIndex(d, p0.body);
    for (const viewer::ViewFrame& f : d.frames) {
      const auto& first = f.muscles[i].lines.front().front();
      Eigen::Vector3d expected = b < 0 ? Eigen::Vector3d(p0.location[0], p0.location[1], p0.location[2])
                                       : apply(f.bodies[size_t(b)], p0.location);
      EXPECT_NEAR((expected - Eigen::Vector3d(first[0], first[1], first[2])).norm(), 0, 1e-12) << m.muscles[i].name;
      ++checked;
    }
  }
  EXPECT_GT(checked, 0);
  // The poses move: the forearm turns over the motion.
  const int ulna = bodyIndex(d, "r_ulna_radius_hand");
  ASSERT_GE(ulna, 0);
  EXPECT_GT(std::abs(d.frames.front().bodies[size_t(ulna)][0] - d.frames.back().bodies[size_t(ulna)][0]), 1e-3);
}

TEST(ViewData, MusclePathLengthsEqualTheFoldersMuscleAnalysis) {
  const viewer::ViewData& d = idView();
  const models::Storage L = models::readStorage((idFolder() / "arm26_MuscleAnalysis_Length.sto").string());
  ASSERT_EQ(L.time.size(), d.frames.size());
  int wrapped = 0;
  for (size_t i = 0; i < d.muscles.size(); ++i) {
    const int c = L.columnIndex(d.muscles[i]);
    ASSERT_GE(c, 0) << d.muscles[i];
    for (size_t k = 0; k < d.frames.size(); ++k) {
      const viewer::MuscleFrame& m = d.frames[k].muscles[i];
      const double stored = L.data[k][size_t(c)];
      EXPECT_NEAR(m.straight_length + m.geodesic_length, stored, 1e-9) << d.muscles[i] << " t=" << L.time[k];
      // The drawn polyline (chords of the geodesic samples) is no longer than the path, and close to it.
      double poly = 0;
      for (const auto& l : m.lines)
        for (size_t j = 0; j + 1 < l.size(); ++j)
          poly += std::hypot(l[j + 1][0] - l[j][0], l[j + 1][1] - l[j][1], l[j + 1][2] - l[j][2]);
      EXPECT_LE(poly, stored + 1e-9);
      EXPECT_NEAR(poly, stored, 1e-4 * stored) << d.muscles[i];
      wrapped += !m.geodesics.empty();
    }
  }
  EXPECT_GT(wrapped, 0);  // some path wraps, so the geodesic parts were exercised
}

TEST(ViewData, GeodesicSamplesLieOnTheirCylinder) {
  const viewer::ViewData& d = idView();
  int on = 0;
  for (const viewer::ViewSurface& s : d.surfaces) {
    if (s.shape != "cylinder") continue;
    const double r = s.params.at("radius").get<double>();
    const int b = bodyIndex(d, s.body);
    ASSERT_GE(b, 0);
    for (const viewer::ViewFrame& f : d.frames)
      for (const viewer::MuscleFrame& m : f.muscles)
        for (const auto& g : m.geodesics)
          for (const auto& p : g) {
            // p in S: X_BS^-1 X_GB^-1 p_G; its distance from the z axis.
            const viewer::Pose& X = f.bodies[size_t(b)];
            Eigen::Matrix3d R_GB, R_BS;
            R_GB << X[0], X[1], X[2], X[3], X[4], X[5], X[6], X[7], X[8];
            R_BS << s.X_BS[0], s.X_BS[1], s.X_BS[2], s.X_BS[3], s.X_BS[4], s.X_BS[5], s.X_BS[6], s.X_BS[7], s.X_BS[8];
            const Eigen::Vector3d p_B = R_GB.transpose() * (Eigen::Vector3d(p[0], p[1], p[2]) - Eigen::Vector3d(X[9], X[10], X[11]));
            const Eigen::Vector3d p_S = R_BS.transpose() * (p_B - Eigen::Vector3d(s.X_BS[9], s.X_BS[10], s.X_BS[11]));
            const double rho = std::hypot(p_S[0], p_S[1]);
            if (std::abs(rho - r) < 1e-6) ++on;
            else if (std::abs(rho - r) > 1e-6 && rho < 2 * r) ADD_FAILURE() << s.name << ": sample at rho " << rho << " vs r " << r;
          }
  }
  EXPECT_GT(on, 0);
}

TEST(ViewData, ReactionsAreTheFoldersGroundReactions) {
  const viewer::ViewData& d = idView();
  const models::Storage t = models::readStorage((idFolder() / "JointReaction_ReactionLoads.sto").string());
  ASSERT_EQ(d.reactions.size(), t.labels.size() / 9);
  for (size_t j = 0; j < d.reactions.size(); ++j) {
    const int c = t.columnIndex(d.reactions[j] + "_fx"), pc = t.columnIndex(d.reactions[j] + "_px");
    ASSERT_GE(c, 0);
    ASSERT_GE(pc, 0);
    for (size_t k = 0; k < d.frames.size(); ++k) {
      EXPECT_EQ(d.frames[k].reactions[j].force[1], t.data[k][size_t(c + 1)]);
      EXPECT_EQ(d.frames[k].reactions[j].point[2], t.data[k][size_t(pc + 2)]);
    }
  }
  EXPECT_EQ(d.colour_by, "activation");
  EXPECT_GT(d.force_max, 0);
}

TEST(ViewData, SimulateModelFolderFollowsItsStates) {
  const fs::path dir = tempDir("forward");
  run(std::string("\"") + SINEW_CLI + "\" simulate --model " + kData + "arm26.osim --controls " + kData +
      "reference-opensim-tutorial/StaticOptimization/PhysiologicalResults/arm26_StaticOptimization_controls.xml "
      "--initial-states " + kData + "arm26_InitialStates.sto --end 0.1 --out " + dir.string());
  viewer::ViewOptions opt;
  if (!fs::exists(dir / "summary.json")) {  // older sinew simulate --model: states.sto only
    std::ofstream(dir / "summary.json") << "{\"kind\": \"model\", \"model\": \"" << kData << "arm26.osim\"}";
  }
  const viewer::ViewData d = viewer::extractViewData(viewer::openResultFolder(dir.string(), opt));
  const models::Storage st = models::readStorage((dir / "states.sto").string());
  EXPECT_EQ(d.kind, viewer::ResultKind::SimulateModel);
  ASSERT_EQ(d.frames.size(), st.time.size());
  EXPECT_EQ(d.colour_by, "activation");
  const int a = st.columnIndex("/forceset/BIClong/activation");
  ASSERT_GE(a, 0);
  for (size_t k = 0; k < d.frames.size(); ++k) EXPECT_EQ(d.frames[k].muscles[3].value, st.data[k][size_t(a)]);
  fs::remove_all(dir);
}

TEST(ViewData, NotAResultFolderIsAnErrorNamingIt) {
  const fs::path dir = tempDir("empty");
  fs::create_directories(dir);
  try {
    viewer::openResultFolder(dir.string());
    ADD_FAILURE() << "no error";
  } catch (const viewer::ViewerError& e) {
    EXPECT_NE(std::string(e.what()).find(dir.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("summary.json"), std::string::npos) << e.what();
  }
  EXPECT_THROW(viewer::openResultFolder((dir / "missing").string()), viewer::ViewerError);
  fs::remove_all(dir);
}

TEST(ViewData, MissingModelIsAnErrorAndNoPageIsWritten) {
  const fs::path dir = tempDir("nomodel");
  fs::create_directories(dir);
  fs::copy_file(idFolder() / "inverse_dynamics.sto", dir / "inverse_dynamics.sto");
  std::ofstream(dir / "summary.json") << "{\"model\": \"no/such/model.osim\", \"motion\": \"" << kData
                                      << "arm26_InverseKinematics.mot\"}";
  const fs::path page = dir / "view.html";
  try {
    viewer::writeViewPage(dir.string(), page.string(), {});
    ADD_FAILURE() << "no error";
  } catch (const viewer::ViewerError& e) {
    EXPECT_NE(std::string(e.what()).find("no/such/model.osim"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(page));
  fs::remove_all(dir);
}

TEST(ViewData, PageInlinesThreeJsAndTheData) {
  const std::string page = viewer::renderPage(idView());
  EXPECT_NE(page.find("THREE.WebGLRenderer"), std::string::npos);
  EXPECT_NE(page.find("\"format\":\"sinew-view-1\""), std::string::npos);
  EXPECT_EQ(page.find("<script src"), std::string::npos);  // nothing fetched
  EXPECT_EQ(page.find("__DATA__"), std::string::npos);
}

TEST(ViewData, BatchTopFolderSaysToViewATrial) {
  const fs::path dir = tempDir("batchtop");
  fs::create_directories(dir);
  std::ofstream(dir / "summary.json") << "{\"trials\": [], \"total\": 0}";
  try {
    viewer::openResultFolder(dir.string());
    ADD_FAILURE() << "no error";
  } catch (const viewer::ViewerError& e) {
    EXPECT_NE(std::string(e.what()).find("<trial>"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

TEST(ViewData, GaitSkeletonReachesTheKnee) {
  // gait2392's knee puts the tibia by its translation functions (location_in_parent
  // is 0): the femur's capsule must still reach the knee, about 0.4 m down.
  const std::string g = std::string(SINEW_DATA_DIR) + "/gait/gait2392/";
  const fs::path dir = tempDir("gait");
  run(std::string("\"") + SINEW_CLI + "\" id --model " + g + "subject01_simbody.osim --motion " + g +
      "subject01_walk1_ik.mot --no-so --start 0.5 --end 0.6 --out " + dir.string());
  const viewer::ViewData d = viewer::extractViewData(viewer::openResultFolder(dir.string()));
  const int femur = bodyIndex(d, "femur_r");
  ASSERT_GE(femur, 0);
  ASSERT_EQ(d.bodies[size_t(femur)].solids.size(), 1u);
  const auto& b = d.bodies[size_t(femur)].solids[0].b;
  EXPECT_GT(std::hypot(b[0], b[1], b[2]), 0.3);
  EXPECT_EQ(d.muscles.size(), 92u);
  EXPECT_EQ(d.colour_by, "none");  // --no-so: no activations or forces
  fs::remove_all(dir);
}
