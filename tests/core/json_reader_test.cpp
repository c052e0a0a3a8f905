// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <string>

#include "mrs/core/error.hpp"
#include "mrs/core/json_reader.hpp"

namespace mrs {
namespace {

std::string message_of(const std::string& text) {
  try {
    (void)parse_json(text, "f.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(ParseJson, RejectsADuplicateKeyAtItsPath) {
  EXPECT_EQ(message_of(R"({"a": 1, "a": 2})"), "f.json: a: duplicate key \"a\" (each key once per object)");
  EXPECT_EQ(message_of(R"({"modules": [{"id": 0}, {"id": 1, "cell": [0,0,0], "id": 2}]})"),
            "f.json: modules[1].id: duplicate key \"id\" (each key once per object)");
  EXPECT_EQ(message_of(R"({"x": {"y": [1, [2, {"k": 0, "k": 1}]]}})"),
            "f.json: x.y[1][1].k: duplicate key \"k\" (each key once per object)");
}

TEST(ParseJson, TheSameKeyInDifferentObjectsIsFine) {
  EXPECT_EQ(message_of(R"([{"id": 0}, {"id": 1}, {"a": {"id": 2}, "id": 3}])"), "(accepted)");
}

TEST(ParseJson, AcceptsAByteOrderMark) { EXPECT_EQ(message_of("\xEF\xBB\xBF{\"a\": 1}"), "(accepted)"); }

TEST(ParseJson, ANumberBeyondADoubleIsReportedWithItsPosition) {
  EXPECT_EQ(message_of("{\n  \"a\": 1e400}"),
            "f.json: line 2, column 8: unreadable JSON: number overflow parsing '1e400' (a number beyond the range "
            "of a double)");
}

TEST(ParseJson, AMillionDigitNumberIsNotEchoed) {
  const std::string message = message_of("[" + std::string(1'000'000, '9') + "]");
  EXPECT_LT(message.size(), 400U) << message.substr(0, 400);
  EXPECT_NE(message.find("line 1, column 2"), std::string::npos) << message.substr(0, 400);
}

TEST(ParseJson, ASyntaxErrorNamesLineAndColumn) {
  EXPECT_EQ(message_of("{\n \"a\": ]").substr(0, 34), "f.json: line 2, column 7: malforme");
}

}  // namespace
}  // namespace mrs
