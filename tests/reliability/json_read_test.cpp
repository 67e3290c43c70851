// The shared JSON reader of scenes, batch summaries and reports
// (models/json_read.hpp) and the regular-file rule of models::readTextFile
// (issue 24, docs/reliability.md).
#include <sinew/models/errors.hpp>
#include <sinew/models/io.hpp>
#include <sinew/models/json_read.hpp>

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <string>

namespace {

namespace sm = sinew::models;

std::string nested(int depth) { return std::string(size_t(depth), '[') + std::string(size_t(depth), ']'); }

std::string parseError(const std::string& text) {
  try {
    sm::parseJsonText(text, "scene.json");
  } catch (const sm::ParseError& e) {
    return e.what();
  }
  return "";
}

TEST(JsonRead, DepthIsBoundedWhileParsing) {
  EXPECT_EQ(parseError(nested(sm::kMaxJsonDepth)), "");
  EXPECT_EQ(parseError(R"({"a": )" + nested(sm::kMaxJsonDepth - 1) + "}"), "");
  for (const int depth : {sm::kMaxJsonDepth + 1, 100000}) {
    const std::string e = parseError(nested(depth));
    EXPECT_NE(e.find("scene.json: invalid JSON: nesting deeper than 64"), std::string::npos) << depth << ": " << e;
  }
  EXPECT_NE(parseError(R"({"a": )" + nested(sm::kMaxJsonDepth) + "}").find("nesting deeper"), std::string::npos);
  const std::string syntax = parseError("[1,");
  EXPECT_NE(syntax.find("scene.json: invalid JSON: "), std::string::npos) << syntax;
  EXPECT_EQ(syntax.find("nesting"), std::string::npos) << syntax;
}

TEST(JsonRead, DescriptionIsTypeAndBoundedPrefix) {
  EXPECT_EQ(sm::describeJson(nlohmann::json::parse("[1,2,3]")), "array [1,2,3]");
  EXPECT_EQ(sm::describeJson(nlohmann::json::parse(R"({"k": [1, 2]})")), R"(object {"k":[1,2]})");
  EXPECT_EQ(sm::describeJson(nlohmann::json("abc")), "string \"abc\"");
  const auto deep = sm::parseJsonText(nested(sm::kMaxJsonDepth), "x");
  const std::string d = sm::describeJson(deep, 40);
  EXPECT_EQ(d, "array " + std::string(40, '[') + "...");
  nlohmann::json wide = nlohmann::json::array();
  for (int i = 0; i < 100000; ++i) wide.push_back(i);
  EXPECT_LE(sm::describeJson(wide, 40).size(), std::string("array ").size() + 40 + 3);
  EXPECT_LE(sm::describeJson(nlohmann::json(std::string(100000, 'x')), 40).size(), 60u);
}

TEST(JsonRead, NonRegularFilesAreRejectedBeforeOpening) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("sinew-json-read-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string fifo = (dir / "fifo").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  auto message = [](const std::string& path) {
    try {
      sm::readTextFile(path);  // a FIFO would block here without the check
    } catch (const sm::ParseError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(message(dir.string()), dir.string() + ": is a directory, expected a regular file");
  EXPECT_EQ(message(fifo), fifo + ": is a FIFO, expected a regular file");
  EXPECT_NE(message((dir / "missing").string()).find("cannot open"), std::string::npos);
  std::filesystem::remove_all(dir);
}

}  // namespace
