// Contact bits from the tactile readings and the 55 ms dwell of the four-state machine.
#include <limits>

#include <gtest/gtest.h>

#include "control/contact_state.h"

namespace dlmsim::control {
namespace {

using Touch = std::array<std::array<double, kTouchAxes>, kArms>;

Touch Hands(double left_n, double right_n) { return Touch{{{left_n, 0.0, 0.0}, {0.0, right_n, 0.0}}}; }

TEST(ContactStateTest, ContactBitThresholdsTheSumOfTheFaces) {
  const ContactParams p;
  EXPECT_DOUBLE_EQ(p.threshold_n, 1.0);
  EXPECT_DOUBLE_EQ(p.dwell_s, 0.055);
  EXPECT_FALSE(HandTouching(p, {0.0, 0.0, 0.0}));
  EXPECT_FALSE(HandTouching(p, {0.9, 0.0, 0.0}));
  EXPECT_TRUE(HandTouching(p, {1.0, 0.0, 0.0}));
  EXPECT_TRUE(HandTouching(p, {0.4, 0.4, 0.4}));  // a corner contact spread over three faces
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(HandTouching(p, {nan, -5.0, 0.5}));
  EXPECT_TRUE(HandTouching(p, {nan, 2.0, 0.0}));
}

TEST(ContactStateTest, A40msTouchNeverChangesTheState) {
  ContactState c;
  for (int k = 0; k < 200; ++k) {
    const bool touching = k >= 10 && k < 50;  // 40 ms
    c.Update(0.001 * k, Hands(touching ? 5.0 : 0.0, 0.0));
    EXPECT_EQ(c.mode(), ContactMode::kNone) << k;
    EXPECT_EQ(c.Lambda(0), 0.0);
  }
}

TEST(ContactStateTest, A60msTouchChangesTheStateExactly55msAfterItBegan) {
  for (const double t0 : {0.0, 12.345}) {
    ContactState c;
    for (int k = 0; k < 200; ++k) {
      const bool touching = k >= 10 && k < 70;  // 60 ms from step 10
      c.Update(t0 + 0.001 * k, Hands(touching ? 5.0 : 0.0, 0.0));
      const ContactMode expected = k >= 65 && k < 70 + 55 ? ContactMode::kLeft : ContactMode::kNone;
      EXPECT_EQ(c.mode(), expected) << "step " << k;  // on at 10 + 55, off 55 ms after release
    }
  }
}

TEST(ContactStateTest, FlickerResetsTheDwellTimer) {
  ContactState c;
  // 30 ms on, 1 ms off, 30 ms on, 1 ms off, then on for good from step 62.
  int changed_at = -1;
  for (int k = 0; k < 200; ++k) {
    const bool touching = (k < 30) || (k >= 31 && k < 61) || k >= 62;
    c.Update(0.001 * k, Hands(0.0, touching ? 3.0 : 0.0));
    if (changed_at < 0 && c.mode() != ContactMode::kNone) changed_at = k;
  }
  EXPECT_EQ(changed_at, 62 + 55);
  EXPECT_EQ(c.mode(), ContactMode::kRight);
  EXPECT_EQ(c.Lambda(1), 1.0);
  EXPECT_EQ(c.Lambda(0), 0.0);
}

TEST(ContactStateTest, AllFourStatesAndEveryNewCandidateDwells) {
  ContactState c;
  double t = 0.0;
  auto run = [&](double l, double r, int steps) {
    for (int k = 0; k < steps; ++k, t += 0.001) c.Update(t, Hands(l, r));
  };
  run(5.0, 0.0, 56);
  EXPECT_EQ(c.mode(), ContactMode::kLeft);
  run(5.0, 5.0, 50);  // the right hand joins: "both" is a new candidate
  EXPECT_EQ(c.mode(), ContactMode::kLeft);
  run(5.0, 5.0, 6);
  EXPECT_EQ(c.mode(), ContactMode::kBoth);
  EXPECT_EQ(c.Lambdas(), (std::array<double, kArms>{1.0, 1.0}));
  run(0.0, 5.0, 20);  // left lets go, then the left comes back before 55 ms
  run(5.0, 5.0, 20);
  EXPECT_EQ(c.mode(), ContactMode::kBoth);
  run(0.0, 5.0, 56);
  EXPECT_EQ(c.mode(), ContactMode::kRight);
  run(0.0, 0.0, 56);
  EXPECT_EQ(c.mode(), ContactMode::kNone);
}

}  // namespace
}  // namespace dlmsim::control
