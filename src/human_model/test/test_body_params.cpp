#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>

#include "human_model/body.hpp"
#include "human_model/body_params.hpp"

using human_model::BodyParams;
using human_model::Sex;
using testing::HasSubstr;
using testing::ThrowsMessage;

TEST(BodyParams, ParsesBothSexesAndNamesTheFieldOnUnknownText) {
  EXPECT_EQ(human_model::parse_sex("male"), Sex::kMale);
  EXPECT_EQ(human_model::parse_sex("female"), Sex::kFemale);
  EXPECT_THAT([] { human_model::parse_sex("robot", "--sex"); },
              ThrowsMessage<std::invalid_argument>(
                  HasSubstr("--sex: expected 'male' or 'female' (got 'robot')")));
}

TEST(BodyParams, RejectsNonPositiveOrNonFiniteScales) {
  BodyParams negative;
  negative.radius_scale = -1.0;
  EXPECT_THAT([&] { negative.validate(); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("BodyParams.radius_scale")));
  BodyParams zero_height;
  zero_height.height_scale = 0.0;
  EXPECT_THAT([&] { human_model::build_body(zero_height); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("BodyParams.height_scale")));
  BodyParams nan_height;
  nan_height.height_scale = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(nan_height.validate(), std::invalid_argument);
  EXPECT_NO_THROW(BodyParams{}.validate());
}

TEST(BodyParams, DrawSexIsSeededAndGivesBothSexes) {
  int male = 0;
  for (uint64_t seed = 0; seed < 400; ++seed) {
    std::mt19937_64 a(seed), b(seed);
    const Sex sex = human_model::draw_sex(a);
    EXPECT_EQ(sex, human_model::draw_sex(b));
    male += sex == Sex::kMale;
  }
  EXPECT_GT(male, 150);
  EXPECT_LT(male, 250);
}
