#include "agm/sensor/beam_model.hpp"

#include <gtest/gtest.h>

namespace agm {
namespace {

TEST(BeamModel, OctoMapDefaults) {
  const BeamModel model;
  const Beam beam;
  EXPECT_EQ(model.hitCell(beam, {0, 0}).steps, 868);   // logit(0.7) * 1024
  EXPECT_EQ(model.freeCell(beam, {0, 0}).steps, -415); // logit(0.4) * 1024
}

TEST(BeamModel, RejectsProbabilitiesOnTheWrongSide) {
  EXPECT_THROW(BeamModel(0.4, 0.4), Error);
  EXPECT_THROW(BeamModel(0.7, 0.6), Error);
  EXPECT_NO_THROW(BeamModel(0.9, 0.2));
}

}  // namespace
}  // namespace agm
