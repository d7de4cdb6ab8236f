// The global plan -> local frame conversion of the navigator and the nav_core adapter, against a TF
// buffer filled by hand (no ROS master).
#include <gtest/gtest.h>

#include <cmath>

#include "dwa_social/ros/plan_transform.h"
#include "social_layer/ros/testing/fake_tf_buffer.h"

using namespace dwa_social;

TEST(PlanTransform, PosesAndPathsThroughAPlanarTransform)
{
  geometry_msgs::TransformStamped t;
  t.transform.translation.x = 1.0;
  t.transform.translation.y = -2.0;
  t.transform.rotation.z = std::sin(M_PI / 4);  // yaw pi/2
  t.transform.rotation.w = std::cos(M_PI / 4);
  const core::Pose2 p = ros_glue::transformPose(t, core::Pose2{ 1.0, 0.0, 0.3 });
  EXPECT_NEAR(p.x, 1.0, 1e-12);
  EXPECT_NEAR(p.y, -1.0, 1e-12);
  EXPECT_NEAR(p.theta, 0.3 + M_PI / 2, 1e-12);
  const core::Path2 path = ros_glue::transformPath(t, { { 0.0, 0.0 }, { 0.0, 2.0 } });
  ASSERT_EQ(path.size(), 2u);
  EXPECT_NEAR(path[1].x, -1.0, 1e-12);
  EXPECT_NEAR(path[1].y, -2.0, 1e-12);
}

TEST(PlanTransform, NavCorePlanAndPose)
{
  std::vector<geometry_msgs::PoseStamped> plan(2);
  plan[1].pose.position.x = 3.0;
  plan[1].pose.orientation.z = std::sin(0.25);
  plan[1].pose.orientation.w = std::cos(0.25);
  const core::Path2 path = ros_glue::toPath2(plan);
  ASSERT_EQ(path.size(), 2u);
  EXPECT_DOUBLE_EQ(path[1].x, 3.0);
  EXPECT_NEAR(ros_glue::toPose2(plan[1].pose).theta, 0.5, 1e-12);
}

TEST(PlanTransform, PlanInFrameUsesTheLatestTransformOrSaysWhy)
{
  social_layer::testing::FakeBuffer tf;
  tf.set("odom", "map", 5.0, 0.0, 0.0, 0.0);
  tf.set("odom", "map", 6.0, 1.0, 0.0, 0.0);  // latest: map is 1 m along odom's x
  core::Path2 out;
  core::Pose2 goal;
  std::string reason;
  ASSERT_TRUE(ros_glue::planInFrame(tf, "odom", "map", { { 0.0, 0.0 }, { 2.0, 0.0 } }, core::Pose2{ 2.0, 0.0, 0.1 },
                                    ros::Duration(0.0), out, goal, reason));
  ASSERT_EQ(out.size(), 2u);
  EXPECT_NEAR(out[1].x, 3.0, 1e-12);
  EXPECT_NEAR(goal.x, 3.0, 1e-12);
  EXPECT_NEAR(goal.theta, 0.1, 1e-12);
  EXPECT_FALSE(ros_glue::planInFrame(tf, "odom", "world", {}, core::Pose2{}, ros::Duration(0.0), out, goal, reason));
  EXPECT_NE(reason.find("'world'"), std::string::npos) << reason;
}
