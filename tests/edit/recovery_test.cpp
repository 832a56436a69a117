// RecoveryStore: a saved recovery reads back exactly (document and rig), per document path; a
// missing one is none, a broken one is an error naming the file, discard removes it, and a
// second save replaces the first whole.
#include "dcshape/edit/recovery.h"

#include <gtest/gtest.h>

#include "edit/edit_test_util.h"
#include "formats/format_test_util.h"

namespace dcshape {
namespace {

using testing::TempDir;

TEST(RecoveryStore, SavesAndFindsTheDocumentAndRigPerPath) {
  TempDir dir;
  const RecoveryStore store(dir.file("recovery"));
  const Document doc = testing::load_example("poivron.xml");
  Rig rig;
  rig.handles.push_back(PointHandle{{100, 120}, {3, -4}, 10, 1.5});
  rig.cage.rest = {{0, 0}, {600, 0}, {600, 600}};
  rig.cage.target = rig.cage.rest;

  Result<std::optional<Recovered>> none = store.find("/some/where/poivron.xml");
  ASSERT_TRUE(none.ok());
  EXPECT_FALSE(none->has_value());

  ASSERT_TRUE(store.save("/some/where/poivron.xml", doc, rig).ok());
  Result<std::optional<Recovered>> found = store.find("/some/where/poivron.xml");
  ASSERT_TRUE(found.ok()) << found.error().message;
  ASSERT_TRUE(found->has_value());
  EXPECT_EQ((*found)->document, doc);
  ASSERT_EQ((*found)->rig.handles.size(), 1u);
  EXPECT_EQ((*found)->rig.handles[0].translate, (Vec2{3, -4}));
  EXPECT_EQ((*found)->rig.handles[0].rotate_deg, 10);
  EXPECT_EQ((*found)->rig.cage.rest, rig.cage.rest);
  EXPECT_EQ((*found)->saved_at.size(), 20u);  // 2026-12-15T06:30:00Z
  // Another file of the same name elsewhere has its own recovery.
  EXPECT_NE(store.stem("/some/where/poivron.xml"), store.stem("/else/poivron.xml"));
  EXPECT_FALSE(store.find("/else/poivron.xml")->has_value());

  // A second save replaces the first.
  Document moved = doc;
  moved.paths[0].points[1] += Vec2{5, 5};  // a tangent point: the junctions stay as they are
  ASSERT_TRUE(store.save("/some/where/poivron.xml", moved, Rig{}).ok());
  found = store.find("/some/where/poivron.xml");
  ASSERT_TRUE(found.ok() && found->has_value());
  EXPECT_EQ((*found)->document, moved);
  EXPECT_TRUE((*found)->rig.handles.empty());

  store.discard("/some/where/poivron.xml");
  EXPECT_FALSE(store.find("/some/where/poivron.xml")->has_value());
  store.discard("/some/where/poivron.xml");  // twice is fine
}

TEST(RecoveryStore, BrokenRecoveryIsAnErrorNamingTheFile) {
  TempDir dir;
  const RecoveryStore store(dir.path().string());
  ASSERT_TRUE(store.save("", testing::load_example("poivron.xml"), Rig{}).ok());  // untitled
  EXPECT_TRUE(store.find("")->has_value());
  testing::spit(store.stem("") + ".xml", "<curve_set><curve>");  // truncated
  Result<std::optional<Recovered>> r = store.find("");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find(store.stem("") + ".xml"), std::string::npos) << r.error().message;
  // A folder that cannot be made: the error names it, nothing is written.
  testing::spit(dir.file("file"), "x");
  const RecoveryStore blocked(dir.file("file") + "/sub");
  const Status s = blocked.save("a.xml", testing::load_example("poivron.xml"), Rig{});
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("file/sub"), std::string::npos) << s.error().message;
}

}  // namespace
}  // namespace dcshape
