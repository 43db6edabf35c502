// The 70 ms π_A(P) ↔ π_A(D) torque blend: α's end point, the per-step torque change and
// continuity through a reversal.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "control/arm_blend.h"

namespace dlmsim::control {
namespace {

const ArmVector kTauP{4.0, -2.0, 7.5, 1.0};
const ArmVector kTauD{-3.0, 5.0, 1.5, -0.5};

double MaxAbsDiff(const ArmVector& a, const ArmVector& b) {
  double m = 0.0;
  for (int k = 0; k < kArmJoints; ++k) m = std::max(m, std::abs(a[k] - b[k]));
  return m;
}

TEST(ArmBlendTest, SettledModesGiveTheirOwnTorque) {
  ArmBlend b;
  ArmVector tau;
  b.Blend(kTauP, kTauD, 3.0, &tau);
  EXPECT_EQ(tau, kTauP);
  EXPECT_EQ(b.Alpha(3.0), 1.0);
  b.Reset(Mode::kD);
  b.Blend(kTauP, kTauD, 3.0, &tau);
  EXPECT_EQ(tau, kTauD);
  b.Start(Mode::kD, Mode::kD, 3.0);  // not a switch
  EXPECT_EQ(b.Alpha(3.0), 1.0);
}

TEST(ArmBlendTest, AlphaRunsFromZeroToExactlyOneIn70ms) {
  for (const bool summed_clock : {false, true}) {
    ArmBlend b;
    double t = 1.234;
    b.Start(Mode::kP, Mode::kD, t);
    EXPECT_EQ(b.Alpha(t), 0.0);
    EXPECT_EQ(b.DWeight(t), 0.0);
    const double t0 = t;
    for (int k = 1; k <= 80; ++k) {
      t = summed_clock ? t + 0.001 : t0 + 0.001 * k;  // a running sum of dt drifts by ulps
      const double a = b.Alpha(t);
      if (k < 70) {
        EXPECT_LT(a, 1.0) << k;
        EXPECT_NEAR(a, k / 70.0, 1e-9) << k;
      } else {
        EXPECT_EQ(a, 1.0) << k;
        EXPECT_EQ(b.DWeight(t), 1.0) << k;
      }
    }
    ArmVector tau;
    b.Blend(kTauP, kTauD, t, &tau);
    EXPECT_EQ(tau, kTauD);
  }
}

TEST(ArmBlendTest, PerStepTorqueChangeIsBoundedByTheLinearRamp) {
  for (const Mode to : {Mode::kD, Mode::kP}) {
    ArmBlend b(0.070, to == Mode::kD ? Mode::kP : Mode::kD);
    const double t0 = 2.0;
    ArmVector prev;
    b.Blend(kTauP, kTauD, t0 - 0.001, &prev);
    b.Start(b.target(), to, t0);
    double worst = 0.0;
    for (int k = 0; k <= 75; ++k) {
      ArmVector tau;
      b.Blend(kTauP, kTauD, t0 + 0.001 * k, &tau);
      for (int j = 0; j < kArmJoints; ++j) {
        const double bound = std::abs(kTauP[j] - kTauD[j]) / 70.0 + 0.05;  // per 1 ms step
        EXPECT_LE(std::abs(tau[j] - prev[j]), bound) << "step " << k << " joint " << j;
      }
      worst = std::max(worst, MaxAbsDiff(tau, prev));
      prev = tau;
    }
    EXPECT_EQ(prev, to == Mode::kD ? kTauD : kTauP);
    EXPECT_GT(worst, 0.0);
  }
}

TEST(ArmBlendTest, ReversalMidBlendIsContinuous) {
  ArmBlend b;
  const double t0 = 0.5;
  b.Start(Mode::kP, Mode::kD, t0);
  ArmVector before, after, tau, prev;
  const double t_rev = t0 + 0.028;
  b.Blend(kTauP, kTauD, t_rev, &before);
  EXPECT_NEAR(b.Alpha(t_rev), 0.4, 1e-12);
  b.Start(Mode::kD, Mode::kP, t_rev);
  b.Blend(kTauP, kTauD, t_rev, &after);
  EXPECT_LT(MaxAbsDiff(before, after), 1e-12);  // no jump
  EXPECT_NEAR(b.Alpha(t_rev), 0.6, 1e-12);      // α restarts from the present mix
  prev = after;
  for (int k = 1; k <= 40; ++k) {
    const double t = t_rev + 0.001 * k;
    b.Blend(kTauP, kTauD, t, &tau);
    for (int j = 0; j < kArmJoints; ++j) {
      EXPECT_LE(std::abs(tau[j] - prev[j]), std::abs(kTauP[j] - kTauD[j]) / 70.0 + 1e-12);
    }
    prev = tau;
    if (k >= 28) {
      EXPECT_EQ(b.Alpha(t), 1.0) << k;  // back at P after 0.4 × 70 ms
    }
  }
  EXPECT_EQ(prev, kTauP);
  // A second reversal mid-way is continuous too.
  b.Start(Mode::kP, Mode::kD, 1.0);
  b.Blend(kTauP, kTauD, 1.01, &before);
  b.Start(Mode::kD, Mode::kP, 1.01);
  b.Blend(kTauP, kTauD, 1.01, &after);
  EXPECT_LT(MaxAbsDiff(before, after), 1e-12);
}

}  // namespace
}  // namespace dlmsim::control
