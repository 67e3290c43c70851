// The .osim reader on the real arm26 files: the canonical 4.0 model against
// the numbers in docs/arm26_model.md §3–§9, and every older copy against the
// canonical one within the differences docs/arm26_model.md §10 documents.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <string>

#include "sinew/models/errors.hpp"
#include "sinew/models/model.hpp"

namespace sm = sinew::models;

namespace {

const std::string kArm26 = std::string(SINEW_DATA_DIR) + "/arm26/";

void expectVec(const sm::Vec3& a, const sm::Vec3& b, double tol, const std::string& what) {
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(a[i], b[i], tol) << what << " component " << i;
}

const sm::Joint& joint(const sm::Model& m, const std::string& name) {
  for (const auto& j : m.joints) {
    if (j.name == name) return j;
  }
  throw std::runtime_error("no joint " + name);
}

}  // namespace

TEST(OsimArm26, CanonicalBodiesJointsCoordinates) {
  const sm::Model m = sm::readOsim(kArm26 + "arm26.osim");
  EXPECT_EQ(m.name, "arm26");
  EXPECT_EQ(m.format_version, 40000);
  EXPECT_EQ(m.ground_name, "ground");
  expectVec(m.gravity, {0, -9.8066, 0}, 1e-12, "gravity");
  EXPECT_TRUE(m.warnings.empty()) << m.warnings.front();

  ASSERT_EQ(m.bodies.size(), 3u);
  const sm::Body* hum = m.findBody("r_humerus");
  ASSERT_NE(hum, nullptr);
  EXPECT_DOUBLE_EQ(hum->mass, 1.864572);
  expectVec(hum->com, {0, -0.180496, 0}, 1e-15, "humerus com");
  EXPECT_DOUBLE_EQ(hum->inertia[0], 0.01481);
  EXPECT_DOUBLE_EQ(hum->inertia[1], 0.004551);
  EXPECT_DOUBLE_EQ(hum->inertia[2], 0.013193);
  const sm::Body* ulna = m.findBody("r_ulna_radius_hand");
  ASSERT_NE(ulna, nullptr);
  EXPECT_DOUBLE_EQ(ulna->mass, 1.534315);
  EXPECT_DOUBLE_EQ(ulna->inertia[2], 0.020062);
  EXPECT_EQ(m.findBody("base")->mass, 0.0);
  EXPECT_EQ(m.findBody("ground"), nullptr);  // ground is not a body

  // Joints in tree order, with OpenSim 4 frame names.
  ASSERT_EQ(m.joints.size(), 3u);
  EXPECT_EQ(m.joints[0].name, "offset");
  EXPECT_EQ(m.joints[1].name, "r_shoulder");
  EXPECT_EQ(m.joints[2].name, "r_elbow");
  const sm::Joint& weld = m.joints[0];
  EXPECT_EQ(weld.type, sm::JointType::Weld);
  EXPECT_EQ(weld.parent_frame.name, "ground_offset");
  EXPECT_EQ(weld.parent_frame.body, "ground");
  expectVec(weld.parent_frame.translation, {0, 0.8, 0}, 1e-15, "weld offset");
  EXPECT_EQ(weld.child_frame.body, "base");
  EXPECT_FALSE(weld.coordinate.has_value());

  const sm::Joint& sh = m.joints[1];
  EXPECT_EQ(sh.type, sm::JointType::Pin);
  EXPECT_EQ(sh.source_type, "CustomJoint");
  EXPECT_EQ(sh.parent_frame.name, "base_offset");
  EXPECT_EQ(sh.parent_frame.body, "base");
  expectVec(sh.parent_frame.translation, {-0.017545, -0.007, 0.17}, 1e-15, "shoulder parent");
  EXPECT_EQ(sh.child_frame.name, "r_humerus_offset");
  expectVec(sh.child_frame.translation, {0, 0, 0}, 0, "shoulder child");
  expectVec(sh.axis, {-0.05889802, 0.0023, 0.99826136}, 1e-15, "shoulder axis");
  ASSERT_TRUE(sh.coordinate.has_value());
  EXPECT_EQ(sh.coordinate->name, "r_shoulder_elev");
  EXPECT_TRUE(sh.coordinate->rotational);
  EXPECT_DOUBLE_EQ(sh.coordinate->range_min, -1.57079633);
  EXPECT_DOUBLE_EQ(sh.coordinate->range_max, 3.14159265);
  EXPECT_FALSE(sh.coordinate->clamped);
  EXPECT_FALSE(sh.coordinate->locked);

  const sm::Joint& el = m.joints[2];
  EXPECT_EQ(el.parent_frame.body, "r_humerus");
  expectVec(el.parent_frame.translation, {0.0061, -0.2904, -0.0123}, 1e-15, "elbow parent");
  expectVec(el.axis, {0.04940001, 0.03660001, 0.99810825}, 1e-15, "elbow axis");
  EXPECT_DOUBLE_EQ(el.coordinate->range_max, 2.26892803);

  EXPECT_EQ(m.rotationalCoordinateNames(), (std::vector<std::string>{"r_shoulder_elev", "r_elbow_flex"}));
  const auto coords = m.coordinates();
  ASSERT_EQ(coords.size(), 2u);
  EXPECT_EQ(coords[0]->name, "r_shoulder_elev");
  EXPECT_EQ(coords[1]->name, "r_elbow_flex");
}

