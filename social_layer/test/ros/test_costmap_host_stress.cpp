// CostmapHost's cross-thread accessors under load (the navigator reads lastUpdateTime() from its
// watchdog while the costmap timer thread writes it): a writer calls updateOnce() in a loop, readers
// call lastUpdateTime(), newestObservationStamp(), isCurrent() / staleReason() and read the grid under
// mutex(). Every read must be a value some update wrote (0 or a ROS time, never torn), non-decreasing
// per reader; no crash, no deadlock.
#include <gtest/gtest.h>

#include <atomic>
#include <thread>
#include <vector>

#include <ros/ros.h>
#include <tf2_ros/buffer.h>

#include "social_layer/ros/costmap_host.h"

TEST(CostmapHostStress, ReadersNeverSeeTornOrBackwardUpdateTimes)
{
  tf2_ros::Buffer tf;
  geometry_msgs::TransformStamped t;
  t.header.frame_id = "odom";
  t.child_frame_id = "base_link";
  t.transform.rotation.w = 1.0;
  tf.setTransform(t, "test", true);  // static, zero stamp: no age
  social_layer::CostmapHost host("stress_costmap", ros::NodeHandle("~stress_costmap"), tf);
  ASSERT_TRUE(host.updateOnce());
  const double first = host.lastUpdateTime();
  ASSERT_GT(first, 0.0);

  constexpr int kUpdates = 2000;
  std::atomic<bool> done{ false };
  std::atomic<int> started{ 0 };
  std::atomic<int> failed_updates{ 0 };
  std::atomic<long> reads{ 0 }, backwards{ 0 }, out_of_range{ 0 };
  std::thread writer([&] {
    while (started < 3)  // every reader runs before the first write
      std::this_thread::yield();
    for (int k = 0; k < kUpdates; ++k)
      if (!host.updateOnce())
        ++failed_updates;
    done = true;
  });
  std::vector<std::thread> readers;
  for (int r = 0; r < 3; ++r)
    readers.emplace_back([&, r] {
      double last = 0.0;
      ++started;
      for (long n = 0; !done || n < 1000; ++n)  // at least 1000 reads each, and all through the writes
      {
        const double u = host.lastUpdateTime();
        if (u < last)
          ++backwards;
        if (u < first || u > ros::Time::now().toSec() + 1e-6)
          ++out_of_range;
        last = u;
        const double obs = host.newestObservationStamp();
        if (obs != -1.0)  // no obstacle layer: never a scan
          ++out_of_range;
        if (r == 0)
          (void)host.staleReason();
        else if (r == 1)
          (void)host.isCurrent();
        else
        {
          std::lock_guard<std::mutex> lock(host.mutex());
          const auto view = host.layeredCostmap().costmap().view();
          unsigned long sum = 0;
          for (unsigned i = 0; i < view.size_x * view.size_y; i += 97)
            sum += view.data[i];
          (void)sum;
        }
        ++reads;
      }
    });
  writer.join();
  for (auto& th : readers)
    th.join();
  EXPECT_EQ(failed_updates.load(), 0);
  EXPECT_GE(reads.load(), 3000);
  EXPECT_EQ(backwards.load(), 0);
  EXPECT_EQ(out_of_range.load(), 0);
  EXPECT_GE(host.lastUpdateTime(), first);
  EXPECT_TRUE(host.isCurrent()) << host.staleReason();
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "costmap_host_stress");
  ros::NodeHandle nh;  // a started node: parameters from the master
  return RUN_ALL_TESTS();
}
