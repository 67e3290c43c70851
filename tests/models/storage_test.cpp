// Storage (.sto/.mot) reader/writer: both header dialects, degrees flag,
// lossless round trip, bad input with file and line in the message.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "sinew/models/errors.hpp"
#include "sinew/models/io.hpp"
#include "sinew/models/storage.hpp"

namespace sm = sinew::models;
namespace fs = std::filesystem;

namespace {

const std::string kData = std::string(SINEW_DATA_DIR) + "/arm26/";

std::string tempPath(const std::string& name) {
  return (fs::temp_directory_path() / ("sinew_storage_test_" + std::to_string(::getpid()) + "_" + name)).string();
}

// Expects ParseError whose message contains every fragment.
void expectParseError(const std::string& text, const std::vector<std::string>& fragments) {
  try {
    sm::readStorageString(text, "bad.sto");
    FAIL() << "no ParseError for:\n" << text;
  } catch (const sm::ParseError& e) {
    const std::string msg = e.what();
    for (const auto& f : fragments) EXPECT_NE(msg.find(f), std::string::npos) << "message '" << msg << "' lacks '" << f << "'";
  }
}

const std::string kGoodHeader = "Coordinates\nversion=1\nnRows=3\nnColumns=3\ninDegrees=no\nendheader\n";

}  // namespace

TEST(Storage, ReadsSimmDialectOpensimCoreMotion) {
  const sm::Storage s = sm::readStorage(kData + "arm26_InverseKinematics.mot");
  EXPECT_EQ(s.name, "inverse kinematics");
  EXPECT_FALSE(s.in_degrees.has_value());  // the old header has no flag
  ASSERT_EQ(s.rows(), 121u);
  ASSERT_EQ(s.labels.size(), 11u);
  EXPECT_EQ(s.labels[0], "r_shoulder_elev");
  EXPECT_EQ(s.labels[1], "r_elbow_flex");
  EXPECT_EQ(s.labels[10], "r_radius_styloid_tz");
  EXPECT_DOUBLE_EQ(s.time.front(), 0.0);
  EXPECT_DOUBLE_EQ(s.time.back(), 1.0);
  const std::vector<double> elbow = s.column("r_elbow_flex");
  EXPECT_DOUBLE_EQ(elbow.back(), 90.10762135);  // last row of the file (degrees)
  EXPECT_THROW(s.column("no_such_column"), sm::ParseError);
}

TEST(Storage, ReadsVersion1DialectWithDegreesFlag) {
  const sm::Storage s = sm::readStorage(kData + "arm26_InverseKinematics_tutorial.mot");
  EXPECT_EQ(s.name, "Coordinates");
  ASSERT_TRUE(s.in_degrees.has_value());
  EXPECT_TRUE(*s.in_degrees);
  EXPECT_EQ(s.rows(), 121u);
  ASSERT_EQ(s.labels.size(), 2u);
  EXPECT_DOUBLE_EQ(s.data[0][0], -0.03394423);
  EXPECT_DOUBLE_EQ(s.data[120][1], 90.17066638);
  // Free-text header lines are kept as comments.
  ASSERT_FALSE(s.comments.empty());
  EXPECT_NE(s.comments.back().find("degrees"), std::string::npos);

  const sm::Storage id = sm::readStorage(kData + "reference-opensim-tutorial/InverseDynamics/FilteredResults/arm26_InverseDynamics.sto");
  ASSERT_TRUE(id.in_degrees.has_value());
  EXPECT_FALSE(*id.in_degrees);
  EXPECT_DOUBLE_EQ(id.time.front(), -0.0000002);
  EXPECT_EQ(id.labels[1], "r_elbow_flex_moment");
}