TEST(OsimArm26, CanonicalMusclesWithOpenSim4Defaults) {
  const sm::Model m = sm::readOsim(kArm26 + "arm26.osim");
  ASSERT_EQ(m.muscles.size(), 6u);
  struct Expect {
    const char* name;
    double f0, l0, lts, pen;
    size_t points;
    std::vector<std::string> wraps;
  };
  const std::vector<Expect> table = {
      {"TRIlong", 798.52, 0.134, 0.143, 0.20943951, 5, {"TRI", "TRIlonghh", "TRIlongglen"}},
      {"TRIlat", 624.3, 0.1138, 0.098, 0.15707963, 5, {"TRI"}},
      {"TRImed", 624.3, 0.1138, 0.0908, 0.15707963, 5, {"TRI"}},
      {"BIClong", 624.3, 0.1157, 0.2723, 0, 9, {"BIClonghh"}},
      {"BICshort", 435.56, 0.1321, 0.1923, 0, 6, {}},
      {"BRA", 987.26, 0.0858, 0.0535, 0, 2, {"TRI"}},
  };
  for (size_t i = 0; i < table.size(); ++i) {
    const sm::Muscle& mu = m.muscles[i];
    const Expect& e = table[i];
    SCOPED_TRACE(e.name);
    EXPECT_EQ(mu.name, e.name);
    EXPECT_EQ(mu.type, sm::MuscleType::Thelen2003);
    EXPECT_DOUBLE_EQ(mu.params.max_isometric_force, e.f0);
    EXPECT_DOUBLE_EQ(mu.params.optimal_fiber_length, e.l0);
    EXPECT_DOUBLE_EQ(mu.params.tendon_slack_length, e.lts);
    EXPECT_DOUBLE_EQ(mu.params.pennation_angle_at_optimal, e.pen);
    EXPECT_EQ(mu.path.size(), e.points);
    ASSERT_EQ(mu.wraps.size(), e.wraps.size());
    for (size_t k = 0; k < e.wraps.size(); ++k) {
      EXPECT_EQ(mu.wraps[k].wrap_object, e.wraps[k]);
      EXPECT_EQ(mu.wraps[k].method, "hybrid");
    }
    // Written in the file.
    EXPECT_DOUBLE_EQ(mu.params.max_contraction_velocity, 10);
    EXPECT_DOUBLE_EQ(mu.params.FmaxTendonStrain, 0.033);
    EXPECT_DOUBLE_EQ(mu.params.FmaxMuscleStrain, 0.6);
    EXPECT_DOUBLE_EQ(mu.params.KshapeActive, 0.5);
    EXPECT_DOUBLE_EQ(mu.params.KshapePassive, 4);
    EXPECT_DOUBLE_EQ(mu.params.Af, 0.3);
    EXPECT_DOUBLE_EQ(mu.params.Flen, 1.8);
    EXPECT_DOUBLE_EQ(mu.params.activation_time_constant, 0.01);
    EXPECT_DOUBLE_EQ(mu.params.deactivation_time_constant, 0.04);
    // Omitted in the 4.0 file: OpenSim 4 class defaults (docs/arm26_model.md §5).
    EXPECT_DOUBLE_EQ(mu.params.minimum_activation, 0.01);
    EXPECT_DOUBLE_EQ(mu.min_control, 0.01);
    EXPECT_DOUBLE_EQ(mu.max_control, 1.0);
    EXPECT_DOUBLE_EQ(mu.params.fv_linear_extrap_threshold, 0.95);
    EXPECT_DOUBLE_EQ(mu.params.maximum_pennation_angle, std::acos(0.1));
    EXPECT_DOUBLE_EQ(mu.params.default_activation, 0.05);
    EXPECT_FALSE(mu.params.ignore_tendon_compliance);
    EXPECT_TRUE(mu.applies_force);
  }
  // Path details: TRIlong origin on base, BIClong wrap restricted to points 2..3.
  const sm::Muscle* tri = m.findMuscle("TRIlong");
  EXPECT_EQ(tri->path.front().body, "base");
  expectVec(tri->path.front().location, {-0.05365, -0.01373, 0.14723}, 1e-15, "TRIlong P1");
  EXPECT_EQ(tri->path.back().body, "r_ulna_radius_hand");
  const sm::Muscle* bic = m.findMuscle("BIClong");
  EXPECT_EQ(bic->wraps[0].range[0], 2);
  EXPECT_EQ(bic->wraps[0].range[1], 3);
  EXPECT_EQ(m.findMuscle("BRA")->wraps[0].range[0], -1);
  expectVec(bic->path[8].location, {0.00751, -0.04839, 0.02179}, 1e-15, "BIClong P9");
}

