// The per-iteration robot methods must not allocate on the heap (fixed-size Eigen types only,
// no std::string on the non-throwing path). This file replaces the global operator new of the
// test binary with a counting one that forwards to malloc; counting is enabled only inside
// the scope of an AllocationCounter on the current thread, so other tests are unaffected.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <new>

#include "visualservo/robots/cartesian_gantry.hpp"
#include "visualservo/robots/eye_in_hand.hpp"
#include "visualservo/robots/free_flying.hpp"
#include "visualservo/robots/pa10_arm.hpp"

namespace {

thread_local bool counting = false;
thread_local long allocations = 0;

struct AllocationCounter {
  AllocationCounter() {
    allocations = 0;
    counting = true;
  }
  ~AllocationCounter() { counting = false; }
  long count() const { return allocations; }
};

void* counted_allocate(std::size_t size) {
  if (counting) ++allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}

}  // namespace

void* operator new(std::size_t size) { return counted_allocate(size); }
void* operator new[](std::size_t size) { return counted_allocate(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace vs = visualservo;

namespace {

// One servo iteration's worth of robot calls, repeated.
long allocations_of_loop(vs::Robot& robot, const vs::EyeInHand& eye) {
  vs::Twist c_v;
  c_v << 0.01, -0.02, 0.015, 0.05, -0.03, 0.04;
  double sink = 0.0;
  long count = 0;
  {
    AllocationCounter counter;
    for (int k = 0; k < 20; ++k) {
      const vs::JointVelocities jv = eye.joint_velocities(robot, (k % 2 ? 1.0 : -1.0) * c_v);
      const vs::StepResult r = robot.step(jv.qdot, 0.01);
      sink += eye.bTc(robot).translation()(0) + r.velocity_scale;
      sink += robot.jacobian()(0, 0) + robot.forward_kinematics(robot.q())(0, 3);
      sink += eye.camera_jacobian(robot)(1, 1) + robot.velocity_scale(jv.qdot);
      sink += std::min(1.0, robot.joint_limit_distance());  // +inf for the free-flying camera
    }
    count = counter.count();
  }
  EXPECT_TRUE(std::isfinite(sink)) << robot.name();
  return count;
}

}  // namespace

TEST(RobotAllocations, CountingWorks) {
  AllocationCounter counter;
  std::string long_text(100, 'x');  // beyond any small-string buffer
  EXPECT_GE(counter.count(), 1);
}

TEST(RobotAllocations, ServoLoopCallsDoNotAllocate) {
  const vs::EyeInHand eye(vs::Pose::Identity());
  vs::Pa10Arm arm;
  vs::CartesianGantry gantry;
  vs::FreeFlyingCamera camera;
  EXPECT_EQ(allocations_of_loop(arm, eye), 0);
  EXPECT_EQ(allocations_of_loop(gantry, eye), 0);
  EXPECT_EQ(allocations_of_loop(camera, eye), 0);
}