TEST(Storage, ReadsTrailingTabsAndNoFlag) {
  // arm26_InitialStates.sto pads every header line with trailing tabs.
  const sm::Storage s = sm::readStorage(kData + "arm26_InitialStates.sto");
  EXPECT_EQ(s.name, "S26pre_CMC_states");
  EXPECT_EQ(s.rows(), 1u);
  EXPECT_EQ(s.labels.size(), 16u);
  EXPECT_DOUBLE_EQ(s.column("TRIlong.fiber_length")[0], 0.134);
}

TEST(Storage, ReadsHeaderWithoutNameLine) {
  // STOFileAdapter style: key=value lines only, space separated cells.
  const sm::Storage s = sm::readStorageString("inDegrees=yes\nDataType=double\nendheader\ntime a b\n0 1 2\n1 3 4\n", "x.sto");
  EXPECT_TRUE(s.name.empty());
  EXPECT_TRUE(*s.in_degrees);
  ASSERT_EQ(s.header.size(), 1u);
  EXPECT_EQ(s.header[0].first, "DataType");
  EXPECT_DOUBLE_EQ(s.data[1][1], 4.0);
}

TEST(Storage, EveryBundledStorageFileReads) {
  size_t n = 0, n_batch = 0;
  for (const auto& e : fs::recursive_directory_iterator(kData)) {
    const std::string ext = e.path().extension().string();
    if (ext != ".sto" && ext != ".mot") continue;
    if (e.path().parent_path().filename() == "batch") ++n_batch;  // synthesized motions (scripts/synth_motions.py)
    SCOPED_TRACE(e.path().string());
    const sm::Storage s = sm::readStorage(e.path().string());
    EXPECT_GE(s.rows(), 1u);
    EXPECT_FALSE(s.labels.empty());
    ++n;
  }
  EXPECT_EQ(n - n_batch, 11u);  // 4 inputs + 6 reference results + the deprecated-Thelen forward standard
  EXPECT_GE(n_batch, 20u);      // data/arm26/batch: at least 20 synthesized motions
}

TEST(Storage, ConvertsDegreesToRadians) {
  sm::Storage s = sm::readStorage(kData + "arm26_InverseKinematics.mot");
  const double elbow_deg = s.data[60][1];
  const double marker = s.data[60][2];
  sm::convertDegreesToRadians(s, {"r_shoulder_elev", "r_elbow_flex"});
  EXPECT_NEAR(s.data[60][1], elbow_deg * M_PI / 180.0, 1e-15);
  EXPECT_EQ(s.data[60][2], marker);  // marker columns untouched
  ASSERT_TRUE(s.in_degrees.has_value());
  EXPECT_FALSE(*s.in_degrees);
  EXPECT_THROW(sm::convertDegreesToRadians(s, {"nope"}), sm::ParseError);
}

TEST(Storage, HonoursDegreesFlagOrOverride) {
  // Tutorial motion: header says inDegrees=yes.
  sm::Storage tut = sm::readStorage(kData + "arm26_InverseKinematics_tutorial.mot");
  const double deg = tut.data[100][1];
  EXPECT_TRUE(sm::convertToRadiansIfInDegrees(tut, {"r_shoulder_elev", "r_elbow_flex", "not_in_file"}));
  EXPECT_NEAR(tut.data[100][1], deg * M_PI / 180.0, 1e-15);
  for (const auto& c : tut.comments) EXPECT_EQ(c.find("degrees"), std::string::npos) << "stale comment kept: " << c;
  EXPECT_FALSE(sm::convertToRadiansIfInDegrees(tut, {"r_elbow_flex"}));  // now radians: untouched
  EXPECT_NEAR(tut.data[100][1], deg * M_PI / 180.0, 1e-15);

  // opensim-core motion: no flag → the caller must decide.
  sm::Storage core = sm::readStorage(kData + "arm26_InverseKinematics.mot");
  try {
    sm::convertToRadiansIfInDegrees(core, {"r_elbow_flex"});
    FAIL();
  } catch (const sm::ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("arm26_InverseKinematics.mot"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("inDegrees"), std::string::npos);
  }
  const double elbow = core.data[60][1];
  EXPECT_TRUE(sm::convertToRadiansIfInDegrees(core, {"r_elbow_flex"}, true));
  EXPECT_NEAR(core.data[60][1], elbow * M_PI / 180.0, 1e-15);
}