TEST(OsimArm26, CanonicalWrapObjectsAndMarkers) {
  const sm::Model m = sm::readOsim(kArm26 + "arm26.osim");
  ASSERT_EQ(m.wrap_objects.size(), 4u);
  const sm::WrapObject* glen = m.findWrapObject("TRIlongglen");
  ASSERT_NE(glen, nullptr);
  EXPECT_EQ(glen->shape, sm::WrapShape::Cylinder);
  EXPECT_EQ(glen->body, "base");
  EXPECT_DOUBLE_EQ(glen->radius, 0.003);
  EXPECT_DOUBLE_EQ(glen->length, 0.03);
  EXPECT_EQ(glen->quadrant, "x");
  expectVec(glen->xyz_body_rotation, {1.37532, -0.294612, 2.43596}, 1e-15, "glen rotation");
  expectVec(glen->translation, {-0.043905, -0.0039, 0.1478}, 1e-15, "glen translation");
  const sm::WrapObject* hh = m.findWrapObject("TRIlonghh");
  EXPECT_EQ(hh->shape, sm::WrapShape::Ellipsoid);
  EXPECT_EQ(hh->body, "r_humerus");
  expectVec(hh->dimensions, {0.035, 0.02, 0.02}, 1e-15, "TRIlonghh radii");
  EXPECT_EQ(hh->quadrant, "z");
  EXPECT_EQ(m.findWrapObject("BIClonghh")->quadrant, "-y");
  const sm::WrapObject* tri = m.findWrapObject("TRI");
  EXPECT_DOUBLE_EQ(tri->radius, 0.016);
  EXPECT_EQ(tri->quadrant, "all");
  EXPECT_TRUE(tri->active);

  ASSERT_EQ(m.markers.size(), 3u);
  EXPECT_EQ(m.markers[0].name, "r_acromion");
  EXPECT_EQ(m.markers[0].body, "base");
  expectVec(m.markers[2].location, {-0.0011, -0.23559, 0.0943}, 1e-15, "styloid");
}

// ---- every copy of arm26 reads to the same physics ----

