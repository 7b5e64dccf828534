// Sections of a frame, one per message, into the state machine's frame: complete when every
// servoed id is in, a newer frame closes an unfinished one as incomplete, other ids are ignored.
#include <gtest/gtest.h>

#include "sonoservo/pipeline/frame_assembler.hpp"

namespace sonoservo::pipeline {
namespace {

Contour square(double size) { return Contour{{{0, 0.02}, {size, 0.02}, {size, 0.02 + size}, {0, 0.02 + size}}, {}}; }

TEST(FrameAssembler, GathersSectionsByIdInIdOrder) {
  FrameAssembler assembler(2);
  auto first = assembler.add(7, 1, 1000, square(0.01), false);
  EXPECT_FALSE(first.complete);
  EXPECT_FALSE(first.incomplete);
  auto second = assembler.add(7, 0, 1000, square(0.02), true);
  ASSERT_TRUE(second.complete);
  EXPECT_EQ(second.complete->sequence, 7u);
  EXPECT_EQ(second.stamp_ns, 1000);
  ASSERT_EQ(second.complete->sections.size(), 2u);
  EXPECT_DOUBLE_EQ(second.complete->sections[0].points[1].x(), 0.02);  // id 0 first
  EXPECT_TRUE(second.complete->normals_warming_up) << "one provisional section makes the frame provisional";
}

TEST(FrameAssembler, ANewerFrameClosesAnUnfinishedOneAsIncomplete) {
  FrameAssembler assembler(2);
  (void)assembler.add(3, 0, 100, square(0.01), false);
  const auto out = assembler.add(4, 0, 200, square(0.01), false);
  ASSERT_TRUE(out.incomplete);
  EXPECT_EQ(out.incomplete->sequence, 3u);
  EXPECT_EQ(out.stamp_ns, 100);
  EXPECT_NE(out.incomplete->reason.find("1 of 2"), std::string::npos) << out.incomplete->reason;
  EXPECT_FALSE(out.complete);
  const auto done = assembler.add(4, 1, 200, square(0.01), false);
  ASSERT_TRUE(done.complete);
  EXPECT_EQ(done.complete->sequence, 4u);
  EXPECT_FALSE(done.complete->normals_warming_up);
}

TEST(FrameAssembler, IgnoresSectionsThatAreNotServoedOn) {
  FrameAssembler assembler(1);
  EXPECT_FALSE(assembler.add(1, 5, 0, square(0.01), false).complete);
  EXPECT_TRUE(assembler.add(1, 0, 0, square(0.01), false).complete);
  EXPECT_THROW(FrameAssembler(0), std::invalid_argument);
}

}  // namespace
}  // namespace sonoservo::pipeline