TEST(Storage, RoundTripIsLossless) {
  sm::Storage s;
  s.name = "roundtrip";
  s.labels = {"q1", "q2 with space", "tiny"};
  s.in_degrees = true;
  s.header = {{"DataType", "double"}};
  s.comments = {"A comment line."};
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double t = -0.0000002;
  for (int r = 0; r < 50; ++r) {
    t += 1.0 / 120.0 * (1 + 0.001 * u(rng));
    s.time.push_back(t);
    s.data.push_back({u(rng) * 1e3, std::exp(30 * u(rng)), u(rng) * 1e-300});
  }
  const std::string path = tempPath("rt.sto");
  sm::writeStorage(s, path);
  const sm::Storage back = sm::readStorage(path);
  EXPECT_EQ(back.name, s.name);
  EXPECT_EQ(back.labels, s.labels);
  EXPECT_EQ(back.in_degrees, s.in_degrees);
  EXPECT_EQ(back.header, s.header);
  EXPECT_EQ(back.comments, s.comments);
  ASSERT_EQ(back.rows(), s.rows());
  double worst = 0;
  for (size_t r = 0; r < s.rows(); ++r) {
    worst = std::max(worst, std::abs(back.time[r] - s.time[r]) / std::abs(s.time[r]));
    for (size_t c = 0; c < s.labels.size(); ++c) {
      worst = std::max(worst, std::abs(back.data[r][c] - s.data[r][c]) / std::abs(s.data[r][c]));
    }
  }
  EXPECT_LE(worst, 1e-12);
  EXPECT_EQ(worst, 0.0);  // %.17g is exact for IEEE doubles
  // No temporary file left behind.
  for (const auto& e : fs::directory_iterator(fs::path(path).parent_path())) {
    EXPECT_EQ(e.path().filename().string().find(fs::path(path).filename().string() + ".tmp"), std::string::npos);
  }
  fs::remove(path);
}

TEST(Storage, RoundTripOfRealFileAndUnknownDegrees) {
  const sm::Storage s = sm::readStorage(kData + "arm26_InverseKinematics.mot");
  const std::string path = tempPath("ik.sto");
  sm::writeStorage(s, path);
  const sm::Storage back = sm::readStorage(path);
  EXPECT_FALSE(back.in_degrees.has_value());  // unknown stays unknown
  EXPECT_EQ(back.time, s.time);
  EXPECT_EQ(back.data, s.data);
  fs::remove(path);
}

TEST(Storage, WritesCsv) {
  sm::Storage s;
  s.labels = {"a", "b,c"};
  s.time = {0.0, 0.5};
  s.data = {{1.0, 0.1}, {2.0, 1.0 / 3.0}};
  const std::string path = tempPath("x.csv");
  sm::writeCsv(s, path);
  std::ifstream in(path);
  std::string l1, l2, l3;
  std::getline(in, l1);
  std::getline(in, l2);
  std::getline(in, l3);
  EXPECT_EQ(l1, "time,a,\"b,c\"");
  EXPECT_EQ(l2, "0,1,0.1");
  EXPECT_DOUBLE_EQ(std::stod(l3.substr(l3.rfind(',') + 1)), 1.0 / 3.0);
  EXPECT_EQ(std::stod(l3.substr(l3.rfind(',') + 1)), 1.0 / 3.0);
  fs::remove(path);
}

