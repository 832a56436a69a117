// Groups: the attribute's text, names in order of use, adding and removing paths.
#include "dcshape/model/groups.h"

#include <gtest/gtest.h>

namespace dcshape {
namespace {

TEST(Groups, SplitAndJoin) {
  EXPECT_EQ(split_groups("stem, leaf,,stem , "), (std::vector<std::string>{"stem", "leaf"}));
  EXPECT_EQ(split_groups(""), std::vector<std::string>{});
  EXPECT_EQ(join_groups({"stem", "leaf"}), "stem,leaf");
  EXPECT_EQ(split_groups(join_groups({"a b", "c"})), (std::vector<std::string>{"a b", "c"}));
}

TEST(Groups, AddRemoveAndList) {
  Document d;
  d.paths.resize(5);
  ASSERT_TRUE(add_to_group(d, {3, 1}, " eyes ").ok());
  ASSERT_TRUE(add_to_group(d, {0, 1}, "face").ok());
  ASSERT_TRUE(add_to_group(d, {1}, "eyes").ok());  // no repeat
  EXPECT_EQ(d.paths[1].groups, (std::vector<std::string>{"eyes", "face"}));
  EXPECT_EQ(group_names(d), (std::vector<std::string>{"face", "eyes"}));  // path 0 first
  EXPECT_EQ(group_paths(d, "eyes"), (Selection{1, 3}));
  remove_from_group(d, {1, 9}, "eyes");
  EXPECT_EQ(group_paths(d, "eyes"), (Selection{3}));
  EXPECT_EQ(add_to_group(d, {0}, " ").error().message, "group: a group needs a name");
  EXPECT_EQ(add_to_group(d, {0}, "a,b").error().message, "group: 'a,b': a group name cannot contain a comma");
  EXPECT_EQ(add_to_group(d, {0, 5}, "x").error().message, "group: path 5 does not exist (the document has 5 paths)");
  EXPECT_TRUE(group_paths(d, "x").empty());  // nothing changed
}

}  // namespace
}  // namespace dcshape
