// The Stribeck friction law at its own extremes, where a division or a comparison could
// give NaN, inf or the wrong branch: v_T = 0 with V_c = 0, v_T just above and just below
// V_c, V_c = 1e-300 and 1e300, mu0 = 0; finite for every finite input
#include "stribeck_friction.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using LAMMPS_NS::GranularStribeck::stribeck_mu;

static const double INF = std::numeric_limits<double>::infinity();
static const double TINY = std::numeric_limits<double>::denorm_min();
static const double HUGE_ = std::numeric_limits<double>::max();

TEST(FrictionExtremes, AtRestWithZeroVc)
{
  EXPECT_EQ(stribeck_mu(1.0, 0.0, 0.0), 1.0);
  EXPECT_EQ(stribeck_mu(1.0, 0.0, TINY), 0.0);
}

TEST(FrictionExtremes, JustBelowAndJustAboveVc)
{
  for (double vc : {6e-6, 0.06, 6e4}) {
    const double below = std::nextafter(vc, 0.0), above = std::nextafter(vc, INF);
    EXPECT_EQ(stribeck_mu(1.0, vc, below), 1.0) << vc;
    EXPECT_EQ(stribeck_mu(1.0, vc, vc), 1.0) << vc;
    EXPECT_LT(stribeck_mu(1.0, vc, above), 1.0) << vc;
    EXPECT_NEAR(stribeck_mu(1.0, vc, above), 1.0, 4e-16) << vc;
  }
}

TEST(FrictionExtremes, TinyVc)
{
  const double vc = 1e-300;
  EXPECT_EQ(stribeck_mu(1.0, vc, 0.0), 1.0);
  EXPECT_EQ(stribeck_mu(1.0, vc, 1e-300), 1.0);
  EXPECT_DOUBLE_EQ(stribeck_mu(1.0, vc, 2e-300), 0.5);
  EXPECT_DOUBLE_EQ(stribeck_mu(10.0, vc, 1.0), 1e-299);    // finite, positive, tiny
  EXPECT_GT(stribeck_mu(1.0, vc, 1e8), 0.0);                // 1e-308: not yet flushed to 0
  EXPECT_EQ(stribeck_mu(1.0, vc, INF), 0.0);
}

TEST(FrictionExtremes, HugeVc)
{
  const double vc = 1e300;
  for (double vt : {0.0, 1.0, 1e299, 1e300}) EXPECT_EQ(stribeck_mu(0.2, vc, vt), 0.2) << vt;
  EXPECT_DOUBLE_EQ(stribeck_mu(0.2, vc, 1e301), 0.02);
  EXPECT_DOUBLE_EQ(stribeck_mu(10.0, vc, HUGE_), 10.0 * 1e300 / HUGE_);
  EXPECT_TRUE(std::isfinite(stribeck_mu(10000.0, vc, HUGE_)));    // mu0 <= 1e4 in LAMMPS
}

TEST(FrictionExtremes, ZeroMu0IsFrictionlessEverywhere)
{
  for (double vc : {0.0, 1e-300, 0.06, 1e300, INF})
    for (double vt : {0.0, TINY, 1e-300, 0.06, 1.0, 1e300, HUGE_})
      EXPECT_EQ(stribeck_mu(0.0, vc, vt), 0.0) << vc << " " << vt;
}

TEST(FrictionExtremes, FiniteForFiniteSpeeds)
{
  for (double mu0 : {0.0, 0.001, 1.0, 10.0, 10000.0})
    for (double vc : {0.0, TINY, 1e-300, 6e-6, 0.06, 6e4, 1e300, INF})
      for (double vt : {0.0, TINY, 1e-300, 1e-6, 1.0, 1e300, HUGE_}) {
        const double mu = stribeck_mu(mu0, vc, vt);
        EXPECT_TRUE(std::isfinite(mu) && mu >= 0.0 && mu <= mu0)
            << mu0 << " " << vc << " " << vt << " -> " << mu;
      }
}