TEST(Storage, WriteRejectsNonFiniteAndKeepsOldFile) {
  const std::string path = tempPath("keep.sto");
  { std::ofstream(path) << "old contents\n"; }
  sm::Storage s;
  s.labels = {"a"};
  s.time = {0.0};
  s.data = {{std::nan("")}};
  EXPECT_THROW(sm::writeStorage(s, path), sm::WriteError);
  s.data = {{1.0, 2.0}};  // ragged
  EXPECT_THROW(sm::writeCsv(s, path), sm::WriteError);
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "old contents");
  fs::remove(path);
  EXPECT_THROW(sm::writeStorage(sm::Storage{}, "/nonexistent_dir_sinew/x.sto"), sm::WriteError);
}

// ---- bad input: each case names the file, the line and what was expected ----

TEST(StorageBadInput, MissingFile) {
  try {
    sm::readStorage("/nonexistent/motion.mot");
    FAIL();
  } catch (const sm::ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/motion.mot"), std::string::npos);
  }
}

TEST(StorageBadInput, RaggedRow) {
  expectParseError(kGoodHeader + "time\ta\tb\n0\t1\t2\n0.1\t1\n0.2\t1\t2\n", {"bad.sto:9:", "expected 3 values", "got 2"});
}

TEST(StorageBadInput, NonNumericCell) {
  expectParseError(kGoodHeader + "time\ta\tb\n0\t1\t2\n0.1\t1\tabc\n0.2\t1\t2\n", {"bad.sto:9:", "'b'", "expected a number", "'abc'"});
  expectParseError(kGoodHeader + "time\ta\tb\n0\t1\t2\n0.1\t1\t2x\n0.2\t1\t2\n", {"bad.sto:9:", "'2x'"});
}

TEST(StorageBadInput, NanAndInf) {
  expectParseError(kGoodHeader + "time\ta\tb\n0\t1\t2\n0.1\tnan\t2\n0.2\t1\t2\n", {"bad.sto:9:", "'a'", "finite", "'nan'"});
  expectParseError(kGoodHeader + "time\ta\tb\n0\t1\t2\n0.1\t1\t2\n0.2\t1\t-inf\n", {"bad.sto:10:", "finite", "'-inf'"});
  expectParseError(kGoodHeader + "time\ta\tb\n0\t1\t2\n0.1\t1\t1e999\n0.2\t1\t2\n", {"bad.sto:9:", "finite"});
}

TEST(StorageBadInput, NonMonotonicAndDuplicateTime) {
  expectParseError(kGoodHeader + "time\ta\tb\n0\t1\t2\n0.2\t1\t2\n0.1\t1\t2\n", {"bad.sto:10:", "strictly increasing"});
  expectParseError(kGoodHeader + "time\ta\tb\n0\t1\t2\n0.1\t1\t2\n0.1\t1\t2\n", {"bad.sto:10:", "duplicates"});
}

TEST(StorageBadInput, MissingEndheader) {
  expectParseError("Coordinates\nversion=1\nnRows=1\nnColumns=2\ntime\ta\n0\t1\n", {"bad.sto:5:", "endheader"});
  expectParseError("Coordinates\nversion=1\nnRows=1\n", {"bad.sto", "no 'endheader'"});
  expectParseError("", {"bad.sto", "empty file"});
}

TEST(StorageBadInput, HeaderDisagreesWithData) {
  expectParseError("x\nnRows=5\nnColumns=3\nendheader\ntime\ta\tb\n0\t1\t2\n", {"bad.sto", "declares 5 rows", "has 1"});
  expectParseError("x\nnRows=1\nnColumns=4\nendheader\ntime\ta\tb\n0\t1\t2\n", {"bad.sto:5:", "4 columns"});
  expectParseError("x\nnRows=abc\nendheader\ntime\ta\n0\t1\n", {"bad.sto:2:", "nRows", "integer"});
  expectParseError("x\ninDegrees=maybe\nendheader\ntime\ta\n0\t1\n", {"bad.sto:2:", "yes or no", "maybe"});
}

