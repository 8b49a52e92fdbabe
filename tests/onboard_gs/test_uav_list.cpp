// swarm-onboard --uav: one id, ranges and lists; bad lists refused naming the part.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "swarm/onboard/uav_list.hpp"

namespace so = swarm::onboard;

namespace {

std::string error_of(const std::string& text) {
  try {
    so::parse_uav_list(text);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(uav_list, ids_ranges_and_lists) {
  EXPECT_EQ(so::parse_uav_list("3"), (std::vector<int>{3}));
  EXPECT_EQ(so::parse_uav_list("0-4"), (std::vector<int>{0, 1, 2, 3, 4}));
  EXPECT_EQ(so::parse_uav_list("7,0,3,5-6"), (std::vector<int>{0, 3, 5, 6, 7}));
  EXPECT_EQ(so::parse_uav_list("127").back(), 127);
  EXPECT_EQ(so::parse_uav_list("0-127").size(), 128u);
}

TEST(uav_list, bad_lists_are_refused_naming_the_part) {
  EXPECT_NE(error_of("").find("'' is not an id"), std::string::npos) << error_of("");
  EXPECT_NE(error_of("1,,2").find("is not an id"), std::string::npos);
  EXPECT_NE(error_of("a-3").find("'a-3'"), std::string::npos);
  EXPECT_NE(error_of("-1").find("'-1'"), std::string::npos);
  EXPECT_NE(error_of("5-2").find("'5-2' is reversed"), std::string::npos);
  EXPECT_NE(error_of("0-128").find("id 128 is out of range [0, 127]"), std::string::npos)
      << error_of("0-128");
  EXPECT_NE(error_of("1,0-3").find("id 1 is given twice"), std::string::npos);
}

TEST(uav_list, formats_back_as_ranges) {
  EXPECT_EQ(so::format_uav_list({0, 1, 2, 3}), "0-3");
  EXPECT_EQ(so::format_uav_list({0, 3, 5, 6, 7}), "0,3,5-7");
  EXPECT_EQ(so::format_uav_list({9}), "9");
  for (const std::string s : {"0-9", "0,3,5-7", "4", "1,3,5"}) {
    EXPECT_EQ(so::format_uav_list(so::parse_uav_list(s)), s);
  }
}
