// The table of E's terms (energy_terms.h): the config keys follow from it, a term that is
// switched off is not evaluated, and the total weighs the terms by it.
#include "tracker/energy_terms.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>

#include "test_scenes.h"
#include "tracker/objective.h"
#include "tracker/preprocess.h"
#include "tracker/tracker_config.h"

namespace handtrack {
namespace {

using ::testing::HasSubstr;
using testing_scenes::OpenHandAt;
using testing_scenes::PaintModel;

TEST(EnergyTermsTest, ConfigKeysFollowTheTable) {
  TrackerConfig c;
  std::set<std::string> keys;
  ForEachConfigField(c, [&](std::string_view key, ConfigValue) { keys.emplace(key); });
  for (const EnergyTerm& term : kEnergyTerms) {
    EXPECT_EQ(term.switch_key, "terms." + std::string(term.key));
    EXPECT_TRUE(keys.count(std::string(term.switch_key))) << term.key;
    if (term.key == "sim") {
      EXPECT_TRUE(term.weight_key.empty()) << "E_sim weighs 1";
    } else {
      EXPECT_EQ(term.weight_key, "weights." + std::string(term.key));
      EXPECT_TRUE(keys.count(std::string(term.weight_key))) << term.key;
    }
    EXPECT_EQ(TermIndex(term.key), static_cast<size_t>(&term - kEnergyTerms.data()));
  }
  EXPECT_EQ(TermIndex("nope"), kNumEnergyTerms);
  EXPECT_THROW(c.objective.term("nope"), std::out_of_range);
  // Through the config's setter, to the table's entry.
  ASSERT_TRUE(SetConfigField(c, "weights.dan", "0.3"));
  ASSERT_TRUE(SetConfigField(c, "terms.lim", "false"));
  EXPECT_DOUBLE_EQ(c.objective.term("dan").weight, 0.3);
  EXPECT_FALSE(c.objective.term("lim").on);
  // The paper's weights by default.
  const TrackerConfig defaults;
  EXPECT_DOUBLE_EQ(defaults.objective.term("col").weight, 1.0);
  EXPECT_DOUBLE_EQ(defaults.objective.term("dan").weight, 0.1);
  EXPECT_DOUBLE_EQ(defaults.objective.term("lim").weight, 0.2);
  EXPECT_DOUBLE_EQ(defaults.objective.term("smo").weight, 1.0);
}

TEST(EnergyTermsTest, CheckNamesTheBadWeight) {
  TrackerConfig c;
  c.objective.term("lim").weight = -1;
  ASSERT_TRUE(c.Check().has_value());
  EXPECT_THAT(*c.Check(), HasSubstr("weights.lim"));
  c = TrackerConfig{};
  c.objective.term("smo").weight = std::numeric_limits<double>::infinity();
  EXPECT_THAT(c.Check().value_or(""), HasSubstr("weights.smo"));
  c = TrackerConfig{};
  c.objective.term("sim").weight = 2;  // not a config key: set in code only
  EXPECT_THAT(c.Check().value_or(""), HasSubstr("terms.sim"));
}

class EnergyTermsSceneTest : public ::testing::Test {
 protected:
  void SetUp() override {
    camera_ = Senz3dIntrinsics();
    theta_ = OpenHandAt(5, 60, 330);
    image_ = BuildImageMixture(FilterDepth(PaintModel(model_, theta_, camera_), {}), camera_, {});
    // A pose off the data, bent against its limits, moving: every term is non-zero.
    moved_ = theta_;
    moved_.head<3>() += Eigen::Vector3d(25, -10, 15);
    moved_[FingerParam(kIndex, 1)] = -1.0, moved_[FingerParam(kMiddle, 0)] = -0.6;
    previous_ = theta_, previous2_ = theta_;
    previous2_[0] -= 20;
    // Beyond the index and middle fingertips, where no model Gaussian reaches.
    const SkeletonPose pose = ForwardKinematics(model_.shape, theta_);
    for (int f : {kIndex, kMiddle})
      tips_.push_back(pose.tip_in_camera[f] + Eigen::Vector3d(0, -18, -8));
  }
  ObjectiveContext Context(const ObjectiveOptions& options) const {
    ObjectiveContext ctx{&image_,
                         &camera_,
                         &model_,
                         &options,
                         ModelSelfOverlap(model_, options.collision_sigma_scale),
                         {},
                         {}};
    ctx.previous = previous_, ctx.previous2 = previous2_;
    ctx.tip_extrema = &tips_;
    return ctx;
  }
  HandModel model_ = MakeHandModel();
  std::vector<Eigen::Vector3d> tips_;  // E_tip's candidates
  CameraIntrinsics camera_;
  HandPose theta_, moved_, previous_, previous2_;
  ImageMixture image_;
};

TEST_F(EnergyTermsSceneTest, ASwitchedOffTermIsNotEvaluated) {
  const ObjectiveOptions all;
  HandPose unused;  // (E_sim's sums differ in the last bits with and without the gradient)
  const ObjectiveTerms every = EvaluateObjective(Context(all), moved_, &unused);
  for (size_t i = 0; i < kNumEnergyTerms; ++i)
    ASSERT_GT(std::abs(every.value[i]), 0) << kEnergyTerms[i].key << " is 0 at the test pose";
  for (size_t off = 0; off < kNumEnergyTerms; ++off) {
    ObjectiveOptions o;
    o.terms[off].on = false;
    const ObjectiveContext ctx = Context(o);
    HandPose gradient;
    const ObjectiveTerms t = EvaluateObjective(ctx, moved_, &gradient);
    for (size_t i = 0; i < kNumEnergyTerms; ++i)
      EXPECT_EQ(t.value[i], i == off ? 0.0 : every.value[i]) << kEnergyTerms[off].key << " off";
    // What E is without it, and its value on request all the same.
    const double weighed =
        off == kSimTerm ? every.value[off] : -all.terms[off].weight * every.value[off];
    EXPECT_NEAR(t.total, every.total - weighed, 1e-12);
    EXPECT_DOUBLE_EQ(EvaluateTerm(ctx, moved_, off), every.value[off]);
  }
}

TEST_F(EnergyTermsSceneTest, TotalIsTheWeightedSum) {
  ObjectiveOptions o;
  o.term("col").weight = 3, o.term("dan").weight = 0.5, o.term("lim").weight = 2;
  o.term("smo").weight = 0.25, o.term("tip").weight = 0.7;
  const ObjectiveTerms t = EvaluateObjective(Context(o), moved_);
  EXPECT_NEAR(t.total,
              t.of("sim") - 3 * t.of("col") - 0.5 * t.of("dan") - 2 * t.of("lim") -
                  0.25 * t.of("smo") - 0.7 * t.of("tip"),
              1e-12);
  EXPECT_EQ(t.total, WeightedTotal(t, o));
}

}  // namespace
}  // namespace handtrack
