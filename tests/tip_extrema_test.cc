// The fingertip candidates of the data (tracker/tip_extrema.h) on painted mixtures: a palm
// with fingers and a wrist, at one depth or with a step in depth.
#include "tracker/tip_extrema.h"

#include <gtest/gtest.h>

#include <numbers>
#include <vector>

namespace handtrack {
namespace {

class TipExtremaTest : public ::testing::Test {
 protected:
  // Square leaves of `side` px from (u0, v0) over w x h px, at depth_mm.
  void Paint(int u0, int v0, int w, int h, int side, double depth_mm) {
    for (int v = v0; v < v0 + h; v += side)
      for (int u = u0; u < u0 + w; u += side) {
        const double cu = u + 0.5 * side, cv = v + 0.5 * side;
        leaves_.push_back(
            {cu, cv, side / std::numbers::sqrt2, depth_mm, camera_.Unproject(cu, cv, depth_mm)});
      }
  }
  // A palm of 40 x 40 px at (140, 100) in 4 px leaves, three fingers of 8 x 40 px above it
  // at u = 140, 156, 172 in 2 px leaves, a wrist of 24 x 32 px below in 8 px leaves; all
  // at 400 mm but the fingers, at finger_depth_mm.
  ImageMixture Hand(double finger_depth_mm) {
    leaves_.clear();
    Paint(140, 100, 40, 40, 4, 400);
    for (int f = 0; f < 3; ++f) Paint(140 + 16 * f, 60, 8, 40, 2, finger_depth_mm);
    Paint(148, 140, 24, 32, 8, 400);
    return MakeImageMixture(leaves_);
  }
  Eigen::Vector3d Point(double u, double v, double depth_mm = 400) const {
    return camera_.Unproject(u, v, depth_mm);
  }

  CameraIntrinsics camera_ = Senz3dIntrinsics();
  std::vector<ImageGaussian> leaves_;
  const Eigen::Vector3d up_ = Eigen::Vector3d(0, -1, 0);  // towards the fingers: -y
};

TEST_F(TipExtremaTest, FindsTheFingertipsAndSkipsTheWrist) {
  const ImageMixture hand = Hand(400);
  const std::vector<TipExtremum> e = GeodesicExtrema(hand, Point(160, 120), up_, 3, 20);
  ASSERT_EQ(e.size(), 3u);
  for (int f = 0; f < 3; ++f) {
    // Each fingertip's top leaf (2 px: about 3 mm here) is one of the three.
    const Eigen::Vector3d tip = Point(140 + 16 * f + 4, 61);
    double nearest_mm = 1e9;
    for (const TipExtremum& x : e)
      nearest_mm = std::min(nearest_mm, (x.point_in_camera - tip).norm());
    EXPECT_LT(nearest_mm, 10) << "finger " << f;
  }
  for (const TipExtremum& x : e) {
    EXPECT_LT(x.point_in_camera.y(), Point(160, 100).y()) << "above the palm";
    EXPECT_GT(x.geodesic_mm, 20);
  }
  // The wrist's end is further along the surface than a fingertip is but lies behind the
  // source: passed over, not counted against `count`.
  const std::vector<TipExtremum> down = GeodesicExtrema(hand, Point(160, 120), -up_, 3, 20);
  ASSERT_FALSE(down.empty());
  for (const TipExtremum& x : down) EXPECT_GT(x.point_in_camera.y(), Point(160, 120).y());
}

TEST_F(TipExtremaTest, ADepthStepCutsTheSurface) {
  // Fingers 30 mm in front of the palm: no link crosses the step, the source reaches no
  // finger, and its extrema are the palm's top edge at most.
  const ImageMixture hand = Hand(370);
  for (const TipExtremum& x : GeodesicExtrema(hand, Point(160, 120), up_, 3, 20))
    EXPECT_GT(x.point_in_camera.y(), Point(160, 99).y()) << "on a finger";
  // 10 mm in front: linked.
  EXPECT_EQ(GeodesicExtrema(Hand(390), Point(160, 120), up_, 3, 20).size(), 3u);
}

TEST_F(TipExtremaTest, NothingWhenThereIsNothingToFind) {
  const ImageMixture hand = Hand(400);
  EXPECT_TRUE(GeodesicExtrema(MakeImageMixture({}), Point(160, 120), up_, 5, 20).empty());
  EXPECT_TRUE(GeodesicExtrema(hand, Point(160, 120), up_, 0, 20).empty());
  EXPECT_TRUE(GeodesicExtrema(hand, Point(160, 120), up_, 5, 1000).empty()) << "none so far";
}

}  // namespace
}  // namespace handtrack
