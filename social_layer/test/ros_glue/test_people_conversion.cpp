// peopleInFrame (the one People -> target frame conversion of every host) against a TF buffer filled by
// hand (tf2::BufferCore behind tf2_ros::BufferInterface, no ROS master): TF at the stamp, the latest
// transform as the fallback, no transform, NaN people skipped, empty frame / zero stamp; PeopleProblems'
// counts; gridViewOf over a costmap_2d-shaped grid.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "social_layer/ros/costmap_2d_grid_view.h"
#include "social_layer/ros/people_conversion.h"
#include "social_layer/ros/testing/fake_tf_buffer.h"

using social_layer::testing::FakeBuffer;

namespace
{
human_tracker::Person person(double x, double y, double vx, double vy)
{
  human_tracker::Person p;
  p.position.x = x;
  p.position.y = y;
  p.velocity.x = vx;
  p.velocity.y = vy;
  return p;
}

human_tracker::People message(const std::string& frame, double stamp)
{
  human_tracker::People m;
  m.header.frame_id = frame;
  m.header.stamp = ros::Time(stamp);
  m.people.push_back(person(1.0, 0.0, 1.0, 0.0));
  return m;
}
}  // namespace

TEST(PeopleInFrame, TransformsAtTheMessageStamp)
{
  FakeBuffer tf;
  tf.set("odom", "base_link", 10.0, 0.0, 0.0, 0.0);
  tf.set("odom", "base_link", 12.0, 2.0, 0.0, M_PI / 2);  // halfway (t = 11): x 1, yaw pi/4
  const social_layer::PeopleInFrame in = social_layer::peopleInFrame(tf, message("base_link", 11.0), "odom", ros::Time(50.0));
  ASSERT_EQ(in.transform, social_layer::PeopleInFrame::Transform::kAtStamp);
  ASSERT_TRUE(in.ok());
  ASSERT_EQ(in.people.size(), 1u);
  EXPECT_NEAR(in.people[0].x, 1.0 + std::cos(M_PI / 4), 1e-9);
  EXPECT_NEAR(in.people[0].y, std::sin(M_PI / 4), 1e-9);
  EXPECT_NEAR(in.people[0].vx, std::cos(M_PI / 4), 1e-9);  // velocity rotated, not translated
  EXPECT_NEAR(in.people[0].vy, std::sin(M_PI / 4), 1e-9);
  EXPECT_DOUBLE_EQ(in.stamp.toSec(), 11.0);
  EXPECT_EQ(in.frame, "base_link");
}

TEST(PeopleInFrame, FallsBackToTheLatestTransform)
{
  FakeBuffer tf;
  tf.set("odom", "base_link", 10.0, 0.0, 0.0, 0.0);
  tf.set("odom", "base_link", 12.0, 2.0, 0.0, 0.0);
  const auto in = social_layer::peopleInFrame(tf, message("base_link", 30.0), "odom", ros::Time(30.0));
  ASSERT_EQ(in.transform, social_layer::PeopleInFrame::Transform::kLatest);
  EXPECT_FALSE(in.error.empty());  // why the stamped lookup failed
  ASSERT_EQ(in.people.size(), 1u);
  EXPECT_NEAR(in.people[0].x, 3.0, 1e-9);  // latest: x + 2
  social_layer::PeopleProblems problems("test");
  problems.report(in, "odom");
  problems.report(in, "odom");
  EXPECT_EQ(problems.total("tf_latest"), 2u);
  EXPECT_EQ(problems.total("tf_missing"), 0u);
}

TEST(PeopleInFrame, DropsPeopleWithoutAnyTransform)
{
  FakeBuffer tf;
  tf.set("odom", "base_link", 10.0, 0.0, 0.0, 0.0);
  const auto in = social_layer::peopleInFrame(tf, message("camera", 10.0), "odom", ros::Time(10.0));
  EXPECT_EQ(in.transform, social_layer::PeopleInFrame::Transform::kNone);
  EXPECT_FALSE(in.ok());
  EXPECT_TRUE(in.people.empty());
  EXPECT_EQ(in.received, 1u);
  EXPECT_NE(in.error.find("camera"), std::string::npos) << in.error;
  social_layer::PeopleProblems problems("test");
  problems.report(in, "odom");
  EXPECT_EQ(problems.total("tf_missing"), 1u);
}

TEST(PeopleInFrame, SkipsAndCountsNonFinitePeople)
{
  FakeBuffer tf;
  human_tracker::People m = message("odom", 5.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  m.people.push_back(person(nan, 0.0, 0.0, 0.0));
  m.people.push_back(person(0.0, 0.0, std::numeric_limits<double>::infinity(), 0.0));
  m.people.push_back(person(2.0, 3.0, 0.0, 0.0));
  const auto in = social_layer::peopleInFrame(tf, m, "odom", ros::Time(5.0));
  ASSERT_TRUE(in.ok());
  EXPECT_EQ(in.received, 4u);
  EXPECT_EQ(in.skipped_non_finite, 2u);
  ASSERT_EQ(in.people.size(), 2u);
  EXPECT_DOUBLE_EQ(in.people[1].y, 3.0);
  social_layer::PeopleProblems problems("test");
  problems.report(in, "odom");
  EXPECT_EQ(problems.total("non_finite"), 2u);
}

TEST(PeopleInFrame, EmptyFrameIsTheTargetAndZeroStampIsNow)
{
  FakeBuffer tf;
  const auto in = social_layer::peopleInFrame(tf, message("", 0.0), "map", ros::Time(42.0));
  ASSERT_EQ(in.transform, social_layer::PeopleInFrame::Transform::kAtStamp);
  EXPECT_EQ(in.frame, "map");
  EXPECT_DOUBLE_EQ(in.stamp.toSec(), 42.0);
  ASSERT_EQ(in.people.size(), 1u);
  EXPECT_DOUBLE_EQ(in.people[0].x, 1.0);
}

namespace
{
// costmap_2d::Costmap2D's accessors, as the adapters use them.
struct FakeCostmap2D
{
  std::vector<unsigned char> cells = std::vector<unsigned char>(12, 0);
  unsigned char* getCharMap() { return cells.data(); }
  unsigned getSizeInCellsX() const { return 4; }
  unsigned getSizeInCellsY() const { return 3; }
  double getResolution() const { return 0.1; }
  double getOriginX() const { return -1.0; }
  double getOriginY() const { return 2.0; }
};
}  // namespace

TEST(GridViewOf, WrapsTheCharMapInPlace)
{
  FakeCostmap2D costmap;
  const social_layer::core::GridView view = social_layer::gridViewOf(costmap);
  EXPECT_EQ(view.data, costmap.cells.data());
  EXPECT_EQ(view.size_x, 4u);
  EXPECT_EQ(view.size_y, 3u);
  EXPECT_DOUBLE_EQ(view.resolution, 0.1);
  unsigned mx, my;
  ASSERT_TRUE(view.worldToMap(-0.65, 2.15, mx, my));
  EXPECT_EQ(mx, 3u);
  EXPECT_EQ(my, 1u);
  view.data[view.index(mx, my)] = 254;
  EXPECT_EQ(costmap.cells[7], 254);
}
