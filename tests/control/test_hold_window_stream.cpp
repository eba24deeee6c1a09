// The streaming held-window rule must give exactly what findHeldWindow gives on the same trace
// (same windows, same first qualifying window, bit-identical mean and spread).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "exo/common/check.hpp"
#include "exo/common/hold_window.hpp"
#include "exo/common/hold_window_stream.hpp"

using namespace exo;

namespace {
std::optional<HeldWindow> stream(const std::vector<double>& t, const std::vector<double>& a,
                                 double w = 1.0, double spread = degToRad(10.0)) {
  HeldWindowTracker tr(w, spread);
  for (std::size_t i = 0; i < t.size(); ++i)
    if (auto r = tr.feed(t[i], a[i])) return r;
  return tr.finish();
}

void expectSame(const std::optional<HeldWindow>& a, const std::optional<HeldWindow>& b) {
  ASSERT_EQ(a.has_value(), b.has_value());
  if (!a) return;
  EXPECT_EQ(a->first, b->first);
  EXPECT_EQ(a->last, b->last);
  EXPECT_EQ(a->start_s, b->start_s);
  EXPECT_EQ(a->mean_rad, b->mean_rad);
  EXPECT_EQ(a->spread_rad, b->spread_rad);
}
}  // namespace

TEST(HoldWindowStream, AgreesWithTheBatchRuleOnRandomTraces) {
  std::mt19937 rng(20261212);  // fixed seed
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int found = 0, none = 0;
  for (int trial = 0; trial < 400; ++trial) {
    // Irregular sampling (5-200 Hz with jitter), random start time, random walks with quiet
    // stretches; some windows and spread limits other than the paper's.
    const double rate = 5.0 + 195.0 * u(rng);
    const double window = trial % 4 == 0 ? 0.3 + 2.0 * u(rng) : 1.0;
    const double spread = trial % 5 == 0 ? degToRad(2.0 + 20.0 * u(rng)) : degToRad(10.0);
    std::vector<double> t, a;
    double ti = 100.0 * u(rng), ang = degToRad(180.0 * u(rng));
    const int n = 10 + static_cast<int>(600 * u(rng));
    for (int i = 0; i < n; ++i) {
      t.push_back(ti);
      a.push_back(ang);
      ti += (0.5 + u(rng)) / rate;
      if (i % 50 == 0 && u(rng) < 0.3) ti += 2.0 * u(rng);  // gaps: empty windows are skipped
      const bool quiet = std::fmod(ti, 7.0) < 2.0 * u(rng) + 0.5;
      ang += degToRad((quiet ? 0.8 : 12.0) * (u(rng) - 0.5));
    }
    const auto batch = findHeldWindow(t, a, window, spread);
    expectSame(stream(t, a, window, spread), batch);
    (batch ? found : none)++;
  }
  EXPECT_GT(found, 50);  // both outcomes are exercised
  EXPECT_GT(none, 20);
}

TEST(HoldWindowStream, WindowEdgesOnARegularGridAgree) {
  // 100 Hz from t = 0: samples land on window ends; windows of exactly 10 deg spread are
  // ignored, the first below 10 deg counts.
  std::vector<double> t, a;
  for (int i = 0; i <= 400; ++i) {
    t.push_back(i / 100.0);
    const int w = i / 100;
    const double spread = w < 2 ? 10.0 : 9.99;
    a.push_back(degToRad(90.0 + ((i % 100) < 50 ? 0.0 : spread)));
  }
  const auto s = stream(t, a);
  expectSame(s, findHeldWindow(t, a));
  ASSERT_TRUE(s);
  EXPECT_DOUBLE_EQ(s->start_s, 2.0);
}

TEST(HoldWindowStream, ReturnsAtTheClosingSampleAndStays) {
  HeldWindowTracker tr;
  for (int i = 0; i < 100; ++i) EXPECT_FALSE(tr.feed(i / 100.0, 1.0));  // [0,1) not yet judged
  const auto r = tr.feed(1.0, 1.0);                                     // closes [0,1)
  ASSERT_TRUE(r);
  EXPECT_EQ(r->last, 100u);
  EXPECT_FALSE(tr.feed(1.01, 2.0));  // later samples change nothing
  EXPECT_EQ(tr.found()->mean_rad, 1.0);
  tr.reset();
  EXPECT_FALSE(tr.found());
}

TEST(HoldWindowStream, TrailingPartialWindowDoesNotCount) {
  HeldWindowTracker tr;
  for (int i = 0; i < 50; ++i) tr.feed(i / 100.0, 0.5);
  EXPECT_FALSE(tr.finish());
}

TEST(HoldWindowStream, BadInputIsRejected) {
  EXPECT_THROW(HeldWindowTracker(0.0), InputError);
  EXPECT_THROW(HeldWindowTracker(1.0, -1.0), InputError);
  HeldWindowTracker tr;
  tr.feed(1.0, 0.0);
  EXPECT_THROW(tr.feed(0.5, 0.0), InputError);
  EXPECT_THROW(tr.feed(2.0, std::nan("")), InputError);
}