namespace {

// docs/arm26_model.md §10: what legitimately differs per copy.
struct VersionFacts {
  std::string file;
  int version;
  double gravity_y;
  bool clamped;
  double min_control, max_control, minimum_activation;
  bool has_wraps = true;
  bool has_base = false;               // 4.0 layout: base body welded to ground at y = 0.8
  double tol = 1e-8;                   // std_arm26_latest prints 6 significant digits
  bool unbounded_ranges = false;       // arm26_20: ±999999.9
  double shoulder_default = 0;         // Arm26_Optimize: -1.57079633
};

const std::vector<VersionFacts>& allVersions() {
  static const std::vector<VersionFacts> v = {
      {"versions/models_Tutorial_InverseKinematics_v40000.osim", 40000, -9.8066, false, 0.01, 1, 0.01, true, true},
      {"versions/core_Analyze_tests_v30000.osim", 30000, -9.8066, false, 1e-5, 1, 0.0},
      {"versions/core_Analyze_tests_bounds_v20300.osim", 20300, -9.80665, true, 0.01, 1, 0.01},
      {"versions/core_ID_tests_v10901.osim", 10901, -9.80665, true, 0.01, 1, 0.01},
      {"versions/core_CMC_tests_v20302.osim", 20302, -9.80665, true, 0, 1, 0.01},
      {"versions/core_Forward_tests_v20302.osim", 20302, -9.80665, true, 0, 1, 0.01},
      {"versions/core_Tests_shared_v20303.osim", 20303, -9.8066, false, 0, 1, 0.01},
      {"versions/core_Tools_std_arm26_latest_v20303.osim", 20303, -9.80665, false, 0, 1, 0.01, true, false, 1e-5},
      {"versions/core_Simulation_Test_v10901.osim", 10901, -9.80665, true, 0.01, 1, 0.01},
      {"versions/core_JNI_arm26_20_v10902.osim", 10902, -9.80665, true, 0.01, 1, 0.01, true, false, 1e-8, true},
      {"Arm26_Optimize.osim", 30000, -9.80665, false, 0, 1, 0.01, false, false, 1e-8, false, -1.57079633},
  };
  return v;
}

// Pre-4.0 files put on ground what the 4.0 file puts on base (same numbers).
std::string mapBody(const std::string& b, bool has_base) { return (!has_base && b == "base") ? "ground" : b; }

// Old files print wrap rotations with more digits than the 4.0 file (1.37531945
// vs 1.37532): agree to 4e-6 rad.
constexpr double kRotationTol = 1e-5;

}  // namespace

TEST(OsimArm26Versions, EveryCopyInTheSharedFolderIsCovered) {
  // Guard: the list above covers every distinct .osim copy shipped in data/.
  size_t n = 0;
  for (const auto& e : std::filesystem::directory_iterator(kArm26 + "versions")) n += e.path().extension() == ".osim";
  EXPECT_EQ(n + 1, allVersions().size());  // + Arm26_Optimize.osim at the top
}

