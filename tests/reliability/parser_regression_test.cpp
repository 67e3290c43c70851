// Regression tests for the parser findings of the libFuzzer targets (fuzz/;
// docs/reliability.md "Findings"). Each input is the minimised form of what the
// fuzzer found.
#include <sinew/models/errors.hpp>
#include <sinew/models/model.hpp>
#include <sinew/models/model_json.hpp>

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

namespace {

std::string readFile(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::ostringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

std::string replaceOnce(std::string s, const std::string& from, const std::string& to) {
  const size_t p = s.find(from);
  EXPECT_NE(p, std::string::npos) << from;
  if (p != std::string::npos) s.replace(p, from.size(), to);
  return s;
}

const std::string kTiny = readFile(SINEW_SOURCE_DIR "/fuzz/corpus/osim/tiny4.osim");

// fuzz_osim finding 1: a byte 0xA9 (Latin-1 '©') inside a name (here the model's) was accepted
// and made `sinew model --json` fail with nlohmann's type_error 316 instead of
// a ParseError naming file and line.
TEST(ParserRegression, OsimInvalidUtf8NameIsAParseError) {
  ASSERT_FALSE(kTiny.empty());
  const std::string bad = replaceOnce(kTiny, "<Model name=\"tiny\">", "<Model name=\"ti\xA9ny\">");
  try {
    sinew::models::readOsimString(bad, "bad.osim");
    FAIL() << "invalid UTF-8 accepted";
  } catch (const sinew::models::ParseError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("bad.osim:3:"), std::string::npos) << msg;
    EXPECT_NE(msg.find("invalid UTF-8"), std::string::npos) << msg;
    EXPECT_NE(msg.find("<Model>"), std::string::npos) << msg;
  }
  // Also in element text and in a truncated multi-byte sequence.
  EXPECT_THROW(sinew::models::readOsimString(replaceOnce(kTiny, "<mass>2.5</mass>", "<mass>2.5\xE2\x82</mass>"), "b.osim"),
               sinew::models::ParseError);
  // Valid multi-byte UTF-8 and arbitrary bytes inside comments stay accepted.
  const std::string ok = replaceOnce(kTiny, "<Model name=\"tiny\">", "<!-- \xA9 --><Model name=\"t\xC3\xAFny\">");
  const sinew::models::Model m = sinew::models::readOsimString(ok, "ok.osim");
  EXPECT_NO_THROW((void)sinew::models::toJson(m).dump());
}

}  // namespace
