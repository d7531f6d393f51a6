// Min-warping against the true geometry of analytically rendered views, and the agreement of
// its implementations.

#include "meander/homing/min_warp.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "meander/core/error.hpp"
#include "meander/homing/min_warp_homing.hpp"
#include "testing/circular_room.hpp"

namespace meander::homing {
namespace {

using testing::CircularRoom;

MinWarpOptions WithImpl(MinWarpOptions o, const char* impl) {
  o.implementation = impl;
  return o;
}

// A pose pair in the room: the snapshot anywhere within 0.6 R of the centre, the current pose
// `separation` away in a random direction, both with random headings.
std::pair<Pose2, Pose2> RandomPair(Rng& rng, double room_radius, double separation) {
  while (true) {
    const double r = 0.6 * room_radius * std::sqrt(rng.Uniform()), a = rng.Uniform(-kPi, kPi);
    const Pose2 s(r * std::cos(a), r * std::sin(a), rng.Uniform(-kPi, kPi));
    const double d = rng.Uniform(-kPi, kPi);
    const Pose2 c(s.x + separation * std::cos(d), s.y + separation * std::sin(d), rng.Uniform(-kPi, kPi));
    if (std::hypot(c.x, c.y) < 0.75 * room_radius) return {s, c};
  }
}

TEST(MinWarp, KnownGeometrySigns) {
  // Moved 0.4 m along +x with the heading unchanged: home is straight behind, compass 0. Then
  // the current heading turned by +0.6 rad: the compass (θ_snapshot − θ_current) is −0.6 and
  // home lies at π − 0.6 in the current frame.
  const CircularRoom room(2.0, 7);
  const MinWarpOptions o;
  const Pose2 s(0.0, 0.0, 0.0);
  for (double turn : {0.0, 0.6, -1.9}) {
    const Pose2 c(0.4, 0.0, turn);
    const HomingMeasurement m = MinWarpHome(room.Render(s, 360, 30), room.Render(c, 360, 30), o, std::nullopt);
    ASSERT_TRUE(m.valid);
    EXPECT_NEAR(AngleDiff(m.home_angle, CircularRoom::TrueHomeAngle(s, c)), 0.0, 0.1) << "turn " << turn;
    EXPECT_NEAR(AngleDiff(m.compass, CircularRoom::TrueCompass(s, c)), 0.0, 0.05) << "turn " << turn;
    EXPECT_NEAR(AngleDiff(m.compass, -turn), 0.0, 0.05);
  }
  // Moved sideways to +y in the snapshot frame with the snapshot heading +π/2: in the world the
  // current position is at −x, home lies at world angle 0 → in the current frame (heading π/2) −π/2.
  const Pose2 s2(0.0, 0.0, kPi / 2), c2(-0.4, 0.0, kPi / 2);
  const HomingMeasurement m2 = MinWarpHome(room.Render(s2, 360, 30), room.Render(c2, 360, 30), o, std::nullopt);
  EXPECT_NEAR(AngleDiff(m2.home_angle, -kPi / 2), 0.0, 0.1);
  EXPECT_NEAR(m2.compass, 0.0, 0.05);
}

// The match ratio (best / mean match sum) tells a view of the same place from one of another:
// the same room 0.3 m on stands out far more than a room with other walls; max_match_ratio
// between the two keeps the first and rejects the second.
TEST(MinWarp, MatchRatioTellsTheSamePlaceFromAnother) {
  const CircularRoom room(2.0, 7), other(2.0, 99);
  const Pose2 s(0.0, 0.0, 0.0), c(0.3, 0.0, 0.4);
  MinWarpOptions o;
  o.max_match_ratio = 0.0;  // no limit: every result is returned with its ratio
  const HomingMeasurement same = MinWarpHome(room.Render(s, 360, 30), room.Render(c, 360, 30), o, std::nullopt);
  const HomingMeasurement elsewhere = MinWarpHome(room.Render(s, 360, 30), other.Render(c, 360, 30), o, std::nullopt);
  ASSERT_TRUE(same.valid);
  ASSERT_TRUE(elsewhere.valid);
  EXPECT_GT(same.match_ratio, 0.0);
  EXPECT_LT(same.match_ratio, elsewhere.match_ratio);
  EXPECT_LE(elsewhere.match_ratio, 1.0);
  o.max_match_ratio = 0.5 * (same.match_ratio + elsewhere.match_ratio);
  EXPECT_TRUE(MinWarpHome(room.Render(s, 360, 30), room.Render(c, 360, 30), o, std::nullopt).valid);
  EXPECT_FALSE(MinWarpHome(room.Render(s, 360, 30), other.Render(c, 360, 30), o, std::nullopt).valid);
}

TEST(MinWarp, AccurateOnSeededPairs) {
  const CircularRoom room(2.5, 11);
  MinWarpOptions o;
  std::vector<double> eh, ec;
  Rng rng = Rng::ForPurpose(3, "pairs");
  for (int k = 0; k < 8; ++k) {
    const auto [s, c] = RandomPair(rng, room.radius(), rng.Uniform(0.2, 0.6));
    const HomingPrediction truth{CircularRoom::TrueHomeAngle(s, c), CircularRoom::TrueCompass(s, c)};
    // A prediction off by 0.3 rad, as the filter's pose estimates would be.
    const HomingPrediction pred{truth.home_angle + 0.3, truth.compass - 0.2};
    const HomingMeasurement m = MinWarpHome(room.Render(s, 360, 30), room.Render(c, 360, 30), o, pred);
    eh.push_back(std::abs(AngleDiff(m.home_angle, truth.home_angle)));
    ec.push_back(std::abs(AngleDiff(m.compass, truth.compass)));
  }
  std::sort(eh.begin(), eh.end());
  std::sort(ec.begin(), ec.end());
  EXPECT_LT(eh[eh.size() / 2], 0.1) << "median home-vector error";
  EXPECT_LT(ec[ec.size() / 2], 0.05) << "median compass error";
  EXPECT_LT(eh.back(), 0.5) << "worst home-vector error";
}

// Every implementation produces the same table and the same search result.
TEST(MinWarp, ImplementationsAgreeExactly) {
  Rng rng = Rng::ForPurpose(5, "agree");
  struct Shape {
    int w, h, steps_a, steps_p;
  };
  const std::vector<Shape> shapes = {{120, 20, 40, 40}, {72, 9, 72, 24}, {90, 12, 45, 30}, {360, 12, 72, 72}};
  int pairs = 0;
  for (const Shape& sh : shapes) {
    const int n_pairs = sh.w == 360 ? 1 : 4;
    for (int k = 0; k < n_pairs; ++k, ++pairs) {
      const CircularRoom room(rng.Uniform(1.5, 3.0), rng.NextU64());
      const auto [s, c] = RandomPair(rng, room.radius(), rng.Uniform(0.05, 1.0));
      const Panorama a = room.Render(s, sh.w, sh.h, 1), b = room.Render(c, sh.w, sh.h, 1);
      MinWarpOptions o;
      o.steps_alpha = sh.steps_a;
      o.steps_psi = sh.steps_p;
      o.elevation_model = k % 2 ? "tangent" : "linear";
      o.w = k % 3 == 0 ? 1.0 / 3.0 : 0.1;
      const ScalePlaneStack ref = BuildScalePlanes(a, b, WithImpl(o, "reference"));
      const ScalePlaneStack port = BuildScalePlanes(a, b, WithImpl(o, "portable"), ref.geometry_ptr());
      const ScalePlaneStack fast = BuildScalePlanes(a, b, WithImpl(o, "fast"), ref.geometry_ptr());
      int mismatches = 0;
      for (int si = 0; si < ref.num_scales(); ++si)
        for (int i = 0; i < sh.w; ++i)
          for (int j = 0; j < sh.w; ++j)
            mismatches += ref.at(si, i, j) != port.at(si, i, j) || ref.at(si, i, j) != fast.at(si, i, j);
      ASSERT_EQ(mismatches, 0) << "shape " << sh.w << "x" << sh.h << " pair " << k;
      // Full search only on the small shapes (the reference search is slow), windows on all.
      std::vector<SearchWindow> windows = {SearchWindow{k % sh.steps_a, sh.steps_a / 4 + 1, (3 * k) % sh.steps_p, 7}};
      if (sh.w <= 120) windows.push_back(FullSearchWindow(o));
      for (const SearchWindow& win : windows) {
        const MinWarpResult r = MinWarp(ref, WithImpl(o, "reference"), win);
        for (const char* impl : {"portable", "fast"}) {
          const MinWarpResult f = MinWarp(fast, WithImpl(o, impl), win);
          EXPECT_EQ(r.best_sum, f.best_sum) << impl;
          EXPECT_EQ(r.alpha_index, f.alpha_index) << impl;
          EXPECT_EQ(r.psi_index, f.psi_index) << impl;
          ASSERT_EQ(r.table.size(), f.table.size());
          for (size_t t = 0; t < r.table.size(); ++t)
            ASSERT_TRUE(r.table[t] == f.table[t] || (std::isnan(r.table[t]) && std::isnan(f.table[t])))
                << impl << " entry " << t;
        }
      }
    }
  }
  EXPECT_GE(pairs, 13);
}

TEST(MinWarp, PredictedWindowFindsTheFullOptimumNearThePrediction) {
  const CircularRoom room(2.0, 21);
  MinWarpOptions o;
  const Pose2 s(0.2, -0.1, 0.3), c(0.5, 0.2, -0.4);
  const ScalePlaneStack st = BuildScalePlanes(room.Render(s, 360, 30), room.Render(c, 360, 30), o);
  const MinWarpResult full = MinWarp(st, o, FullSearchWindow(o));
  const HomingMeasurement mf = ToMeasurement(full);
  const SearchWindow win = MakeSearchWindow(o, HomingPrediction{mf.home_angle - 0.4, mf.compass + 0.3});
  EXPECT_EQ(win.alpha_count, 19);
  EXPECT_EQ(win.psi_count, 19);
  const MinWarpResult limited = MinWarp(st, o, win);
  EXPECT_EQ(limited.alpha_index, full.alpha_index);
  EXPECT_EQ(limited.psi_index, full.psi_index);
  EXPECT_EQ(limited.best_sum, full.best_sum);
  // Only the window is filled in the match table.
  const auto filled = std::count_if(limited.table.begin(), limited.table.end(), [](double v) { return !std::isnan(v); });
  EXPECT_EQ(filled, 19 * 19);
  // Without a prediction the "predicted" search falls back to the full one.
  const SearchWindow none = MakeSearchWindow(o, std::nullopt);
  EXPECT_EQ(none.alpha_count, 72);
  EXPECT_EQ(none.psi_count, 72);
}

// A prediction whose compass is 1.2 rad off the truth puts the true optimum outside the ±π/4
// window: the best inside lies on its edge, and with reject_window_edge that is no measurement.
// A prediction 0.3 rad off leaves the optimum inside, valid either way.
TEST(MinWarp, ABestOrientationOnTheWindowEdgeIsNoMeasurement) {
  const CircularRoom room(2.0, 21);
  const Pose2 s(0.2, -0.1, 0.3), c(0.5, 0.2, -0.4);
  const Panorama vs = room.Render(s, 360, 30), vc = room.Render(c, 360, 30);
  const HomingPrediction truth{CircularRoom::TrueHomeAngle(s, c), CircularRoom::TrueCompass(s, c)};
  MinWarpOptions o;
  // The default match-ratio limit rejects the wrong edge result by itself; the window-edge rule
  // is looked at alone.
  EXPECT_FALSE(MinWarpHome(vs, vc, o, HomingPrediction{truth.home_angle, truth.compass + 1.2}).valid);
  EXPECT_TRUE(MinWarpHome(vs, vc, o, HomingPrediction{truth.home_angle, truth.compass + 0.3}).valid);
  o.max_match_ratio = 0.0;
  const ScalePlaneStack st = BuildScalePlanes(vs, vc, o);
  const HomingPrediction far{truth.home_angle, truth.compass + 1.2}, near{truth.home_angle, truth.compass + 0.3};
  const SearchWindow wf = MakeSearchWindow(o, far), wn = MakeSearchWindow(o, near);
  EXPECT_TRUE(OnWindowEdge(MinWarp(st, o, wf), wf));
  EXPECT_FALSE(OnWindowEdge(MinWarp(st, o, wn), wn));
  EXPECT_FALSE(OnWindowEdge(MinWarp(st, o, FullSearchWindow(o)), FullSearchWindow(o)));  // no edge
  // The rule is off by default (the paper's method): the edge result is returned, and it is wrong.
  const HomingMeasurement kept = MinWarpHome(vs, vc, o, far);
  ASSERT_TRUE(kept.valid);
  EXPECT_GT(std::abs(AngleDiff(kept.compass, truth.compass)), 0.3);
  o.reject_window_edge = true;
  EXPECT_FALSE(MinWarpHome(vs, vc, o, far).valid);
  const HomingMeasurement inside = MinWarpHome(vs, vc, o, near);
  ASSERT_TRUE(inside.valid);
  EXPECT_NEAR(AngleDiff(inside.compass, truth.compass), 0.0, 0.05);
  // The homing method behind the filter's interface does the same.
  MinWarpHoming homing{o};
  const View a{1, 0.0, std::make_shared<Panorama>(vs)}, b{2, 1.0, std::make_shared<Panorama>(vc)};
  EXPECT_FALSE(homing.Home(a, b, far).valid);
  EXPECT_TRUE(homing.Home(a, b, near).valid);
}

// The edge of a window that wraps round ψ = 0.
TEST(MinWarp, WindowEdgeWrapsRound) {
  MinWarpResult r;
  r.steps_psi = 72;
  const SearchWindow w{0, 19, 65, 19};  // ψ steps 65 .. 71, 0 .. 11
  for (int i : {65, 11}) {
    r.psi_index = i;
    EXPECT_TRUE(OnWindowEdge(r, w)) << i;
  }
  for (int i : {66, 71, 0, 10}) {
    r.psi_index = i;
    EXPECT_FALSE(OnWindowEdge(r, w)) << i;
  }
}

TEST(MinWarp, ExchangeViewsIsItsOwnInverse) {
  const HomingMeasurement m{true, 1.0, -0.7, 5.0};
  const HomingMeasurement back = ExchangeViews(ExchangeViews(m));
  EXPECT_NEAR(AngleDiff(back.home_angle, m.home_angle), 0.0, 1e-12);
  EXPECT_NEAR(AngleDiff(back.compass, m.compass), 0.0, 1e-12);
  // And it matches the geometry: the exchanged search on rendered views agrees with the truth.
  const CircularRoom room(2.0, 8);
  const Pose2 s(-0.3, 0.1, 1.0), c(0.1, 0.3, 0.2);
  MinWarpOptions o;
  o.exchange = "average";
  const HomingMeasurement e = MinWarpHome(room.Render(s, 360, 30), room.Render(c, 360, 30), o, std::nullopt);
  EXPECT_NEAR(AngleDiff(e.home_angle, CircularRoom::TrueHomeAngle(s, c)), 0.0, 0.1);
  EXPECT_NEAR(AngleDiff(e.compass, CircularRoom::TrueCompass(s, c)), 0.0, 0.05);
}

TEST(MinWarp, HomingMethodInterface) {
  const CircularRoom room(2.0, 9);
  MinWarpHoming homing{MinWarpOptions{}};
  EXPECT_TRUE(homing.NeedsImages());
  const Pose2 s(0.0, 0.3, -2.0), c(0.35, 0.1, 2.5);
  View vs{1, 0.0, std::make_shared<Panorama>(room.Render(s, 360, 30))};
  View vc{2, 1.0, std::make_shared<Panorama>(room.Render(c, 360, 30))};
  const HomingMeasurement m = homing.Home(vs, vc, std::nullopt);
  ASSERT_TRUE(m.valid);
  EXPECT_NEAR(AngleDiff(m.home_angle, CircularRoom::TrueHomeAngle(s, c)), 0.0, 0.2);
  EXPECT_NEAR(AngleDiff(m.compass, CircularRoom::TrueCompass(s, c)), 0.0, 0.05);
  EXPECT_GT(m.match_value, 0.0);
  // Same call again (memory reused): same answer.
  const HomingMeasurement m2 = homing.Home(vs, vc, std::nullopt);
  EXPECT_EQ(m.home_angle, m2.home_angle);
  EXPECT_EQ(m.compass, m2.compass);
  // A view without an image gives an invalid measurement, not a crash.
  EXPECT_FALSE(homing.Home(View{3, 0.0, nullptr}, vc, std::nullopt).valid);
}

TEST(MinWarp, BadInputIsAnInputError) {
  const MinWarpOptions o;
  const Panorama a(360, 30, 100.0f), b(360, 20, 100.0f), c(350, 30, 100.0f), empty;
  EXPECT_THROW(BuildScalePlanes(a, b, o), InputError);
  EXPECT_THROW(BuildScalePlanes(c, c, o), InputError);  // 72 does not divide 350
  EXPECT_THROW(BuildScalePlanes(empty, empty, o), InputError);
  try {
    BuildScalePlanes(c, c, o);
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not divisible"), std::string::npos) << e.what();
  }
  MinWarpOptions bad = o;
  bad.thresholds = "0.0,0.45,0.56";
  EXPECT_THROW(ParseScaleSet(bad), InputError);
  bad = o;
  bad.scales = "0.4,0.5,x";
  EXPECT_THROW(MinWarpHoming{bad}, InputError);
  bad = o;
  bad.scales = "0.5,0.4,0.625,0.8,1.0,1.25,1.6,2.0,2.5";
  EXPECT_THROW(ParseScaleSet(bad), InputError);
}

TEST(MinWarpGeometry, ScaleSelectionFollowsEquationOne) {
  const ScaleSet set = ParseScaleSet(MinWarpOptions{});
  // y = 0: the column keeps its size (σ = 1 → scale 1.0, index 4).
  EXPECT_EQ(SelectScale(set, 1.0, 0.0), 4);
  // The paper's example: σ = 0.694 → scale 0.625 (index 2).
  const double x = 0.5, y = std::asin(std::sin(x) / 0.694) - x;  // sin x / sin(x + y) = 0.694
  EXPECT_EQ(SelectScale(set, x, y), 2);
  EXPECT_EQ(SelectScale(set, -x, -y), 2);
  EXPECT_EQ(SelectScale(set, x + y, -y), 6);  // the inverse, 1/0.694 = 1.44 → scale 1.6
  // σ beyond the last threshold is not searched.
  EXPECT_EQ(SelectScale(set, 0.5, kPi - 0.5 - 0.01), -1);
  const auto g = BuildMinWarpGeometry(360, MinWarpOptions{});
  EXPECT_EQ(g->run_begin.size(), 361u);
  EXPECT_GT(g->candidates_per_hypothesis, 20000);
  EXPECT_LT(g->candidates_per_hypothesis, 360 * 182);
}

}  // namespace
}  // namespace meander::homing