TEST(OsimArm26Versions, SamePhysicsAsCanonical) {
  const sm::Model ref = sm::readOsim(kArm26 + "arm26.osim");
  for (const VersionFacts& f : allVersions()) {
    SCOPED_TRACE(f.file);
    const sm::Model m = sm::readOsim(kArm26 + f.file);
    EXPECT_EQ(m.format_version, f.version);
    EXPECT_DOUBLE_EQ(m.gravity[1], f.gravity_y);
    EXPECT_EQ(m.ground_name, "ground");

    // Bodies (base exists only in the 4.0 layout).
    EXPECT_EQ(m.bodies.size(), f.has_base ? 3u : 2u);
    EXPECT_EQ(m.findBody("base") != nullptr, f.has_base);
    for (const char* name : {"r_humerus", "r_ulna_radius_hand"}) {
      const sm::Body* a = m.findBody(name);
      const sm::Body* b = ref.findBody(name);
      ASSERT_NE(a, nullptr) << name;
      EXPECT_NEAR(a->mass, b->mass, f.tol);
      expectVec(a->com, b->com, f.tol, name);
      for (int i = 0; i < 6; ++i) EXPECT_NEAR(a->inertia[i], b->inertia[i], f.tol) << name;
    }

    // Joints: same axes, offsets and coordinates; parent of the shoulder is
    // base (4.0) or ground (older), at the same numbers.
    ASSERT_EQ(m.joints.size(), f.has_base ? 3u : 2u);
    for (const char* name : {"r_shoulder", "r_elbow"}) {
      SCOPED_TRACE(name);
      const sm::Joint& a = joint(m, name);
      const sm::Joint& b = joint(ref, name);
      EXPECT_EQ(a.type, sm::JointType::Pin);
      EXPECT_EQ(a.parent_frame.body, mapBody(b.parent_frame.body, f.has_base));
      EXPECT_EQ(a.child_frame.body, b.child_frame.body);
      EXPECT_EQ(a.parent_frame.name, mapBody(b.parent_frame.body, f.has_base) + "_offset");
      expectVec(a.parent_frame.translation, b.parent_frame.translation, f.tol, "parent translation");
      expectVec(a.parent_frame.orientation, b.parent_frame.orientation, 0, "parent orientation");
      expectVec(a.child_frame.translation, b.child_frame.translation, 0, "child translation");
      expectVec(a.axis, b.axis, f.tol, "axis");
      ASSERT_TRUE(a.coordinate.has_value());
      EXPECT_EQ(a.coordinate->name, b.coordinate->name);
      EXPECT_EQ(a.coordinate->clamped, f.clamped);
      EXPECT_FALSE(a.coordinate->locked);
      if (f.unbounded_ranges) {
        EXPECT_DOUBLE_EQ(a.coordinate->range_min, -999999.9);
        EXPECT_DOUBLE_EQ(a.coordinate->range_max, 999999.9);
      } else {
        EXPECT_NEAR(a.coordinate->range_min, b.coordinate->range_min, f.tol);
        EXPECT_NEAR(a.coordinate->range_max, b.coordinate->range_max, f.tol);
      }
    }
    EXPECT_NEAR(joint(m, "r_shoulder").coordinate->default_value, f.shoulder_default, 1e-12);
    if (f.has_base) {
      expectVec(m.joints[0].parent_frame.translation, {0, 0.8, 0}, 0, "weld");
    }

    // Muscles: parameters, controls per §9, paths, wraps.
    ASSERT_EQ(m.muscles.size(), 6u);
    for (size_t i = 0; i < 6; ++i) {
      const sm::Muscle& a = m.muscles[i];
      const sm::Muscle& b = ref.muscles[i];
      SCOPED_TRACE(b.name);
      EXPECT_EQ(a.name, b.name);
      EXPECT_NEAR(a.params.max_isometric_force, b.params.max_isometric_force, f.tol);
      EXPECT_NEAR(a.params.optimal_fiber_length, b.params.optimal_fiber_length, f.tol);
      EXPECT_NEAR(a.params.tendon_slack_length, b.params.tendon_slack_length, f.tol);
      EXPECT_NEAR(a.params.pennation_angle_at_optimal, b.params.pennation_angle_at_optimal, f.tol);
      EXPECT_NEAR(a.params.max_contraction_velocity, 10, f.tol);
      EXPECT_NEAR(a.params.FmaxTendonStrain, b.params.FmaxTendonStrain, f.tol);
      EXPECT_NEAR(a.params.FmaxMuscleStrain, b.params.FmaxMuscleStrain, f.tol);
      EXPECT_NEAR(a.params.KshapeActive, b.params.KshapeActive, f.tol);
      EXPECT_NEAR(a.params.KshapePassive, b.params.KshapePassive, f.tol);
      EXPECT_NEAR(a.params.Af, b.params.Af, f.tol);
      EXPECT_NEAR(a.params.Flen, b.params.Flen, f.tol);
      EXPECT_NEAR(a.params.activation_time_constant, 0.01, f.tol);
      EXPECT_NEAR(a.params.deactivation_time_constant, 0.04, f.tol);
      EXPECT_DOUBLE_EQ(a.params.minimum_activation, f.minimum_activation);
      EXPECT_DOUBLE_EQ(a.min_control, f.min_control);
      EXPECT_DOUBLE_EQ(a.max_control, f.max_control);
      EXPECT_TRUE(a.applies_force);
      ASSERT_EQ(a.path.size(), b.path.size());
      for (size_t k = 0; k < a.path.size(); ++k) {
        EXPECT_EQ(a.path[k].body, mapBody(b.path[k].body, f.has_base)) << "point " << k;
        expectVec(a.path[k].location, b.path[k].location, f.tol, "point " + std::to_string(k));
      }
      if (!f.has_wraps) {
        EXPECT_TRUE(a.wraps.empty());
        continue;
      }
      ASSERT_EQ(a.wraps.size(), b.wraps.size());
      for (size_t k = 0; k < a.wraps.size(); ++k) {
        EXPECT_EQ(a.wraps[k].wrap_object, b.wraps[k].wrap_object);
        EXPECT_EQ(a.wraps[k].method, b.wraps[k].method);
        EXPECT_EQ(a.wraps[k].range, b.wraps[k].range);
      }
    }

    // Wrap objects.
    if (!f.has_wraps) {
      EXPECT_TRUE(m.wrap_objects.empty());
    } else {
      ASSERT_EQ(m.wrap_objects.size(), ref.wrap_objects.size());
      for (const sm::WrapObject& b : ref.wrap_objects) {
        SCOPED_TRACE(b.name);
        const sm::WrapObject* a = m.findWrapObject(b.name);
        ASSERT_NE(a, nullptr);
        EXPECT_EQ(a->shape, b.shape);
        EXPECT_EQ(a->body, mapBody(b.body, f.has_base));
        expectVec(a->translation, b.translation, f.tol, "translation");
        expectVec(a->xyz_body_rotation, b.xyz_body_rotation, kRotationTol, "rotation");
        EXPECT_NEAR(a->radius, b.radius, f.tol);
        EXPECT_NEAR(a->length, b.length, f.tol);
        expectVec(a->dimensions, b.dimensions, f.tol, "dimensions");
        EXPECT_EQ(a->quadrant, b.quadrant);
        EXPECT_EQ(a->active, b.active);
      }
    }

    // Markers.
    ASSERT_EQ(m.markers.size(), 3u);
    for (size_t k = 0; k < 3; ++k) {
      EXPECT_EQ(m.markers[k].name, ref.markers[k].name);
      EXPECT_EQ(m.markers[k].body, mapBody(ref.markers[k].body, f.has_base));
      expectVec(m.markers[k].location, ref.markers[k].location, f.tol, m.markers[k].name);
    }
  }
}