// OpenSim's Storage accepts repeated labels (gait2392's IK file repeats the GRF
// columns of both feet); the first column of a name is the one found, with a notice.
TEST(Storage, RepeatedLabelsUseTheFirstColumnWithANotice) {
  const sm::Storage s = sm::readStorageString("x\nendheader\ntime\ta\tb\ta\n0\t1\t2\t3\n", "dup.sto");
  ASSERT_EQ(s.labels.size(), 3u);
  EXPECT_EQ(s.columnIndex("a"), 0);
  EXPECT_DOUBLE_EQ(s.data[0][0], 1.0);
  ASSERT_EQ(s.notices.size(), 1u);
  EXPECT_NE(s.notices[0].find("dup.sto:3: 1 repeated column label(s) ('a')"), std::string::npos) << s.notices[0];
}

TEST(StorageBadInput, BadLabelRow) {
  expectParseError("x\nendheader\nframe\ta\n0\t1\n", {"bad.sto:3:", "expected 'time'", "'frame'"});
  expectParseError("x\nendheader\n\n", {"bad.sto", "no column label row"});
}

// ------------------------------------------------- OpenSim 4 table files
// OpenSim's STOFileAdapter (version=3) keeps nRows/nColumns as metadata and
// lets the label row and the data rows decide; sinew does the same, with one
// notice. Ragged rows and non-numeric cells stay errors (OpenSim rejects them).
namespace {
const std::string kTableHeader = "Coordinates\ninDegrees=no\nnColumns=5\nnRows=2\nDataType=double\nversion=3\n"
                                 "OpenSimVersion=4.5-2024-03-01-1daf88a4f\nendheader\n";
}  // namespace

TEST(StorageOpenSim4, ReadsTheShippedMocoWalkingCoordinates) {
  const std::string path = std::string(SINEW_DATA_DIR) + "/gait/rajagopal-walk/coordinates.sto";
  const sm::Storage s = sm::readStorage(path);
  EXPECT_EQ(s.name, "Coordinates");
  ASSERT_TRUE(s.in_degrees.has_value());
  EXPECT_FALSE(*s.in_degrees);
  ASSERT_EQ(s.rows(), 1350u);
  ASSERT_EQ(s.labels.size(), 31u);  // the header says nColumns=40
  EXPECT_EQ(s.labels.front(), "/jointset/ground_pelvis/pelvis_tilt/value");
  EXPECT_EQ(s.labels[9], "/jointset/walker_knee_r/knee_angle_r/value");
  EXPECT_EQ(s.labels.back(), "/jointset/patellofemoral_l/knee_angle_l_beta/value");
  EXPECT_DOUBLE_EQ(s.time.front(), 0.45);
  EXPECT_DOUBLE_EQ(s.time.back(), 1.799);
  EXPECT_DOUBLE_EQ(s.data[0][0], 0.001606593553352076);
  EXPECT_DOUBLE_EQ(s.column("/jointset/ground_pelvis/pelvis_ty/value")[0], 0.96796985);
  // DataType / OpenSimVersion are kept as header pairs; version, nRows, nColumns are not
  bool has_datatype = false, has_osim_version = false;
  for (const auto& [k, v] : s.header) {
    has_datatype |= (k == "DataType" && v == "double");
    has_osim_version |= (k == "OpenSimVersion" && v == "4.5-2024-03-01-1daf88a4f");
    EXPECT_NE(k, "nColumns");
    EXPECT_NE(k, "version");
  }
  EXPECT_TRUE(has_datatype);
  EXPECT_TRUE(has_osim_version);
  // one notice, naming the file and both column counts
  ASSERT_EQ(s.notices.size(), 1u);
  const std::string& n = s.notices[0];
  EXPECT_NE(n.find(path), std::string::npos) << n;
  EXPECT_NE(n.find("nColumns=40"), std::string::npos) << n;
  EXPECT_NE(n.find("32 columns"), std::string::npos) << n;
  EXPECT_EQ(n.find("nRows"), std::string::npos) << n;  // nRows=1350 agrees
  // readMotion passes it on (`sinew id` prints Motion::notice)
  const sm::Motion m = sm::readMotion(path);
  EXPECT_FALSE(m.in_degrees);
  ASSERT_TRUE(m.notice.has_value());
  EXPECT_EQ(*m.notice, n);
}

