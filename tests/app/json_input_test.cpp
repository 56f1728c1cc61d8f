// Issue 13: JSON input that would crash, overflow or be taken silently is an InputError
// naming the file and the JSON path; messages quote bad values as short excerpts; command-line
// values are read strictly.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "app/json_reader.h"
#include "app/scenario.h"
#include "app/strict_parse.h"

namespace {

using nlohmann::json;

std::string parse_error(const std::string& text) {
  try {
    app::parse_scenario(app::parse_json_text(text, "s.json"), "s.json");
  } catch (const app::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(JsonInput, DuplicateKeysAreErrorsWithTheirPath) {
  EXPECT_EQ(parse_error(R"({"seed": 1, "seed": 2})"),
            "s.json: /seed: duplicate key (each field may be given once)");
  EXPECT_EQ(parse_error(R"({"expect": {"rows": [{"step": 1, "step": 1}]}})"),
            "s.json: /expect/rows/0/step: duplicate key (each field may be given once)");
  // the same key in two objects is no duplicate
  EXPECT_EQ(parse_error(R"({"task": {"tables": 1}, "timing": {"arm_s": 1}, "user": {}})"), "");
}

TEST(JsonInput, NestingIsLimitedWithoutRecursion) {
  const auto nested = [](int n) { return std::string(n, '[') + std::string(n, ']'); };
  EXPECT_NO_THROW(app::parse_json_text(nested(app::kMaxJsonDepth), "d.json"));
  EXPECT_THROW(app::parse_json_text(nested(app::kMaxJsonDepth + 1), "d.json"), app::InputError);
  const std::string deep = parse_error("{\"name\": " + nested(100000) + "}");
  EXPECT_NE(deep.find("s.json: /name/0/0/0/0/0/... (64 levels)"), std::string::npos) << deep;
  EXPECT_LT(deep.size(), 200u);
}

TEST(JsonInput, NumbersBeyondADoubleNameTheirPath) {
  EXPECT_EQ(parse_error(R"({"user": {"palm_prob": 1e400}})"),
            "s.json: /user/palm_prob: expected a number within a double's range (about "
            "1.8e308), got 1e400");
  EXPECT_NE(parse_error(R"({"sweep": {"rates": [0.5, -1e999]}})").find("/sweep/rates/1:"),
            std::string::npos);
}

TEST(JsonInput, BadValuesAreQuotedAsShortExcerpts) {
  const std::string big = "{\"seed\": \"" + std::string(1000000, 'x') + "\"}";
  const std::string e = parse_error(big);
  EXPECT_LT(e.size(), 200u) << e.substr(0, 300);
  EXPECT_NE(e.find("(a string of 1000000 bytes)"), std::string::npos) << e;
  json wide = json::array();
  for (int i = 0; i < 100000; ++i) wide.push_back(i);
  EXPECT_EQ(app::excerpt(wide), "[0, 1, 2, 3... (100000 items)]");
  EXPECT_EQ(app::excerpt(json::parse("[[[[[1]]]]]")), "[[[[...]]]]");
}

TEST(JsonInput, EmptyObjectsNoLongerStandForAbsentFields) {
  EXPECT_NE(parse_error(R"({"seed": {}})").find("/seed: expected a non-negative integer"),
            std::string::npos);
  EXPECT_NE(parse_error(R"({"expect": {"rows": {}}})").find("/expect/rows: expected an array"),
            std::string::npos);
  EXPECT_NE(parse_error(R"({"expect": {"learnt": {}}})").find("/expect/learnt: expected"),
            std::string::npos);
}

TEST(JsonInput, RangesThatOverflowLaterAreRejectedNow) {
  EXPECT_NE(parse_error(R"({"timing": {"arm_s": 1e300}})").find("/timing/arm_s: expected a "
                                                                "duration in [0, 3600]"),
            std::string::npos);
  EXPECT_NE(parse_error(R"({"expect": {"metrics": {"rad": {"min": 2, "max": 1}}}})")
                .find("/expect/metrics/rad/min: expected a bound at most max"),
            std::string::npos);
  EXPECT_NE(parse_error(R"({"sweep": {"methods": []}})").find("/sweep/methods: expected at least"),
            std::string::npos);
  EXPECT_NE(parse_error(R"({"sweep": {"rates": []}})").find("/sweep/rates: expected at least"),
            std::string::npos);
  EXPECT_NE(parse_error(R"({"task": {"tables": 18446744073709551615}})").find("/task/tables"),
            std::string::npos);
}

TEST(JsonInput, FilesAreCheckedBeforeReading) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("pilsim_json_input_" + std::to_string(getpid()));
  fs::create_directories(dir);
  try {
    app::load_json_file(dir.string());
    ADD_FAILURE() << "a folder was read";
  } catch (const app::InputError& e) {
    EXPECT_EQ(std::string(e.what()), dir.string() + ": is a folder, expected a JSON file");
  }
  const fs::path big = dir / "big.json";
  std::ofstream(big) << "[" << std::string(100, ' ') << "]";
  EXPECT_NO_THROW(app::load_json_file(big.string(), 200));
  EXPECT_THROW(app::load_json_file(big.string(), 50), app::InputError);
  EXPECT_THROW(app::load_json_file("/dev/null"), app::InputError);
  fs::remove_all(dir);
}

TEST(StrictParse, SeedsRatesAndMethodsAreTakenWholeOrRejected) {
  EXPECT_EQ(app::strict_u64("18446744073709551615"), 18446744073709551615ull);
  EXPECT_EQ(app::strict_u64("0"), 0u);
  for (const char* s : {"-1", "+1", " 1", "1 ", "1x", "", "18446744073709551616", "1e3"})
    EXPECT_FALSE(app::strict_u64(s)) << s;
  EXPECT_EQ(app::strict_double("0.25"), 0.25);
  EXPECT_EQ(app::strict_double("1e-1"), 0.1);
  for (const char* s : {"nan", "inf", "-inf", " 0.5", "0.5 ", "0x1p-1", "", "+0.5", "1e400"})
    EXPECT_FALSE(app::strict_double(s)) << s;
  for (const char* m : {"pil2", "pil1", "reactive", "oracle", "irl1", "irl2@0.9", "irl1@1"})
    EXPECT_TRUE(app::canonical_method(m)) << m;
  for (const char* m : {"irl1@ 0.5", "irl1@0.5 ", "irl1@+0.5", "irl1@5e-1", "irl1@.5", "irl1@",
                        "irl1@0", "PIL2", " pil2", ""})
    EXPECT_FALSE(app::canonical_method(m)) << m;
  EXPECT_EQ(app::split_list("a,b", "--x"), (std::vector<std::string>{"a", "b"}));
  for (const char* l : {"", ",", "a,", ",a", "a,,b"})
    EXPECT_THROW(app::split_list(l, "--x"), app::InputError) << l;
}

TEST(StrictParse, OutputFolderIsCheckedWithoutBeingMade) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("pilsim_out_check_" + std::to_string(getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "file") << "x";
  EXPECT_NO_THROW(app::check_out_dir((dir / "new" / "deeper").string(), "--out"));
  EXPECT_FALSE(fs::exists(dir / "new"));
  EXPECT_NO_THROW(app::check_out_dir(dir.string(), "--out"));
  EXPECT_THROW(app::check_out_dir((dir / "file").string(), "--out"), app::InputError);
  EXPECT_THROW(app::check_out_dir((dir / "file" / "sub").string(), "--out"), app::InputError);
  EXPECT_THROW(app::check_out_dir("/proc/pilsim-nope", "--out"), app::InputError);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
  fs::remove_all(dir);
}

}  // namespace