TEST(OsimArm26Versions, OldPropertiesAreWarnedAboutNotSilentlyDropped) {
  const sm::Model m = sm::readOsim(kArm26 + "versions/core_ID_tests_v10901.osim");
  bool damping = false;
  for (const auto& w : m.warnings) damping = damping || (w.find("<damping>") != std::string::npos && w.find("x6") != std::string::npos);
  EXPECT_TRUE(damping) << "expected one merged warning about the six ignored <damping> properties";
  const sm::Model so = sm::readOsim(kArm26 + "versions/core_Analyze_tests_v30000.osim");
  ASSERT_FALSE(so.warnings.empty());
  EXPECT_NE(so.warnings[0].find("minimum_activation"), std::string::npos);
}

TEST(OsimArm26, ReserveActuatorFilesBothVersions) {
  const sm::Model m = sm::readOsim(kArm26 + "arm26.osim");
  for (const char* file : {"arm26_Reserve_Actuators.xml", "arm26_Reserve_Actuators_tutorial.xml"}) {
    SCOPED_TRACE(file);
    const std::vector<sm::CoordinateActuator> acts = sm::readActuators(kArm26 + file, m);
    ASSERT_EQ(acts.size(), 2u);
    EXPECT_EQ(acts[0].name, "r_shoulder_elev_reserve");
    EXPECT_EQ(acts[0].coordinate, "r_shoulder_elev");
    EXPECT_EQ(acts[1].coordinate, "r_elbow_flex");
    EXPECT_DOUBLE_EQ(acts[1].optimal_force, 1.0);
    // Omitted (CMC test copy) or "-infinity"/"infinity" (tutorial copy): unbounded.
    EXPECT_EQ(acts[0].min_control, -sm::kUnbounded);
    EXPECT_EQ(acts[0].max_control, sm::kUnbounded);
  }
  EXPECT_EQ(sm::readActuators(kArm26 + "arm26_Reserve_Actuators.xml").size(), 2u);
}