TEST(StorageOpenSim4, CountsDisagreeingGiveOneNotice) {
  // header says 5 columns and 2 rows; the file has 3 columns and 3 rows
  const std::string body = "time\ta\tb\n0\t1\t2\n0.1\t1\t2\n0.2\t1\t2\n";
  const sm::Storage s = sm::readStorageString(kTableHeader + body, "walk.sto");
  EXPECT_EQ(s.labels, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(s.rows(), 3u);
  ASSERT_EQ(s.notices.size(), 1u);
  for (const char* f : {"walk.sto", "nColumns=5", "3 columns", "nRows=2", "3 data rows", "OpenSim"})
    EXPECT_NE(s.notices[0].find(f), std::string::npos) << s.notices[0] << " lacks " << f;
  // counts that agree: no notice
  const sm::Storage ok = sm::readStorageString(
      "version=3\nnRows=1\nnColumns=3\nDataType=double\nendheader\ntime\ta\tb\n0\t1\t2\n", "ok.sto");
  EXPECT_TRUE(ok.notices.empty());
  // no counts at all (what STOFileAdapter writes for a fresh table): no notice
  const sm::Storage none = sm::readStorageString("DataType=double\nversion=3\nendheader\ntime\ta\n0\t1\n", "n.sto");
  EXPECT_TRUE(none.notices.empty());
  EXPECT_EQ(none.rows(), 1u);
  // a count that is not a number is only metadata to OpenSim 4: ignored
  const sm::Storage text = sm::readStorageString("version=3\nnRows=many\nendheader\ntime\ta\n0\t1\n", "t.sto");
  EXPECT_EQ(text.rows(), 1u);
}

TEST(StorageOpenSim4, StillRejectsWhatOpenSimRejects) {
  // ragged row (OpenSim: RowLengthMismatch), non-numeric and non-finite cells
  expectParseError(kTableHeader + "time\ta\tb\n0\t1\t2\n0.1\t1\n", {"bad.sto:11:", "expected 3 values", "got 2"});
  expectParseError(kTableHeader + "time\ta\tb\n0\t1\t2\n0.1\t1\t2\t3\n", {"bad.sto:11:", "got 4"});
  expectParseError(kTableHeader + "time\ta\tb\n0\t1\tx\n", {"bad.sto:10:", "'b'", "expected a number", "'x'"});
  expectParseError(kTableHeader + "time\ta\tb\n0\t1\tnan\n", {"bad.sto:10:", "finite"});
  expectParseError(kTableHeader + "time\ta\tb\n0\t1\t2\n0\t1\t2\n", {"bad.sto:11:", "strictly increasing"});
  expectParseError(kTableHeader + "frame\ta\tb\n0\t1\t2\n", {"bad.sto:9:", "expected 'time'"});
  // tables of vectors (OpenSim: DataType=Vec3 etc.) are not tables of numbers
  expectParseError("DataType=Vec3\nversion=3\nendheader\ntime\tm\n0\t~[1,2,3]\n", {"bad.sto:1:", "DataType=Vec3", "double"});
  // the older dialects keep their checks (OpenSim's legacy reader reads exactly nRows x nColumns)
  expectParseError("x\nversion=1\nnRows=1\nnColumns=4\nendheader\ntime\ta\tb\n0\t1\t2\n", {"bad.sto:6:", "4 columns"});
}

TEST(StorageOpenSim4, BundledArm26FilesHaveNoNotices) {
  for (const auto& e : fs::recursive_directory_iterator(kData)) {
    const std::string ext = e.path().extension().string();
    if (ext != ".sto" && ext != ".mot") continue;
    SCOPED_TRACE(e.path().string());
    EXPECT_TRUE(sm::readStorage(e.path().string()).notices.empty());
  }
}
