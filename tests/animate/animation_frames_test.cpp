// AnimationFrames: a frame rendered out of order (its group's earlier frames rendered first) is
// the frame of a run from the start, to the float — also where a cold render cascades and
// relaxes (over RenderOptions::cascade_above_pixels); at a key's time the document is the
// deformer's for that pose.
#include "dcshape/animate/animation_frames.h"

#include <gtest/gtest.h>

#include "dcshape/formats/animation_json.h"
#include "dcshape/formats/document_io.h"

namespace dcshape {
namespace {

struct AnimSetup {
  Document doc;
  Animation anim;
  std::shared_ptr<const Binding> binding;
};

AnimSetup poivron_animation() {
  AnimSetup s;
  Result<LoadedDocument> d = load_document(std::string(DCSHAPE_DATA_DIR) + "/examples/poivron.xml");
  EXPECT_TRUE(d.ok());
  Result<Animation> a = read_animation(std::string(DCSHAPE_DATA_DIR) + "/examples/animations/poivron.json");
  EXPECT_TRUE(a.ok()) << (a ? "" : a.error().message);
  if (!d || !a) return s;
  s.doc = d->document;
  s.anim = *a;
  Result<Binding> b = bind(s.doc, s.anim.rig, BindOptions{});
  EXPECT_TRUE(b.ok());
  if (b) s.binding = std::make_shared<const Binding>(std::move(*b));
  return s;
}

TEST(AnimationFrames, OutOfOrderFramesEqualARunFromTheStart) {
  const AnimSetup s = poivron_animation();
  ASSERT_TRUE(s.binding);
  RenderOptions o;
  o.scale = 0.25;
  o.cascade_above_pixels = 1000;  // a cold frame of 128² cascades and relaxes the touched pixels
  Result<AnimationFrames> run = AnimationFrames::make(s.doc, s.anim, s.binding, {}, 2);
  Result<AnimationFrames> jump = AnimationFrames::make(s.doc, s.anim, s.binding, {}, 2);
  ASSERT_TRUE(run.ok() && jump.ok());
  Image a, b;
  for (int f = 0; f <= 30; ++f) ASSERT_TRUE(run->render(f, o, a).ok());
  ASSERT_TRUE(jump->render(30, o, b).ok());  // renders 24–29 first
  ASSERT_EQ(a.data.size(), b.data.size());
  EXPECT_TRUE(a.data == b.data) << "frame 30 out of order differs from frame 30 of a run";
  // Back again: frame 5 after frame 30.
  ASSERT_TRUE(jump->render(5, o, b).ok());
  Result<AnimationFrames> again = AnimationFrames::make(s.doc, s.anim, s.binding, {}, 2);
  for (int f = 0; f <= 5; ++f) ASSERT_TRUE(again->render(f, o, a).ok());
  EXPECT_TRUE(a.data == b.data);
  EXPECT_FALSE(jump->render(run->frame_count(), o, b).ok());
}

TEST(AnimationFrames, AtAKeyTheDocumentIsThatPosesDeformation) {
  const AnimSetup s = poivron_animation();
  ASSERT_TRUE(s.binding);
  Result<AnimationFrames> frames = AnimationFrames::make(s.doc, s.anim, s.binding);
  ASSERT_TRUE(frames.ok());
  Document at_key;
  ASSERT_TRUE(frames->document(48, at_key).ok());  // t = 2 s, the third key
  Rig pose = s.anim.rig;
  for (std::size_t i = 0; i < pose.handles.size(); ++i) {
    pose.handles[i].translate = s.anim.keys[2].handles[i].translate;
    pose.handles[i].rotate_deg = s.anim.keys[2].handles[i].rotate_deg;
    pose.handles[i].scale = s.anim.keys[2].handles[i].scale;
  }
  Result<Document> expected = frames->deformer().deform(handle_transforms(pose));
  ASSERT_TRUE(expected.ok());
  EXPECT_TRUE(*expected == at_key);
}

}  // namespace
}  // namespace dcshape
